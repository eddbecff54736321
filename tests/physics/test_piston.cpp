// The piston wavemaker's motion and its absorption logic (physics/piston.hpp), without any SPH.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "physics/piston.hpp"

namespace wavesph {
namespace {

PistonParams flume_piston(bool absorption) {
  PistonParams p;
  p.wave = linear_wave(0.10, 1.3, 0.326, 9.81);
  p.x0 = 0.0;
  p.ramp = 2.6;
  p.absorption = absorption;
  p.gauge_offset = 0.03;
  p.drift_time = 13.0;
  return p;
}

TEST(Piston, TargetMotionStartsAtRestAndReachesTheStroke) {
  const Piston pis(flume_piston(false));
  EXPECT_EQ(pis.target_position(0.0), 0.0);
  EXPECT_EQ(pis.target_velocity(0.0), 0.0);  // no impulsive start
  EXPECT_EQ(pis.target_eta(0.0), 0.0);
  EXPECT_NEAR(pis.ramp(2.6), std::tanh(3.0), 1e-15);
  // After the ramp the excursion is ±S/2.
  double x_max = 0, x_min = 0;
  for (double t = 10.0; t < 12.6; t += 1e-4) {
    x_max = std::max(x_max, pis.target_position(t));
    x_min = std::min(x_min, pis.target_position(t));
  }
  EXPECT_NEAR(x_max, 0.5 * pis.params().wave.stroke, 1e-6);
  EXPECT_NEAR(x_min, -0.5 * pis.params().wave.stroke, 1e-6);
  // The velocity is the derivative of the position (central differences, error O(δ²)).
  for (double t : {0.1, 0.7, 1.9, 2.6, 5.0, 13.3}) {
    const double dt = 1e-5;
    const double fd = (pis.target_position(t + dt) - pis.target_position(t - dt)) / (2 * dt);
    EXPECT_NEAR(pis.target_velocity(t), fd, 1e-8) << "t = " << t;
  }
}

// Drives the piston for `t_end` s in steps of dt with η_SPH = η_target + offset(t).
template <class Offset>
Piston drive(bool absorption, double t_end, Offset offset, double* max_abs_correction = nullptr) {
  Piston pis(flume_piston(absorption));
  const double dt = 1e-3;
  double worst = 0;
  for (double t = 0; t < t_end - 1e-12; t += dt) {
    pis.begin_step(t, dt, pis.target_eta(t) + offset(t));
    pis.end_step(t + dt);
    worst = std::max(worst, std::abs(pis.position(t + dt) - pis.target_position(t + dt)));
  }
  if (max_abs_correction) *max_abs_correction = worst;
  return pis;
}

TEST(Piston, WithoutAbsorptionThePaddleFollowsTheTarget) {
  double worst = 0;
  drive(
      false, 20.0, [](double) { return 0.01; }, &worst);
  EXPECT_EQ(worst, 0.0);
}

TEST(Piston, MeasuringTheTargetNeedsNoCorrection) {
  double worst = 0;
  drive(
      true, 20.0, [](double) { return 0.0; }, &worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(Piston, AReflectedCrestPushesThePaddleBack) {
  // A crest arriving from the flume (η_SPH above the target) must be absorbed by moving with its
  // water, towards −x: U_R = √(g/d)·B[η_T − η_SPH] < 0 as the crest rises (B: the band-pass).
  Piston pis(flume_piston(true));
  const double dt = 1e-3;
  double t = 0;
  for (; t < 5.0 - 1e-12; t += dt) {  // the target measured: B stays at rest
    pis.begin_step(t, dt, pis.target_eta(t));
    pis.end_step(t + dt);
  }
  EXPECT_NEAR(pis.state().u_c, 0.0, 1e-12);
  for (int k = 1; k <= 100; ++k, t += dt) {  // a crest rising over 0.1 s (a quarter of ω's cycle: 0.33 s)
    pis.begin_step(t, dt, pis.target_eta(t) + 0.01 * k / 100.0);
    pis.end_step(t + dt);
    EXPECT_LT(pis.state().u_c, 0.0) << "t = " << t;
  }
  EXPECT_LT(pis.velocity(t), pis.target_velocity(t));
}

TEST(Piston, ASteadyGaugeOffsetDoesNotMakeThePaddleDrift) {
  // The gauge reads still water 4 mm high (the bias of the fluid-fraction threshold at dx = 0.02 m):
  // without the drift correction the paddle would walk off at √(g/d)·4 mm ≈ 22 mm/s, 0.9 m over 40 s.
  // The first measurement sets the band-pass at rest: no correction at all.
  double worst = 0;
  drive(
      true, 40.0, [](double) { return 0.004; }, &worst);
  EXPECT_LT(worst, 1e-12);
  // A level change later in the run (δη = 1 mm of set-down from t = 10 s) moves the paddle by the
  // integral of the band-pass's step response, √(g/d)·δη/(Qω) = 1.1 mm, overshooting it by at most
  // e^(−πζ/√(1−ζ²)) = 16 % (ζ = 1/(2Q)); the restoring term takes it back.
  const Piston pis = drive(
      true, 40.0, [](double t) { return t < 10.0 ? 0.0 : -0.001; }, &worst);
  const double w = pis.params().wave.omega, zeta = 0.5 / kAbsorptionQ;
  const double settle = std::sqrt(9.81 / 0.326) * 0.001 / (kAbsorptionQ * w);
  EXPECT_LT(worst, settle * (1 + std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)))) << "largest excursion";
  EXPECT_GT(worst, 0.8 * settle) << "largest excursion";
  EXPECT_LT(std::abs(pis.state().correction), 0.2 * settle) << "left after 40 s (30 s = 2.3 τ)";
}

TEST(Piston, AReflectedWaveIsAbsorbedAtItsFrequency) {
  // A reflected wave of amplitude a at the wave frequency: the correction velocity follows
  // −√(g/d)·a·cos(ωt + φ) filtered by the band-pass (exactly 1 at ω) and the restoring term
  // (iωτ/(1 + iωτ)); its projection on the ideal absorption velocity is the real part of their product.
  const double a = 0.02;
  auto refl = [&](double t) { return a * std::cos(4.8332194670612196 * t + 0.7); };
  Piston pis(flume_piston(true));
  const double dt = 1e-3, c = std::sqrt(9.81 / 0.326);
  double num = 0, den = 0;
  for (double t = 0; t < 30.0; t += dt) {
    pis.begin_step(t, dt, pis.target_eta(t) + refl(t));
    if (t > 20.0) {
      num += pis.state().u_c * (-c * refl(t));
      den += (c * refl(t)) * (c * refl(t));
    }
    pis.end_step(t + dt);
  }
  const std::complex<double> i_wtau(0, 4.8332194670612196 * 13.0);
  const double expected = std::real(i_wtau / (1.0 + i_wtau));
  EXPECT_GT(expected, 0.99);
  // 0.005: the 10 s window (not a whole number of periods) and the discrete steps.
  EXPECT_NEAR(num / den, expected, 0.005);
}

}  // namespace
}  // namespace wavesph
