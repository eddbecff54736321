#include "core/stepper.hpp"

namespace wavesph {

void run_time_loop(Stepper& stepper, Clock& clock, double t_end, StepObserver& observer) {
  const double tol = end_time_tolerance(t_end);
  while (t_end - clock.t > tol) {
    if (clock.dt_next > 0 && t_end - clock.t <= clock.dt_next) observer.before_last_step(clock);
    stepper.step(clock, t_end - clock.t);
    PhaseTimer output(stepper.times.output);
    observer.after_step(clock);
    if (observer.stop_requested()) break;
  }
}

}  // namespace wavesph
