// The sub-particle-scale stress (sps.hpp) in simple shear, v_x = γ̇ z, against its closed form
// (Dalrymple & Rogers 2006, eq. 9): S_xz = γ̇/2, |S| = γ̇, ν_t = (C_s Δ)² γ̇, so
//   τ_xz = ρ ν_t γ̇ = ρ (C_s Δ γ̇)²,   τ_xx = τ_zz = −(2/3) ρ C_I Δ² γ̇²,
// and in pure strain (v_x = ε̇ x, v_z = −ε̇ z, trace-free): τ_xx = 2ρν_t ε̇ − iso, τ_zz = −2ρν_t ε̇ − iso,
// τ_xz = 0 with |S| = 2ε̇. Then the velocity gradient the force pass measures on a lattice in shear.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "physics/solver_registry.hpp"
#include "physics/sps.hpp"

namespace wavesph {
namespace {

constexpr double kCs = 0.12, kCi = 0.0066, kRho = 1000.0;

TEST(SpsStress, SimpleShearIsTheClosedForm) {
  const double delta = 0.004 / std::sqrt(2.0), gamma = 3.0;
  const SpsStress t = sps_stress(0.0, gamma, 0.0, 0.0, kRho, kCs, kCi, delta);
  const double cs_d = kCs * delta;
  EXPECT_NEAR(t.xz, kRho * cs_d * cs_d * gamma * gamma, 1e-12);
  EXPECT_NEAR(t.xx, -2.0 / 3.0 * kRho * kCi * delta * delta * gamma * gamma, 1e-12);
  EXPECT_DOUBLE_EQ(t.xx, t.zz);
}

TEST(SpsStress, PureStrainIsTheClosedForm) {
  const double delta = 0.003, e = 2.0;
  const SpsStress t = sps_stress(e, 0.0, 0.0, -e, kRho, kCs, kCi, delta);
  const double s_abs = 2.0 * e, nu_t = kCs * kCs * delta * delta * s_abs;
  const double iso = 2.0 / 3.0 * kCi * delta * delta * s_abs * s_abs;
  EXPECT_NEAR(t.xx, kRho * (2.0 * nu_t * e - iso), 1e-12);
  EXPECT_NEAR(t.zz, kRho * (-2.0 * nu_t * e - iso), 1e-12);
  EXPECT_EQ(t.xz, 0.0);
}

// On a square lattice in simple shear, the force pass's velocity gradient Σ_b V_b (v_b − v_a) ⊗ ∇_a W_ab
// gives ∂v_x/∂z = γ̇ times the lattice's kernel moment M = −Σ_b V_b z_ab² F_ab (1.02 for the quadratic
// kernel at h = 1.3 dx, kernel_correction.hpp), so an interior particle's new τ_xz is ρ(C_s Δ M γ̇)².
TEST(SpsStress, TheForcePassMeasuresTheShearOfALattice) {
  const double dx = 0.01, gamma = 2.0;
  SphParams p;
  p.dx = dx;
  p.h = 1.3 * dx;
  p.depth = 0.3;
  p.z_swl = 0.3;
  p.c0 = 20;
  p.g = 0;
  p.viscosity = "laminar_sps";
  Particles s;
  for (int a = 0; a < 30; ++a) {
    for (int b = 0; b < 30; ++b) {
      const std::size_t i = s.push(Kind::kFluid, (a + 0.5) * dx, (b + 0.5) * dx, kRho * dx * dx, kRho);
      s.vx[i] = gamma * s.z[i];
    }
  }
  std::unique_ptr<Stepper> solver = make_wcsph_solver(s, p, wcsph_grid(0, 0, 0.3, 0.3, p.h));
  solver->evaluate_rates();
  const Particles& r = solver->particles();
  // The lattice's moment, from the kernel the solver uses (quadratic).
  const QuadraticKernel w(p.h);
  double moment = 0;
  for (int a = -3; a <= 3; ++a) {
    for (int b = -3; b <= 3; ++b) {
      const double rr = dx * std::hypot(a, b);
      if ((a || b) && rr < 2 * p.h) moment -= dx * dx * b * dx * b * dx * w.f(rr);
    }
  }
  EXPECT_NEAR(moment, 1.02, 0.01);
  const double delta = dx / std::sqrt(2.0), want = kRho * std::pow(kCs * delta * moment * gamma, 2);
  int interior = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r.x[i] < 0.05 || r.x[i] > 0.25 || r.z[i] < 0.05 || r.z[i] > 0.25) continue;
    ++interior;
    EXPECT_NEAR(r.tau_xz[i], want, 1e-9 * want) << r.x[i] << ", " << r.z[i];
  }
  EXPECT_GT(interior, 300);
}

}  // namespace
}  // namespace wavesph
