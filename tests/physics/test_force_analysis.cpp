// The force analysis on synthetic series whose F1 and F2 are known: a single hump (quasi-standing wave),
// a double hump (impact then the water falling back), a double first peak (two close impact spikes), and
// added noise; the filter against a slow window-by-window twin and on signals it must keep.
#include "physics/force_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

namespace wavesph {
namespace {

constexpr double kT = 1.3;  // wave period [s]
constexpr double kPi = std::numbers::pi;

struct Series {
  std::vector<double> t, f;
};

Series sample(const std::function<double(double)>& f, double t_end, double dt) {
  Series s;
  for (std::size_t i = 0; i * dt <= t_end; ++i) {
    s.t.push_back(static_cast<double>(i) * dt);
    s.f.push_back(f(s.t.back()));
  }
  return s;
}

// A pulse of height a and width w [s] at phase tau0 [s] of every period.
double pulse(double t, double tau0, double a, double w) {
  const double d = std::remainder(t - tau0, kT);
  return a * std::exp(-(d / w) * (d / w));
}

// Impact (F1, short and high at 0.30 s of each period) then the water falling back (F2, at 0.75 s).
double double_hump(double t, double f1 = 1000, double f2 = 500) {
  return 200 + pulse(t, 0.30, f1, 0.03) + pulse(t, 0.75, f2, 0.12);
}

// Gaussian noise of standard deviation sigma from a fixed seed, by Box–Muller on std::mt19937_64 (whose
// output the standard fixes, unlike that of the distributions).
std::vector<double> noise(std::size_t n, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto uniform = [&] { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1p-53; };
  std::vector<double> out(n);
  for (double& v : out) v = sigma * std::sqrt(-2 * std::log(uniform())) * std::cos(2 * kPi * uniform());
  return out;
}

struct Found {
  std::vector<WaveWindow> windows;
  std::vector<WavePeaks> peaks;
};

Found analyse(const Series& s, double t_fit_from = 2.0, const PeakRule& rule = {}) {
  Found out;
  out.windows = force_wave_windows(s.t, s.f, kT, t_fit_from);
  for (const WaveWindow& w : out.windows) out.peaks.push_back(wave_peaks(s.t, s.f, w, kT, rule));
  return out;
}

// The phase of t within its period [s], in [0, T).
double phase(double t) { return t - kT * std::floor(t / kT); }

// --- the filter -----------------------------------------------------------------------------------

// The slow twin: every window summed sample by sample, the reflection written out for each index.
std::vector<double> moving_average_slow(std::vector<double> x, int window, int passes) {
  const long n = static_cast<long>(x.size());
  const auto at = [&](const std::vector<double>& y, long m) {
    if (m < 0) return 2 * y[0] - y[static_cast<std::size_t>(std::min(-m, n - 1))];
    if (m > n - 1) return 2 * y[n - 1] - y[static_cast<std::size_t>(n - 1 - std::min(m - (n - 1), n - 1))];
    return y[static_cast<std::size_t>(m)];
  };
  for (int pass = 0; pass < passes; ++pass) {
    const long left = pass % 2 == 0 ? window / 2 : (window - 1) / 2;
    std::vector<double> y(x.size());
    for (long i = 0; i < n; ++i) {
      double sum = 0;
      for (long k = i - left; k < i - left + window; ++k) sum += at(x, k);
      y[static_cast<std::size_t>(i)] = sum / window;
    }
    x = y;
  }
  return x;
}

TEST(ForceAnalysis, FilterMatchesItsSlowTwin) {
  const std::vector<double> x = [] {
    std::vector<double> v = noise(500, 100.0, 7);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] += 1000 + double_hump(0.01 * static_cast<double>(i));
    return v;
  }();
  for (const auto& [window, passes] : {std::pair{10, 5}, std::pair{7, 3}, std::pair{1, 2}, std::pair{4, 0}}) {
    const std::vector<double> fast = moving_average(x, window, passes);
    const std::vector<double> slow = moving_average_slow(x, window, passes);
    ASSERT_EQ(fast.size(), x.size());
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(fast[i], slow[i], 1e-9) << window << " " << i;
  }
  // Series shorter than the window.
  for (std::size_t n : {1u, 2u, 3u, 9u}) {
    const std::vector<double> s(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n));
    const std::vector<double> fast = moving_average(s), slow = moving_average_slow(s, 10, 5);
    for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(fast[i], slow[i], 1e-9) << n;
  }
}

