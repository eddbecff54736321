// Dummy wall particles (physics/dummy_wall.hpp; Adami, Hu & Adams 2012): the extrapolated pressure is
// exact for a pressure field that balances gravity and the wall's acceleration, the no-slip velocity
// mirrors the fluid's, and the force pass's wall terms equal a plain O(N²) sum written from the paper.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/cell_index.hpp"
#include "physics/dummy_wall.hpp"
#include "physics/fluid_state.hpp"
#include "physics/kernels.hpp"
#include "physics/solver_registry.hpp"
#include "physics/wall_set.hpp"
#include "physics/wcsph_forces.hpp"

namespace wavesph {
namespace {

constexpr double kDx = 0.01, kRho0 = 1000, kG = -9.81, kDepth = 0.1;

SphParams params() {
  SphParams p;
  p.dx = kDx;
  p.h = 0.92 * std::sqrt(2.0) * kDx;
  p.c0 = 16 * std::sqrt(9.81 * kDepth);
  p.depth = kDepth;
  p.z_swl = kDepth;
  p.nu0 = 1e-3;  // large, so that the viscous terms weigh in the comparison
  p.wall_nu = 0;
  return p;
}

// A wall particle of `type` in row `row` (0, 1, 2) of a three-row wall with normal (nx, nz), spacing dx.
void push_wall(Particles& s, std::uint8_t type, Kind kind, double x, double z, double nx, double nz, int row) {
  const std::size_t k = s.push(kind, x, z, kRho0 * kDx * kDx, kRho0);
  s.nx[k] = nx;
  s.nz[k] = nz;
  s.wall_db[k] = kDx;
  s.wall_type[k] = type;
  s.wall_leak_depth[k] = (2 - row) * kDx + 0.5 * kDx;  // half a spacing beyond the third row
}

// Fluid on the lattice (i dx, j dx), 0 < x ≤ 0.15, 0 < z ≤ kDepth, jittered by up to `jitter`·dx; under it a
// bed (z = 0, −dx, −2dx) and at x = 0 a paddle (x = 0, −dx, −2dx, over the fluid's height) of the given wall
// type; the bed's particles are Kind::kWall, the paddle's Kind::kPiston.
Particles scene(std::uint8_t type, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles s;
  const TaitEos eos(kRho0, params().c0);
  for (int j = 1; j <= 10; ++j) {
    for (int i = 1; i <= 15; ++i) {
      const double z = j * kDx + jitter * kDx * u(rng), x = i * kDx + jitter * kDx * u(rng);
      const double rho = eos.density(kRho0 * 9.81 * (kDepth - z)) * (1.0 + 1e-3 * jitter * u(rng));
      const std::size_t k = s.push(Kind::kFluid, x, z, kRho0 * kDx * kDx, rho);
      s.vx[k] = 0.3 * jitter * u(rng);
      s.vz[k] = 0.3 * jitter * u(rng);
    }
  }
  for (int l = 0; l < 3; ++l) {
    for (int i = -2; i <= 18; ++i) push_wall(s, type, Kind::kWall, i * kDx, -l * kDx, 0, 1, l);
    for (int j = 1; j <= 12; ++j) push_wall(s, type, Kind::kPiston, -l * kDx, j * kDx, 1, 0, l);
  }
  return s;
}

CellGrid grid() { return wcsph_grid(-0.05, -0.05, 0.25, 0.2, params().h); }

// Whether particle i has a fluid particle within 2h (a dummy wall particle without one keeps P = 0, ṽ = v).
bool has_fluid_within_2h(const Particles& s, std::size_t i, double h) {
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (s.kind[j] == Kind::kFluid && std::hypot(s.x[i] - s.x[j], s.z[i] - s.z[j]) < 2 * h) return true;
  }
  return false;
}

template <Slip kSlip>
constexpr std::uint8_t type_of() {
  return kSlip == Slip::kNo ? 2 : 1;
}

TEST(DummyWall, TypesAreIndexedAsTheSetLists) {
  EXPECT_EQ(kWallTypeNames[kRepulsiveWallType], "repulsive");
  EXPECT_EQ(kWallTypeNames[type_of<Slip::kFree>()], DummyFreeSlipWall::kName);
  EXPECT_EQ(kWallTypeNames[type_of<Slip::kNo>()], DummyNoSlipWall::kName);
}

// P = a0 + ρ0 (g z − a_x x) satisfies ∇P = ρ0(g − a): the extrapolation (eq. 27) gives it at each wall
// particle exactly, whatever the fluid's arrangement (a Shepard mean of a linear field is the field at the
// mean position, and the gravity term carries it from there to the wall particle).
TEST(DummyWall, PressureOfABalancedLinearFieldIsExtrapolatedExactly) {
  const SphParams prm = params();
  const QuadraticKernel kernel(prm.h);
  const TaitEos eos(kRho0, prm.c0);
  const DummyFreeSlipWall wall = DummyFreeSlipWall::from(prm);
  for (double a_x : {0.0, 2.5}) {
    Particles s = scene(type_of<Slip::kFree>(), 0.3, 7);
    CellIndex cells;
    cells.sort(s, grid());
    update_pressure(s, eos);
    const double a0 = 1234.5;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] != Kind::kFluid) continue;
      s.rho[i] = kRho0;
      s.p[i] = a0 + kRho0 * (kG * s.z[i] - a_x * s.x[i]);
    }
    wall.prepare(s, cells, kernel, eos, a_x, type_of<Slip::kFree>());
    int checked = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] == Kind::kFluid) continue;
      const bool has_fluid = has_fluid_within_2h(s, i, prm.h);
      const bool moves = s.kind[i] == Kind::kPiston;
      const double expected = !has_fluid ? 0.0 : a0 + kRho0 * (kG * s.z[i] - (moves ? a_x : 0.0) * s.x[i]);
      if (a_x != 0.0 && !moves) continue;  // the bed does not move: the field balances only the paddle's particles
      EXPECT_NEAR(s.p[i], expected, 1e-9 * kRho0 * 9.81 * kDepth) << "wall particle at " << s.x[i] << ", " << s.z[i];
      EXPECT_NEAR(s.rho[i], eos.density(s.p[i]), 1e-12 * kRho0);
      EXPECT_NEAR(s.p_rho2[i], s.p[i] / (s.rho[i] * s.rho[i]), 1e-15);
      checked += has_fluid;
    }
    EXPECT_GT(checked, a_x == 0.0 ? 50 : 20);  // the bed and the paddle, or the paddle alone
  }
}

