// `wavesph calibrate CASE`: the wave calibration that laboratories do before a test. The flume runs without
// the structure (io/case_file.hpp: flume_without_structure), the incident wave's height H_I is measured at
// the gauges where the structure will stand (analysis/run_analysis.hpp: the first harmonic separated from the
// reflection, as `analyze` reports it), and the paddle's height factor f (wavemaker.height_factor: the paddle
// makes f·H) is scaled until H_I is within the tolerance of the target H: by H/H_I after the first run, then
// along the secant through the last two runs (the height grows about as the stroke, somewhat faster), which
// converges in two or three runs.
//
// It makes the study usable at any resolution: the loss along the flume (notes/flume_decay.md) is made up
// at the paddle. It does not make the loss go away: the wave's shape near the structure (its harmonics) is
// that of a wave that was higher, and every report says the factor was used.
#pragma once

#include <array>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/case_file.hpp"

namespace wavesph {

// What the calibration matches to the target height H: the incident first harmonic H_I itself, or the
// crest-to-trough height of the steady nonlinear wave with H_I's first harmonic (physics/steady_wave.hpp) —
// a laboratory's measure, which for a steep wave asks for H_I = 2E_1 of the steady wave of height H
// (0.93 H for case 8's wave) rather than H.
enum class CalibrationMeasure { kFirstHarmonic, kCrestToTrough };
// Their names on the command line (`calibrate --measure NAME`).
inline constexpr std::array<std::pair<std::string_view, CalibrationMeasure>, 2> kCalibrationMeasures{{
    {"first-harmonic", CalibrationMeasure::kFirstHarmonic},
    {"crest-to-trough", CalibrationMeasure::kCrestToTrough},
}};
std::string_view calibration_measure_name(CalibrationMeasure m);

struct CalibrateOptions {
  std::string out_dir;               // one run per step in DIR/step_N, the table in DIR/calibration.md
  int threads = 0;                   // 0 = OpenMP's default
  std::optional<double> t_from;      // the analysis window [t_from, end]; default: the wave established at the
  std::optional<double> t_end;       // gauges (ramp + x/C_g + 2T) and six periods after it [s]
  std::optional<double> far_wall_x;  // the calibration flume's far wall (default: the caisson's face) [m]
  CalibrationMeasure measure = CalibrationMeasure::kFirstHarmonic;
  double tolerance = 0.02;  // |H_I/target − 1| accepted [-]
  int max_runs = 4;
  std::FILE* console = stderr;  // the runs' progress and the steps; nullptr = silent
};

struct CalibrationStep {
  double factor = 1;        // wavemaker.height_factor of the run [-]
  double incident = 0;      // H_I at the gauges [m]
  double reflection = 0;    // K_r [-]
  std::string gauges;       // where H_I was measured
  double wall_seconds = 0;  // the run's wall time [s]
  std::string dir;
};

struct Calibration {
  double height = 0;  // the target H [m]
  CalibrationMeasure measure = CalibrationMeasure::kFirstHarmonic;
  double target = 0;  // the H_I sought: H, or 2E_1 of the steady wave of height H [m]
  double t_from = 0, t_end = 0;
  std::vector<CalibrationStep> steps;
  double factor = 1;       // the last step's factor when converged, else the next one to try [-]
  bool converged = false;  // the last step's H_I is within the tolerance
  bool stopped = false;    // a signal or DIR/stop ended a run: the steps before it only
};

// The first harmonic H_I that the calibration seeks for the target height H of `c`'s wavemaker [m].
// Throws InputError where no steady wave has that height (beyond the breaking limit).
double calibration_target(const Case& c, CalibrationMeasure measure);

// Runs the calibration of `c` (a case with a wavemaker and gauges in front of the structure); a run stopped
// by a signal ends it (Calibration::stopped, the table not written). Throws
// InputError (no wavemaker; no incident wave separated at the gauges: the reason the analysis gives) and
// what run_case throws.
Calibration calibrate(const Case& c, const CalibrateOptions& opt);

// The steps as a Markdown table, with the factor and how to use it.
std::string calibration_markdown(const Calibration& cal, const Case& c);

// Sets height_factor in the [wavemaker] table of the case file `path` (the file itself, not its base):
// replaces the line that sets it, or adds one under the table's header, or adds the table; the comment
// follows it on its line.
void write_height_factor(const std::string& path, double factor, const std::string& comment);

}  // namespace wavesph
