// Error types. Every failure reaches the user as one line; the exit status tells its class.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

#include "core/numerical_event.hpp"

namespace wavesph {

// A bad case file or command line: refused before any work.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The numerics failed (NaN, a particle through a wall): the run stops instead of running on. `event` says
// what, where and when (core/numerical_event.hpp).
struct NumericalFailure : std::runtime_error {
  explicit NumericalFailure(NumericalEvent e) : std::runtime_error(e.message), event(std::move(e)) {}
  NumericalEvent event;
};

// Writing results failed (disk full, permissions).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum ExitStatus : int {
  kExitOk = 0,
  kExitFailure = 1,      // anything else (I/O, internal)
  kExitBadInput = 2,     // case file or command line
  kExitNumerical = 3,    // NaN, escape through a wall
  kExitInterrupted = 4,  // stopped by SIGINT/SIGTERM or DIR/stop after a checkpoint: `wavesph resume` continues
};

}  // namespace wavesph
