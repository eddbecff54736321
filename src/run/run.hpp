// Running a case into a run directory (DESIGN.md §6):
//   DIR/case.toml               the fully resolved case
//   DIR/log.txt                 what was run, with which build, threads and policies; progress; errors
//   DIR/series/diagnostics.csv  t, step, dt, n_fluid, n_wall, mass, e_kin, e_pot, rho_min, rho_max, n_lost, …
//   DIR/series/…                the probes' series (run/probes.hpp) and events.csv
//   DIR/snapshots/              snapshot_NNNNNN.h5 + particles.xdmf
//   DIR/checkpoints/            checkpoint_<step>.h5, the newest checkpoint.keep (io/checkpoint.hpp)
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "core/clock.hpp"
#include "core/phase_times.hpp"
#include "io/case_file.hpp"
#include "run/stop_signal.hpp"

namespace wavesph {

struct RunOptions {
  std::string out_dir;                     // run directory
  int threads = 0;                         // 0 = OpenMP's default (OMP_NUM_THREADS or the cores)
  std::optional<double> end_time;          // run to this time instead of time.end [s]
  std::optional<std::uint64_t> max_steps;  // stop after this many steps (a resumed run: more steps)
  bool overwrite = false;                  // allow a directory that holds an earlier run
  bool any_build = false;                  // resume a checkpoint of another build (not bit-exact)
  std::FILE* console = stderr;             // progress and messages; nullptr = silent
};

struct RunSummary {
  Clock clock;
  std::size_t n_fluid = 0, n_wall = 0;
  int threads = 0;
  double wall_seconds = 0;
  double particle_steps_per_second = 0;  // (fluid + wall particles) × steps / wall time of the loop
  int stop_signal = 0;                   // the SIGINT/SIGTERM that stopped the run early, or 0
  bool stop_file = false;                // stopped early by a file DIR/stop (removed)
  std::string checkpoint;                // the last checkpoint written
  PhaseTimes phases;                     // where the loop's wall time went
};

// Runs the case. Throws InputError (bad geometry), NumericalFailure (after writing
// snapshots/failure.h5 and logging it) or OutputError. Checkpoints every checkpoint.interval of simulated
// and checkpoint.wall_interval of wall-clock time, and when it ends (t_end, max_steps or a signal).
RunSummary run_case(const Case& c, const RunOptions& opt);

// Continues the run in opt.out_dir from its newest valid checkpoint (a damaged one is skipped with a
// warning): the series and the snapshot index are cut back to the checkpoint, the log is appended to.
// Throws CheckpointError (none valid, another build or format) or InputError (DIR/case.toml no longer
// the checkpoint's case), and what run_case throws.
RunSummary resume_run(const RunOptions& opt);

// A run also stops early, as for a signal (run/stop_signal.hpp), when a file DIR/stop appears (looked
// for every 100 steps; the run removes it): for batch systems that give no signal.

// The thread count a run with `requested` threads uses (0 = default).
int resolve_threads(int requested);

}  // namespace wavesph
