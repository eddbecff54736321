// `wavesph analyze DIR…` (DESIGN.md §4 "Analysis the users do on every run", §6), the analysis: reads a run
// directory's series and does the per-wave force analysis (physics/force_analysis.hpp), the wave heights at
// the gauges and the overtopping per wave. The reports of the analysis: io/run_report.hpp (one run) and
// io/sweep_report.hpp (several runs); the plots: io/plots.hpp.
//
// Reads (DIR = a run directory):
//   DIR/case.toml                  the resolved case, through the case parser: H and T from [wavemaker], the
//                                  depth d from the geometry, the optional [breakwater] keys
//   DIR/series/caisson_force.csv   t, force_cv[, force_wall] [N/m]          (required with a [breakwater])
//   DIR/series/caisson_pressure.csv t, p@<z> … [Pa], one column per face element             (optional)
//   DIR/series/gauges.csv          t, η [m] per gauge                                        (optional)
//   DIR/series/pressure_probes.csv t, P [Pa] per pressure probe                             (optional)
//   DIR/series/diagnostics.csv     its column `overtopping`, cumulative [m²/m]             (optional)
//   DIR/series/caisson_force_variants.csv  t, force_cv of other control volumes         (optional)
// A row whose t repeats the time of an earlier row to the bit starts the rows of a resumed run written again (in a
// series not cut back to the checkpoint): they supersede the rows from that time on. Any other row that is not
// after the one before, or whose t is not a number, is an InputError naming the file and line; a gap in a series
// (more than 5 sampling intervals without a row) is a warning in the report and on stderr.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "physics/breakwater_formulas.hpp"
#include "physics/force_analysis.hpp"
#include "physics/wave_analysis.hpp"

