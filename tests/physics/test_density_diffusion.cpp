// Density diffusion (src/physics/density_diffusion.hpp): the pair form moves density between particles
// and creates none (Σ_a V_a D_a = 0 on a random set, and V_a D_a = −V_b D_b for a pair), it is zero on
// the hydrostatic initial state where Molteni & Colagrossi's plain form is not, the "antuono" form is zero
// on any linear field, a density bump on a uniform lattice spreads and decays, and δ = 0 leaves continuity
// as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>

#include "core/cell_index.hpp"
#include "io/case_file.hpp"
#include "io/geometry.hpp"
#include "physics/kernels.hpp"
#include "physics/solver_registry.hpp"
#include "physics/viscosity.hpp"
#include "physics/wcsph_forces.hpp"

namespace wavesph {
namespace {

constexpr double kDx = 0.01;
constexpr double kH = 0.92 * 1.4142135623730951 * kDx;

SphParams params(double delta, double g, bool renormalised = false) {
  SphParams p;
  p.dx = kDx;
  p.h = kH;
  p.c0 = 25;
  p.depth = 0.3;
  p.z_swl = 0.3;
  p.g = g;
  p.density_diffusion = delta;
  p.density_diffusion_renormalised = renormalised;
  return p;
}

using Forces = WcsphForces<QuadraticKernel, LaminarViscosity, false>;

// drho of every particle after one evaluation (ax, az are not looked at).
std::vector<double> drho_of(Particles s, const SphParams& p) {
  Forces forces(p, LaminarViscosity{p.nu0, p.eta2()});
  CellIndex ci;
  ci.sort(s, wcsph_grid(-0.05, -0.05, 0.35, 0.35, p.h));
  forces.evaluate(s, ci);
  // Back to the order the particles were made in (the sort permutes them).
  std::vector<double> d(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) d[s.id[i]] = s.drho[i];
  return d;
}

// Fluid at rest (so continuity's velocity part is zero and drho is D_a alone), random positions,
// densities and masses; a few wall particles, which must not take part.
Particles random_fluid_at_rest(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 0.3), r(990.0, 1020.0), m(0.9, 1.1);
  Particles s;
  for (std::size_t i = 0; i < n; ++i) {
    const double rho = r(rng);
    s.push(Kind::kFluid, u(rng), u(rng), rho * kDx * kDx * m(rng), rho);
  }
  for (int i = 0; i < 30; ++i) {
    const std::size_t k = s.push(Kind::kWall, i * kDx, 0.1, 1000.0 * kDx * kDx, 1000.0);
    s.nz[k] = 1.0;
  }
  return s;
}

TEST(DensityDiffusion, ConservesMassOnARandomSet) {
  for (const auto& [g, renormalised] : {std::pair{0.0, false}, {-9.81, false}, {-9.81, true}}) {
    const Particles s = random_fluid_at_rest(1500, 5);
    const std::vector<double> d = drho_of(s, params(0.1, g, renormalised));
    double sum = 0, scale = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] != Kind::kFluid) continue;
      const double vd = s.m[i] / s.rho[i] * d[i];  // V_a D_a
      sum += vd;
      scale += std::abs(vd);
    }
    ASSERT_GT(scale, 0.0);
    EXPECT_NEAR(sum, 0.0, 1e-12 * scale) << "g = " << g << (renormalised ? ", antuono" : "");
  }
}

TEST(DensityDiffusion, PairTermIsAntisymmetricAndDiffuses) {
  Particles s;
  s.push(Kind::kFluid, 0.10, 0.10, 0.10, 1002.0);
  s.push(Kind::kFluid, 0.10 + 0.7 * kH, 0.10 + 0.4 * kH, 0.11, 998.0);
  const std::vector<double> d = drho_of(s, params(0.1, 0.0));
  EXPECT_NEAR(s.m[0] / s.rho[0] * d[0], -s.m[1] / s.rho[1] * d[1], 1e-14 * std::abs(d[0]));
  EXPECT_LT(d[0], 0.0);  // the denser particle loses density
  EXPECT_GT(d[1], 0.0);
}

// The hydrostatic initial state of cases/still_tank.toml (lattice, densities from the inverse EOS).
TEST(DensityDiffusion, VanishesOnTheHydrostaticInitialState) {
  const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/still_tank.toml",
                           {"numerics.density_diffusion=0.1", "numerics.kernel_gradient_correction=false"});
  const Scene sc = build_scene(c);
  SphParams plain = sc.sph;
  plain.g = 0.0;  // ρ^H uniform: Molteni & Colagrossi's form, which diffuses the hydrostatic gradient
  Forces forces(sc.sph, LaminarViscosity{sc.sph.nu0, sc.sph.eta2()});
  Forces mc(plain, LaminarViscosity{plain.nu0, plain.eta2()});
  Particles a = sc.particles, b = sc.particles;
  CellIndex ca, cb;
  ca.sort(a, sc.grid);
  cb.sort(b, sc.grid);
  forces.evaluate(a, ca);
  mc.evaluate(b, cb);
  double max_d = 0, max_mc = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.kind[i] != Kind::kFluid) continue;
    max_d = std::max(max_d, std::abs(a.drho[i]));
    max_mc = std::max(max_mc, std::abs(b.drho[i]));
  }
  // Where the kernel is cut (surface, bed) the plain form moves density at ~ δ c0 ρ0|g|/c0², about
  // 30 kg/m³/s here...
  EXPECT_GT(max_mc, 1.0);
  // ...the hydrostatic one not at all: ρ'_a is 0 to rounding (ρ_a and ρ^H(z_a) are the same expression).
  EXPECT_LT(max_d, 1e-9 * max_mc);
}