TEST(DummyWall, NoSlipVelocityMirrorsTheFluidsAndFreeSlipLeavesItAlone) {
  const SphParams prm = params();
  const QuadraticKernel kernel(prm.h);
  const TaitEos eos(kRho0, prm.c0);
  for (bool no_slip : {false, true}) {
    const std::uint8_t type = no_slip ? type_of<Slip::kNo>() : type_of<Slip::kFree>();
    Particles s = scene(type, 0.2, 3);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] == Kind::kFluid) {
        s.vx[i] = 0.4;
        s.vz[i] = -0.1;
      } else if (s.kind[i] == Kind::kPiston) {
        s.vx[i] = 0.25;  // the paddle's velocity
      }
    }
    CellIndex cells;
    cells.sort(s, grid());
    update_pressure(s, eos);
    for (std::size_t i = 0; i < s.size(); ++i) s.ux[i] = s.uz[i] = -7.0;  // marks what prepare leaves
    if (no_slip) {
      DummyNoSlipWall::from(prm).prepare(s, cells, kernel, eos, 0.0, type);
    } else {
      DummyFreeSlipWall::from(prm).prepare(s, cells, kernel, eos, 0.0, type);
    }
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] == Kind::kFluid) continue;
      if (!no_slip) {
        EXPECT_EQ(s.ux[i], -7.0);
        continue;
      }
      if (!has_fluid_within_2h(s, i, prm.h)) {
        EXPECT_EQ(s.ux[i], s.vx[i]);
        EXPECT_EQ(s.uz[i], s.vz[i]);
        continue;
      }
      EXPECT_NEAR(s.ux[i], 2.0 * s.vx[i] - 0.4, 1e-14);
      EXPECT_NEAR(s.uz[i], 2.0 * s.vz[i] + 0.1, 1e-14);
    }
  }
}

