// The series a run writes at every output time (DESIGN.md §6; the run directory's series/), each one a
// probe: a class that names its file and columns and fills its row from the state after a step. The run
// (run/run_observer.hpp) samples every probe of the list at each output time and keeps the files' lengths
// in its checkpoints; a new output is one class here and one line in make_probes.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "core/clock.hpp"
#include "core/stepper.hpp"
#include "io/case_file.hpp"
#include "io/csv_series.hpp"
#include "io/geometry.hpp"
#include "physics/diagnostics.hpp"

namespace wavesph {

// What a probe reads at an output time: the clock and the state after the step, and the invariant
// monitor's diagnostics of that state.
struct ProbeInput {
  const Clock& clock;
  const Stepper& stepper;
  const Diagnostics& diagnostics;
};

class Probe {
 public:
  virtual ~Probe() = default;
  // Writes its rows for the state of `in`.
  virtual void sample(const ProbeInput& in) = 0;
  // The series files it writes (their lengths go into checkpoints).
  virtual std::vector<CsvSeries*> files() = 0;
  // What a resumed run needs of it beyond its files (for a checkpoint, as Stepper::visit_state).
  virtual void visit_state(StateVisitor&) {}
};

// The probes of the case and its scene, writing into DIR/series (and DIR/snapshots): the diagnostics
// always; the free-surface gauges, the pressure probes, the wavemaker, the caisson's force and pressure and
// its control-volume variants where the case has them. `resume`: the files exist and are continued.
std::vector<std::unique_ptr<Probe>> make_probes(const Case& c, const Scene& scene, const Stepper& stepper,
                                                const std::filesystem::path& dir, bool resume);

}  // namespace wavesph
