// The repulsive wall's depth factors (physics/repulsive_wall.hpp; DESIGN.md §2).
#include <gtest/gtest.h>

#include "physics/repulsive_wall.hpp"

namespace wavesph {
namespace {

constexpr double kRho0 = 1000, kG = 9.81, kD = 0.326;  // the flume's still water
constexpr double kInvRhoGD = 1.0 / (kRho0 * kG * kD);

TEST(RepulsiveWall, StillWaterDepthFactorFollowsTheDepth) {
  const double z_swl = kD;
  EXPECT_DOUBLE_EQ(wall_depth_factor(z_swl + 0.05, z_swl, kD), 0.02);  // above the still water
  EXPECT_DOUBLE_EQ(wall_depth_factor(z_swl - 0.1, z_swl, kD), 0.02 + 0.1 / kD);
  EXPECT_DOUBLE_EQ(wall_depth_factor(0.001, z_swl, kD), 1.0);  // next to the bed
}

TEST(RepulsiveWall, PressureDepthFactorIsTheStillWaterOneAtRest) {
  // A fluid particle at the wall particle's depth D in water at rest holds P = ρ0 g D: the factor that
  // follows the pressure is then the still-water one, so the option changes nothing at rest.
  for (double D : {0.0, 0.03, 0.1, 0.2, 0.3}) {
    const double eps_z = wall_depth_factor(kD - D, kD, kD);
    EXPECT_NEAR(pressure_depth_factor(eps_z, 1.0, kRho0 * kG * D, kInvRhoGD), eps_z, 1e-15) << "D = " << D;
  }
}

TEST(RepulsiveWall, PressureDepthFactorTakesTheLargerAndAtMostOne) {
  const double eps_z = wall_depth_factor(kD - 0.05, kD, kD);  // 5 cm deep
  // Under a crest (or the paddle's push) the pressure is larger: so is the factor.
  const double p_crest = kRho0 * kG * 0.10;
  EXPECT_DOUBLE_EQ(pressure_depth_factor(eps_z, 1.0, p_crest, kInvRhoGD), 0.02 + 0.10 / kD);
  // Below the hydrostatic value (a trough, tension) the still-water factor stays: the wall does not weaken.
  EXPECT_DOUBLE_EQ(pressure_depth_factor(eps_z, 1.0, -500.0, kInvRhoGD), eps_z);
  EXPECT_DOUBLE_EQ(pressure_depth_factor(eps_z, 1.0, 0.0, kInvRhoGD), eps_z);
  // An impact: no more than the full repulsion.
  EXPECT_DOUBLE_EQ(pressure_depth_factor(eps_z, 1.0, 1e5, kInvRhoGD), 1.0);
  // Switched off: the still-water factor whatever the pressure.
  EXPECT_DOUBLE_EQ(pressure_depth_factor(eps_z, 0.0, p_crest, kInvRhoGD), eps_z);
}

TEST(RepulsiveWall, PressureOnlyDepthFactorFollowsThePressureBothWays) {
  // `depth_factor = "pressure_only"`: eps_z is the surface value, so the pressure alone sets the factor,
  // down to the surface value and no lower.
  const double eps_z = kSurfaceDepthFactor;
  EXPECT_DOUBLE_EQ(pressure_depth_factor(eps_z, 1.0, kRho0 * kG * 0.05, kInvRhoGD), 0.02 + 0.05 / kD);
  EXPECT_DOUBLE_EQ(pressure_depth_factor(eps_z, 1.0, 0.0, kInvRhoGD), 0.02);
  EXPECT_DOUBLE_EQ(pressure_depth_factor(eps_z, 1.0, -500.0, kInvRhoGD), 0.02);
  EXPECT_DOUBLE_EQ(pressure_depth_factor(eps_z, 1.0, 1e5, kInvRhoGD), 1.0);
}

}  // namespace
}  // namespace wavesph
