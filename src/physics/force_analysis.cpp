#include "physics/force_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "physics/wave_analysis.hpp"

namespace wavesph {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// x extended by `left` and `right` samples of point reflection about its end samples.
std::vector<double> reflect_pad(std::span<const double> x, std::size_t left, std::size_t right) {
  const std::size_t n = x.size();
  std::vector<double> out;
  out.reserve(n + left + right);
  for (std::size_t k = left; k >= 1; --k) out.push_back(2 * x[0] - x[std::min(k, n - 1)]);
  out.insert(out.end(), x.begin(), x.end());
  for (std::size_t k = 1; k <= right; ++k) out.push_back(2 * x[n - 1] - x[n - 1 - std::min(k, n - 1)]);
  return out;
}

// Topographic prominence of the maximum at p within samples [b, e]: a sample of the same height does
// not stop the walk, a higher one does.
double prominence(std::span<const double> f, std::size_t b, std::size_t e, std::size_t p) {
  double left = f[p], right = f[p];
  for (std::size_t k = p; k > b && f[k - 1] <= f[p]; --k) left = std::min(left, f[k - 1]);
  for (std::size_t k = p; k < e && f[k + 1] <= f[p]; ++k) right = std::min(right, f[k + 1]);
  return f[p] - std::max(left, right);
}

Peak peak_at(std::span<const double> t, std::span<const double> f, std::size_t i) { return {i, t[i], f[i]}; }

}  // namespace

std::vector<double> moving_average(std::span<const double> x, int window, int passes) {
  if (window < 1 || passes < 0) throw std::invalid_argument("moving_average: window ≥ 1 and passes ≥ 0");
  std::vector<double> y(x.begin(), x.end());
  if (y.size() < 2) return y;
  const std::size_t n = y.size(), w = static_cast<std::size_t>(window);
  for (int pass = 0; pass < passes; ++pass) {
    // Odd passes (pass = 0, 2, …) average samples i − ⌊w/2⌋ … i + ⌊(w − 1)/2⌋, even ones the mirror
    // image (the same window for an odd w).
    const std::size_t left = pass % 2 == 0 ? w / 2 : (w - 1) / 2;
    const std::vector<double> p = reflect_pad(y, left, w - 1 - left);
    double sum = 0;
    for (std::size_t k = 0; k < w; ++k) sum += p[k];
    y[0] = sum / static_cast<double>(w);
    for (std::size_t i = 1; i < n; ++i) {
      sum += p[i + w - 1] - p[i - 1];
      y[i] = sum / static_cast<double>(w);
    }
  }
  return y;
}

std::vector<WaveWindow> force_wave_windows(std::span<const double> t, std::span<const double> f, double period,
                                           double t_fit_from) {
  if (t.size() != f.size()) throw std::invalid_argument("force_wave_windows: t and f differ in length");
  if (!(period > 0)) throw std::invalid_argument("force_wave_windows: the period must be > 0");
  std::vector<WaveWindow> waves;
  if (t.size() < 3) return waves;
  const double omega = 2 * std::numbers::pi / period, quarter = 0.25 * period;
  const double fit_from = t.back() - t_fit_from >= period ? t_fit_from : t.front();
  const Harmonic h = fit_harmonic(t, f, omega, fit_from, t.back());
  // Troughs of the fundamental c + A cos(ωt − φ): ωt − φ = π + 2πn.
  const double t_trough = (h.phase + std::numbers::pi) / omega;
  // The trough nearest each t_trough + n·T (n counts periods), found within a quarter period of it. A
  // window without samples (a gap in the series) is skipped to the next window that holds one, and a wave
  // spans two consecutive periods only: no wave across a gap, and no loop over the periods of an empty span.
  // The windows are disjoint, so each holds samples of its own; the loop ends where a period no longer
  // moves the window (times so large that n·T + T is n·T in double precision).
  std::vector<std::size_t> bounds;
  std::vector<double> period_of;
  double t_before = -std::numeric_limits<double>::infinity();
  for (double n = std::ceil((t.front() + quarter - t_trough) / period);; n += 1) {
    const double tn = t_trough + n * period;
    if (tn + quarter > t.back() || !(tn > t_before)) break;
    t_before = tn;
    const auto lo = std::lower_bound(t.begin(), t.end(), tn - quarter);
    const auto hi = std::upper_bound(t.begin(), t.end(), tn + quarter);
    if (lo == hi) {  // *lo > tn + quarter: on from the first window that reaches it
      n = std::ceil((*lo - quarter - t_trough) / period) - 1;
      continue;
    }
    std::size_t best = static_cast<std::size_t>(lo - t.begin());
    for (auto it = lo; it != hi; ++it) {
      const std::size_t i = static_cast<std::size_t>(it - t.begin());
      if (std::isfinite(f[i]) && !(f[i] >= f[best])) best = i;
    }
    bounds.push_back(best);
    period_of.push_back(n);
  }
  for (std::size_t k = 1; k < bounds.size(); ++k) {
    if (period_of[k] == period_of[k - 1] + 1 && bounds[k] > bounds[k - 1] + 1) {
      waves.push_back({bounds[k - 1], bounds[k], t[bounds[k - 1]], t[bounds[k]]});
    }
  }
  return waves;
}