// The force pass with dummy walls against an O(N²) sum over every particle pair: continuity with the wall's
// own velocity, the pressure term with the extrapolated P_w and ρ_w (computed here again from eq. 27), the
// laminar viscosity between fluid particles and, no-slip, towards the wall's ṽ_w.
template <Slip kSlip>
void expect_forces_match_brute_force() {
  const SphParams prm = params();
  const QuadraticKernel kernel(prm.h);
  const TaitEos eos(kRho0, prm.c0);
  constexpr std::uint8_t type = type_of<kSlip>();
  Particles s = scene(type, 0.3, 11);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == Kind::kPiston) s.vx[i] = 0.2;
  }
  const double a_x = 1.5;
  CellIndex cells;
  cells.sort(s, grid());
  WcsphForces<QuadraticKernel, LaminarViscosity, false, false> forces(prm, LaminarViscosity::from(prm));
  forces.piston_acceleration(a_x);
  forces.evaluate(s, cells);

  const std::size_t n = s.size();
  const double four_h2 = 4 * prm.h * prm.h, eta2 = prm.eta2();
  std::vector<double> p(n), rho(n), ux(n), uz(n);
  for (std::size_t i = 0; i < n; ++i) {
    rho[i] = s.rho[i];
    p[i] = s.kind[i] == Kind::kFluid ? eos.pressure(rho[i]) : 0.0;
  }
  for (std::size_t w = 0; w < n; ++w) {  // eq. 27 and eq. 23
    if (s.kind[w] == Kind::kFluid) continue;
    double sw = 0, sp = 0, sx = 0, sz = 0, svx = 0, svz = 0;
    for (std::size_t f = 0; f < n; ++f) {
      const double dx = s.x[w] - s.x[f], dz = s.z[w] - s.z[f];
      if (s.kind[f] != Kind::kFluid || dx * dx + dz * dz >= four_h2) continue;
      const double wk = kernel.w(std::hypot(dx, dz));
      sw += wk;
      sp += p[f] * wk;
      sx += rho[f] * dx * wk;
      sz += rho[f] * dz * wk;
      svx += s.vx[f] * wk;
      svz += s.vz[f] * wk;
    }
    const double acc = s.kind[w] == Kind::kPiston ? a_x : 0.0;
    p[w] = sw > 0 ? std::max(0.0, (sp + (0.0 - acc) * sx + kG * sz) / sw) : 0.0;  // no tension at the wall
    rho[w] = eos.density(p[w]);
    ux[w] = sw > 0 ? 2 * s.vx[w] - svx / sw : s.vx[w];
    uz[w] = sw > 0 ? 2 * s.vz[w] - svz / sw : s.vz[w];
  }
  int walls_seen = 0;
  for (std::size_t a = 0; a < n; ++a) {
    if (s.kind[a] != Kind::kFluid) continue;
    double ax = 0, az = kG, drho = 0, scale = 9.81, dscale = 0;
    bool near_wall = false;
    for (std::size_t b = 0; b < n; ++b) {
      if (b == a) continue;
      const double dx = s.x[a] - s.x[b], dz = s.z[a] - s.z[b], r2 = dx * dx + dz * dz;
      if (r2 >= four_h2) continue;
      const double f = kernel.f(std::sqrt(r2));
      const bool wall = s.kind[b] != Kind::kFluid;
      near_wall |= wall;
      const double m = s.m[b];
      const double dvx = s.vx[a] - s.vx[b], dvz = s.vz[a] - s.vz[b];
      drho += m * f * (dvx * dx + dvz * dz);
      dscale += std::abs(m * f * (dvx * dx + dvz * dz));
      // A wall pair counts the fluid particle's pressure only where it pushes (P_a ≥ 0).
      const double pr = (wall ? std::max(p[a], 0.0) : p[a]) / (rho[a] * rho[a]) + p[b] / (rho[b] * rho[b]);
      ax -= m * pr * f * dx;
      az -= m * pr * f * dz;
      scale += std::abs(m * pr * f) * std::sqrt(r2);
      const double lam = m * 4 * prm.nu0 * f * r2 / ((rho[a] + rho[b]) * (r2 + eta2));
      if (!wall) {
        ax += lam * dvx;
        az += lam * dvz;
      } else if (kSlip == Slip::kNo) {
        ax += lam * (s.vx[a] - ux[b]);
        az += lam * (s.vz[a] - uz[b]);
      }
      scale += std::abs(lam) * std::hypot(dvx, dvz);
    }
    walls_seen += near_wall;
    EXPECT_NEAR(s.ax[a], ax, 1e-9 * scale) << "fluid particle " << s.id[a];
    EXPECT_NEAR(s.az[a], az, 1e-9 * scale) << "fluid particle " << s.id[a];
    EXPECT_NEAR(s.drho[a], drho, 1e-9 * dscale + 1e-12) << "fluid particle " << s.id[a];
  }
  EXPECT_GT(walls_seen, 30);
}

