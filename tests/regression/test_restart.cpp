// Restart gives the same bits (STYLE.md principle 5): the breakwater demo made coarse, with the
// piston absorbing, SPS and the Shepard filter, run 2N steps straight and N + resume + N (also on another
// thread count): every series file and the final snapshot are the same bytes. A damaged newest checkpoint
// is skipped with a warning; with none valid, or with a changed case, resume refuses.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "io/geometry.hpp"
#include "physics/solver_registry.hpp"
#include "run_helpers.hpp"

namespace fs = std::filesystem;

namespace wavesph {
namespace {

using namespace wavesph::testing;

constexpr std::uint64_t kHalf = 150;  // N [steps]
constexpr std::size_t kSeries = 7;  // diagnostics, events, gauges, pressure probes, paddle, caisson force and pressure

// The breakwater demo at dx = 0.03 m: 848 particles, a few hundred steps in a second on one thread; a
// snapshot every 0.01 s, a pressure probe on the caisson's face; and `more`.
Case coarse_demo(const std::vector<std::string>& more) {
  std::vector<std::string> sets{"resolution.dx=0.03", "output.snapshot_interval=0.01",
                                "pressure_probe=[{name=\"face\", x=4.34, z=0.25}]"};
  sets.insert(sets.end(), more.begin(), more.end());
  return load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/breakwater/demo.toml", sets);
}

// Checkpoints every 0.02 s (about 75 steps), kept 3.
Case coarse_breakwater(const std::vector<std::string>& more = {}) {
  std::vector<std::string> sets{"checkpoint.interval=0.02", "checkpoint.keep=3"};
  sets.insert(sets.end(), more.begin(), more.end());
  return coarse_demo(sets);
}

std::string out(const std::string& name) { return std::string(WAVESPH_TEST_OUTPUT) + "/" + name; }

// The uninterrupted run, into a directory of the test's own: ctest -j2 runs these tests side by side, each
// in its own process, and a shared directory would be written by two at once.
class Restart : public ::testing::Test {
 protected:
  std::string straight() {
    const std::string name =
        std::string("restart_straight_") + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    run_quiet(coarse_breakwater(), name, 1, 2 * kHalf);
    return out(name);
  }
};

TEST_F(Restart, HalfAndResumeGiveTheSameBitsAsOneRun) {
  const RunSummary first = run_quiet(coarse_breakwater(), "restart_halves", 1, kHalf);
  EXPECT_EQ(first.clock.step, kHalf);
  EXPECT_TRUE(fs::exists(first.checkpoint));
  const RunSummary second = resume_quiet(out("restart_halves"), 1, kHalf);
  EXPECT_EQ(second.clock.step, 2 * kHalf);
  expect_same_outputs(straight(), out("restart_halves"), kSeries);
}

TEST_F(Restart, ResumedOnTwoThreadsGivesTheSameBits) {
  run_quiet(coarse_breakwater(), "restart_threads", 1, kHalf);
  const RunSummary second = resume_quiet(out("restart_threads"), 2, kHalf);
  EXPECT_EQ(second.threads, 2);
  expect_same_outputs(straight(), out("restart_threads"), kSeries);
}

TEST_F(Restart, ResumedTwiceFromTheMiddleOfAnInterval) {
  // Stopped at steps 100 and 200, off the checkpoint schedule: each stop writes its own checkpoint.
  run_quiet(coarse_breakwater(), "restart_thirds", 1, 100);
  resume_quiet(out("restart_thirds"), 1, 100);
  resume_quiet(out("restart_thirds"), 1, 2 * kHalf - 200);
  expect_same_outputs(straight(), out("restart_thirds"), kSeries);
}

TEST_F(Restart, RunExtendedPastItsEndGivesTheSameBitsAsOneLongerRun) {
  // A run to time.end = 0.03 s, whose last step is shortened to land on it, resumed to 0.07 s
  // (`resume --end-time`), gives the bytes of one run to 0.07 s: the extension goes on from the checkpoint
  // before that shortened step, with the step the longer run takes there.
  constexpr double kEnd = 0.03, kLonger = 0.07;  // [s]
  const RunSummary first = run_quiet(coarse_breakwater({"time.end=0.03"}), "restart_extended", 1);
  EXPECT_DOUBLE_EQ(first.clock.t, kEnd);
  const RunSummary second = resume_quiet(out("restart_extended"), 1, std::nullopt, kLonger);
  EXPECT_DOUBLE_EQ(second.clock.t, kLonger);
  const RunSummary straight = run_quiet(coarse_breakwater({"time.end=0.07"}), "restart_extended_straight", 1);
  EXPECT_EQ(second.clock.step, straight.clock.step);
  expect_same_outputs(out("restart_extended_straight"), out("restart_extended"), kSeries);
}

// The demo at dx = 0.03 with `sets`: N steps on one thread, then a resume for N more on two, gives the bytes
// of 2N steps straight on one (the restart and the thread-count identity at once). Runs NAME_straight and
// NAME_halves.
void expect_halves_on_two_threads_match_one_run(const std::string& name, const std::vector<std::string>& sets) {
  const Case c = coarse_breakwater(sets);
  run_quiet(c, name + "_straight", 1, 2 * kHalf);
  run_quiet(c, name + "_halves", 1, kHalf);
  const RunSummary second = resume_quiet(out(name + "_halves"), 2, kHalf);
  EXPECT_EQ(second.threads, 2);
  EXPECT_EQ(second.clock.step, 2 * kHalf);
  expect_same_outputs(out(name + "_straight"), out(name + "_halves"), kSeries);
}

TEST(RestartDummyWalls, HalfAndResumeOnTwoThreadsGiveTheSameBitsAsOneRunOnOne) {
  // Every wall of dummy particles (physics/dummy_wall.hpp): the bed and the paddle no-slip, the mound and
  // the caisson free-slip. Their pressures are extrapolated from the fluid before every evaluation and the
  // paddle's layers move with it.
  expect_halves_on_two_threads_match_one_run(
      "restart_dummy", {"geometry.wall[0].type=\"dummy_no_slip\"", "geometry.wall[1].type=\"dummy_no_slip\"",
                        "breakwater.wall_type=\"dummy_free_slip\""});
}

TEST(RestartWavesPreset, HalfAndResumeOnTwoThreadsGiveTheSameBitsAsOneRunOnOne) {
  // numerics.preset = "waves": dummy free-slip walls everywhere, the Wendland C2 kernel at h/dx = 1.7 and
  // density diffusion (its hydrostatic density and its pass over the fluid pairs).
  expect_halves_on_two_threads_match_one_run("restart_waves", {"numerics.preset=\"waves\""});
}

TEST(RestartVerlet, HalfAndResumeGiveTheSameBitsAsOneRun) {
  // The Verlet integrator: its history (vx_n, vz_n, rho_n) and its forward step every 50 steps.
  const Case c = coarse_demo({"checkpoint.interval=0", "numerics.integrator=\"verlet\""});
  run_quiet(c, "restart_verlet_straight", 1, 2 * kHalf);
  run_quiet(c, "restart_verlet_halves", 1, kHalf - 7);  // off the reset period and the Shepard period
  resume_quiet(out("restart_verlet_halves"), 1, kHalf + 7);
  expect_same_outputs(out("restart_verlet_straight"), out("restart_verlet_halves"), kSeries);
}

TEST(RestartSchedule, WallClockIntervalAndNoSimulatedInterval) {
  // interval = 0: none by simulated time; wall_interval tiny: one after every step; keep 1000 keeps all.
  const Case c = load_case(
      std::string(WAVESPH_SOURCE_DIR) + "/cases/breakwater/demo.toml",
      {"resolution.dx=0.03", "checkpoint.interval=0", "checkpoint.wall_interval=1e-9", "checkpoint.keep=1000"});
  run_quiet(c, "restart_wall", 1, 12);
  EXPECT_EQ(list_checkpoints(out("restart_wall")).size(), 12u);
  const Case only_end = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/breakwater/demo.toml",
                                  {"resolution.dx=0.03", "checkpoint.interval=0", "checkpoint.wall_interval=0"});
  run_quiet(only_end, "restart_end_only", 1, 12);
  const std::vector<std::string> end = list_checkpoints(out("restart_end_only"));
  ASSERT_EQ(end.size(), 1u);
  EXPECT_EQ(fs::path(end[0]).filename(), "checkpoint_000000000012.h5");
}

TEST(RestartCounts, ParticlesTheFirstSortRemovesAreCountedAtTheFirstStep) {
  // A resumed run's solver is built on the checkpoint's particles, some of which may have left the box
  // during the step before it (over the top, or into a structure's lee): the constructor's sort removes
  // them, and the first step counts them, as the straight run's next sort would.
  const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/breakwater/demo.toml", {"resolution.dx=0.03"});
  Scene scene = build_scene(c);
  Particles& s = scene.particles;
  const std::size_t n = s.size();
  s.push(Kind::kFluid, 3.0, scene.grid.z_hi + 0.1, 0.9, 1000.0);     // over the top
  s.push(Kind::kFluid, scene.grid.x_sink + 0.01, 0.6, 0.9, 1000.0);  // in the lee
  auto stepper = make_wcsph_solver(std::move(scene.particles), scene.sph, scene.grid, scene.piston);
  EXPECT_EQ(stepper->particles().size(), n);
  Clock clock;
  stepper->step(clock, 1.0);
  EXPECT_EQ(clock.n_lost, 1u);
  EXPECT_EQ(clock.n_overtopped, 1u);
  EXPECT_EQ(clock.overtopped_volume, 0.9 / 1000.0);
  stepper->step(clock, 1.0);
  EXPECT_EQ(clock.n_lost, 1u);  // counted once
}

void truncate_file(const std::string& path) { fs::resize_file(path, fs::file_size(path) / 2); }

void flip_bit(const std::string& path, std::uintmax_t at) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(at));
  char c = 0;
  f.get(c);
  f.seekp(static_cast<std::streamoff>(at));
  f.put(static_cast<char>(c ^ 0x10));
}

