// The free-surface gauge (physics/free_surface.hpp) against its slow twin and simple geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/cell_index.hpp"
#include "physics/free_surface.hpp"
#include "physics/kernels.hpp"
#include "physics/solver_registry.hpp"

namespace wavesph {
namespace {

constexpr double kDx = 0.01, kH = 0.92 * 1.4142135623730951 * kDx;
thread_local std::vector<GaugeNeighbour> buf;  // scratch of surface_level

// Water on a square lattice at kDx: columns i·kDx for x in (0, 1], rows from kDx up to level(x).
template <class Level>
Particles lattice_water(Level level, double jitter = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  Particles s;
  for (int i = 1; i <= 100; ++i) {
    const double x = i * kDx;
    for (int j = 1; j * kDx <= level(x) + 1e-12; ++j)
      s.push(Kind::kFluid, x + u(rng), j * kDx + u(rng), kDx * kDx * 1000, 1000);
  }
  return s;
}

// Slow twin: φ summed over every particle, scanned from the top down in steps of 1e−4 m, then from the
// last step above the crossing down in steps of 1e−7 m; the first z with φ ≥ ½.
double level_by_brute_force(const Particles& s, const QuadraticKernel& k, double x_g) {
  auto phi = [&](double z) {
    double sum = 0;
    for (std::size_t b = 0; b < s.size(); ++b) {
      const double r = std::hypot(x_g - s.x[b], z - s.z[b]);
      if (r < 2 * kH) sum += s.m[b] / s.rho[b] * k.w(r);
    }
    return sum;
  };
  for (double z = 1.0; z > 0.0; z -= 1e-4) {
    if (phi(z) < 0.5) continue;
    for (double f = z + 1e-4; f >= z; f -= 1e-7) {
      if (phi(f) >= 0.5) return f;
    }
    return z;
  }
  return NAN;
}

TEST(FreeSurface, LevelAgreesWithBruteForceOnADisorderedSurface) {
  // A wavy surface of disordered particles: the fast scan with bisection and the brute force agree
  // to the brute force's step (1e−7 m), at gauges on and between lattice columns.
  Particles s = lattice_water([](double x) { return 0.3 + 0.03 * std::sin(6.0 * x); }, 0.2 * kDx, 5);
  CellIndex ci;
  ci.sort(s, wcsph_grid(-0.05, -0.05, 1.1, 0.5, kH));
  const QuadraticKernel k(kH);
  for (double x_g : {0.2, 0.333, 0.5, 0.71, 0.905}) {
    EXPECT_NEAR(surface_level(s, ci, k, x_g, buf), level_by_brute_force(s, k, x_g), 2e-7) << "x = " << x_g;
  }
}

TEST(FreeSurface, FollowsTheWaterUpAndDown) {
  // Raising the water by δ (one lattice shift plus a fraction) raises the level by δ exactly.
  const QuadraticKernel k(kH);
  auto level_at = [&](double shift) {
    Particles s = lattice_water([](double) { return 0.30; });
    for (double& z : s.z) z += shift;
    CellIndex ci;
    ci.sort(s, wcsph_grid(-0.05, -0.05, 1.1, 0.5, kH));
    return surface_level(s, ci, k, 0.5, buf);
  };
  const double base = level_at(0.0);
  // On a flat lattice the φ = ½ crossing lies between the top row and half a spacing above it.
  EXPECT_GT(base, 0.30);
  EXPECT_LT(base, 0.30 + 0.5 * kDx);
  for (double shift : {0.0037, 0.0123, -0.05}) EXPECT_NEAR(level_at(shift) - base, shift, 1e-6 * kH);
}

TEST(FreeSurface, DryWhereThereIsNoWater) {
  Particles s = lattice_water([](double x) { return x < 0.5 ? 0.2 : -1.0; });
  CellIndex ci;
  ci.sort(s, wcsph_grid(-0.05, -0.05, 1.1, 0.5, kH));
  const QuadraticKernel k(kH);
  EXPECT_TRUE(std::isnan(surface_level(s, ci, k, 0.8, buf)));
  EXPECT_NEAR(surface_level(s, ci, k, 0.3, buf), surface_level(s, ci, k, 0.25, buf), 1e-9);
}

}  // namespace
}  // namespace wavesph
