// What the time loop drives: one step of some scheme on some particles.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/clock.hpp"
#include "core/particles.hpp"
#include "core/phase_times.hpp"

namespace wavesph {
class Piston;
}

namespace wavesph {

// Reads or writes named state values for a checkpoint. One `visit_state(v)` list serves both directions:
// a writing visitor reads each value, a restoring one assigns it (the pattern of the particle field list).
class StateVisitor {
 public:
  virtual ~StateVisitor() = default;
  virtual void value(std::string_view name, double& v) = 0;
  virtual void value(std::string_view name, std::uint64_t& v) = 0;
  virtual void value(std::string_view name, bool& v) = 0;
  virtual void values(std::string_view name, std::vector<double>& v) = 0;
};

class Stepper {
 public:
  virtual ~Stepper() = default;
  // Advances the particles by one step of at most dt_max and updates the clock. Throws
  // NumericalFailure when the state goes bad (NaN, a particle through a wall).
  virtual void step(Clock& clock, double dt_max) = 0;
  // One force evaluation of the current state without advancing it: the rates of every particle (the
  // slow twin's test and diagnostics). Returns the time step it proposes [s]; throws as step() does.
  virtual double evaluate_rates() = 0;
  virtual Particles& particles() = 0;
  virtual const Particles& particles() const = 0;
  // The compiled policies, e.g. "quadratic / laminar_sps / predictor_corrector".
  virtual std::string describe() const = 0;
  // Free-surface level z_s at abscissa x (DESIGN.md §3, physics/free_surface.hpp); NaN where dry.
  virtual double surface_level(double x) const = 0;
  // Pressure at the point (x, z) as a transducer there reads it (physics/point_pressure.hpp); 0 where dry [Pa].
  virtual double pressure_at(double x, double z) const = 0;
  // The wavemaker, if the scene has one.
  virtual const Piston* piston() const { return nullptr; }
  // Solver state beyond the particles and the clock (the wavemaker's), for checkpoints.
  virtual void visit_state(StateVisitor&) {}

  // The wall-clock time of this stepper's steps so far, by phase (step() and run_time_loop add to it).
  PhaseTimes times;
};

// Hooks the loop calls after every step; the I/O side implements them.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void after_step(const Clock& clock) = 0;
  // Before the step that ends the run at t_end, shortened to land on it (run_time_loop).
  virtual void before_last_step(const Clock&) {}
  virtual bool stop_requested() { return false; }
};

// Steps until clock.t reaches t_end (the last step is shortened to land on it) or the observer asks
// to stop. The observer hears of the last step before it is taken, when the time step of the step before
// (clock.dt_next) says that it is the last.
void run_time_loop(Stepper& stepper, Clock& clock, double t_end, StepObserver& observer);

// Times closer to t_end than this are taken as t_end (double rounding of a sum of ~10^6 steps) [s].
inline double end_time_tolerance(double t_end) { return 1e-12 * (t_end > 1.0 ? t_end : 1.0); }

}  // namespace wavesph
