#pragma once
// Crest tracking of a solitary wave over a run (Section 3, Table 1): per frame, the amplitude
// A is the height of the highest free-surface point (free_surface.hpp) in [x_min, x_max] above
// the still-water depth d; the crest position is the centroid of the part of the hump above
// A/2 (the highest point itself jumps along a flat crest). A is averaged over the frames whose crest lies
// in [window_min, window_max] on its first passage (the wave has left the block region and not
// yet reflected), and
// frames with a crest lower than min_amplitude (still water, no wave yet) do not count;
// the celerity is the least-squares slope of crest position against time in that window.
#include <cmath>
#include <string>
#include <vector>

#include "analysis/free_surface.hpp"
#include "io/frame.hpp"

namespace sph {

struct CrestSample {
  double time = 0, x = 0, A = 0;
};

struct WaveSummary {
  std::vector<CrestSample> samples;
  double A = std::nan(""), A_std = std::nan(""), celerity = std::nan("");
  int frames_in_window = 0;
};

// Mean free-surface height over [x_min, x_max] (the still-water level as the free-surface
// method sees it: the particle set's surface lies about dx/2 above the nominal depth, since
// the first row sits r0 = dx above the bed).
inline double still_level(const Frame& f, double x_min, double x_max, double step, double y = 0.0) {
  FreeSurface fs(f);
  double s = 0;
  int n = 0;
  for (double x = x_min; x <= x_max + 1e-12; x += step) {
    const double e = fs.eta_x(x, y);
    if (std::isfinite(e)) {
      s += e;
      ++n;
    }
  }
  return n ? s / n : std::nan("");
}

// y: 3D only, the line y = const along which the crest is tracked.
inline CrestSample find_crest(const Frame& f, double d, double x_min, double x_max, double step, double y = 0.0) {
  FreeSurface fs(f);
  CrestSample c;
  c.time = f.time;
  c.A = -1e300;
  std::vector<std::pair<double, double>> prof;
  std::size_t top = 0;
  for (double x = x_min; x <= x_max + 1e-12; x += step) {
    const double e = fs.eta_x(x, y);
    if (!std::isfinite(e)) continue;
    prof.emplace_back(x, e - d);
    if (e - d > c.A) {
      c.A = e - d;
      c.x = x;
      top = prof.size() - 1;
    }
  }
  if (prof.empty() || c.A <= 0) return c;
  // centroid of the connected part around the top that lies above A/2
  double sw = 0, swx = 0;
  for (std::size_t k = top; k < prof.size() && prof[k].second > 0.5 * c.A; ++k) {
    sw += prof[k].second - 0.5 * c.A;
    swx += (prof[k].second - 0.5 * c.A) * prof[k].first;
  }
  for (std::size_t k = top; k-- > 0 && prof[k].second > 0.5 * c.A;) {
    sw += prof[k].second - 0.5 * c.A;
    swx += (prof[k].second - 0.5 * c.A) * prof[k].first;
  }
  if (sw > 0) c.x = swx / sw;
  return c;
}

inline WaveSummary summarize_wave(std::vector<CrestSample> s, double window_min, double window_max,
                                  double min_amplitude) {
  WaveSummary w;
  w.samples = std::move(s);
  double sa = 0, saa = 0, st = 0, sx = 0, stt = 0, stx = 0;
  int n = 0;
  bool entered = false;
  for (const auto& c : w.samples) {  // first passage only: from entering the window to leaving it
    if (!entered && c.x >= window_min && c.x <= window_max && c.A >= min_amplitude) entered = true;
    if (!entered) continue;
    if (c.x > window_max || c.x < window_min) break;
    sa += c.A; saa += c.A * c.A;
    st += c.time; sx += c.x; stt += c.time * c.time; stx += c.time * c.x;
    ++n;
  }
  w.frames_in_window = n;
  if (n >= 1) {
    w.A = sa / n;
    w.A_std = std::sqrt(std::max(0.0, saa / n - w.A * w.A));
  }
  if (n >= 3) w.celerity = (n * stx - st * sx) / (n * stt - st * st);
  return w;
}

}  // namespace sph