TEST_F(Restart, DamagedCheckpointsAreSkippedWithAWarningAndNoneValidIsRefused) {
  run_quiet(coarse_breakwater(), "restart_damaged", 1, kHalf);
  const std::string dir = out("restart_damaged");
  std::vector<std::string> cks = list_checkpoints(dir);
  ASSERT_EQ(cks.size(), 3u);  // steps 150 (the end), 149, 75
  for (const std::string& c : cks) EXPECT_NO_THROW(Checkpoint::read(c)) << c;
  truncate_file(cks[0]);
  flip_bit(cks[1], fs::file_size(cks[1]) / 2);  // in the particle data
  for (const std::string& c : {cks[0], cks[1]}) {
    try {
      Checkpoint::read(c);
      ADD_FAILURE() << c << " reads back";
    } catch (const CheckpointError& e) {
      EXPECT_FALSE(e.incompatible) << e.what();
      EXPECT_NE(std::string(e.what()).find(c), std::string::npos) << e.what();
    }
  }
  const RunSummary r = resume_quiet(dir, 1, 10);
  EXPECT_EQ(r.clock.step, 85u);  // from the checkpoint at step 75
  const std::string log = read_file(dir + "/log.txt");
  EXPECT_NE(log.find("warning: skipping damaged checkpoint " + cks[0]), std::string::npos);
  EXPECT_NE(log.find("warning: skipping damaged checkpoint " + cks[1]), std::string::npos);
  EXPECT_NE(log.find("resumed from " + cks[2]), std::string::npos);
  // The damaged ones are set aside (kept, renamed), the resumed run's end written: 85 and 75 remain.
  EXPECT_TRUE(fs::exists(cks[0] + ".damaged") && fs::exists(cks[1] + ".damaged"));
  EXPECT_EQ(list_checkpoints(dir).size(), 2u);

  for (const std::string& c : list_checkpoints(dir)) truncate_file(c);
  try {
    resume_quiet(dir, 1, 10);
    ADD_FAILURE() << "resumed without a valid checkpoint";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("none of its 2 checkpoints is valid"), std::string::npos) << e.what();
  }
}

