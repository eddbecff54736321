// The numerical wave flume (DESIGN.md §3, §5, at CI size):
//  - generation: the first fully developed waves one wavelength from the paddle have the target height
//    and the wavelength of the dispersion relation, before the wall's reflection comes back;
//  - absorption: in a short flume closed by a reflecting wall, the height in front of the wall stays
//    steady with absorption and grows without it (each run is its own test; the comparison needs both);
//  - no particle gets behind or under the moving paddle.
// The long runs (40 s, 12 particles per wave height) are outside CI: scripts/flume_validation.sh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "io/hdf5_snapshot.hpp"
#include "physics/linear_waves.hpp"
#include "physics/wave_analysis.hpp"
#include "run_helpers.hpp"

namespace wavesph {
namespace {

using namespace wavesph::testing;

const LinearWave kWave = linear_wave(0.10, 1.3, 0.326, 9.81);  // cases/flume.toml
// CI resolution: H/6, 20 particles per depth (scripts/flume_validation.sh runs finer ones).
const std::string kCiDx = "resolution.dx=0.016667";

std::string points(double x_wall) {
  return "geometry.wall[0].points=[[-0.3, 0.6], [-0.3, 0.0], [" + std::to_string(x_wall) + ", 0.0], [" +
         std::to_string(x_wall) + ", 0.6]]";
}
std::string gauge(int i, double x) { return "gauge[" + std::to_string(i) + "].x=" + std::to_string(x); }

double mean_height(const std::vector<Wave>& w) {
  double s = 0;
  for (const Wave& x : w) s += x.height;
  return w.empty() ? NAN : s / w.size();
}

// Every fluid particle of the run's last snapshot is in front of the paddle's face, and none was lost.
void expect_nothing_behind_the_paddle(const std::string& dir, const RunSummary& sum) {
  EXPECT_EQ(sum.clock.n_lost, 0u);
  const Csv paddle = read_csv(dir + "/series/paddle.csv");
  const std::string last = snapshots(dir).back();
  const auto x = read_snapshot_field(last, "x"), kind = read_snapshot_field(last, "kind");
  double x_paddle = 1e300, x_fluid = 1e300;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (kind[i] == 2) x_paddle = std::min(x_paddle, x[i]);
    if (kind[i] == 0) x_fluid = std::min(x_fluid, x[i]);
  }
  EXPECT_NEAR(x_paddle, paddle["position"].back(), 1e-12);
  EXPECT_GT(x_fluid, x_paddle) << "a fluid particle is behind the paddle";
  EXPECT_EQ(static_cast<std::size_t>(std::count(kind.begin(), kind.end(), 0.0)), sum.n_fluid);
}

// Generation: the wall at 5.5 m (2.7 L) keeps its reflection out of G1 (1 L) until about 8 s and out of
// G2 (1.5 L) until about 7 s (group velocity 1.20 m/s); the waves emitted after the ramp (t ≥ 2 s) are
// at G1 from 3.7 s and at G2 from 4.5 s. The run goes on to 7.8 s: G1's up-crossings fall near 3.6, 4.9,
// 6.2 and 7.5 s, so a run that ended at 7.5 s cut the second clean wave at its end or not, by a few
// milliseconds of phase, and the mean was of one wave or of two from one build to another.
TEST(Flume, GenerationWavelengthAndHeightAtThePaddle) {
  const double L = kWave.length;
  const Case c = shipped_case(
      "flume", {kCiDx, points(5.5), gauge(0, L), gauge(1, 1.5 * L), gauge(2, 0.05 * L), "gauge[2].name=NEAR",
                gauge(3, 5.5 - 0.5 * L), "time.end=7.8", "output.snapshot_interval=2.5"});
  const RunSummary sum = run_quiet(c, "flume_generation", 1);
  const std::string dir = std::string(WAVESPH_TEST_OUTPUT) + "/flume_generation";
  expect_nothing_behind_the_paddle(dir, sum);
  const Csv g = read_csv(dir + "/series/gauges.csv");

  const auto waves = zero_upcrossing_waves(g["t"], g["G1"], 3.7, 7.8);
  ASSERT_EQ(waves.size(), 2u);
  const double h1 = mean_height(waves);
  // Wavelength from the phase lag between G1 and G2 (0.5 L apart) over the window both are clean in;
  // the whole number of periods in the lag is taken from theory (the nearest one; they are 2k apart).
  const Harmonic a = fit_harmonic(g["t"], g["G1"], kWave.omega, 4.5, 7.0);
  const Harmonic b = fit_harmonic(g["t"], g["G2"], kWave.omega, 4.5, 7.0);
  const double dx = 0.5 * L, k_theory = kWave.k;
  double dphi = b.phase - a.phase;
  dphi += 2 * M_PI * std::round((k_theory * dx - dphi) / (2 * M_PI));
  const double L_measured = 2 * M_PI * dx / dphi;
  std::printf(
      "[flume generation] G1 (1 L): %zu waves, mean height %.4f m (target %.3f, %+.1f %%); wavelength "
      "%.4f m (theory %.4f, %+.1f %%); %zu fluid particles\n",
      waves.size(), h1, kWave.height, 100 * (h1 / kWave.height - 1), L_measured, L, 100 * (L_measured / L - 1),
      sum.n_fluid);
  EXPECT_NEAR(L_measured / L, 1.0, 0.05);  // within 5 % of the dispersion relation
  // The first fully developed waves at 1 L within 10 % of the target. Met with the walls'
  // pressure-following repulsion and no density filter (cases/flume.toml); with DESIGN.md §2's still-water
  // factor and the Shepard filter they were 24 % low (notes/flume_decay.md §8).
  EXPECT_NEAR(h1 / kWave.height, 1.0, 0.10);

  // The wave is generated at the target height: 0.05 L from the paddle the first harmonic's amplitude is
  // H/2 within 10 % (measured 0.046–0.049 m at H/5 and H/6 resolution).
  const Harmonic near = fit_harmonic(g["t"], g["NEAR"], kWave.omega, 3.9, 5.2);
  EXPECT_NEAR(2 * near.amplitude / kWave.height, 1.0, 0.10);
}

// Absorption, shortened: H/5 (the comparison needs no finer), the wall at 1.5 L, so that a wave re-reflected by a
// paddle that does not absorb comes back in phase (round trip 3 L); gauge WALL L/2 in front of the wall. Round trip
// 5 s.
const double kShortWall = 1.5 * linear_wave(0.10, 1.3, 0.326, 9.81).length;
std::vector<std::string> short_flume(bool absorption) {
  const double L = kWave.length;
  return {"resolution.dx=0.02",
          points(kShortWall),
          gauge(0, 0.5 * L),
          gauge(1, 0.75 * L),
          gauge(2, L),
          gauge(3, kShortWall - 0.5 * L),
          std::string("wavemaker.absorption=") + (absorption ? "true" : "false"),
          "time.end=14",
          "output.snapshot_interval=4"};
}

void absorption_run(bool on) {
  const std::string name = on ? "flume_absorption_on" : "flume_absorption_off";
  const RunSummary sum = run_quiet(shipped_case("flume", short_flume(on)), name, 1);
  expect_nothing_behind_the_paddle(std::string(WAVESPH_TEST_OUTPUT) + "/" + name, sum);
}
TEST(Flume, AbsorptionOnRun) { absorption_run(true); }
TEST(Flume, AbsorptionOffRun) { absorption_run(false); }

struct AbsorptionFigures {
  std::vector<Wave> waves;                             // at WALL
  double early = 0, late = 0;                          // mean heights over [6, 10] s and [10, 14] s
  double paddle_mean_early = 0, paddle_mean_late = 0;  // mean paddle position over the same windows
};
AbsorptionFigures figures(const std::string& name) {
  const std::string dir = std::string(WAVESPH_TEST_OUTPUT) + "/" + name;
  const Csv g = read_csv(dir + "/series/gauges.csv"), p = read_csv(dir + "/series/paddle.csv");
  AbsorptionFigures f;
  f.waves = zero_upcrossing_waves(g["t"], g["WALL"], 4.0, 14.0);
  f.early = mean_height(zero_upcrossing_waves(g["t"], g["WALL"], 6.0, 10.0));
  f.late = mean_height(zero_upcrossing_waves(g["t"], g["WALL"], 10.0, 14.0));
  auto mean_x = [&](double a, double b) {
    const Harmonic h = fit_harmonic(p["t"], p["position"], kWave.omega, a, b);
    return h.mean;
  };
  f.paddle_mean_early = mean_x(6.0, 10.0);
  f.paddle_mean_late = mean_x(10.0, 14.0);
  return f;
}

TEST(Flume, AbsorptionKeepsTheWaveInFrontOfTheWallSteady) {
  const AbsorptionFigures on = figures("flume_absorption_on"), off = figures("flume_absorption_off");
  ASSERT_GE(on.waves.size(), 6u);
  ASSERT_GE(off.waves.size(), 6u);
  std::printf(
      "[flume absorption] height at WALL: on %.4f → %.4f m (%+.1f %%), off %.4f → %.4f m (%+.1f %%); "
      "paddle mean position on %.4f → %.4f m (stroke %.4f)\n",
      on.early, on.late, 100 * (on.late / on.early - 1), off.early, off.late, 100 * (off.late / off.early - 1),
      on.paddle_mean_early, on.paddle_mean_late, kWave.stroke);
  // With absorption every wave from 6 s on is within ±15 % of their mean (from wave 6 on).
  std::vector<double> h;
  for (const Wave& w : on.waves)
    if (w.t_start >= 6.0) h.push_back(w.height);
  double mean = 0;
  for (double x : h) mean += x / h.size();
  for (double x : h) EXPECT_NEAR(x / mean, 1.0, 0.15);
  // Without absorption the wave re-reflected by the paddle adds to the standing wave: over 10–14 s it stands
  // higher than with absorption (measured: 1.24 and 1.26 times, by two builds whose arithmetic differs by
  // rounding). How much each grows from 6–10 s to 10–14 s is not a stable measure: the same two builds give
  // +7.4 % and +11.9 % with absorption, +26.5 % and +17.0 % without (notes/flume_decay.md §11).
  EXPECT_GT(off.late / on.late, 1.10);
  // The paddle's mean position moves less than 10 % of the stroke.
  EXPECT_LT(std::abs(on.paddle_mean_late - on.paddle_mean_early), 0.10 * kWave.stroke);
  EXPECT_LT(std::abs(on.paddle_mean_late), 0.10 * kWave.stroke);
}

}  // namespace
}  // namespace wavesph
