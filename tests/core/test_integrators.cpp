// The time integrators against analytic motions: free fall (constant acceleration, which both integrate
// exactly) and the harmonic oscillator, whose error after a fixed time must fall with the step as Δt²
// (both schemes are second order: Monaghan 1989 for the predictor–corrector, Verlet 1967).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/integrators.hpp"

namespace wavesph {
namespace {

// One fluid particle at x with velocity v, density rho.
Particles one_particle(double x, double v, double rho) {
  Particles s;
  s.push(Kind::kFluid, x, 0.0, 1.0, rho);
  s.vx[0] = v;
  return s;
}

// Rates of the particle: dv/dt = a(x), dρ/dt = d(x).
using Rates = std::function<void(Particles&)>;

void pc_step(Particles& s, double dt, const Rates& rates) {
  rates(s);
  pc_predict(s, dt, {s.vx, s.vz});
  rates(s);
  pc_correct(s, dt, {s.vx, s.vz});
}

void verlet_run(Particles& s, double dt, int steps, const Rates& rates) {
  for (int n = 0; n < steps; ++n) {
    rates(s);
    verlet_step(s, dt, n == 0, {s.vx, s.vz});
  }
}

constexpr double kG = -9.81;  // [m/s²]

TEST(Integrators, FreeFallIsExactForBoth) {
  const Rates fall = [](Particles& s) {
    s.ax[0] = kG;
    s.drho[0] = 2.0;  // a constant density rate: ρ grows linearly
  };
  const double dt = 1e-3, x0 = 1.0, v0 = 0.5;
  const int steps = 500;
  const double t = steps * dt;
  Particles pc = one_particle(x0, v0, 1000.0);
  for (int n = 0; n < steps; ++n) pc_step(pc, dt, fall);
  Particles vv = one_particle(x0, v0, 1000.0);
  verlet_run(vv, dt, steps, fall);
  for (const Particles* s : {&pc, &vv}) {
    EXPECT_NEAR(s->x[0], x0 + v0 * t + 0.5 * kG * t * t, 1e-12);
    EXPECT_NEAR(s->vx[0], v0 + kG * t, 1e-12);
    EXPECT_NEAR(s->rho[0], 1000.0 + 2.0 * t, 1e-10);
  }
}

// |x(T) − cos(ωT)| of x'' = −ω²x, x(0) = 1, v(0) = 0, with `steps` steps to T.
double oscillator_error(bool verlet, int steps) {
  // 1¼ periods: x passes through 0, where a phase error shows at first order in it (after whole periods
  // the error of a symmetric scheme shows only at a higher order).
  constexpr double kOmega = 2.0 * 3.14159265358979323846, kT = 1.25;
  const Rates spring = [](Particles& s) { s.ax[0] = -kOmega * kOmega * s.x[0]; };
  const double dt = kT / steps;
  Particles s = one_particle(1.0, 0.0, 1000.0);
  if (verlet) {
    verlet_run(s, dt, steps, spring);
  } else {
    for (int n = 0; n < steps; ++n) pc_step(s, dt, spring);
  }
  return std::abs(s.x[0] - std::cos(kOmega * kT));
}

TEST(Integrators, BothAreSecondOrderOnTheOscillator) {
  for (bool verlet : {false, true}) {
    const double e1 = oscillator_error(verlet, 200), e2 = oscillator_error(verlet, 400),
                 e3 = oscillator_error(verlet, 800);
    const double order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
    // Second order: halving Δt divides the error by 4 (order 2 ± 0.1 in the asymptotic range).
    EXPECT_NEAR(order12, 2.0, 0.1) << (verlet ? "verlet" : "predictor-corrector") << " e = " << e1 << ", " << e2;
    EXPECT_NEAR(order23, 2.0, 0.1) << (verlet ? "verlet" : "predictor-corrector") << " e = " << e2 << ", " << e3;
    EXPECT_LT(e1, 0.01);
  }
}

// Only fluid particles move: a wall particle keeps its state whatever its rates say.
TEST(Integrators, WallParticlesAreNotIntegrated) {
  Particles s;
  s.push(Kind::kWall, 0.3, 0.1, 1.0, 1000.0);
  s.vx[0] = 0.2;
  s.ax[0] = 5.0;
  s.drho[0] = 3.0;
  pc_predict(s, 1e-3, {s.vx, s.vz});
  pc_correct(s, 1e-3, {s.vx, s.vz});
  verlet_step(s, 1e-3, false, {s.vx, s.vz});
  EXPECT_EQ(s.x[0], 0.3);
  EXPECT_EQ(s.vx[0], 0.2);
  EXPECT_EQ(s.rho[0], 1000.0);
}

}  // namespace
}  // namespace wavesph
