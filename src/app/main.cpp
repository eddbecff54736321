// The `wavesph` command line: parses, calls the library, maps failures to one line and an exit status.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>

#include "analysis/run_analysis.hpp"
#include "app/demo_case.hpp"
#include "calibration/calibrate.hpp"
#include "core/error.hpp"
#include "core/openmp_wait.hpp"
#include "io/build_id.hpp"
#include "io/case_file.hpp"
#include "io/formulas_report.hpp"
#include "io/geometry.hpp"
#include "io/plots.hpp"
#include "io/run_report.hpp"
#include "io/sweep_report.hpp"
#include "run/check_report.hpp"
#include "run/run.hpp"

namespace wavesph {
namespace {

Case read_case_arg(const std::string& path, const std::vector<std::string>& sets) {
  if (path.empty()) return parse_case(kDemoCase, "<built-in demo: cases/dam_break.toml>", sets);
  return load_case(path, sets);
}

// The last line of a run or a resumed run, and its exit status.
int finished(const RunSummary& sum, const std::string& dir) {
  if (sum.stop_signal || sum.stop_file) {
    const std::string by = sum.stop_signal ? fmt::format("signal {}", sum.stop_signal) : dir + "/stop";
    std::fprintf(stderr,
                 "wavesph: stopped by %s at t = %.6g s after a checkpoint; `wavesph resume %s` "
                 "continues\n",
                 by.c_str(), sum.clock.t, dir.c_str());
    return kExitInterrupted;
  }
  fmt::print("results in {}/ (series/diagnostics.csv, snapshots/particles.xdmf, checkpoints/)\n", dir);
  return kExitOk;
}

// The options of `run` and `resume`, checked (the thread count is checked by resolve_threads).
RunOptions run_options(int threads, std::optional<double> end_time, std::optional<std::int64_t> max_steps) {
  if (end_time && !(std::isfinite(*end_time) && *end_time > 0)) {
    throw InputError(fmt::format("--end-time: must be a finite time > 0 [s], not {}", *end_time));
  }
  if (max_steps && *max_steps < 1) {
    throw InputError(fmt::format("--max-steps: must be ≥ 1 (the steps to take), not {}", *max_steps));
  }
  RunOptions opt;
  opt.threads = threads;
  opt.end_time = end_time;
  if (max_steps) opt.max_steps = static_cast<std::uint64_t>(*max_steps);
  return opt;
}

int cmd_run(const std::string& path, std::string out, int threads, std::optional<double> end_time,
            std::optional<std::int64_t> max_steps, const std::vector<std::string>& sets, bool overwrite) {
  RunOptions opt = run_options(threads, end_time, max_steps);
  const Case c = read_case_arg(path, sets);
  opt.out_dir = out.empty() ? "runs/" + c.name : out;
  opt.overwrite = overwrite || path.empty();  // the demo may be re-run
  install_stop_handlers();
  return finished(run_case(c, opt), opt.out_dir);
}

int cmd_resume(const std::string& dir, int threads, std::optional<double> end_time,
               std::optional<std::int64_t> max_steps, bool any_build) {
  RunOptions opt = run_options(threads, end_time, max_steps);
  opt.out_dir = dir;
  opt.any_build = any_build;
  install_stop_handlers();
  return finished(resume_run(opt), dir);
}

// One line: a message's line breaks (a --set value or a file's cell may hold one) shown as "\n".
std::string one_line(std::string m) {
  for (std::size_t at = m.find_first_of("\r\n"); at != std::string::npos; at = m.find_first_of("\r\n", at + 2)) {
    m.replace(at, 1, m[at] == '\n' ? "\\n" : "\\r");
  }
  return m;
}

int cmd_check(const std::string& path, const std::vector<std::string>& sets) {
  fmt::print("{}", check_report(read_case_arg(path, sets), resolve_threads(0)));
  return kExitOk;
}

int cmd_formulas(const std::string& path, const std::vector<std::string>& sets, bool json,
                 double design_height_factor) {
  if (!(design_height_factor > 0)) throw InputError("--design-height-factor: must be > 0");
  const Case c = read_case_arg(path, sets);
  if (!c.wavemaker) throw InputError(fmt::format("{}: the case has no [wavemaker]: no wave to compute", c.file));
  const Scene sc = build_scene(c);
  const FormulasOptions opt{
      .design_height_factor = design_height_factor, .berm_width = sc.berm_width, .rho = sc.sph.rho0};
  fmt::print("{}", json ? formulas_json(*sc.piston, sc.section, opt) : formulas_text(*sc.piston, sc.section, opt));
  return kExitOk;
}

// What analyze found in a run, in one line: the force maxima, else the pressure probes' peaks and the gauges.
std::string run_line(const RunAnalysis& r, double t_from) {
  if (r.has_force) {
    const std::string f2 = r.cv.f2.count ? fmt::format("F2 mean {:.1f} N/m ({} waves)", r.cv.f2.mean, r.cv.f2.count)
                                         : std::string("no second peak (F2) found in any wave");
    return fmt::format("{} waves from t = {:g} s: F1 mean {:.1f} N/m (max {:.1f}), {}", r.cv.f1.count, t_from,
                       r.cv.f1.mean, r.cv.f1.max, f2);
  }
  std::vector<std::string> parts;
  for (const ProbePeak& p : r.pressure_probes)
    parts.push_back(fmt::format("{} max {:.0f} Pa at t = {:.4g} s", p.name, p.max, p.t_max));
  if (r.has_wave) {
    for (const GaugeHeights& g : r.gauges) {
      parts.push_back(g.count ? fmt::format("{} H mean {:.4f} m ({} waves)", g.name, g.mean, g.count)
                              : fmt::format("{} no waves", g.name));
    }
  } else {
    for (const GaugeLevels& l : r.levels) parts.push_back(fmt::format("{} η {:.4f} to {:.4f} m", l.name, l.min, l.max));
  }
  return fmt::format("{}", fmt::join(parts, ", "));
}

int cmd_analyze(const std::vector<std::string>& dirs, const std::string& out, double t_from, bool plots) {
  if (!(t_from >= 0)) throw InputError("--from: must be ≥ 0 [s]");
  if (!out.empty() && dirs.size() < 2) {
    throw InputError("-o/--output: names the sweep report of several run directories (one run's report is DIR/report)");
  }
  std::set<std::string> seen;
  for (const std::string& d : dirs) {
    if (!seen.insert(std::filesystem::weakly_canonical(d).string()).second) {
      throw InputError(fmt::format("{}: given twice", d));
    }
  }
  AnalyzeOptions opt;
  opt.t_from = t_from;
  std::vector<RunAnalysis> runs;
  for (const std::string& d : dirs) runs.push_back(analyze_run(d, opt));  // every run read before any report
  if (runs.size() > 1) check_sweep_runs(runs);                            // before any report is written
  for (const RunAnalysis& r : runs) {
    for (const std::string& w : r.warnings) std::fprintf(stderr, "wavesph: warning: %s\n", one_line(w).c_str());
    write_run_report(r);
    fmt::print("{}: {}; report in {}/report/summary.md\n", r.dir, run_line(r, t_from), r.dir);
  }
  std::string sweep_dir;
  if (runs.size() > 1) {
    sweep_dir = out.empty() ? default_sweep_dir(dirs.front()) : out;
    write_sweep_report(runs, sweep_dir);
    fmt::print("sweep of {} runs: {}/summary.md\n", runs.size(), sweep_dir);
  }
  if (plots) {
    const std::string warning = draw_plots(dirs, sweep_dir);
    if (!warning.empty()) std::fprintf(stderr, "wavesph: warning: %s\n", warning.c_str());
  }
  return kExitOk;
}

// The names `calibrate --measure` takes.
std::vector<std::string> measure_names() {
  std::vector<std::string> names;
  for (const auto& m : kCalibrationMeasures) names.emplace_back(m.first);
  return names;
}

struct CalibrateArgs {
  std::optional<double> t_from, t_end, far_wall;
  std::string measure{calibration_measure_name(CalibrationMeasure::kFirstHarmonic)};  // kCalibrationMeasures
  double tolerance = 0.02;
  int runs = 4;
  bool write = false;
};

int cmd_calibrate(const std::string& path, std::string out, int threads, const std::vector<std::string>& sets,
                  const CalibrateArgs& a) {
  const Case c = load_case(path, sets);
  CalibrateOptions opt;
  opt.out_dir = out.empty() ? "runs/" + c.name + "_calibration" : out;
  opt.threads = threads;
  opt.t_from = a.t_from;
  opt.t_end = a.t_end;
  opt.far_wall_x = a.far_wall;
  for (const auto& [name, measure] : kCalibrationMeasures) {
    if (name == a.measure) opt.measure = measure;  // --measure is checked against these names
  }
  opt.tolerance = a.tolerance;
  opt.max_runs = a.runs;
  install_stop_handlers();
  const Calibration cal = calibrate(c, opt);
  if (cal.stopped) {
    std::fprintf(stderr, "wavesph: calibration stopped during run %zu; nothing written\n", cal.steps.size() + 1);
    return kExitInterrupted;
  }
  fmt::print("{}", calibration_markdown(cal, c));
  fmt::print("table in {}/calibration.md\n", opt.out_dir);
  if (!cal.converged) return kExitFailure;
  if (a.write) {
    const CalibrationStep& last = cal.steps.back();
    write_height_factor(
        path, cal.factor,
        fmt::format("wavesph calibrate: H_I = {:.3f} H at {}, dx = {:g} m{}", last.incident / cal.height, last.gauges,
                    c.sph.dx,
                    cal.measure == CalibrationMeasure::kCrestToTrough
                        ? fmt::format(" (crest to trough: H_I sought {:.3f} H)", cal.target / cal.height)
                        : std::string()));
    fmt::print("wavemaker.height_factor = {:.4f} written into {}\n", cal.factor, path);
  }
  return kExitOk;
}

}  // namespace
}  // namespace wavesph

