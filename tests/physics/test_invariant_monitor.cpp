// The invariant monitor (physics/invariant_monitor.hpp): each bound reported at the particle that crosses it,
// fatal ones as a NumericalFailure with the event, warnings once and again at each doubling; a still state
// reports nothing; the pass gives the same bits for any thread count.
#include "physics/invariant_monitor.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wavesph {
namespace {

constexpr double kRho0 = 1000, kC0 = 20, kDx = 0.01, kG = 9.81;

// A block of 40 × 20 fluid particles at rest on a bed at z = 0, and one wall particle.
Particles block() {
  Particles s;
  for (int i = 0; i < 40; ++i) {
    for (int k = 0; k < 20; ++k) s.push(Kind::kFluid, (i + 0.5) * kDx, (k + 0.5) * kDx, kRho0 * kDx * kDx, kRho0);
  }
  s.push(Kind::kWall, 0, 0, kRho0 * kDx * kDx, kRho0);
  return s;
}

MonitorScale scale() { return {.rho0 = kRho0, .c0 = kC0, .dt_rest = 0.2 * 0.013 / kC0, .gravity = kG, .z_bed = 0}; }

Clock clock_at(double t, std::uint64_t step) {
  Clock c;
  c.t = t;
  c.step = step;
  c.dt_next = scale().dt_rest;
  return c;
}

// The fatal event check() throws for s (fails the test when it throws none).
NumericalEvent fatal_event(InvariantMonitor& m, const Particles& s, const Clock& c) {
  try {
    m.check(s, c);
  } catch (const NumericalFailure& e) {
    EXPECT_TRUE(e.event.fatal);
    EXPECT_EQ(std::string(e.what()), e.event.message);
    return e.event;
  }
  ADD_FAILURE() << "no fatal event";
  return {};
}

TEST(InvariantMonitor, AStillBlockReportsNothing) {
  const Particles s = block();
  InvariantMonitor m({}, scale(), s);
  EXPECT_TRUE(m.check(s, clock_at(1.0, 100)).empty());
}

TEST(InvariantMonitor, ANonFiniteValueStopsTheRunAtItsParticle) {
  Particles s = block();
  InvariantMonitor m({}, scale(), s);
  s.vz[123] = std::numeric_limits<double>::quiet_NaN();
  const NumericalEvent e = fatal_event(m, s, clock_at(0.5, 7));
  EXPECT_EQ(e.name, "non_finite");
  EXPECT_EQ(e.particle, s.id[123]);
  EXPECT_EQ(e.step, 7u);
  EXPECT_NE(e.message.find(fmt::format("particle {} at x = ", s.id[123])), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("Likely cause"), std::string::npos) << e.message;
}

TEST(InvariantMonitor, AParticleFasterThanTheSoundSpeedStopsTheRun) {
  Particles s = block();
  InvariantMonitor m({}, scale(), s);
  s.vx[50] = 0.99 * kC0;  // below the bound: nothing (its kinetic energy is below the block's potential energy)
  EXPECT_TRUE(m.check(s, clock_at(0.1, 1)).empty());
  s.vx[60] = -1.01 * kC0;
  const NumericalEvent e = fatal_event(m, s, clock_at(0.1, 2));
  EXPECT_EQ(e.name, "speed");
  EXPECT_EQ(e.particle, s.id[60]);
  EXPECT_DOUBLE_EQ(e.value, 1.01 * kC0);
  EXPECT_DOUBLE_EQ(e.limit, kC0);
}

TEST(InvariantMonitor, KineticEnergyBeyondWhatTheSceneCanGiveStopsTheRun) {
  Particles s = block();
  // The block's potential energy above the bed: Σ m g z = 800 m g · 0.1 m (its centre is 0.1 m up).
  const double m_p = kRho0 * kDx * kDx, e_pot = 800 * m_p * kG * 0.1;
  InvariantMonitor m({}, scale(), s);
  const double v_twice = std::sqrt(2 * 2 * e_pot / (800 * m_p));  // every particle at this speed: 2 × e_pot
  for (std::size_t i = 0; i < 800; ++i) s.vx[i] = 0.99 * v_twice;
  EXPECT_TRUE(m.check(s, clock_at(0.3, 10)).empty());
  for (std::size_t i = 0; i < 800; ++i) s.vx[i] = 1.01 * v_twice;
  const NumericalEvent e = fatal_event(m, s, clock_at(0.3, 11));
  EXPECT_EQ(e.name, "kinetic_energy");
  EXPECT_NEAR(e.limit, 2 * e_pot, 1e-9 * e_pot);
  // A paddle's work raises the bound with time: the same state is allowed later.
  MonitorScale with_paddle = scale();
  with_paddle.paddle_power = e_pot;  // [W/m]: the bound grows by e_pot a second
  InvariantMonitor p({}, with_paddle, block());
  EXPECT_THROW(p.check(s, clock_at(0.01, 1)), NumericalFailure);
  EXPECT_TRUE(p.check(s, clock_at(0.1, 2)).empty());
}

TEST(InvariantMonitor, ACollapsedTimeStepStopsTheRun) {
  const Particles s = block();
  InvariantMonitor m({}, scale(), s);
  Clock c = clock_at(0.2, 3);
  c.dt_next = 1.01e-3 * scale().dt_rest;
  EXPECT_TRUE(m.check(s, c).empty());
  c.dt_next = 0.99e-3 * scale().dt_rest;
  EXPECT_EQ(fatal_event(m, s, c).name, "time_step");
}

TEST(InvariantMonitor, DensityOutOfItsBandWarnsAtFirstAndAtEachDoublingAndStopsBeyondItsFraction) {
  Particles s = block();
  InvariantMonitor m({}, scale(), s);  // band 10 %, fraction 1 % of 800 = 8 particles
  s.rho[5] = 0.85 * kRho0;             // a droplet torn off
  std::vector<NumericalEvent> w = m.check(s, clock_at(1, 1));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].name, "density");
  EXPECT_FALSE(w[0].fatal);
  EXPECT_EQ(w[0].particle, s.id[5]);
  EXPECT_NEAR(w[0].value, -0.15, 1e-12);
  EXPECT_TRUE(m.check(s, clock_at(1, 2)).empty());  // the same one again: not repeated
  s.rho[6] = 1.12 * kRho0;                          // two out: twice as many
  w = m.check(s, clock_at(1, 3));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].particle, s.id[5]);  // the one farthest out
  EXPECT_NE(w[0].message.find("2 fluid particles"), std::string::npos) << w[0].message;
  for (std::size_t i = 10; i < 16; ++i) s.rho[i] = 1.2 * kRho0;  // 8 out: 1 %, still allowed
  EXPECT_EQ(m.check(s, clock_at(1, 4)).size(), 1u);              // 8 ≥ 2 × 2: reported
  s.rho[16] = 1.2 * kRho0;                                       // 9 > 8: the run stops
  NumericalEvent e = fatal_event(m, s, clock_at(1, 5));
  EXPECT_EQ(e.name, "density");
  EXPECT_EQ(e.particle, s.id[10]);
  EXPECT_NE(e.message.find("monitor.density_fraction"), std::string::npos) << e.message;
  // A density ≤ 0 (a negative volume) stops the run even alone.
  Particles t = block();
  InvariantMonitor n({}, scale(), t);
  t.rho[3] = -1;
  e = fatal_event(n, t, clock_at(1, 1));
  EXPECT_EQ(e.particle, t.id[3]);
  EXPECT_NE(e.message.find("negative volume"), std::string::npos) << e.message;
}

