#include "fluid_from_frame.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/frame.hpp"
#include "kernel/cubic_spline.hpp"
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
    x_.push_back(f.x[2 * i]);
    z_.push_back(f.x[2 * i + 1]);
    u_.push_back(f.v[2 * i]);
    w_.push_back(f.v[2 * i + 1]);
    m_.push_back(f.m[i]);
    rho_.push_back(f.rho[i]);
  }
  if (x_.empty()) throw InputError(fmt::format("{}: the frame holds no fluid particle", path));
  for (std::size_t i = 0; i < x_.size(); ++i)
    if (!(std::isfinite(x_[i]) && std::isfinite(z_[i]) && std::isfinite(u_[i]) && std::isfinite(w_[i]) && m_[i] > 0 &&
          rho_[i] > 0))
      throw InputError(fmt::format("{}: fluid particle {} has a non-finite position or velocity, or a mass or "
                                   "density that is not positive", path, i));
  // cells of edge 2h (the kernel's support) over the particles' bounding box
  cell_ = 2.0 * h_;
  x0_ = *std::min_element(x_.begin(), x_.end());
  z0_ = *std::min_element(z_.begin(), z_.end());
  top_ = *std::max_element(z_.begin(), z_.end());
  nx_ = static_cast<long>((*std::max_element(x_.begin(), x_.end()) - x0_) / cell_) + 1;
  nz_ = static_cast<long>((top_ - z0_) / cell_) + 1;
  std::vector<std::size_t> cell(x_.size());
  start_.assign(static_cast<std::size_t>(nx_ * nz_) + 1, 0);
  for (std::size_t i = 0; i < x_.size(); ++i) {
    const long cx = static_cast<long>((x_[i] - x0_) / cell_), cz = static_cast<long>((z_[i] - z0_) / cell_);
    cell[i] = static_cast<std::size_t>(cz * nx_ + cx);
    ++start_[cell[i] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  order_.resize(x_.size());
  std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < x_.size(); ++i) order_[fill[cell[i]]++] = i;
}

FrameSample FluidFromFrame::at(double x, double z) const {
  FrameSample s;
  const CubicSpline<2> W(h_);
  const long cx = static_cast<long>(std::floor((x - x0_) / cell_)), cz = static_cast<long>(std::floor((z - z0_) / cell_));
  double sm = 0, su = 0, sw = 0;
  for (long kz = std::max(cz - 1, 0L); kz <= std::min(cz + 1, nz_ - 1); ++kz)
    for (long kx = std::max(cx - 1, 0L); kx <= std::min(cx + 1, nx_ - 1); ++kx) {
      const std::size_t c = static_cast<std::size_t>(kz * nx_ + kx);
      for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) {
        const std::size_t j = order_[k];
        const double r = std::hypot(x - x_[j], z - z_[j]);
        if (r >= cell_) continue;
        const double wv = W.W(r), vol = m_[j] / rho_[j] * wv;
        s.phi += vol;
        sm += m_[j] * wv;
        su += vol * u_[j];
        sw += vol * w_[j];
      }
    }
  if (s.phi > 0) {
    s.rho = sm / s.phi;
    s.u = su / s.phi;
    s.w = sw / s.phi;
  }
  return s;
}

double FluidFromFrame::area(double lo, double hi) const {
  double a = 0;
  for (std::size_t i = 0; i < x_.size(); ++i)
    if (x_[i] >= lo && x_[i] < hi) a += m_[i] / rho_[i];
  return a;
}

}  // namespace sph
