#include "fluid_from_frame.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/frame.hpp"
#include "params/input_error.hpp"

namespace sph {

FluidFromFrame::FluidFromFrame(const std::string& path) {
  const Frame f = read_frame(path);
  if (f.dim != 2)
    throw InputError(fmt::format("{}: a frame of a {}D run; wave = \"from_frame\" takes the frame of a 2D run", path,
                                 f.dim));
  f.require({"v", "rho", "mass"}, "wave = \"from_frame\"");
  if (!(f.h > 0)) throw InputError(fmt::format("{}: the frame has no smoothing length h", path));
  h_ = f.h;
  dx_ = f.dx > 0 ? f.dx : f.h;
  time_ = f.time;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.kind[i] != 0) continue;
    x_[0].push_back(f.x[2 * i]);
    x_[1].push_back(f.x[2 * i + 1]);
    u_.push_back(f.v[2 * i]);
    w_.push_back(f.v[2 * i + 1]);
    m_.push_back(f.m[i]);
    rho_.push_back(f.rho[i]);
  }
  if (u_.empty()) throw InputError(fmt::format("{}: the frame holds no fluid particle", path));
  for (std::size_t i = 0; i < u_.size(); ++i)
    if (!(std::isfinite(x_[0][i]) && std::isfinite(x_[1][i]) && std::isfinite(u_[i]) && std::isfinite(w_[i]) &&
          m_[i] > 0 && rho_[i] > 0))
      throw InputError(fmt::format("{}: fluid particle {} has a non-finite position or velocity, or a mass or "
                                   "density that is not positive", path, i));
  top_ = *std::max_element(x_[1].begin(), x_[1].end());
  W_ = CubicSpline<2>(h_);
  cells_.build(x_, u_.size(), 2.0 * h_);
}

FrameSample FluidFromFrame::at(double x, double z) const {
  FrameSample s;
  const double q[2] = {x, z}, r2max = 4.0 * h_ * h_;
  double sm = 0, su = 0, sw = 0;
  cells_.for_each_near(q, [&](std::size_t j) {
    const double r2 = (x - x_[0][j]) * (x - x_[0][j]) + (z - x_[1][j]) * (z - x_[1][j]);
    if (r2 >= r2max) return;
    const double wv = W_.W(std::sqrt(r2)), vol = m_[j] / rho_[j] * wv;
    s.phi += vol;
    sm += m_[j] * wv;
    su += vol * u_[j];
    sw += vol * w_[j];
  });
  if (s.phi > 0) {
    s.rho = sm / s.phi;
    s.u = su / s.phi;
    s.w = sw / s.phi;
  }
  return s;
}

double FluidFromFrame::area(double lo, double hi) const {
  double a = 0;
  for (std::size_t i = 0; i < u_.size(); ++i)
    if (x_[0][i] >= lo && x_[0][i] < hi) a += m_[i] / rho_[i];
  return a;
}

}  // namespace sph