TEST(InvariantMonitor, FluidLostOverTheTopWarnsAtEachDoubling) {
  const Particles s = block();
  InvariantMonitor m({.lost_fraction = 0.01}, scale(), s);  // 8 of 800
  Clock c = clock_at(2, 10);
  c.n_lost = 8;
  EXPECT_TRUE(m.check(s, c).empty());
  c.n_lost = 9;
  std::vector<NumericalEvent> w = m.check(s, c);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].name, "fluid_lost");
  EXPECT_NE(w[0].message.find("geometry.headroom"), std::string::npos) << w[0].message;
  c.n_lost = 17;
  EXPECT_TRUE(m.check(s, c).empty());
  c.n_lost = 18;
  EXPECT_EQ(m.check(s, c).size(), 1u);
}

TEST(InvariantMonitor, TheWarningsCountersGoIntoCheckpoints) {
  // A monitor restored from another's state warns as the other would have.
  struct Copy final : StateVisitor {
    std::map<std::string, double, std::less<>> v;
    bool restore = false;
    void value(std::string_view n, double& x) override {
      if (restore)
        x = v.at(std::string(n));
      else
        v[std::string(n)] = x;
    }
    void value(std::string_view, std::uint64_t&) override {}
    void value(std::string_view, bool&) override {}
    void values(std::string_view, std::vector<double>&) override {}
  } copy;
  Particles s = block();
  InvariantMonitor a({}, scale(), s);
  s.rho[5] = 0.85 * kRho0;
  ASSERT_EQ(a.check(s, clock_at(1, 1)).size(), 1u);
  a.visit_state(copy);
  copy.restore = true;
  InvariantMonitor b({}, scale(), block());
  b.visit_state(copy);
  EXPECT_TRUE(b.check(s, clock_at(1, 2)).empty());
}

TEST(InvariantMonitor, TheDiagnosticsPassGivesTheSameBitsForAnyThreadCount) {
  Particles s = block();
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.vx[i] = std::sin(0.37 * static_cast<double>(i));
    s.rho[i] = kRho0 * (1 + 0.2 * std::cos(0.11 * static_cast<double>(i)));
  }
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const Diagnostics one = compute_diagnostics(s, kG, kRho0, 0.1);
  omp_set_num_threads(2);
  const Diagnostics two = compute_diagnostics(s, kG, kRho0, 0.1);
  omp_set_num_threads(before);
  EXPECT_EQ(std::memcmp(&one.e_kin, &two.e_kin, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&one.e_pot, &two.e_pot, sizeof(double)), 0);
  EXPECT_EQ(one.fastest, two.fastest);
  EXPECT_EQ(one.rho_min_at, two.rho_min_at);
  EXPECT_EQ(std::memcmp(&one.mass, &two.mass, sizeof(double)), 0);
  EXPECT_EQ(one.n_out_of_band, two.n_out_of_band);
  EXPECT_GT(one.n_out_of_band, 0u);
}

}  // namespace
}  // namespace wavesph