TEST(DummyWall, FreeSlipForcesMatchBruteForce) { expect_forces_match_brute_force<Slip::kFree>(); }
TEST(DummyWall, NoSlipForcesMatchBruteForce) { expect_forces_match_brute_force<Slip::kNo>(); }

// A lone fluid particle in tension (ρ < ρ0, P < 0) just above the bed is not drawn into it: with P_w = 0
// the wall pair would otherwise pull it down with its own −P_a/ρ_a².
TEST(DummyWall, AParticleInTensionIsNotPulledIntoTheWall) {
  const SphParams prm = params();
  Particles s;
  for (int l = 0; l < 3; ++l) {
    for (int i = -5; i <= 5; ++i) push_wall(s, type_of<Slip::kFree>(), Kind::kWall, 0.05 + i * kDx, -l * kDx, 0, 1, l);
  }
  const std::size_t k = s.push(Kind::kFluid, 0.05, 0.8 * kDx, kRho0 * kDx * kDx, 0.995 * kRho0);  // P < 0
  const std::uint32_t id = s.id[k];
  CellIndex cells;
  cells.sort(s, grid());
  WcsphForces<QuadraticKernel, LaminarViscosity, false, false> forces(prm, LaminarViscosity::from(prm));
  forces.evaluate(s, cells);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.id[i] != id) continue;
    ASSERT_LT(s.p[i], 0.0);
    EXPECT_GE(s.az[i], kG - 1e-9) << "pulled into the wall beyond gravity";
    EXPECT_NEAR(s.ax[i], 0.0, 1e-9);
  }
}

using DropForces = WcsphForces<QuadraticKernel, LaminarViscosity, false, false>;

// One symplectic Euler step of every fluid particle; whether one was flagged as leaked.
bool euler_step(Particles& s, const DropForces& forces, CellIndex& cells, double dt) {
  cells.sort(s, grid());
  const bool leaked = forces.evaluate(s, cells).leaked >= 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != Kind::kFluid) continue;
    s.vx[i] += dt * s.ax[i];
    s.vz[i] += dt * s.az[i];
    s.x[i] += dt * s.vx[i];
    s.z[i] += dt * s.vz[i];
    s.rho[i] += dt * s.drho[i];
  }
  return leaked;
}

// The index of the particle with this id (the sort moves it).
std::size_t index_of(const Particles& s, std::uint32_t id) {
  return static_cast<std::size_t>(std::find(s.id.begin(), s.id.end(), id) - s.id.begin());
}

