#include "core/stepper.hpp"

#include <algorithm>

namespace wavesph {

void run_time_loop(Stepper& stepper, Clock& clock, double t_end, StepObserver& observer) {
  // Times closer to t_end than this are taken as t_end (double rounding of a sum of ~10^6 steps).
  const double tol = 1e-12 * std::max(1.0, t_end);
  while (t_end - clock.t > tol) {
    stepper.step(clock, t_end - clock.t);
    PhaseTimer output(stepper.times.output);
    observer.after_step(clock);
    if (observer.stop_requested()) break;
  }
}

}  // namespace wavesph
