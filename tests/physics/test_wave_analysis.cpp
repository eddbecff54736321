// Zero-crossing waves, the harmonic fit and the incident/reflected separation on synthetic series whose
// answers are known.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "physics/kernels.hpp"
#include "physics/wave_analysis.hpp"

namespace wavesph {
namespace {

struct Series {
  std::vector<double> t, eta;
};

template <class F>
Series sample(F f, double t_end, double dt) {
  Series s;
  for (double t = 0; t <= t_end; t += dt) {
    s.t.push_back(t);
    s.eta.push_back(f(t));
  }
  return s;
}

TEST(WaveAnalysis, ZeroCrossingHeightsAndPeriodsOfASteepWave) {
  // A second-order Stokes-like profile (crests higher than troughs are deep) on an offset level.
  const double T = 1.3, w = 2 * kPi / T, a = 0.05;
  const Series s =
      sample([&](double t) { return 0.004 + a * std::cos(w * t) + 0.2 * a * std::cos(2 * w * t); }, 20, 0.01);
  const auto waves = zero_upcrossing_waves(s.t, s.eta, 5.0, 15.0);
  ASSERT_GE(waves.size(), 6u);
  for (const Wave& wv : waves) {
    EXPECT_NEAR(wv.t_end - wv.t_start, T, 2e-3);
  }
  // a cos θ + 0.2a cos 2θ has its extremes where sin θ (1 + 0.8 cos θ) = 0, i.e. only at θ = 0 (crest
  // 1.2a) and θ = π (trough −0.8a): the height is 2a (to the 0.01 s sampling, 2e−4 m).
  for (const Wave& wv : waves) EXPECT_NEAR(wv.height, 2 * a, 2e-4);
}

TEST(WaveAnalysis, HarmonicFitRecoversAmplitudeAndPhase) {
  const double w = 4.8332194670612196;
  const Series s =
      sample([&](double t) { return 0.01 + 0.047 * std::cos(w * t - 2.1) + 0.004 * std::cos(2 * w * t); }, 10, 0.01);
  const Harmonic h = fit_harmonic(s.t, s.eta, w, 4.5, 7.0);  // not a whole number of periods
  EXPECT_NEAR(h.amplitude, 0.047, 2e-4);
  EXPECT_NEAR(h.phase, 2.1, 5e-3);
  EXPECT_NEAR(h.mean, 0.01, 5e-4);
}

// A partially standing wave, η(x, t) = a_I cos(ωt − kx) + a_R cos(ωt + kx + θ) plus a second harmonic and a
// set-up, sampled at gauges as the solver writes them; the separation gives back a_I, a_R whatever the
// gauges see locally (near a node of the first harmonic a gauge's zero crossings count two waves a period).
TEST(WaveAnalysis, SeparationRecoversIncidentAndReflectedWaves) {
  const double T = 1.3, w = 2 * kPi / T, L = 2.0232, k = 2 * kPi / L;  // case 8: d = 0.326 m
  const double a_i = 0.048, a_r = 0.041, theta = 0.7;
  for (const std::vector<double>& xs : {std::vector<double>{3.36, 3.64}, std::vector<double>{3.36, 3.64, 3.94}}) {
    std::vector<std::complex<double>> z;
    for (double x : xs) {
      const Series s = sample(
          [&](double t) {
            return 0.003 + a_i * std::cos(w * t - k * x) + a_r * std::cos(w * t + k * x + theta) +
                   0.006 * std::cos(2 * w * t - 2 * k * x + 0.3);
          },
          40, 0.002);
      const Harmonic h = fit_harmonic(s.t, s.eta, w, 10.0, 40.0);
      z.push_back(h.complex_amplitude());
    }
    const auto r = separate_incident_reflected(xs, z, k);
    ASSERT_TRUE(r.has_value());
    // The fit over 23.1 periods (not a whole number) lets the second harmonic leak into the first: the
    // separated heights are off by up to 3e−5 m, a third of the tolerance.
    EXPECT_NEAR(r->incident, 2 * a_i, 1e-4) << xs.size() << " gauges";
    EXPECT_NEAR(r->reflected, 2 * a_r, 1e-4);
    EXPECT_NEAR(r->coefficient, a_r / a_i, 3e-3);
  }
}

// A pure progressive wave has no reflection, a perfect standing wave K_r = 1; gauges half a wavelength
// apart see the same amplitude for any mix, and the separation is refused (Goda & Suzuki's spacing rule).
TEST(WaveAnalysis, SeparationLimitsAndRefusedSpacing) {
  const double k = 2 * kPi / 2.0;
  auto at = [&](double x, double a_i, double a_r) {
    return a_i * std::polar(1.0, -k * x) + a_r * std::polar(1.0, k * x);
  };
  const std::vector<double> xs{1.0, 1.3};
  const auto progressive = separate_incident_reflected(xs, std::vector{at(1.0, 0.05, 0), at(1.3, 0.05, 0)}, k);
  ASSERT_TRUE(progressive.has_value());
  EXPECT_NEAR(progressive->incident, 0.1, 1e-12);
  EXPECT_NEAR(progressive->coefficient, 0.0, 1e-12);
  const auto standing = separate_incident_reflected(xs, std::vector{at(1.0, 0.03, 0.03), at(1.3, 0.03, 0.03)}, k);
  ASSERT_TRUE(standing.has_value());
  EXPECT_NEAR(standing->coefficient, 1.0, 1e-12);
  const std::vector<double> half{1.0, 2.0};  // L/2 apart
  EXPECT_FALSE(separate_incident_reflected(half, std::vector{at(1.0, 0.05, 0.01), at(2.0, 0.05, 0.01)}, k));
  const std::vector<double> near{1.0, 1.09};  // 0.045 L apart: below 0.05 L
  EXPECT_FALSE(separate_incident_reflected(near, std::vector{at(1.0, 0.05, 0.01), at(1.09, 0.05, 0.01)}, k));
  const std::vector<double> one{1.0};
  EXPECT_FALSE(separate_incident_reflected(one, std::vector{at(1.0, 0.05, 0.01)}, k));
}

}  // namespace
}  // namespace wavesph
