#pragma once
// A number written with its unit in quotes, h = "2 cm": the value in the schema's SI unit
// (0.02 m), so that the hint says h = 0.02 and not h = 2. Units not known here give nothing.
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <string>

namespace sph {

// `text` as a number and a unit (spaces allowed between), converted to `si_unit`; nullopt when
// the text is no number, or its unit is neither `si_unit` nor one it converts from.
inline std::optional<double> value_in_unit(const std::string& text, const std::string& si_unit) {
  std::size_t used = 0;
  double num = 0;
  try {
    num = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (!std::isfinite(num)) return std::nullopt;
  std::string unit;
  for (std::size_t k = used; k < text.size(); ++k)
    if (!std::isspace(static_cast<unsigned char>(text[k]))) unit += text[k];
  if (unit.empty() || unit == si_unit) return num;
  static const std::map<std::string, std::map<std::string, double>> factor{
      {"m", {{"mm", 1e-3}, {"cm", 1e-2}, {"dm", 0.1}, {"km", 1e3}, {"um", 1e-6}}},
      {"s", {{"ms", 1e-3}, {"min", 60.0}, {"h", 3600.0}}},
      {"m/s", {{"cm/s", 1e-2}, {"mm/s", 1e-3}, {"km/h", 1.0 / 3.6}}},
      {"kg", {{"g", 1e-3}, {"t", 1e3}}},
      {"kg/m^3", {{"g/cm^3", 1e3}, {"kg/m3", 1.0}}},
      {"min", {{"s", 1.0 / 60}, {"h", 60.0}}},
  };
  const auto u = factor.find(si_unit);
  if (u == factor.end()) return std::nullopt;
  const auto f = u->second.find(unit);
  if (f == u->second.end()) return std::nullopt;
  return num * f->second;
}

}  // namespace sph
