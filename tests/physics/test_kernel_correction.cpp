// Kernel gradient correction (src/physics/kernel_correction.hpp): the cell-list pass against an O(N²)
// twin, the hydrostatic balance on a square lattice that the plain gradient misses by its moment (1.02 for
// the quadratic kernel at h = 1.30 dx), and the conservation laws the pair form keeps: the pressure forces'
// work equals minus the change of internal energy, and angular momentum is conserved.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/cell_index.hpp"
#include "physics/kernel_correction.hpp"
#include "physics/kernels.hpp"
#include "physics/solver_registry.hpp"
#include "physics/viscosity.hpp"
#include "physics/wcsph_forces.hpp"

namespace wavesph {
namespace {

constexpr double kDx = 0.01;
constexpr double kH = 0.92 * 1.4142135623730951 * kDx;

// A jittered lattice of fluid on a bed of wall particles at z = 0.
Particles jittered_block(int nx, int nz, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter), r(998.0, 1004.0);
  Particles s;
  for (int i = 1; i <= nx; ++i) {
    for (int j = 1; j <= nz; ++j) {
      const double rho = r(rng);
      s.push(Kind::kFluid, i * kDx + u(rng) * kDx, j * kDx + u(rng) * kDx, rho * kDx * kDx * (1 + 0.1 * u(rng)), rho);
    }
  }
  for (int i = 0; i <= nx + 1; ++i) {
    const std::size_t k = s.push(Kind::kWall, i * kDx, 0.0, 1000.0 * kDx * kDx, 1000.0);
    s.nz[k] = 1.0;
  }
  return s;
}

// 2/tr A_a over every neighbour (walls counted), or 1 near a free surface, by brute force.
double brute_force_c(const Particles& s, std::size_t i, const QuadraticKernel& w) {
  double a_xx = 0, a_xz = 0, a_zz = 0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j], r2 = dx * dx + dz * dz;
    if (j == i || r2 >= 4 * kH * kH) continue;
    const double vf = -s.m[j] / s.rho[j] * w.f(std::sqrt(r2));
    a_xx += vf * dx * dx;
    a_xz += vf * dx * dz;
    a_zz += vf * dz * dz;
  }
  // Smallest eigenvalue of the symmetric 2×2 matrix.
  const double lambda = 0.5 * (a_xx + a_zz) - std::hypot(0.5 * (a_xx - a_zz), a_xz);
  return lambda > KernelCorrection::kSurfaceLambda ? 2.0 / (a_xx + a_zz) : 1.0;
}

TEST(KernelCorrection, MatchesBruteForce) {
  Particles s = jittered_block(30, 25, 0.2, 3);
  CellIndex ci;
  ci.sort(s, wcsph_grid(-0.03, -0.03, 0.34, 0.29, kH));
  const QuadraticKernel w(kH);
  KernelCorrection kc;
  kc.compute(s, ci, w);
  int corrected = 0, plain = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != Kind::kFluid) {
      ASSERT_EQ(kc.c(i), 1.0);
      continue;
    }
    const double c = brute_force_c(s, i, w);
    ASSERT_NEAR(kc.c(i), c, 1e-12) << i;
    (c == 1.0 ? plain : corrected) += 1;
  }
  // The bed counts as support; the free surface, the open sides and the top corners do not.
  EXPECT_GT(corrected, 500);
  EXPECT_GT(plain, 50);
}

// Restricted to x ≥ x_min (`kernel_gradient_correction_x_min`): the particles before it keep the plain
// gradient (c = 1), those from it on have exactly the c of the correction everywhere.
TEST(KernelCorrection, RegionLeavesThePlainGradientBeforeXMin) {
  Particles s = jittered_block(30, 25, 0.2, 5);
  CellIndex ci;
  ci.sort(s, wcsph_grid(-0.03, -0.03, 0.34, 0.29, kH));
  const QuadraticKernel w(kH);
  KernelCorrection everywhere, region;
  everywhere.compute(s, ci, w);
  constexpr double kXMin = 0.155;
  region.compute(s, ci, w, kXMin);
  int before = 0, after_corrected = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == Kind::kFluid && s.x[i] < kXMin) {
      ASSERT_EQ(region.c(i), 1.0) << i;
      before += everywhere.c(i) != 1.0;
    } else {
      ASSERT_EQ(region.c(i), everywhere.c(i)) << i;
      after_corrected += everywhere.c(i) != 1.0;
    }
  }
  EXPECT_GT(before, 200);  // the region did switch corrected particles back to the plain gradient
  EXPECT_GT(after_corrected, 200);
}

