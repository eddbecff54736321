#include "calibration/calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "analysis/run_analysis.hpp"
#include "core/error.hpp"
#include "io/report_text.hpp"
#include "physics/linear_waves.hpp"
#include "physics/steady_wave.hpp"
#include "run/run.hpp"

namespace wavesph {

namespace {

// The window of the measurement: from the fully developed wave at the farthest gauge (the ramp, the group's
// travel and two periods more) over six periods.
void default_window(const Case& c, const CalibrateOptions& opt, Calibration& cal) {
  const WavemakerSpec& w = *c.wavemaker;
  const LinearWave wave = linear_wave(w.height, w.period, c.depth(), c.gravity);
  double x_far = w.x0;
  for (const GaugeSpec& g : c.gauges) x_far = std::max(x_far, g.x);
  cal.t_from = opt.t_from.value_or(w.ramp + (x_far - w.x0) / wave.group_velocity + 2.0 * w.period);
  cal.t_end = opt.t_end.value_or(cal.t_from + 6.0 * w.period);
  if (!(cal.t_from >= 0 && cal.t_end >= cal.t_from + 2.0 * w.period)) {
    throw InputError(
        fmt::format("calibrate: the window {:g}–{:g} s must start at t ≥ 0 and hold at least two "
                    "periods ({:g} s)",
                    cal.t_from, cal.t_end, w.period));
  }
}

// A table header line ([name] or [[name]], spaces and a comment allowed) and its name.
bool header(const std::string& line, std::string* name) {
  const std::size_t a = line.find_first_not_of(" \t");
  if (a == std::string::npos || line[a] != '[') return false;
  const bool array = line.compare(a, 2, "[[") == 0;
  const std::size_t b = line.find(array ? "]]" : "]", a);
  if (b == std::string::npos) return false;
  const std::size_t open = a + (array ? 2 : 1);
  std::string n = line.substr(open, b - open);
  n.erase(0, n.find_first_not_of(" \t"));
  n.erase(n.find_last_not_of(" \t") + 1);
  *name = array ? "[" + n + "]" : n;  // an array of tables is never [wavemaker]
  return true;
}

bool sets_key(const std::string& line, const std::string& key) {
  const std::size_t a = line.find_first_not_of(" \t");
  if (a == std::string::npos || line.compare(a, key.size(), key) != 0) return false;
  const std::size_t b = line.find_first_not_of(" \t", a + key.size());
  return b != std::string::npos && line[b] == '=';
}

// The next factor: f·H/H_I after the first run, then the secant through the last two runs (the height
// grows somewhat faster than the stroke: 0.61 H at f = 1 and 1.08 H at f = 1.65 at dx = 25 mm).
double next_factor(const std::vector<CalibrationStep>& steps, double target) {
  const CalibrationStep& b = steps.back();
  if (steps.size() >= 2) {
    const CalibrationStep& a = steps[steps.size() - 2];
    const double slope = (b.incident - a.incident) / (b.factor - a.factor);
    if (slope > 0) return b.factor + (target - b.incident) / slope;
  }
  return b.factor * target / b.incident;
}

}  // namespace

std::string_view calibration_measure_name(CalibrationMeasure m) {
  for (const auto& [name, measure] : kCalibrationMeasures) {
    if (measure == m) return name;
  }
  return "?";
}

double calibration_target(const Case& c, CalibrationMeasure measure) {
  if (!c.wavemaker) throw InputError(fmt::format("{}: the case has no [wavemaker]: no wave to calibrate", c.file));
  const WavemakerSpec& w = *c.wavemaker;
  if (measure == CalibrationMeasure::kFirstHarmonic) return w.height;
  const std::optional<SteadyWave> sw = steady_wave(w.height, w.period, c.depth(), c.gravity);
  if (!sw) {
    throw InputError(
        fmt::format("{}: no steady wave of height {:g} m and period {:g} s converges in this depth (at or "
                    "beyond the breaking limit): no crest-to-trough target",
                    c.file, w.height, w.period));
  }
  return sw->first_harmonic_share() * w.height;
}

Calibration calibrate(const Case& c, const CalibrateOptions& opt) {
  const double target = calibration_target(c, opt.measure);  // refuses a case without a wavemaker
  if (c.gauges.size() < 2) {
    throw InputError(
        fmt::format("{}: calibration needs at least two gauges where the structure stands (SL1, SL2 "
                    "in the breakwater cases), to separate the incident wave from the reflected",
                    c.file));
  }
  if (!(opt.tolerance > 0 && opt.tolerance < 0.5)) throw InputError("calibrate: the tolerance must be in (0, 0.5)");
  if (opt.max_runs < 1) throw InputError("calibrate: at least one run");
  const Case flume = flume_without_structure(c, opt.far_wall_x);
  Calibration cal;
  cal.height = c.wavemaker->height;
  cal.measure = opt.measure;
  cal.target = target;
  default_window(flume, opt, cal);
  const std::string flume_toml = resolved_toml(flume);
  double f = c.wavemaker->height_factor;
  make_dir(opt.out_dir);
  const auto write_table = [&] {
    write_text(std::filesystem::path(opt.out_dir) / "calibration.md", calibration_markdown(cal, c));
  };
  for (int n = 1; n <= opt.max_runs; ++n) {
    const Case step_case = parse_case(
        flume_toml, flume.file, {fmt::format("wavemaker.height_factor={:.17g}", f), "output.snapshot_interval=0"});
    RunOptions ro;
    ro.out_dir = (std::filesystem::path(opt.out_dir) / fmt::format("step_{}", n)).string();
    ro.threads = opt.threads;
    ro.end_time = cal.t_end;
    ro.overwrite = true;
    ro.console = opt.console;
    const RunSummary sum = run_case(step_case, ro);
    if (sum.stop_signal || sum.stop_file) {
      cal.stopped = true;
      return cal;
    }
    AnalyzeOptions ao;
    ao.t_from = cal.t_from;
    const RunAnalysis r = analyze_run(ro.out_dir, ao);
    if (!r.incident) {
      throw InputError(fmt::format("{}: no incident wave measured at the gauges over {:g}–{:g} s: {}", ro.out_dir,
                                   cal.t_from, cal.t_end, r.separation_note));
    }
    CalibrationStep s;
    s.factor = f;
    s.incident = r.incident->incident;
    s.reflection = r.incident->coefficient;
    s.gauges = fmt::format("{}", fmt::join(r.separation_gauges, ", "));
    s.wall_seconds = sum.wall_seconds;
    s.dir = ro.out_dir;
    cal.steps.push_back(s);
    const double ratio = s.incident / cal.target;
    if (opt.console) {
      std::fprintf(
          opt.console,
          "calibrate: run %d, height factor %.4f: H_I = %.4f m = %.3f H = %.3f × the target at %s (K_r %.2f)\n", n, f,
          s.incident, s.incident / cal.height, ratio, s.gauges.c_str(), s.reflection);
    }
    if (std::abs(ratio - 1.0) <= opt.tolerance) {
      cal.converged = true;
      cal.factor = f;
      break;
    }
    f = next_factor(cal.steps, cal.target);
    cal.factor = f;
    if (f < kMinHeightFactor || f > kMaxHeightFactor) {
      write_table();
      throw InputError(
          fmt::format("calibrate: the paddle would need {:.3g} × H, beyond the factor's range [{:g}, {:g}]: "
                      "the flume loses or gains too much of the wave (see {}/calibration.md)",
                      f, kMinHeightFactor, kMaxHeightFactor, opt.out_dir));
    }
  }
  write_table();
  return cal;
}

std::string calibration_markdown(const Calibration& cal, const Case& c) {
  std::string s = fmt::format("# Wave calibration of {}\n\n", c.name);
  s += fmt::format(
      "The flume without its structure (a vertical wall where the structure stands); the incident height H_I "
      "from the first harmonic at the gauges, separated from the reflected wave, over {:g}–{:g} s; target H = "
      "{:g} m, {}.\n\n",
      cal.t_from, cal.t_end, cal.height,
      cal.measure == CalibrationMeasure::kFirstHarmonic
          ? fmt::format("matched by H_I itself (`--measure {}`)", calibration_measure_name(cal.measure))
          : fmt::format("matched from crest to trough (`--measure {}`): H_I sought = {:.4f} m, the first "
                        "harmonic of the steady wave of height H ({:.4f} H; physics/steady_wave.hpp)",
                        calibration_measure_name(cal.measure), cal.target, cal.target / cal.height));
  s += "| run | height factor | H_I [m] | H_I / H | H_I / target | K_r | gauges | wall time [s] |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < cal.steps.size(); ++i) {
    const CalibrationStep& st = cal.steps[i];
    s += fmt::format("| {} | {:.4f} | {:.4f} | {:.3f} | {:.3f} | {:.2f} | {} | {:.0f} |\n", i + 1, st.factor,
                     st.incident, st.incident / cal.height, st.incident / cal.target, st.reflection, st.gauges,
                     st.wall_seconds);
  }
  s += cal.converged
           ? fmt::format(
                 "\nConverged: `wavemaker.height_factor = {:.4f}` (`--set wavemaker.height_factor={:.4f}`, or "
                 "`wavesph calibrate --write` puts it into the case file).\n",
                 cal.factor, cal.factor)
           : fmt::format("\nNot converged within {} runs; the next factor to try is {:.4f}.\n", cal.steps.size(),
                         cal.factor);
  return s;
}

