// A run that blows up never ends as if it had succeeded, even when its values stay finite and the
// solver's own checks (a particle through a wall) do not see it: the invariant monitor stops it with a
// NumericalFailure, a row in series/events.csv and the state at the failure in snapshots/failure.h5, also
// when a step limit ends it first.
#include "io/run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/case_file.hpp"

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

}  // namespace
}  // namespace wavesph