// A droplet torn off in tension (ρ = 0.3 ρ0, as spray thrown over the caisson reaches) falling onto a
// dummy-wall bed at 3 m/s (0.19 c0; case 13's spray fell from 1.4 m at 5 m/s, 0.17 c0): the wall's P_w
// follows the droplet's own pressure, so the droplet enters the bed's rows (in case 13 it went through
// them); with numerics.droplet_relaxation its density is ρ0 by the time it reaches the wall, continuity
// against the wall raises its pressure, and the wall stops it above its first row. Symplectic Euler steps of CFL·h/c0,
// until the droplet is flagged as leaked or 60 ms have passed (it would cross 18 cm).
double lowest_droplet_z(bool relax, bool* leaked) {
  SphParams prm = params();
  prm.droplet_relaxation = relax;
  Particles s;
  for (int l = 0; l < 3; ++l) {
    for (int i = -8; i <= 8; ++i) push_wall(s, type_of<Slip::kFree>(), Kind::kWall, 0.05 + i * kDx, -l * kDx, 0, 1, l);
  }
  const std::size_t k = s.push(Kind::kFluid, 0.05, 0.06, kRho0 * kDx * kDx, 0.3 * kRho0);
  s.vz[k] = -3.0;
  const std::uint32_t id = s.id[k];
  const DropForces forces(prm, LaminarViscosity::from(prm));
  CellIndex cells;
  const double dt = prm.rest_step();
  double lowest = 1.0;
  *leaked = false;
  for (double t = 0; t < 0.06 && !*leaked; t += dt) {
    *leaked = euler_step(s, forces, cells, dt);
    lowest = std::min(lowest, s.z[index_of(s, id)]);
  }
  return lowest;
}

TEST(DummyWall, ADropletInTensionEntersTheWallUnlessRelaxedToRho0) {
  bool leaked_without = false, leaked_with = false;
  const double without = lowest_droplet_z(false, &leaked_without);
  const double with = lowest_droplet_z(true, &leaked_with);
  EXPECT_LT(without, 0.0) << "not into the bed's rows without the relaxation";
  EXPECT_FALSE(leaked_with);
  EXPECT_GT(with, 0.5 * kDx) << "the relaxed droplet is not stopped above the bed (without: " << without << " m)";
}

// A drop in tension (ρ = 0.75 ρ0, −117 kPa: what a drop running down the caisson's face held in case 8 at
// 5.6 mm, notes/flume_decay.md §27) sliding down a vertical dummy wall at 1.4 m/s and slowly towards it:
// the wall's particles within 2h give it a density rate (not the exact zeros of a droplet in the air), but
// no fluid particle is within 2h. Without the relaxation it keeps its tension; with it, its density is ρ0
// within 0.5 % after 10 ms (six times 2h/c0 = 1.6 ms: e^−6 = 0.25 % of the 25 % left).
double drop_density_on_a_wall(bool relax, double* first_drho) {
  SphParams prm = params();
  prm.droplet_relaxation = relax;
  Particles s;
  for (int l = 0; l < 3; ++l) {
    for (int j = -4; j <= 12; ++j) push_wall(s, type_of<Slip::kFree>(), Kind::kWall, -l * kDx, 0.05 + j * kDx, 1, 0, l);
  }
  const std::size_t k = s.push(Kind::kFluid, 0.8 * kDx, 0.1, kRho0 * kDx * kDx, 0.75 * kRho0);
  s.vx[k] = -0.05;
  s.vz[k] = -1.4;
  const std::uint32_t id = s.id[k];
  const DropForces forces(prm, LaminarViscosity::from(prm));
  CellIndex cells;
  const double dt = prm.rest_step();
  euler_step(s, forces, cells, dt);
  *first_drho = s.drho[index_of(s, id)];
  for (double t = dt; t < 0.01; t += dt) euler_step(s, forces, cells, dt);
  return s.rho[index_of(s, id)];
}

TEST(DummyWall, ADropInTensionRunningDownAWallRelaxesToRho0) {
  double drho_without = 0, drho_with = 0;
  const double without = drop_density_on_a_wall(false, &drho_without);
  const double with = drop_density_on_a_wall(true, &drho_with);
  EXPECT_NE(drho_without, 0.0) << "the wall gives the drop no density rate: not the case this test is about";
  EXPECT_LT(without, 0.8 * kRho0) << "the drop lost its tension without the relaxation";
  EXPECT_NEAR(with, kRho0, 0.005 * kRho0) << "(without: " << without << " kg/m³)";
}

