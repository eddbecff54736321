// What the time loop of a run does after every step (run/run.cpp drives it): the invariant monitor's
// check, the probes' rows and the snapshots at their output times, checkpoints at their simulated and
// wall-clock intervals, progress; and a resumed run's outputs cut back to its checkpoint.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/stepper.hpp"
#include "io/case_file.hpp"
#include "io/csv_series.hpp"
#include "io/geometry.hpp"
#include "io/hdf5_snapshot.hpp"
#include "physics/invariant_monitor.hpp"
#include "run/probes.hpp"
#include "run/progress.hpp"
#include "run/run_log.hpp"

namespace wavesph {

// Samples due at t: the first step at or after k·interval writes sample k.
struct Schedule {
  double interval = 0;  // 0 = never
  std::uint64_t next = 0;
  bool due(double t) const { return interval > 0 && t >= next * interval * (1.0 - 1e-12); }
  void advance(double t) {
    while (due(t)) ++next;
  }
};

class RunObserver final : public StepObserver {
 public:
  // `resume`: the series files exist and are continued (after restore_outputs).
  RunObserver(const Case& c, const Scene& scene, Stepper& stepper, const std::filesystem::path& dir, RunLog& log,
              std::FILE* console, double t_end, std::optional<std::uint64_t> max_steps, bool resume);

  void after_step(const Clock& clock) override;
  // The checkpoint of the run's end: written before the last step, which is shortened to land on t_end, so
  // that a run resumed to a later end goes on from it as an uninterrupted longer run does (its step not
  // shortened) and gives the same bits.
  void before_last_step(const Clock& clock) override { checkpoint(clock); }
  bool stop_requested() override;
  bool stopped_by_file() const { return stop_file_; }

  // The loop starts (or resumes) at clock.
  void start(const Clock& clock, std::string checkpoint = {});
  // Everything a resumed run needs of the outputs: their schedules and counters, the snapshot index, the
  // probes' state, the length of every series file.
  void visit_state(StateVisitor& v);
  // After visit_state restored the counters: the series cut back to their length at the checkpoint (no
  // row twice, none missing), the snapshot index to its snapshots, later snapshot files removed.
  void restore_outputs();
  // Writes a checkpoint of the state after the step just taken (unless one is there already); the monitor
  // has checked that state (after_step), so a checkpoint is never of a state that is not physical.
  void checkpoint(const Clock& clock);
  // After the loop: a checkpoint of the state it stopped at, unless that state is the end t_end and the
  // checkpoint before its last step is there (before_last_step).
  void final_checkpoint(const Clock& clock);
  const std::string& last_checkpoint() const { return last_checkpoint_; }
  // Writes the samples due at clock.t (all of them when `final`).
  void output(const Clock& clock, bool final);
  void write_snapshot_now(const Clock& clock, const std::string& name);
  void finish() { progress_.finish(); }
  // An event of the monitor or the solver: a line in the log (on the console too) and a row of events.csv.
  void record(const NumericalEvent& e);

 private:
  static std::string snapshot_name(std::uint64_t i);

  // clock.t is the end of the run (its last step landed on t_end).
  bool at_end(const Clock& clock) const;

  const Case& c_;
  double t_end_;           // [s]
  std::string case_text_;  // the resolved case, stored in checkpoints
  Stepper& stepper_;
  std::filesystem::path dir_;
  RunLog& log_;
  CsvSeries events_;  // the monitor's and the solver's events
  InvariantMonitor monitor_;
  std::vector<std::unique_ptr<Probe>> probes_;  // sampled at every output time
  XdmfIndex xdmf_;
  Progress progress_;
  Progress log_progress_;  // a plain line into the log every 10 s
  std::optional<std::uint64_t> max_steps_;
  Schedule series_, snapshots_, checkpoints_;
  std::uint64_t first_step_ = 0, last_step_ = 0;
  std::uint64_t last_series_step_ = ~0ull, last_snapshot_step_ = ~0ull;
  std::uint64_t snapshot_count_ = 0;
  std::vector<double> snapshot_time_, snapshot_particles_;  // of the snapshots in the index [s], [-]
  std::vector<CsvSeries*> series_files_;                    // every series written
  std::vector<std::uint64_t> series_bytes_;                 // their lengths at the last checkpoint [B]
  std::uint64_t last_checkpoint_step_ = 0;
  std::chrono::steady_clock::time_point last_checkpoint_wall_;
  bool stop_file_ = false;
  std::string last_checkpoint_;
};

}  // namespace wavesph
