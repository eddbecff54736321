// The Tait equation of state (eos.hpp) against its closed form: P(ρ0) = 0, P = B[(ρ/ρ0)^7 − 1] with
// B = c0²ρ0/7, the inverse ρ(P) undoing it, and c² = dP/dρ (the sound speed is the EOS's own).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/eos.hpp"

namespace wavesph {
namespace {

constexpr double kRho0 = 1000.0, kC0 = 28.0;

TEST(TaitEos, PressureIsTheClosedForm) {
  const TaitEos eos(kRho0, kC0);
  const double b = kC0 * kC0 * kRho0 / 7.0;
  EXPECT_DOUBLE_EQ(eos.b(), b);
  EXPECT_EQ(eos.pressure(kRho0), 0.0);
  for (double rho : {980.0, 999.0, 1001.0, 1010.0, 1050.0}) {
    EXPECT_NEAR(eos.pressure(rho), b * (std::pow(rho / kRho0, 7.0) - 1.0), 1e-12 * b) << rho;
  }
  EXPECT_LT(eos.pressure(990.0), 0.0);  // tension below ρ0
}

TEST(TaitEos, DensityOfThePressureIsTheInverse) {
  const TaitEos eos(kRho0, kC0);
  for (double rho : {950.0, 999.5, 1000.0, 1003.0, 1040.0}) {
    EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-10 * rho) << rho;
  }
  // Hydrostatic: 1 m of water, ρ0 g d = 9810 Pa, is 1000·(1 + 9810/B)^(1/7) kg/m³.
  EXPECT_NEAR(eos.density(9810.0), kRho0 * std::pow(1.0 + 9810.0 / eos.b(), 1.0 / 7.0), 1e-9);
}

TEST(TaitEos, SoundSpeedSquaredIsTheSlopeOfThePressure) {
  const TaitEos eos(kRho0, kC0);
  EXPECT_DOUBLE_EQ(eos.sound_speed(kRho0), kC0);
  for (double rho : {970.0, 1000.0, 1020.0}) {
    const double e = 1e-4;
    const double slope = (eos.pressure(rho + e) - eos.pressure(rho - e)) / (2 * e);
    const double c = eos.sound_speed(rho);
    EXPECT_NEAR(c * c, slope, 1e-6 * slope) << rho;  // central difference: O(e²) and rounding ~1e-9
  }
}

}  // namespace
}  // namespace wavesph