// Where every fluid particle has neighbours, the relaxation changes nothing: the same rates, to the bit.
TEST(DummyWall, DropletRelaxationLeavesParticlesWithNeighboursAlone) {
  Particles off = scene(type_of<Slip::kFree>(), 0.3, 11);
  Particles on = off;
  SphParams prm = params();
  CellIndex cells;
  cells.sort(off, grid());
  DropForces(prm, LaminarViscosity::from(prm)).evaluate(off, cells);
  prm.droplet_relaxation = true;
  cells.sort(on, grid());
  DropForces(prm, LaminarViscosity::from(prm)).evaluate(on, cells);
  for (std::size_t i = 0; i < on.size(); ++i) {
    ASSERT_EQ(on.id[i], off.id[i]);
    EXPECT_EQ(on.drho[i], off.drho[i]) << i;
    EXPECT_EQ(on.az[i], off.az[i]) << i;
  }
}

// Whether the one fluid particle added at (x, z), under the bed, is the one flagged as leaked (and not
// another, nor none).
::testing::AssertionResult flagged_as_leaked(double x, double z) {
  Particles s = scene(type_of<Slip::kFree>(), 0.0, 1);
  const std::uint32_t id = s.id[s.push(Kind::kFluid, x, z, kRho0 * kDx * kDx, kRho0)];
  CellIndex cells;
  cells.sort(s, grid());
  const SphParams prm = params();
  WcsphForces<QuadraticKernel, LaminarViscosity, false, false> forces(prm, LaminarViscosity::from(prm));
  const std::int64_t leaked = forces.evaluate(s, cells).leaked;
  if (leaked < 0) return ::testing::AssertionFailure() << "no particle flagged";
  if (s.id[static_cast<std::size_t>(leaked)] != id) return ::testing::AssertionFailure() << "another particle flagged";
  return ::testing::AssertionSuccess();
}

TEST(DummyWall, AFluidParticleBeyondTheLastRowIsFlaggedAsLeaked) {
  // Between the first and the second row (0.6 spacings under the wall line), and between the second and the
  // third: still inside the wall's rows, which push it back, so not leaked.
  EXPECT_FALSE(flagged_as_leaked(0.05, -0.6 * kDx));
  EXPECT_FALSE(flagged_as_leaked(0.05, -1.6 * kDx));
  // 0.6 spacings beyond the third (last) row: through the wall.
  EXPECT_TRUE(flagged_as_leaked(0.05, -2.6 * kDx));
}

// A lone particle in tension (ρ = 0.975 ρ0) between the second and the third (last) row of a vertical dummy
// wall, carried up along it at 1.9 m/s and into it at 0.42 m/s: the particle that went through the
// caisson's face in case 4's impact (notes/flume_decay.md §31). Moving away from the wall's particles, which
// are all on its fluid side now, it expands, has no pressure, and the rows do not hold it: without the
// guard it leaves through the back of the wall, flagged as leaked. The guard stops it and pushes it back in
// front of the first row within 60 ms (its push at rest, 0.02·R at contact ≈ 48 m/s² here, moves it the
// 16 mm out in about 26 ms).
TEST(DummyWall, AParticleDrivenIntoTheRowsIsPushedBackOut) {
  SphParams prm = params();
  prm.droplet_relaxation = true;
  Particles s;
  for (int l = 0; l < 3; ++l) {
    for (int j = -4; j <= 40; ++j) push_wall(s, type_of<Slip::kFree>(), Kind::kWall, -l * kDx, 0.05 + j * kDx, 1, 0, l);
  }
  const std::size_t k = s.push(Kind::kFluid, -1.6 * kDx, 0.1, kRho0 * kDx * kDx, 0.975 * kRho0);
  s.vx[k] = -0.42;
  s.vz[k] = 1.9;
  const std::uint32_t id = s.id[k];
  const DropForces forces(prm, LaminarViscosity::from(prm));
  CellIndex cells;
  const double dt = prm.rest_step();
  double t_out = -1.0;
  for (double t = 0; t < 0.06 && t_out < 0; t += dt) {
    ASSERT_FALSE(euler_step(s, forces, cells, dt)) << "flagged as leaked at t = " << t << " s";
    if (s.x[index_of(s, id)] > 0.0) t_out = t;
  }
  EXPECT_GT(t_out, 0.0) << "still behind the first row after 60 ms, at x = " << s.x[index_of(s, id)] << " m";
}

}  // namespace
}  // namespace wavesph