TEST(ForceAnalysis, FilterKeepsAConstantAndALinearTrendToTheEnds) {
  const std::vector<double> c(300, 1234.5);
  for (double v : moving_average(c)) EXPECT_DOUBLE_EQ(v, 1234.5);
  // A linear trend comes out exact but for the lag of half a sample, at the ends too.
  std::vector<double> lin(300);
  for (std::size_t i = 0; i < lin.size(); ++i) lin[i] = -40 + 3.0 * static_cast<double>(i);
  const std::vector<double> y = moving_average(lin);
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(y[i], -40 + 3.0 * (static_cast<double>(i) - 0.5), 1e-9) << i;
}

TEST(ForceAnalysis, FilterKernelIs46SamplesWideWithUnitSumAndHalfASampleLag) {
  std::vector<double> x(200, 0.0);
  x[100] = 1;
  const std::vector<double> y = moving_average(x);
  double sum = 0, moment = 0;
  std::size_t first = y.size(), last = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (std::abs(y[i]) < 1e-15) continue;
    first = std::min(first, i);
    last = std::max(last, i);
    sum += y[i];
    moment += y[i] * static_cast<double>(i);
  }
  EXPECT_EQ(last - first + 1, 46u);
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_NEAR(moment / sum, 100.5, 1e-9);  // the filtered series lags by Δt/2
}

// --- waves, F1 and F2 -------------------------------------------------------------------------------

TEST(ForceAnalysis, SingleHumpGivesF1AtTheCrestAndNoF2) {
  const double dt = 0.01;
  const Series s = sample([](double t) { return 500 + 300 * std::cos(2 * kPi * t / kT); }, 20, dt);
  const Found r = analyse(s);
  ASSERT_GE(r.windows.size(), 13u);
  for (std::size_t k = 0; k < r.windows.size(); ++k) {
    const WaveWindow& w = r.windows[k];
    EXPECT_NEAR(w.t_end - w.t_start, kT, 2 * dt);
    EXPECT_NEAR(std::remainder(w.t_start - 0.5 * kT, kT), 0.0, dt);  // boundaries at the troughs
    ASSERT_TRUE(r.peaks[k].f1) << k;
    EXPECT_NEAR(r.peaks[k].f1->value, 800, 0.1);
    EXPECT_NEAR(std::remainder(r.peaks[k].f1->t, kT), 0.0, dt);
    EXPECT_FALSE(r.peaks[k].f2) << k;
  }
}

TEST(ForceAnalysis, DoubleHumpGivesImpactThenFallBack) {
  const double dt = 0.002;
  for (const double f2 : {500.0, 1150.0}) {  // F2 lower than F1, and higher ("comparable")
    const Series s = sample([&](double t) { return double_hump(t, 1000, f2); }, 20, dt);
    const Found r = analyse(s);
    ASSERT_GE(r.windows.size(), 13u);
    for (std::size_t k = 0; k < r.windows.size(); ++k) {
      const WavePeaks& p = r.peaks[k];
      ASSERT_TRUE(p.f1 && p.f2) << k;
      EXPECT_NEAR(phase(p.f1->t), 0.30, dt);
      EXPECT_NEAR(p.f1->value, 1200, 10);
      EXPECT_NEAR(phase(p.f2->t), 0.75, dt);
      EXPECT_NEAR(p.f2->value, 200 + f2, 1);
    }
  }
}