void write_height_factor(const std::string& path, double factor, const std::string& comment) {
  const std::string original = read_text(path);
  std::vector<std::string> lines;
  {
    std::istringstream in(original);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  const std::string line = fmt::format("height_factor = {:.4f}  # {}", factor, comment);
  std::size_t table = lines.size();
  std::string name;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (header(lines[i], &name) && name == "wavemaker") {
      table = i;
      break;
    }
  }
  if (table == lines.size()) {
    lines.push_back("");
    lines.push_back("[wavemaker]");
    lines.push_back(line);
  } else {
    std::size_t i = table + 1;
    for (; i < lines.size() && !header(lines[i], &name); ++i) {
      if (sets_key(lines[i], "height_factor")) break;
    }
    if (i < lines.size() && sets_key(lines[i], "height_factor")) {
      lines[i] = line;
    } else {
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(table) + 1, line);
    }
  }
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  write_text(path, text);
  // Read back: the case must parse and hold the factor, or the file is restored.
  try {
    const Case back = load_case(path);
    if (!back.wavemaker || std::abs(back.wavemaker->height_factor - factor) > 5e-5) {
      throw InputError("the factor does not read back");
    }
  } catch (const std::exception& e) {
    write_text(path, original);
    throw InputError(
        fmt::format("{}: could not write height_factor into its [wavemaker] table ({}); the file is "
                    "unchanged: set wavemaker.height_factor = {:.4f} by hand",
                    path, e.what(), factor));
  }
}

}  // namespace wavesph
