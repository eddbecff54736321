// The time-integration clock: everything about "where the run is" besides the particles.
#pragma once

#include <cstdint>

namespace wavesph {

struct Clock {
  double t = 0;                    // simulated time, kept in double precision [s]
  std::uint64_t step = 0;          // steps taken [-]
  double dt = 0;                   // last step taken [s]
  double dt_next = 0;              // step proposed for the next step (0 = none yet) [s]
  std::uint64_t n_lost = 0;        // fluid particles removed after leaving through the top [-]
  std::uint64_t n_overtopped = 0;  // fluid particles removed in the lee of a structure [-]
  double overtopped_volume = 0;    // their volume, Σ m/ρ [m³ per metre of width = m²]

  // Every member, for checkpoints (v: a StateVisitor of core/stepper.hpp).
  template <class V>
  void visit_state(V& v) {
    v.value("clock/t", t);
    v.value("clock/step", step);
    v.value("clock/dt", dt);
    v.value("clock/dt_next", dt_next);
    v.value("clock/n_lost", n_lost);
    v.value("clock/n_overtopped", n_overtopped);
    v.value("clock/overtopped_volume", overtopped_volume);
  }
};

}  // namespace wavesph