TEST(ForceAnalysis, ADipBelowTheMeanBetweenF1AndF2DoesNotSplitTheWave) {
  // Between the impact and the fall-back the force drops to its floor: F − mean has two up-crossings in
  // every wave, the segmentation still one wave per period.
  const double dt = 0.01;
  const Series s = sample([](double t) { return pulse(t, 0.2, 1500, 0.05) + pulse(t, 0.75, 1000, 0.08); }, 26, dt);
  const Found r = analyse(s);
  ASSERT_EQ(r.windows.size(), 18u);  // the 20 periods less the two whose search windows leave the series
  for (std::size_t k = 0; k < r.windows.size(); ++k) {
    EXPECT_NEAR(r.windows[k].t_end - r.windows[k].t_start, kT, 0.5 * kT);
    ASSERT_TRUE(r.peaks[k].f1 && r.peaks[k].f2);
    EXPECT_NEAR(phase(r.peaks[k].f1->t), 0.20, dt);
    EXPECT_NEAR(phase(r.peaks[k].f2->t), 0.75, dt);
  }
}

TEST(ForceAnalysis, DoubleFirstPeakIsOneF1) {
  // Two impact spikes 0.04 s apart (the second higher), then the fall-back hump; sampled finely enough
  // (1 ms) that the filter keeps the two spikes apart.
  const double dt = 0.001;
  const Series raw = sample(
      [](double t) {
        return 200 + pulse(t, 0.30, 900, 0.008) + pulse(t, 0.34, 1100, 0.008) + pulse(t, 0.75, 500, 0.12);
      },
      15, dt);
  for (const bool filtered : {false, true}) {
    Series s = raw;
    if (filtered) s.f = moving_average(raw.f);
    const Found r = analyse(s);
    ASSERT_GE(r.windows.size(), 9u);
    for (std::size_t k = 0; k < r.windows.size(); ++k) {
      const WavePeaks& p = r.peaks[k];
      ASSERT_TRUE(p.f1 && p.f2) << k;
      EXPECT_NEAR(phase(p.f1->t), 0.34, 0.002) << filtered;             // the higher spike, not the first
      EXPECT_GT(p.f1->value, filtered ? s.f[p.f1->index - 40] : 1290);  // above the first spike, 40 ms before
      EXPECT_NEAR(phase(p.f2->t), 0.75, 0.002) << filtered;             // not the second spike
      EXPECT_NEAR(p.f2->value, 700, 2);
    }
  }
}

TEST(ForceAnalysis, NoiseChangesNeitherTheWavesNorTheirMaxima) {
  const double dt = 0.01;  // the reference resolution's series interval
  // White noise of standard deviation σ leaves σ·√(Σ w²) after the filter (w its kernel).
  const double kept = [] {
    std::vector<double> x(200, 0.0);
    x[100] = 1;
    double s2 = 0;
    for (double w : moving_average(x)) s2 += w * w;
    return std::sqrt(s2);
  }();
  EXPECT_NEAR(kept, 0.21, 0.01);
  for (const bool hump : {false, true}) {
    const auto clean_f = [&](double t) { return hump ? double_hump(t) : 500 + 300 * std::cos(2 * kPi * t / kT); };
    const Series clean = sample(clean_f, 40, dt);
    Series noisy = clean;
    const double sigma = hump ? 100.0 : 30.0;  // 10 % of the force range
    const std::vector<double> e = noise(clean.f.size(), sigma, 42);
    const double tol = 4 * kept * sigma;  // four standard deviations of the filtered noise
    for (std::size_t i = 0; i < e.size(); ++i) noisy.f[i] += e[i];
    Series a = clean, b = noisy;
    a.f = moving_average(clean.f);
    b.f = moving_average(noisy.f);
    const Found ra = analyse(a, 10.0), rb = analyse(b, 10.0);
    ASSERT_EQ(ra.windows.size(), rb.windows.size());
    ASSERT_GE(ra.windows.size(), 29u);
    for (std::size_t k = 0; k < ra.windows.size(); ++k) {
      const WavePeaks &pa = ra.peaks[k], &pb = rb.peaks[k];
      ASSERT_TRUE(pa.f1 && pb.f1);
      EXPECT_NEAR(pb.f1->t, pa.f1->t, 0.05) << hump << " " << k;
      EXPECT_NEAR(pb.f1->value, pa.f1->value, tol) << hump << " " << k;
      ASSERT_EQ(pa.f2.has_value(), hump);
      ASSERT_EQ(pb.f2.has_value(), hump) << "spurious or lost F2 in wave " << k;
      if (!hump) continue;
      EXPECT_NEAR(pb.f2->t, pa.f2->t, 0.06) << k;
      EXPECT_NEAR(pb.f2->value, pa.f2->value, tol) << k;
      // The filter more than halves the 0.03 s impact (its kernel is 0.46 s wide) and keeps its time.
      EXPECT_LT(pa.f1->value, 0.5 * 1200);
      EXPECT_NEAR(phase(pa.f1->t), 0.30 + 0.5 * dt, 0.011);
    }
  }
}