namespace wavesph {

// The filter of the force and pressure series: moving_average (physics/force_analysis.hpp) over kFilterWindow
// samples applied kFilterPasses times (the reference's filter, DESIGN.md §4).
inline constexpr int kFilterWindow = 10, kFilterPasses = 5;

struct AnalyzeOptions {
  double t_from = 10.0;  // statistics over the waves starting at t ≥ t_from [s] (DESIGN.md §4)
  PeakRule rule;
};

struct WaveRow {
  std::size_t index = 0;
  double t_start = 0, t_end = 0;  // [s]
  bool counted = false;           // t_start ≥ t_from: in the statistics
  WavePeaks cv, wall;             // of the filtered control-volume force and wall reaction [N/m] (both in
                                  // the waves cut on the control-volume force)
  double raw_max = 0;             // highest raw control-volume force in the wave [N/m]
  double overtopping = 0;         // volume overtopped during the wave [m²/m]; NaN without the series
};

struct ForceStats {
  PeakStats f1, f2, raw_max;  // [N/m], over the counted waves
};

struct GaugeHeights {
  std::string name;
  double x = 0;                       // [m] (NaN if the case no longer names the gauge)
  std::size_t count = 0;              // zero-up-crossing waves after t_from
  double mean = 0, std = 0, max = 0;  // wave height [m]
  double period = 0;                  // mean zero-up-crossing period [s]
};

// A gauge of a run without a wavemaker (a dam break): the range of its level.
struct GaugeLevels {
  std::string name;
  double x = 0;                       // [m] (NaN if the case no longer names the gauge)
  double min = 0, max = 0, last = 0;  // η = z_s − d [m]: lowest, highest, at the end of the series
};

// A pressure probe's largest pressure (series/pressure_probes.csv).
struct ProbePeak {
  std::string name;
  double x = 0, z = 0;        // [m] (NaN if the case no longer names the probe)
  double max = 0, t_max = 0;  // the largest pressure [Pa] and its time [s]
  double last = 0;            // at the end of the series [Pa]
};

struct PressureProfile {
  std::size_t wave = 0;                   // WaveRow::index
  double t = 0;                           // the pressure sample nearest t_F1 [s]
  std::vector<double> p_filtered, p_raw;  // [Pa], one per element
};

// ---- The formulas and regime block (physics/breakwater_formulas.hpp) -------------------------------------
// The PROVERBS regime and the Goda / Goda–Takahashi forces beside the simulated maxima, for the design
// height H_D = H of regular waves (the target) and H_D = the measured height reaching the structure; none
// without a [breakwater].
struct FormulaComparison {
  std::string regime_target, regime_measured;     // PROVERBS map with the target and with the measured height
  double h_b_star = 0, H_s_star = 0, B_star = 0;  // the map's inputs (with the target height) [-]
  double design_height = 0;                       // H_D used by the formulas [m]
  double goda_F = 0;                              // Goda (1974/2000) horizontal force per metre [N/m]
  double takahashi_F = 0;                         // Goda–Takahashi (1994) [N/m]
  double takahashi_alpha_I = 0;
  // The same with the measured height reaching the structure as H_D (NaN without one).
  double measured_height = std::numeric_limits<double>::quiet_NaN();  // [m]
  double goda_F_measured = std::numeric_limits<double>::quiet_NaN(), takahashi_F_measured = goda_F_measured;
  double takahashi_alpha_I_measured = goda_F_measured;
};
struct RunAnalysis;
std::optional<FormulaComparison> breakwater_formulas(const RunAnalysis& run);
// ----------------------------------------------------------------------------------------------------------

// The force of another set of control volumes (series/caisson_force_variants.csv, one column each), cut into
// the same waves as force_cv: how the statistics depend on l_int, d_int, dy.
struct VariantStats {
  std::string name;  // the column: l<l_int>_d<d_int>_dy<dy> [m]
  ForceStats stats;
};

// What analyze finds in a run: the per-wave analysis of the caisson force where the run has one (a case
// with a [breakwater] must), the waves at the gauges where the case has a wavemaker, the gauges' levels
// where it has none, and the pressure probes' peaks.
struct RunAnalysis {
  std::string dir, name;
  AnalyzeOptions options;
  bool has_wave = false;   // the case has a [wavemaker]: height, period, length are its target wave
  bool has_force = false;  // the run has series/caisson_force.csv: the force's fields (dt … variants) are set
  double height = 0, period = 0, depth = 0, length = 0;  // the target wave: H, T, d, L (linear theory); d
                                                         // the still-water depth in every case
  double height_factor = 1;                              // the paddle made height_factor·H (calibration)
  int wavemaker_order = 1;                               // its generation: first or second order (Madsen)
  double z_swl = 0;                                      // still-water level [m]
  double rho0 = 1000, gravity = 9.81;                    // [kg/m³], [m/s²]
  std::optional<BreakwaterSpec> breakwater;
  std::optional<BreakwaterSection> section;  // as the formulas see it (io/geometry.hpp)
  BermWidth berm_width = BermWidth::kEquivalent;
  double dt = 0;  // median interval of the force series [s]
  std::size_t samples = 0;
  double t_first = 0, t_last = 0;                                       // [s]
  bool has_wall = false;                                                // force_wall present
  std::vector<double> t, cv_raw, cv_filtered, wall_raw, wall_filtered;  // the force series, in time order
  std::vector<WaveRow> waves;
  std::vector<WaveWindow> windows;  // the waves' sample ranges in the force series (one per WaveRow)
  ForceStats cv, wall;
  std::vector<GaugeHeights> gauges;  // with a wavemaker
  std::vector<GaugeLevels> levels;   // without one
  std::vector<ProbePeak> pressure_probes;
  // The gauge nearest the structure: the largest x with waves (in front of caisson_face_x when known).
  std::optional<std::size_t> structure_gauge;
  // The incident and reflected waves (physics/wave_analysis.hpp), separated at the gauges in front of the
  // structure where the depth is within kLevelBed of d (over the bed under them, from the case's walls;
  // in the breakwater cases SL1 on the flume's bed and SL2, 2 cm up the mound's slope and 7 mm above the
  // bed), from the first harmonic over [t_from, the end of the gauge series]. The incident wave travels
  // towards +x (the piston at the left end, DESIGN.md §3). H_I is a first-harmonic height, 2|a_I|: for the
  // steep waves of the shallow cases the crest-to-trough height is somewhat larger. None (and
  // separation_note says why) with:
  // - fewer than two such gauges with finite values over at least half the window, or spacings the
  //   separation refuses, or less than two periods of series after t_from;
  // - no regular wave: the first harmonic carries less than kMinHarmonicShare of η's variance (summed
  //   over the gauges: a gauge at a node has little of either);
  // - K_r > kMaxReflection: a structure reflects at most what reaches it; beyond this margin the fit is
  //   not of an incident and a reflected wave;
  // - an incident height that is not steady: H_I of the window's two halves differ by more than
  //   kSteadyIncident of their mean (0.3–7 % in the CI-sized demo over 2–6.8 s, 7 % in the 40 s case-8
  //   run over 10–23.6 s; a train still ramping up differs by far more). The reflected wave may still be
  //   building up over a short window: K_r is then its mean over the window.
  static constexpr double kLevelBed = 0.05;         // [-] of d
  static constexpr double kMinHarmonicShare = 0.5;  // [-]
  static constexpr double kMaxReflection = 1.2;     // [-]
  static constexpr double kSteadyIncident = 0.15;   // [-]
  std::vector<std::string> separation_gauges;
  std::optional<IncidentReflected> incident;
  std::array<double, 2> incident_halves{};  // H_I over the window's first and second half [m]
  // The steady nonlinear wave (physics/steady_wave.hpp) beside the first-harmonic H_I: the first harmonic's
  // share 2E_1/H of the steady wave of the target height H (what H_I of a correct wave is, over H; for
  // every run with a wavemaker, separated or not), and the crest-to-trough height of the steady wave whose
  // first harmonic is H_I [m] (NaN where the waves are not separated or no steady wave has it).
  double steady_first_harmonic_share = std::numeric_limits<double>::quiet_NaN();
  double incident_steady_height = std::numeric_limits<double>::quiet_NaN();
  std::string separation_note;
  bool has_overtopping = false;
  double overtopping_total = 0;              // at the end of the series [m²/m]
  double overtopping_counted = 0;            // over the counted waves [m²/m]
  std::vector<double> element_z;             // element midpoints [m] (caisson_pressure.csv)
  std::vector<PressureProfile> f1_profiles;  // at t_F1 of each counted wave with an F1, in wave order
  std::optional<std::size_t> largest_f1;     // index into f1_profiles
  std::optional<FormulaComparison> formulas;
  std::vector<VariantStats> variants;
  std::vector<std::string> warnings;  // the monitor's events and what the series lack (gaps), one line each,
                                      // "FILE:LINE: …"

  // The measured height reaching the structure [m], a crest-to-trough height as the formulas take it: when
  // the waves are separated, that of the steady wave whose first harmonic is H_I (incident_steady_height;
  // H_I itself where no steady wave has it), else the zero-crossing height at the structure's gauge (NaN
  // without gauges).
  double structure_height() const;
  // How structure_height() was measured: "incident_steady" (the steady wave's height of H_I), "incident"
  // (H_I itself), "gauge" or "none".
  std::string structure_height_method() const;
};

// Reads and analyses one run directory. InputError (one line) for a missing directory or file, an unusable
// series, a force series without a wavemaker (its waves are cut at the wave period), no wave with an F1
// after t_from, or nothing to analyse (no force, gauge or pressure probe series).
RunAnalysis analyze_run(const std::string& dir, const AnalyzeOptions& opt);

}  // namespace wavesph
