// The breakwater. Still water against the caisson (cases/breakwater/still_water.toml): the
// control-volume integrator's force equals the hydrostatic thrust ½ρg(d − h_b)² per metre, its pressure
// profile the hydrostatic one, and the wall-particle reaction the same force.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/run_analysis.hpp"
#include "io/checkpoint.hpp"
#include "io/geometry.hpp"
#include "io/run_report.hpp"
#include "run_helpers.hpp"

namespace wavesph {
namespace {

using namespace wavesph::testing;

// Coarser than the reference (dx = 3.97e-3 m) so that the run fits CI: 18 particles over the wetted face.
// d = 41 dx: the lattice's top row is at the level d, so the water surface stands at d + dx/2 over a bed
// whose water begins dx/2 above the wall (physics/caisson_force.hpp). Off the lattice (dx = 0.008: top row
// at 0.320 m) the water would be 6 mm shallower than d, and the thrust 8 % smaller.
constexpr double kDx = 0.326 / 41;
constexpr double kRho = 1000, kG = 9.81, kDepth = 0.326, kBerm = 0.181;

double mean_over(const Csv& csv, const std::string& col, double t_from) {
  double s = 0;
  int n = 0;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    if (csv["t"][i] >= t_from) {
      s += csv[col][i];
      ++n;
    }
  }
  return n > 0 ? s / n : NAN;
}

// The checks of the still-water run `name` with numerics.preset `preset`.
void check_still_water(const std::string& name, const std::string& preset) {
  const Case c = shipped_case("breakwater/still_water",
                              {fmt::format("resolution.dx={}", kDx), fmt::format("numerics.preset=\"{}\"", preset)});
  ASSERT_EQ(c.preset, preset);
  for (const WallSpec& w : c.walls)
    ASSERT_EQ(w.type, preset == "waves" ? 1 : 0) << w.name;  // dummy_free_slip, repulsive
  const RunSummary sum = run_quiet(c, name, 0);
  ASSERT_NEAR(sum.clock.t, c.t_end, 1e-12);
  EXPECT_EQ(sum.clock.n_lost, 0u);
  EXPECT_EQ(sum.clock.n_overtopped, 0u);  // still water does not reach the lee
  const std::string dir = std::string(WAVESPH_TEST_OUTPUT) + "/" + name;

  // Means over the second half of the run: the start-up's acoustic oscillation (period ~4d/c0 ≈ 0.05 s)
  // averages out; its amplitude left at 1 s is below 1 % of the force.
  const double t_from = 0.5 * c.t_end;
  // The berm as the walls stand, the scene's face foot: a dummy wall's horizontal segments lie on the
  // fluid's lattice (io/wall_lattice.hpp), so with the waves preset the berm is at 23 dx = 0.18288 m.
  const double berm = build_scene(c).caisson->z_bottom;
  EXPECT_NEAR(berm, preset == "waves" ? 23 * kDx : kBerm, 1e-12);
  const double f_hs = 0.5 * kRho * kG * (kDepth - berm) * (kDepth - berm);  // 103.1 N/m (100.5 on the lattice)
  const Csv force = read_csv(dir + "/series/caisson_force.csv");
  const double f_cv = mean_over(force, "force_cv", t_from), f_wall = mean_over(force, "force_wall", t_from);
  EXPECT_NEAR(f_cv, f_hs, 0.02 * f_hs) << "control-volume integrator (required: 2 %)";
  EXPECT_NEAR(f_wall, f_hs, 0.05 * f_hs) << "wall-particle reaction (required: 5 %)";

  // The profile: each element against ρg(d − z′), z′ = z − dx/2 (the water column filled to the level d
  // stands half a spacing higher: physics/caisson_force.hpp), within 3 % of the pressure at the face's
  // foot (required: 3 %). Elements whose control volume reaches above the still-water level are left
  // out: their volume is only partly wet.
  const Csv prof = read_csv(dir + "/series/caisson_pressure.csv");
  const double p_foot = kRho * kG * (kDepth - berm);
  int checked = 0;
  for (const std::string& col : prof.columns) {
    if (col == "t") continue;
    const double z = std::stod(col.substr(2));  // "p@0.18450"
    if (z + 0.5 * c.breakwater->d_int > kDepth) continue;
    const double ref = kRho * kG * (kDepth - (z - 0.5 * kDx));
    EXPECT_NEAR(mean_over(prof, col, t_from), ref, 0.03 * p_foot) << "element at z = " << z << " m";
    ++checked;
  }
  EXPECT_GE(checked, 8);  // the wetted face is 0.145 m: 9 elements of 2 dx, the top one part dry
}

TEST(Breakwater, StillWaterForceAndPressureProfileAreHydrostatic) {
  check_still_water("breakwater_still_water", "reference");
}

// The same with the waves preset (dummy-particle mound and caisson, Wendland C2 at h/dx = 1.7, density
// diffusion), with the same tolerances: both of the caisson's forces count the dummy wall's pairs.
TEST(Breakwater, StillWaterIsHydrostaticWithTheWavesPreset) {
  check_still_water("breakwater_still_water_waves", "waves");
}

// The demonstration's run: to 6.8 s, three impacts after t = 2 s (the first at about 2.9 s, then one every
// T = 1.3 s). Over a shorter window (2–5.5 s) the separation's test of a steady incident height rode on the
// run's chaos: H_I of the window's two halves differed by 5–18 % between runs whose CFL number differed by
// 5e-7 (notes/performance.md); over 2–6.8 s by 0.3–7 %.
constexpr double kDemoEnd = 6.8;

// The demonstration (cases/breakwater/demo.toml: case 8 in a short flume at dx = 12.5 mm) end to end
// through `analyze`: no leak, no NaN, and a report whose figures are finite and plausible.
TEST(Breakwater, DemoCase8RunsThroughAnalyze) {
  const double t_end = kDemoEnd, t_from = 2.0;
  // Snapshots and checkpoints (every 1 s of simulated time, none by wall-clock time) for
  // DemoResumedFromItsLastButOneCheckpointGivesTheSameBits.
  const Case c = shipped_case("breakwater/demo", {fmt::format("time.end={}", t_end), "output.snapshot_interval=0.5",
                                                  "checkpoint.interval=1", "checkpoint.wall_interval=0"});
  const RunSummary sum = run_quiet(c, "breakwater_demo", 0);  // throws on a NaN or a particle through a wall
  ASSERT_NEAR(sum.clock.t, t_end, 1e-12);
  EXPECT_EQ(sum.clock.n_lost, 0u);
  const std::string dir = std::string(WAVESPH_TEST_OUTPUT) + "/breakwater_demo";

  AnalyzeOptions opt;
  opt.t_from = t_from;
  const RunAnalysis r = analyze_run(dir, opt);
  write_run_report(r);
  for (const char* f : {"summary.md", "summary.json", "waves.csv"}) {
    EXPECT_FALSE(read_file(dir + "/report/" + f).empty()) << f;
  }
  EXPECT_GE(r.cv.f1.count, 2u) << "waves counted";
  // A wave of H = 0.12 m against the caisson pushes beyond the still water's ½ρg(d − h_b)² = 103 N/m, and
  // below the Goda–Takahashi force for the random-wave design height 1.8 H (1150 N/m).
  const double f_still = 0.5 * kRho * kG * (kDepth - kBerm) * (kDepth - kBerm);
  EXPECT_GT(r.cv.f1.mean, f_still);
  EXPECT_LT(r.cv.f1.max, 1150.0);
  // Case 8 at the reference resolution, 40 s: F1 = 262.3 ± 22.0 N/m (notes/long_run_case08.md). The demo's
  // first two waves at 12.5 mm in the short flume measure 229 N/m: within 20 % of it.
  EXPECT_NEAR(r.cv.f1.mean, 262.3, 0.2 * 262.3);
  EXPECT_TRUE(std::isfinite(r.cv.f1.std));
  ASSERT_TRUE(r.formulas);
  EXPECT_GT(r.formulas->goda_F, f_still);
  // The height reaching the caisson, the incident wave separated at SL1 and SL2: between ½H and 2H.
  const double h_structure = r.structure_height();
  EXPECT_GT(h_structure, 0.06);
  EXPECT_LT(h_structure, 0.24);
  // The caisson reflects a good part of the wave and at most all of it. The window (2 to 6.8 s, 3.7 periods)
  // is short and the reflection still builds up in it, so K_r is its mean over the window (0.54 on this
  // build); the 5 % above 1 allows for the fit's error over so few periods.
  ASSERT_TRUE(r.incident);
  EXPECT_EQ(r.separation_gauges, (std::vector<std::string>{"SL1", "SL2"}));
  EXPECT_GT(r.incident->coefficient, 0.2);
  EXPECT_LT(r.incident->coefficient, 1.05);
  EXPECT_TRUE(r.has_overtopping);
  EXPECT_GE(r.overtopping_total, 0.0);
  EXPECT_TRUE(std::isfinite(r.overtopping_total));
}

// The bit-exact restart at CI resolution, with waves on the caisson: the demo run above (one thread)
// resumed on two threads from its checkpoint at t = 6 s, between the third and fourth impacts, gives the
// same bytes in every series, the last snapshot and the picture of the largest force.
TEST(Breakwater, DemoResumedFromItsLastButOneCheckpointGivesTheSameBits) {
  namespace fs = std::filesystem;
  const std::string straight = std::string(WAVESPH_TEST_OUTPUT) + "/breakwater_demo";
  const std::string dir = fresh_dir("breakwater_demo_resumed");
  for (const char* sub : {"case.toml", "series", "snapshots", "checkpoints"}) {
    fs::copy(straight + "/" + sub, dir + "/" + sub, fs::copy_options::recursive);
  }
  const std::vector<std::string> checkpoints = list_checkpoints(dir);  // newest first
  ASSERT_EQ(checkpoints.size(), 2u);  // t = 6 s and the one before the last step (shortened to land on the end)
  fs::remove(checkpoints.front());
  const RunSummary sum = resume_quiet(dir, 2);
  EXPECT_EQ(sum.threads, 2);
  EXPECT_NEAR(sum.clock.t, kDemoEnd, 1e-12);
  EXPECT_NE(read_file(dir + "/log.txt").find("resumed from " + checkpoints.back()), std::string::npos);
  expect_same_outputs(straight, dir, 6);  // diagnostics, events, gauges, paddle, caisson force and pressure
}

}  // namespace
}  // namespace wavesph
