// The pressure probe (physics/point_pressure.hpp) against a slow twin and the hydrostatic pressure.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/cell_index.hpp"
#include "physics/eos.hpp"
#include "physics/kernels.hpp"
#include "physics/point_pressure.hpp"
#include "physics/solver_registry.hpp"

namespace wavesph {
namespace {

constexpr double kDx = 0.01, kH = 1.3 * kDx, kRho0 = 1000, kG = 9.81, kTop = 0.405;
const TaitEos kEos(kRho0, 20.0);

// Water at rest on a square lattice: columns i·kDx for x in (0, 1], rows j·kDx up to 0.4, jittered by
// `jitter`; each particle's density gives the hydrostatic pressure ρ0 g (kTop − z) at its height.
Particles still_water(double jitter = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  Particles s;
  for (int i = 1; i <= 100; ++i) {
    for (int j = 1; j <= 40; ++j) {
      const double x = i * kDx + u(rng), z = j * kDx + u(rng);
      const double rho = kEos.density(kRho0 * kG * (kTop - z));
      s.push(Kind::kFluid, x, z, kDx * kDx * kRho0, rho);
    }
  }
  return s;
}

CellIndex sorted(Particles& s) {
  CellIndex ci;
  ci.sort(s, wcsph_grid(-0.05, -0.05, 1.1, 0.6, kH));
  return ci;
}

// Slow twin: every particle of the store, no cells.
double pressure_by_brute_force(const Particles& s, const QuadraticKernel& k, double x, double z) {
  double sw = 0, spw = 0;
  for (std::size_t b = 0; b < s.size(); ++b) {
    const double r = std::hypot(x - s.x[b], z - s.z[b]);
    if (r >= 2 * kH) continue;
    const double vw = s.m[b] / s.rho[b] * k.w(r);
    sw += vw;
    spw += vw * kEos.pressure(s.rho[b]);
  }
  return sw > 0.0 ? spw / sw : 0.0;
}

TEST(PointPressure, AgreesWithBruteForceAmongDisorderedParticles) {
  // Points inside, on cell borders, near the surface and at the side: the 3×3 cells hold every
  // particle within 2h. Rounding of a few hundred terms: 1e-12 of the pressure.
  Particles s = still_water(0.2 * kDx, 7);
  const CellIndex ci = sorted(s);
  const QuadraticKernel k(kH);
  for (auto [x, z] : {std::pair{0.5, 0.2}, {0.3, 0.39}, {0.0, 0.1}, {1.005, 0.05}, {0.7123, 0.011}}) {
    const double p = point_pressure(s, ci, k, kEos, x, z);
    EXPECT_NEAR(p, pressure_by_brute_force(s, k, x, z), 1e-12 * kRho0 * kG * kTop) << x << ", " << z;
  }
}

TEST(PointPressure, ReadsTheHydrostaticPressureInsideAndOnAWallWithHalfItsSupportDry) {
  // On the lattice, at a row or midway between two, a pressure linear in z is interpolated exactly but
  // for the volumes' weights (the kernel's first moment in z vanishes by symmetry, and the normalisation
  // removes the zeroth), also at x = 0, half a spacing beyond the first column, where half the support
  // holds no water: a transducer on the tank's wall. The volumes m/ρ_b are not symmetric: they change by
  // ρ0 g 2h/(γB) = 6.4e-4 across the support, which moves the weights' centre by less than that of 2h and
  // the pressure by less than ρ0 g · 2h · 6.4e-4 = 0.17 Pa (4e-5 of ρ0 g kTop); the EOS's round trip adds
  // 1e-12 of B.
  Particles s = still_water();
  const CellIndex ci = sorted(s);
  const QuadraticKernel k(kH);
  for (auto [x, z] : {std::pair{0.5, 0.2}, {0.505, 0.135}, {0.005, 0.2}, {0.0, 0.2}, {1.01, 0.3}}) {
    EXPECT_NEAR(point_pressure(s, ci, k, kEos, x, z), kRho0 * kG * (kTop - z), 5e-5 * kRho0 * kG * kTop)
        << x << ", " << z;
  }
}

TEST(PointPressure, ReadsZeroInTheAirAndTheWaterNearestWithinReach) {
  // 2h above the top row no particle is in reach: 0. Just below that the top row alone is in reach, with
  // a small kernel sum, and the point reads the top row's pressure (the weighted mean of the particles in
  // reach, however few): ρ0 g (kTop − 0.4), within the volumes' asymmetry of the test above.
  Particles s = still_water();
  const CellIndex ci = sorted(s);
  const QuadraticKernel k(kH);
  EXPECT_EQ(point_pressure(s, ci, k, kEos, 0.5, 0.4 + 2.0 * kH), 0.0);
  EXPECT_NEAR(point_pressure(s, ci, k, kEos, 0.5, 0.4 + 2.0 * kH - 1e-4), kRho0 * kG * (kTop - 0.4),
              5e-5 * kRho0 * kG * kTop);
}

}  // namespace
}  // namespace wavesph