TEST(ForceAnalysis, AFlatSeriesHasWavesButNoMaxima) {
  const Series s = sample([](double) { return 321.0; }, 10, 0.01);
  const Found r = analyse(s);
  ASSERT_FALSE(r.windows.empty());
  for (const WavePeaks& p : r.peaks) EXPECT_FALSE(p.f1 || p.f2);
}

// A gap in the series (rows lost) makes no wave across it, and a last row far beyond the others costs
// nothing (fuzzing found t = 2.4e9 s after 10 s of rows: a window per period of the empty span took 2 GB;
// then t = 1e21 s, where n·T + T rounds to n·T and the loop stood still).
TEST(ForceAnalysis, NoWaveAcrossAGapAndNoCostForAnEmptySpan) {
  Series s = sample([](double t) { return double_hump(t); }, 20, 0.01);
  const Found whole = analyse(s);
  Series gap;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (s.t[i] < 8 || s.t[i] > 12) {
      gap.t.push_back(s.t[i]);
      gap.f.push_back(s.f[i]);
    }
  }
  const Found cut = analyse(gap);
  for (const WaveWindow& w : cut.windows) {
    EXPECT_TRUE(w.t_end <= 8 || w.t_start >= 12) << "a wave from " << w.t_start << " to " << w.t_end << " s";
  }
  EXPECT_GE(cut.windows.size(), whole.windows.size() - 4);  // only the waves in and at the gap's ends are gone
  for (double t_far : {2.4e9, 1e21}) {  // 1e21 s: a period no longer moves a time in double precision
    Series far = s;
    far.t.push_back(t_far);
    far.f.push_back(far.f.back());
    EXPECT_EQ(force_wave_windows(far.t, far.f, kT, 2.0).size(), force_wave_windows(s.t, s.f, kT, 2.0).size()) << t_far;
  }
}

TEST(ForceAnalysis, PeakStatistics) {
  const std::vector<double> v{1, 2, 3, 4};
  const PeakStats s = peak_stats(v);
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.std, std::sqrt(5.0 / 3.0), 1e-15);  // sample standard deviation
  EXPECT_EQ(s.max, 4);
  EXPECT_EQ(s.min, 1);
  const std::vector<double> one{7};
  EXPECT_TRUE(std::isnan(peak_stats(one).std));
  EXPECT_EQ(peak_stats(one).mean, 7);
  const PeakStats none = peak_stats({});
  EXPECT_EQ(none.count, 0u);
  EXPECT_TRUE(std::isnan(none.mean) && std::isnan(none.max));
}

}  // namespace
}  // namespace wavesph
