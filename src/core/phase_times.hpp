// Where a run's wall-clock time goes, phase by phase (the throughput harness prints it per step; the
// timers cost two clock reads a phase, a few per step).
#pragma once

#include <chrono>
#include <cstdint>

namespace wavesph {

// Seconds spent in each phase [s].
struct PhaseTimes {
  double sort = 0;          // cell keys, radix sort, permutation of the fields
  double lists = 0;         // neighbour lists cut from the cells
  double filter = 0;        // Shepard filter
  double pre_passes = 0;    // before the pair loop: pressure update, kernel correction, density diffusion's gradient
  double pairs = 0;         // the pair loop of the force evaluations
  double integration = 0;   // integrator, wavemaker, checks of the new state
  double output = 0;        // after each step: series, snapshots, checkpoints, progress
  std::uint64_t sorts = 0;  // the sorts, each with its build of the neighbour lists

  // The phases timed inside a step's own passes; the rest of a step is `integration`.
  double passes() const { return sort + lists + filter + pre_passes + pairs; }
  double total() const { return passes() + integration + output; }
};

// Adds the seconds between its construction and stop() (or its destruction) to `acc`.
class PhaseTimer {
 public:
  explicit PhaseTimer(double& acc) : acc_(&acc), t0_(std::chrono::steady_clock::now()) {}
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;
  ~PhaseTimer() { stop(); }
  void stop() {
    if (!acc_) return;
    *acc_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    acc_ = nullptr;
  }

 private:
  double* acc_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace wavesph