int main(int argc, char** argv) {
  using namespace wavesph;
  set_openmp_wait_default(argv);
  CLI::App app{"wavesph: SPH numerical wave flume (2-D WCSPH, OpenMP)"};
  app.set_version_flag("--version", build_id());
  app.require_subcommand(1);

  std::string case_path, out_dir;
  int threads = 0;
  std::optional<double> end_time;
  std::optional<std::int64_t> max_steps;  // signed, so that -1 is refused rather than wrapped round
  std::vector<std::string> sets;
  bool overwrite = false;

  CLI::App* run = app.add_subcommand("run", "Run a case (without CASE: the built-in dam-break demonstration)");
  run->add_option("CASE", case_path, "Case file (TOML)")->check(CLI::ExistingFile);
  run->add_option("-o,--output", out_dir, "Run directory (default: runs/<case name>)");
  run->add_option("--threads", threads,
                  "OpenMP threads, at most 4 × the processors (default: OMP_NUM_THREADS or the cores available)");
  run->add_option("--end-time", end_time, "Run to this simulated time [s] instead of time.end");
  run->add_option("--max-steps", max_steps, "Stop after this many steps");
  run->add_option("--set", sets, "Override a case key: section.key=value (repeatable)")->take_all();
  run->add_flag("--overwrite", overwrite, "Replace an earlier run in the run directory");

  CLI::App* check = app.add_subcommand("check", "Validate a case and print what it implies, without running it");
  check->add_option("CASE", case_path, "Case file (TOML)")->required()->check(CLI::ExistingFile);
  check->add_option("--set", sets, "Override a case key: section.key=value (repeatable)")->take_all();

  bool json = false;
  CLI::App* formulas =
      app.add_subcommand("formulas",
                         "Linear wave theory, the piston stroke and (with a [breakwater]) the PROVERBS regime and the "
                         "Goda / Goda–Takahashi forces, without running it");
  formulas->add_option("CASE", case_path, "Case file (TOML) with a [wavemaker]")->required()->check(CLI::ExistingFile);
  formulas->add_option("--set", sets, "Override a case key: section.key=value (repeatable)")->take_all();
  formulas->add_flag("--json", json, "Print one JSON object (keys L, k, kd, celerity, group_velocity, stroke, …)");
  double design_height_factor = 1.0;
  formulas->add_option("--design-height-factor", design_height_factor,
                       "Design wave height H_D = F·H in Goda's and Takahashi's formulas (default 1; 1.8 for the "
                       "random-wave convention)");

  std::string resume_dir;
  CLI::App* resume = app.add_subcommand("resume", "Continue a run from the newest valid checkpoint in DIR/checkpoints");
  resume->add_option("DIR", resume_dir, "Run directory (of `wavesph run`)")->required()->check(CLI::ExistingDirectory);
  resume->add_option("--end-time", end_time, "Run to this simulated time [s] instead of time.end");
  resume->add_option("--threads", threads,
                     "OpenMP threads, at most 4 × the processors (any count: the result is the same bits)");
  resume->add_option("--max-steps", max_steps, "Stop after this many more steps");
  bool any_build = false;
  resume->add_flag("--any-build", any_build,
                   "Accept a checkpoint written by another build (after an upgrade): the run goes on, with a "
                   "warning in the log, but no longer the same bits as an uninterrupted run");

  std::vector<std::string> run_dirs;
  double t_from = 10.0;
  bool no_plots = false;
  CLI::App* analyze = app.add_subcommand(
      "analyze",
      "Per-wave force maxima F1/F2, wave heights, overtopping and pressure-probe peaks of runs into "
      "DIR/report (a run without a caisson: its gauges and probes); several DIRs also give the sweep report");
  analyze->add_option("DIR", run_dirs, "Run directories (of `wavesph run`)")->required();
  analyze->add_option("-o,--output", out_dir, "Sweep report directory (default: sweep_report/ beside the first DIR)");
  analyze->add_option("--from", t_from, "Statistics over the waves starting at t ≥ this time [s]")
      ->capture_default_str();
  analyze->add_flag("--no-plots", no_plots, "Skip the PNG plots (drawn by /usr/bin/python3 or $WAVESPH_PYTHON)");

  CalibrateArgs cal;
  CLI::App* calibrate = app.add_subcommand(
      "calibrate",
      "Wave calibration: run the flume without its structure and scale the paddle (wavemaker.height_factor) "
      "until the incident height at the gauges is the target's");
  calibrate->add_option("CASE", case_path, "Case file (TOML) with a [wavemaker] and gauges where the structure stands")
      ->required()
      ->check(CLI::ExistingFile);
  calibrate->add_option("-o,--output", out_dir, "Directory of the runs (default: runs/<case name>_calibration)");
  calibrate->add_option("--threads", threads, "OpenMP threads of each run");
  calibrate->add_option("--set", sets, "Override a case key: section.key=value (repeatable)")->take_all();
  calibrate->add_option("--from", cal.t_from,
                        "Measure from this time [s] (default: the wave established at the farthest gauge, "
                        "ramp + x/C_g + 2T)");
  calibrate->add_option("--end-time", cal.t_end, "Run to this time [s] (default: --from + 6T)");
  calibrate->add_option("--far-wall", cal.far_wall,
                        "x of the vertical wall that ends the flume without the structure [m] (default: the "
                        "caisson's face)");
  calibrate
      ->add_option("--measure", cal.measure,
                   "What is matched to H: first-harmonic (H_I itself), or crest-to-trough (the height of the steady "
                   "nonlinear wave with H_I's first harmonic: H_I = 2E_1 of the steady wave of height H)")
      ->check(CLI::IsMember(measure_names()))
      ->capture_default_str();
  calibrate->add_option("--tolerance", cal.tolerance, "Accepted |H_I/target − 1|")->capture_default_str();
  calibrate->add_option("--runs", cal.runs, "At most this many runs")->capture_default_str();
  calibrate->add_flag("--write", cal.write, "Write the factor into the case file's [wavemaker] table");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "wavesph: error: %s (see wavesph --help)\n", one_line(e.what()).c_str());
    return kExitBadInput;
  }
  try {
    if (*run) return cmd_run(case_path, out_dir, threads, end_time, max_steps, sets, overwrite);
    if (*resume) return cmd_resume(resume_dir, threads, end_time, max_steps, any_build);
    if (*check) return cmd_check(case_path, sets);
    if (*formulas) return cmd_formulas(case_path, sets, json, design_height_factor);
    if (*analyze) return cmd_analyze(run_dirs, out_dir, t_from, !no_plots);
    if (*calibrate) return cmd_calibrate(case_path, out_dir, threads, sets, cal);
  } catch (const InputError& e) {
    std::fprintf(stderr, "wavesph: error: %s\n", one_line(e.what()).c_str());
    return kExitBadInput;
  } catch (const NumericalFailure& e) {
    std::fprintf(stderr, "\nwavesph: run stopped: %s\n", one_line(e.what()).c_str());
    return kExitNumerical;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wavesph: error: %s\n", one_line(e.what()).c_str());
    return kExitFailure;
  }
  return kExitFailure;
}
