// Linear wave theory (physics/linear_waves.hpp) against slow, obvious twins and the known limits.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/kernels.hpp"
#include "physics/linear_waves.hpp"

namespace wavesph {
namespace {

constexpr double g = 9.81;

// The root of x tanh x = k0 d by bisection in long double (64-bit mantissa): slow and obviously right.
long double kd_by_bisection(long double k0d) {
  long double lo = 0, hi = k0d + 1;  // x tanh x < x + 1 ... and ≥ k0d at x = k0d + 1
  for (int i = 0; i < 200; ++i) {
    const long double mid = 0.5L * (lo + hi);
    (mid * std::tanh(mid) < k0d ? lo : hi) = mid;
  }
  return 0.5L * (lo + hi);
}

TEST(LinearWaves, DispersionToMachinePrecisionFromShallowToDeep) {
  // kd from 0.05 to 10, in several depths: ω from the exact relation for the chosen k.
  for (double d : {0.05, 0.326, 2.0, 30.0}) {
    for (double kd = 0.05; kd <= 10.0 + 1e-9; kd *= 1.25) {
      const double k = kd / d;
      const double omega = std::sqrt(g * k * std::tanh(kd));
      const double k_num = wave_number(omega, d, g);
      const long double k0d = static_cast<long double>(omega) * omega * d / g;
      const double k_ref = static_cast<double>(kd_by_bisection(k0d) / d);
      EXPECT_NEAR(k_num, k_ref, 4e-15 * k_ref) << "d = " << d << ", kd = " << kd;
      // and it satisfies ω² = g k tanh(kd) to rounding
      EXPECT_NEAR(g * k_num * std::tanh(k_num * d), omega * omega, 1e-14 * omega * omega);
    }
  }
}

TEST(LinearWaves, ShallowAndDeepLimits) {
  // Shallow water (kd = 0.02): C → √(g d), C_g → C, H/S → kd (Dean & Dalrymple 1991, §6.2).
  {
    const double d = 0.1, L = 2 * kPi * d / 0.02;
    const double T = L / std::sqrt(g * d);  // approximately; the limits need only kd ≪ 1
    const LinearWave w = linear_wave(0.01, T, d, g);
    EXPECT_LT(w.kd, 0.03);
    EXPECT_NEAR(w.celerity / std::sqrt(g * d), 1.0, 1e-3);  // relative O((kd)²/6)
    EXPECT_NEAR(w.group_velocity / w.celerity, 1.0, 1e-3);
    EXPECT_NEAR(piston_height_to_stroke(w.kd) / w.kd, 1.0, 1e-3);
  }
  // Deep water (kd = 20): L → g T²/2π, C_g → C/2, H/S → 2.
  {
    const double T = 1.0, L0 = g * T * T / (2 * kPi), d = 20.0 / (2 * kPi / L0);
    const LinearWave w = linear_wave(0.01, T, d, g);
    EXPECT_NEAR(w.length / L0, 1.0, 1e-12);
    EXPECT_NEAR(w.group_velocity / w.celerity, 0.5, 1e-12);
    EXPECT_NEAR(piston_height_to_stroke(w.kd), 2.0, 1e-12);
    EXPECT_EQ(piston_height_to_stroke(1000.0), 2.0);  // no overflow
  }
}

TEST(LinearWaves, BieselTransferFunctionAgainstItsSinhForm) {
  // H/S = 2(cosh 2kd − 1)/(sinh 2kd + 2kd) = 4 sinh² kd / (sinh 2kd + 2kd) (Dean & Dalrymple 1991,
  // eq. 6.21), evaluated for a table of (d, T) pairs with k from the bisection twin.
  const double pairs[][2] = {{0.186, 1.3}, {0.326, 1.3}, {0.346, 1.3}, {0.5, 1.0},
                             {0.5, 3.0},   {1.0, 0.8},   {2.0, 6.0},   {0.1, 2.0}};
  for (const auto& [d, T] : pairs) {
    const double omega = 2 * kPi / T;
    const double kd = static_cast<double>(kd_by_bisection(static_cast<long double>(omega) * omega * d / g));
    const double ref = 4 * std::sinh(kd) * std::sinh(kd) / (std::sinh(2 * kd) + 2 * kd);
    const LinearWave w = linear_wave(0.1, T, d, g);
    EXPECT_NEAR(0.1 / w.stroke, ref, 1e-13) << "d = " << d << ", T = " << T;
  }
  // A hand value: kd = 1 gives 2(cosh 2 − 1)/(sinh 2 + 2) = 0.981789…
  EXPECT_NEAR(piston_height_to_stroke(1.0), 2 * (std::cosh(2.0) - 1) / (std::sinh(2.0) + 2), 1e-15);
  EXPECT_NEAR(piston_height_to_stroke(1.0), 0.981789, 1e-6);
}

TEST(LinearWaves, ReferenceStudyWave) {
  // The worked check for the study's wave: T = 1.3 s in d = 0.326 m has L = 2.0232 m.
  const LinearWave w = linear_wave(0.12, 1.3, 0.326, g);
  EXPECT_NEAR(w.length, 2.0232, 5e-5);
  EXPECT_NEAR(w.celerity * 1.3, w.length, 1e-12);
}

}  // namespace
}  // namespace wavesph
