// A run that blows up never ends as if it had succeeded, even when its values stay finite and the
// solver's own checks (a particle through a wall) do not see it: the invariant monitor stops it with a
// NumericalFailure, a row in series/events.csv and the state at the failure in snapshots/failure.h5, also
// when a step limit ends it first. The probes write their series.
#include "run/run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/case_file.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_table.hpp"
#include "io/geometry.hpp"
#include "physics/eos.hpp"
#include "physics/kernels.hpp"

namespace fs = std::filesystem;

namespace wavesph {
namespace {

TEST(Run, BlownUpRunStopsWithANumericalFailureBeforeItsStepLimit) {
  Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/flume.toml", {"resolution.dx=0.03"});
  // A paddle beating at 1 MHz, past the case reader's check of the wave: the fluid in front of it reaches
  // absurd (finite) speeds and negative densities within a few dozen steps.
  c.wavemaker->period = 1e-6;
  c.wavemaker->ramp = 2e-6;
  c.wavemaker->drift_time = 1e-5;
  RunOptions opt;
  opt.out_dir = (fs::path(WAVESPH_TEST_OUTPUT) / "run" / "blown_up").string();
  fs::remove_all(opt.out_dir);
  opt.max_steps = 50;
  opt.console = nullptr;
  try {
    run_case(c, opt);
    FAIL() << "the blown-up run ended normally";
  } catch (const NumericalFailure& e) {
    const std::string m = e.what();
    const std::string& n = e.event.name;
    EXPECT_TRUE(n == "time_step" || n == "speed" || n == "kinetic_energy" || n == "density") << n << ": " << m;
    EXPECT_TRUE(e.event.fatal);
    EXPECT_NE(m.find("fluid particle"), std::string::npos) << m;
    EXPECT_NE(m.find("Likely cause"), std::string::npos) << m;
    // The event is the last row of events.csv.
    std::ifstream in(fs::path(opt.out_dir) / "series" / "events.csv");
    std::string line, last;
    while (std::getline(in, line)) last = line;
    EXPECT_NE(last.find(fmt::format(",{},{},fatal,{},", e.event.step, n, e.event.particle)), std::string::npos) << last;
  }
  EXPECT_TRUE(fs::exists(fs::path(opt.out_dir) / "snapshots" / "failure.h5"));
}

TEST(Run, PressureProbesWriteThePressureAtTheirPointsAtEveryOutputTime) {
  // Probes in the still tank (d = 0.40 m, dx = 0.01 m) at half depth, near the bed, on the side wall and
  // in the air: series/pressure_probes.csv has a column per probe, named as the case names them, and a
  // row per output time.
  // - The last row is the probe of the final state: the Shepard-weighted pressure of the fluid within 2h
  //   summed again here from the final checkpoint's particles (1e-9: the series' 17 digits and rounding).
  // - The tank starts hydrostatic, P = ρ0 g (d + dx/2 − z) (z measured as tests/regression/
  //   test_still_tank.cpp does), and after 60 steps holds it at half depth within 2 % of ρ0 g d (its
  //   layer-averaged pressure stays within 1 % over 2 s, notes/performance.md). Not so next to the
  //   repulsive walls: there the start-up transient puts the first row 15–20 % below hydrostatic, which
  //   the bed and side probes read (their values are checked against the particles, not the hydrostatic).
  // - The probe above the water reads 0.
  const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/still_tank.toml",
                           {"pressure_probe=[{name=\"mid\", x=0.25, z=0.2}, {name=\"bed\", x=0.25, z=0.02}, "
                            "{name=\"side\", x=0.0, z=0.1}, {name=\"air\", x=0.25, z=0.5}]",
                            "output.series_interval=0.001"});
  RunOptions opt;
  opt.out_dir = (fs::path(WAVESPH_TEST_OUTPUT) / "run" / "pressure_probes").string();
  fs::remove_all(opt.out_dir);
  opt.max_steps = 60;
  opt.console = nullptr;
  const RunSummary sum = run_case(c, opt);
  const CsvTable p = read_csv_table((fs::path(opt.out_dir) / "series" / "pressure_probes.csv").string());
  ASSERT_EQ(p.columns, (std::vector<std::string>{"t", "mid", "bed", "side", "air"}));
  ASSERT_GE(p.rows(), 3u);
  const double rho_g = 1000 * 9.81, d = 0.4, top = d + 0.005;
  for (std::size_t k = 0; k < p.rows(); ++k) {
    EXPECT_NEAR(p["mid"][k], rho_g * (top - 0.2), 0.02 * rho_g * d) << "t = " << p["t"][k];
    EXPECT_EQ(p["air"][k], 0.0) << "t = " << p["t"][k];
  }
  const std::size_t last = p.rows() - 1;
  EXPECT_DOUBLE_EQ(p["t"][last], sum.clock.t);
  const Particles s = Checkpoint::read(sum.checkpoint).particles();
  const Scene scene = build_scene(c);
  const TaitEos eos(scene.sph.rho0, scene.sph.c0);
  ASSERT_EQ(scene.sph.kernel, "quadratic");  // the kernel summed with here
  const QuadraticKernel kernel(scene.sph.h);
  for (const PressureProbeSpec& q : c.pressure_probes) {
    double sw = 0, spw = 0;
    for (std::size_t b = 0; b < s.size(); ++b) {
      const double r = std::hypot(q.x - s.x[b], q.z - s.z[b]);
      if (s.kind[b] != Kind::kFluid || r >= 2 * scene.sph.h) continue;
      sw += s.m[b] / s.rho[b] * kernel.w(r);
      spw += s.m[b] / s.rho[b] * kernel.w(r) * eos.pressure(s.rho[b]);
    }
    EXPECT_NEAR(p[q.name][last], sw > 0.0 ? spw / sw : 0.0, 1e-9 * rho_g * d) << q.name;
  }
}

}  // namespace
}  // namespace wavesph