TEST_F(Restart, AChangedCaseIsRefusedButANewEndTimeOrCflIsNot) {
  run_quiet(coarse_breakwater(), "restart_changed", 1, 20);
  const std::string dir = out("restart_changed");
  const std::string original = read_file(dir + "/case.toml");
  const auto with = [&](const std::string& text, const std::string& from, const std::string& to) {
    std::string changed = text;
    const std::size_t at = changed.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) changed.replace(at, from.size(), to);
    return changed;
  };
  std::ofstream(dir + "/case.toml") << with(original, "sound_speed_coefficient = 16.0",
                                            "sound_speed_coefficient = 20.0");
  try {
    resume_quiet(dir, 1, 1);
    ADD_FAILURE() << "resumed with another sound speed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no longer the one of checkpoint"), std::string::npos) << e.what();
  }
  const std::string later = with(original, "end = 8.0", "end = 9.0");
  std::ofstream(dir + "/case.toml") << later;
  EXPECT_EQ(resume_quiet(dir, 1, 1).clock.step, 21u);
  // A new CFL number (the way on for a run stopped in an impact): the first step after the resumption is
  // already in proportion to it, and log.txt says that the run changed.
  const std::string twin = out("restart_changed_twin");
  fs::remove_all(twin);
  fs::copy(dir, twin, fs::copy_options::recursive);
  const double dt_same = resume_quiet(twin, 1, 1).clock.dt;
  std::ofstream(dir + "/case.toml") << with(later, "cfl = ", "cfl = 0.1 # was ");
  const RunSummary lower = resume_quiet(dir, 1, 1);
  EXPECT_EQ(lower.clock.step, 22u);
  EXPECT_DOUBLE_EQ(lower.clock.dt, 0.5 * dt_same);
  EXPECT_NE(read_file(dir + "/log.txt").find("numerics.cfl is 0.1 in"), std::string::npos);
}

}  // namespace
}  // namespace wavesph