WavePeaks wave_peaks(std::span<const double> t, std::span<const double> f, const WaveWindow& w, double period,
                     const PeakRule& rule) {
  const std::size_t b = w.begin, e = w.end;
  if (t.size() != f.size() || e >= f.size() || b >= e) throw std::invalid_argument("wave_peaks: bad window");
  const auto [lo, hi] =
      std::minmax_element(f.begin() + static_cast<std::ptrdiff_t>(b), f.begin() + static_cast<std::ptrdiff_t>(e) + 1);
  const double threshold = rule.min_prominence * (*hi - *lo), floor = *lo + rule.min_height * (*hi - *lo);
  WavePeaks out;
  if (!(*hi - *lo > 0)) return out;

  // 1–2. The significant interior maxima, in time order (a plateau at its middle sample).
  std::vector<std::size_t> sig;
  for (std::size_t i = b + 1; i < e; ++i) {
    if (!(f[i] > f[i - 1])) continue;
    std::size_t j = i;
    while (j + 1 < e && f[j + 1] == f[i]) ++j;
    if (j + 1 <= e && f[j + 1] < f[i]) {
      const std::size_t p = i + (j - i) / 2;
      if (f[p] >= floor && prominence(f, b, e, p) >= threshold) sig.push_back(p);
    }
    i = j;
  }
  if (sig.empty()) return out;

  // 3. F1: the highest within min_separation·T of the first significant maximum.
  const double separation = rule.min_separation * period;
  std::size_t i1 = sig.front();
  for (std::size_t p : sig) {
    if (t[p] - t[sig.front()] >= separation) break;
    if (f[p] > f[i1]) i1 = p;
  }
  out.f1 = peak_at(t, f, i1);

  // 4. F2: the highest later one, far enough from F1 and behind a dip.
  std::optional<std::size_t> i2;
  for (std::size_t p : sig) {
    if (p <= i1 || t[p] - t[i1] < separation) continue;
    const double dip =
        *std::min_element(f.begin() + static_cast<std::ptrdiff_t>(i1) + 1, f.begin() + static_cast<std::ptrdiff_t>(p));
    if (std::min(f[i1], f[p]) - dip < threshold) continue;
    if (!i2 || f[p] > f[*i2]) i2 = p;
  }
  if (i2) out.f2 = peak_at(t, f, *i2);
  return out;
}

PeakStats peak_stats(std::span<const double> values) {
  PeakStats s;
  s.count = values.size();
  if (values.empty()) {
    s.mean = s.std = s.max = s.min = kNaN;
    return s;
  }
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.count);
  double ss = 0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.std = s.count > 1 ? std::sqrt(ss / static_cast<double>(s.count - 1)) : kNaN;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  s.min = *lo;
  s.max = *hi;
  return s;
}

}  // namespace wavesph