// Hydrostatic density on a square lattice, P = ρ0 g (d − z): the pressure force −(1/ρ)∂P/∂z = g ρ0/ρ
// is exact in the interior with the correction; the plain gradient overshoots by its moment
// −Σ V_b z_ab² F_ab = 1.0203.
TEST(KernelCorrection, SquareLatticeHoldsHydrostaticPressure) {
  SphParams prm;
  prm.dx = kDx;
  prm.h = kH;
  prm.depth = 0.3;
  prm.c0 = 16 * std::sqrt(9.81 * prm.depth);
  const TaitEos eos(prm.rho0, prm.c0);
  Particles s;
  for (int i = 1; i <= 30; ++i) {
    for (int j = 1; j <= 30; ++j) {
      const double rho = eos.density(prm.rho0 * 9.81 * (0.3 - j * kDx));
      s.push(Kind::kFluid, i * kDx, j * kDx, rho * kDx * kDx, rho);
    }
  }
  CellIndex ci;
  const CellGrid grid = wcsph_grid(-0.03, -0.03, 0.34, 0.34, kH);
  const ArtificialViscosity visc{0.05, kH, prm.eta2()};
  auto interior_az = [&](const Particles& p, std::size_t i) {
    return p.x[i] > 0.1 && p.x[i] < 0.21 && p.z[i] > 0.1 && p.z[i] < 0.21 ? p.az[i] : std::nan("");
  };
  Particles plain = s, corrected = s;
  ci.sort(plain, grid);
  WcsphForces<QuadraticKernel, ArtificialViscosity, false, false>(prm, visc).evaluate(plain, ci);
  ci.sort(corrected, grid);
  WcsphForces<QuadraticKernel, ArtificialViscosity, false, true>(prm, visc).evaluate(corrected, ci);
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double a_plain = interior_az(plain, i), a_kgc = interior_az(corrected, i);
    if (std::isnan(a_plain)) continue;
    ++n;
    const double ratio = prm.rho0 / plain.rho[i];  // dv/dt = pressure force + g
    EXPECT_NEAR(a_plain, 9.81 * (1.0203 * ratio - 1), 1e-3 * 9.81) << i;
    EXPECT_NEAR(a_kgc, 9.81 * (ratio - 1), 1e-5 * 9.81) << i;
  }
  EXPECT_GT(n, 50);
}

// Pressure forces only (no gravity, no viscosity, no walls), random velocities: the work of the pressure
// forces Σ_a m_a v_a·dv_a/dt and the rate of internal energy Σ_a m_a (P_a/ρ_a²) dρ_a/dt cancel, and the
// torque Σ_a m_a r_a × dv_a/dt vanishes (the pair forces are central), to rounding.
TEST(KernelCorrection, PressureForcesConserveEnergyAndAngularMomentum) {
  Particles s = jittered_block(30, 25, 0.25, 11);
  s.resize(30 * 25);  // drop the bed
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> v(-0.5, 0.5);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vx[i] = v(rng);
    s.vz[i] = v(rng);
  }
  SphParams prm;
  prm.dx = kDx;
  prm.h = kH;
  prm.depth = 0.3;
  prm.c0 = 16 * std::sqrt(9.81 * prm.depth);
  prm.g = 0;
  prm.wall_nu = 0;
  CellIndex ci;
  ci.sort(s, wcsph_grid(-0.03, -0.03, 0.34, 0.29, kH));
  WcsphForces<QuadraticKernel, LaminarViscosity, false, true> forces(prm, LaminarViscosity{0.0, prm.eta2()});
  forces.evaluate(s, ci);
  double work = 0, internal = 0, torque = 0, scale_e = 0, scale_t = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double de = s.m[i] * s.p[i] / (s.rho[i] * s.rho[i]) * s.drho[i];
    work += s.m[i] * (s.vx[i] * s.ax[i] + s.vz[i] * s.az[i]);
    internal += de;
    torque += s.m[i] * (s.z[i] * s.ax[i] - s.x[i] * s.az[i]);
    scale_e += std::abs(de);
    scale_t += s.m[i] * std::hypot(s.x[i], s.z[i]) * std::hypot(s.ax[i], s.az[i]);
  }
  ASSERT_GT(scale_e, 0.0);
  EXPECT_NEAR(work + internal, 0.0, 1e-12 * scale_e);
  EXPECT_NEAR(torque, 0.0, 1e-12 * scale_t);
}

}  // namespace
}  // namespace wavesph
