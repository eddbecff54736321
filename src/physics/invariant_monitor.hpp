// The invariant monitor: after every step, one pass over the particles checks what a stable run keeps
// and reports at once, with the particle, the place, the time, the likely cause and the knob to turn,
// what it does not (core/numerical_event.hpp):
//   non_finite      a position, velocity or density that is not a number (fatal)
//   density         fluid density outside (1 ± density_band)·ρ0: a warning for the first particle out and
//                   whenever their count doubles; fatal when more than density_fraction of the fluid is out,
//                   or at a density ≤ 0 (a negative volume m/ρ)
//   speed           a fluid particle faster than max_mach·c0: the weak compressibility no longer holds (fatal)
//   kinetic_energy  more kinetic energy than energy_factor × what the scene can give it: the potential energy
//                   above the bed at the start plus, with a wavemaker, a bound of the paddle's work (fatal)
//   time_step       the step the forces propose below dt_floor·CFL·h/c0 (fatal)
//   fluid_lost      more than lost_fraction of the fluid gone over the top of the box: a warning, again at
//                   every doubling
// Particles out of the domain or through a wall are the solver's own checks (escaped, through_wall).
// The pass is the scene's diagnostics (physics/diagnostics.hpp): the same bits for any thread count, and
// the diagnostics series writes what the monitor read.
#pragma once

#include <cstddef>
#include <vector>

#include "core/clock.hpp"
#include "core/numerical_event.hpp"
#include "core/particles.hpp"
#include "core/stepper.hpp"
#include "physics/diagnostics.hpp"

namespace wavesph {

// The case's [monitor] table (case_file.cpp): the bounds, each dimensionless.
struct MonitorLimits {
  double density_band = 0.1;       // |ρ/ρ0 − 1| beyond this is reported [-]
  double density_fraction = 0.01;  // the run stops when more of the fluid than this is outside the band [-]
  double max_mach = 1.0;           // a fluid speed above this × c0 stops the run [-]
  double energy_factor = 2.0;      // kinetic energy above this × the energy available stops the run [-]
  double dt_floor = 1e-3;          // a proposed step below this × CFL·h/c0 stops the run [-]
  double lost_fraction = 1e-3;     // fluid lost over the top beyond this fraction is reported [-]
};

// The scales the bounds are relative to.
struct MonitorScale {
  double rho0 = 1000;       // [kg/m³]
  double c0 = 0;            // [m/s]
  double dt_rest = 0;       // CFL·h/c0 [s]
  double gravity = 9.81;    // |g| [m/s²]
  double z_bed = 0;         // the lowest wall point [m]
  double paddle_power = 0;  // a bound of the wavemaker's power per metre of width [W/m]; 0 without one
};

class InvariantMonitor {
 public:
  // `initial`: the particles at t = 0, whose energy above the bed is what the scene can give.
  InvariantMonitor(const MonitorLimits& limits, const MonitorScale& scale, const Particles& initial);

  // Checks the state after the step that ended at `clock`. Throws NumericalFailure for a fatal event;
  // returns the warnings.
  std::vector<NumericalEvent> check(const Particles& s, const Clock& clock);
  // The diagnostics of the state last checked (or of `initial`).
  const Diagnostics& diagnostics() const { return last_; }

  // The reference energy and the warnings' counters, for checkpoints.
  void visit_state(StateVisitor& v);

 private:
  Diagnostics scan(const Particles& s) const;

  MonitorLimits limits_;
  MonitorScale scale_;
  Diagnostics last_;
  double n_fluid0_ = 0;          // fluid particles at t = 0
  double energy0_ = 0;           // their kinetic energy and potential energy above the bed at t = 0 [J/m]
  double density_reported_ = 0;  // particles out of the band at the last density warning
  double lost_reported_ = 0;     // particles lost at the last fluid_lost warning
};

}  // namespace wavesph