// A Gaussian bump of 1 kg/m³ on a uniform lattice at rest (no gravity), particles held in place:
// dρ/dt = D integrated by forward Euler at the solver's step. The peak falls, the flanks rise, no new
// extremum appears and the bump's mass Σ_a V_a (ρ_a − ρ0) is kept.
TEST(DensityDiffusion, ADensityBumpSpreads) {
  const SphParams p = params(0.1, 0.0);
  Particles s;
  const int n = 31;  // 0.3 m square
  const double x_c = 0.15, sigma = 3 * kDx;
  auto bump = [&](double x, double z) {
    return std::exp(-((x - x_c) * (x - x_c) + (z - x_c) * (z - x_c)) / (sigma * sigma));
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = i * kDx, z = j * kDx;
      s.push(Kind::kFluid, x, z, 1000.0 * kDx * kDx, 1000.0 + bump(x, z));
    }
  }
  Forces forces(p, LaminarViscosity{p.nu0, p.eta2()});
  CellIndex ci;
  ci.sort(s, wcsph_grid(-0.05, -0.05, 0.35, 0.35, p.h));
  auto peak = [&] { return *std::max_element(s.rho.begin(), s.rho.end()) - 1000.0; };
  auto flank = [&]() -> double {  // the density 2σ from the centre
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (std::abs(s.x[i] - x_c - 2 * sigma) < 1e-9 && std::abs(s.z[i] - x_c) < 1e-9) return s.rho[i] - 1000.0;
    }
    return NAN;
  };
  auto bump_mass = [&] {
    double m = 0;
    for (std::size_t i = 0; i < s.size(); ++i) m += s.m[i] / s.rho[i] * (s.rho[i] - 1000.0);
    return m;
  };
  const double peak0 = peak(), flank0 = flank(), m0 = bump_mass();
  const double dt = p.rest_step();
  for (int step = 0; step < 400; ++step) {
    forces.evaluate(s, ci);
    const double before = peak();
    for (std::size_t i = 0; i < s.size(); ++i) s.rho[i] += dt * s.drho[i];
    ASSERT_LT(peak(), before);                                                // falls at every step
    ASSERT_GE(*std::min_element(s.rho.begin(), s.rho.end()), 1000.0 - 1e-9);  // no undershoot
  }
  EXPECT_LT(peak(), 0.7 * peak0);
  EXPECT_GT(flank(), flank0);
  // Σ_a V_a D_a = 0 at every step; forward Euler with V_a = m_a/ρ_a changing by 1e-3 at most keeps the
  // bump's mass to that order.
  EXPECT_NEAR(bump_mass(), m0, 2e-3 * m0);
}

// The "antuono" form is zero for a linear density field on a jittered block, at its free edges too
// (the kernel cut), where the plain form is not.
TEST(DensityDiffusion, RenormalisedFormVanishesOnALinearField) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Particles s;
  for (int i = 0; i < 25; ++i) {
    for (int j = 0; j < 20; ++j) {
      const double x = 0.02 + (i + u(rng)) * kDx, z = 0.02 + (j + u(rng)) * kDx;
      const double rho = 1000.0 + 30.0 * x - 50.0 * z;  // [kg/m³], 1.5 kg/m³ across the block
      s.push(Kind::kFluid, x, z, 1000.0 * kDx * kDx, rho);
    }
  }
  const std::vector<double> plain = drho_of(s, params(0.1, 0.0, false));
  const std::vector<double> renorm = drho_of(s, params(0.1, 0.0, true));
  double max_plain = 0, max_renorm = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    max_plain = std::max(max_plain, std::abs(plain[i]));
    max_renorm = std::max(max_renorm, std::abs(renorm[i]));
  }
  EXPECT_GT(max_plain, 1.0);
  EXPECT_LT(max_renorm, 1e-9 * max_plain);
}

TEST(DensityDiffusion, OffLeavesContinuityAsItWas) {
  Particles s = random_fluid_at_rest(800, 9);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> v(-1.0, 1.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == Kind::kFluid) s.vx[i] = v(rng), s.vz[i] = v(rng);
  }
  const std::vector<double> off = drho_of(s, params(0.0, -9.81));
  const std::vector<double> on = drho_of(s, params(0.1, -9.81));
  // Reference: continuity alone, by brute force.
  const QuadraticKernel w(kH);
  double differs = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != Kind::kFluid) continue;
    double d = 0;
    for (std::size_t j = 0; j < s.size(); ++j) {
      const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j], r2 = dx * dx + dz * dz;
      if (j == i || s.kind[j] != Kind::kFluid || r2 >= 4 * kH * kH) continue;
      d += s.m[j] * w.f(std::sqrt(r2)) * ((s.vx[i] - s.vx[j]) * dx + (s.vz[i] - s.vz[j]) * dz);
    }
    EXPECT_NEAR(off[i], d, 1e-9 * (std::abs(d) + 1.0));
    differs = std::max(differs, std::abs(on[i] - off[i]));
  }
  EXPECT_GT(differs, 0.0);
}

}  // namespace
}  // namespace wavesph
