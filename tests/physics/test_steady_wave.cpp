// The steady nonlinear wave by Fourier approximation (physics/steady_wave.hpp): its equations hold between
// the points where they were imposed, it converges in the number of terms, and at small heights it is
// Stokes' wave — the first-harmonic share of third-order theory with an error that falls as ε⁴, the bound
// second harmonic of second-order theory, linear theory's wave number.
#include "physics/steady_wave.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "physics/linear_waves.hpp"
#include "physics/second_order_waves.hpp"

namespace wavesph {
namespace {

constexpr double kG = 9.81;
constexpr double kT = 1.3, kD = 0.326;  // case 8's period and depth

// 2a_1/H to third order (Fenton 1985, "A fifth-order Stokes theory for steady waves", J. Waterway Port
// Coastal Ocean Eng. 111(2), 216–234): kη = ε cos θ + ε²B22 cos 2θ + ε³B31(cos θ − cos 3θ) + …, ε = kH/2,
// B31 = −3(1 + 3S + 3S² + 2S³)/(8(1 − S)³), S = sech 2kd, so that 2a_1/H = 1 + ε²B31.
double stokes3_share(double height) {
  const LinearWave w = linear_wave(height, kT, kD, kG);
  const double s = 1.0 / std::cosh(2.0 * w.kd);
  const double b31 = -3.0 * (1 + 3 * s + 3 * s * s + 2 * s * s * s) / (8.0 * std::pow(1 - s, 3));
  const double eps = 0.5 * w.k * height;
  return 1.0 + eps * eps * b31;
}

TEST(SteadyWave, HoldsBetweenItsCollocationPoints) {
  for (const double h : {0.06, 0.12, 0.16}) {  // cases 10, 8 and 14
    const std::optional<SteadyWave> w = steady_wave(h, kT, kD, kG);
    ASSERT_TRUE(w) << "H = " << h;
    // The streamline and Bernoulli's constant between the points, relative to cd and gd: the truncation
    // error of 24 terms, whose last harmonic is below 1e-6 of the first for the steepest case (case 14:
    // 2.9e-7 and 7.5e-7; its 2E_1/H is the same to 1e-8 from 16 to 40 terms). The equations themselves
    // are checked against Stokes theory below.
    EXPECT_LT(steady_wave_residual_between_points(*w, kG), 1e-6) << "H = " << h;
    EXPECT_LT(std::abs(w->harmonics.back()), 1e-6 * w->harmonics.front()) << "H = " << h;
    EXPECT_GT(w->crest, -w->trough) << "a steep wave's crest stands higher than its trough lies";
  }
}

TEST(SteadyWave, ConvergesInTheNumberOfTerms) {
  const std::optional<SteadyWave> a = steady_wave(0.12, kT, kD, kG, 12), b = steady_wave(0.12, kT, kD, kG, 32);
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(a->first_harmonic_share(), b->first_harmonic_share(), 1e-6);
  EXPECT_NEAR(a->length, b->length, 1e-9 * b->length);
  // Case 8's wave (notes/flume_decay.md §21): a first harmonic of 0.931 H, a wave 2.4 % longer than
  // linear theory's 2.023 m.
  EXPECT_NEAR(b->first_harmonic_share(), 0.9313, 5e-5);
  EXPECT_NEAR(b->length, 2.0708, 5e-4);
}

TEST(SteadyWave, IsStokessWaveAtSmallHeights) {
  // The first-harmonic share against third order: what is left is of fifth order, so halving the height
  // divides it by 16 (measured 16.0 from 0.02 to 0.01 m, 16.4 from 0.04 to 0.02 m).
  const auto error = [](double h) { return steady_wave(h, kT, kD, kG)->first_harmonic_share() - stokes3_share(h); };
  const double e1 = error(0.01), e2 = error(0.02), e4 = error(0.04);
  EXPECT_LT(std::abs(e1), 3e-7);  // measured 1.5e-7; ε⁴ = 5e-8 at ε = kH/2 = 0.015
  EXPECT_NEAR(e2 / e1, 16.0, 1.5);
  EXPECT_NEAR(e4 / e2, 16.0, 1.5);
  // The bound second harmonic is Stokes's (second_order_waves.hpp) to the next order in ε² (ε = kH/2 = 0.015).
  const double h = 0.01;
  const std::optional<SteadyWave> w = steady_wave(h, kT, kD, kG);
  const double a2 = stokes_second_harmonic(linear_wave(h, kT, kD, kG));
  EXPECT_NEAR(w->harmonics[1], a2, 0.01 * a2);
  // Linear theory's wave number, and its celerity with no mean mass flux, to O(ε²).
  const LinearWave lin = linear_wave(h, kT, kD, kG);
  EXPECT_NEAR(w->k, lin.k, 1e-3 * lin.k);
  EXPECT_NEAR(w->celerity, lin.celerity, 1e-3 * lin.celerity);
}

TEST(SteadyWave, TheMeanCurrentCriterionIsADopplerShift) {
  // With no mean mass flux the wave rides on the return current −q/d of its own volume flux q = gH²/(8C)
  // (linear theory), against the wave with no Eulerian mean current; at the fixed period a current ū
  // changes the celerity by (C/C_g)·ū (ω = k(C_r + ū) with the intrinsic C_r(k)): c_E − c_M = (C/C_g)·q/d to
  // O(ε²) of itself (measured within 0.4 % at H = 0.01 m).
  const double h = 0.01;
  const LinearWave lin = linear_wave(h, kT, kD, kG);
  const std::optional<SteadyWave> m = steady_wave(h, kT, kD, kG, kSteadyWaveOrder, MeanCurrent::kNoMassFlux);
  const std::optional<SteadyWave> e = steady_wave(h, kT, kD, kG, kSteadyWaveOrder, MeanCurrent::kNoEulerianCurrent);
  ASSERT_TRUE(m && e);
  const double q = kG * h * h / (8.0 * lin.celerity);
  const double expected = lin.celerity / lin.group_velocity * q / kD;
  EXPECT_NEAR(e->celerity - m->celerity, expected, 0.02 * expected);
}

TEST(SteadyWave, TheHeightOfAFirstHarmonicInvertsTheShare) {
  const std::optional<SteadyWave> w = steady_wave(0.12, kT, kD, kG);
  ASSERT_TRUE(w);
  const std::optional<double> h = steady_wave_height_with_first_harmonic(2.0 * w->harmonics[0], kT, kD, kG);
  ASSERT_TRUE(h);
  EXPECT_NEAR(*h, 0.12, 1e-9);
}

TEST(SteadyWave, NoneBeyondTheBreakingLimit) {
  // H/d = 1.2: beyond the limit of any steady wave in this depth (H/d ≤ 0.83, McCowan-type bound).
  EXPECT_FALSE(steady_wave(0.4, kT, kD, kG));
  EXPECT_FALSE(steady_wave(-0.1, kT, kD, kG));
}

}  // namespace
}  // namespace wavesph
