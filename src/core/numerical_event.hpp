// Something the numerics did that a user must hear of: seen by the invariant monitor after a step
// (physics/invariant_monitor.hpp) or by the solver's own checks during one (a particle out of the domain or
// through a wall). A fatal event stops the run (NumericalFailure, status 3); every event is one line in the
// log and one row of DIR/series/events.csv.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace wavesph {

struct NumericalEvent {
  std::string name = {};  // non_finite, density, speed, kinetic_energy, time_step, fluid_lost, escaped,
                          // through_wall
  bool fatal = true;
  double t = 0;  // [s]
  std::uint64_t step = 0;
  std::int64_t particle = -1;                                  // the particle's id, −1 for none
  double x = std::numeric_limits<double>::quiet_NaN(), z = x;  // where it is [m]
  double value = x, limit = x;  // what was measured and the bound it crossed (units of the event)
  std::string message = {};     // one line: what, which particle, where, when, the likely cause, the knob
};

}  // namespace wavesph
