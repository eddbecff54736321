#include "io/analyze_report.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.hpp"
#include "io/analyze_plots_script.hpp"
#include "io/case_file.hpp"
#include "io/csv_series.hpp"
#include "io/csv_table.hpp"
#include "io/geometry.hpp"
#include "io/json_writer.hpp"
#include "physics/wave_analysis.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace wavesph {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kFilterWindow = 10, kFilterPasses = 5;  // the reference's filter (DESIGN.md §4)

// ---- reading ----------------------------------------------------------------------------------------------

double median_interval(const std::vector<double>& t) {
  std::vector<double> d;
  for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
  if (d.empty()) return kNaN;
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

// A series of the run directory with its rows in time order. A series that a resumed run continued without cutting
// it back to the checkpoint (`resume` cuts it back; a series appended to by other means may not be) holds the rows
// after the checkpoint twice: the second time they start again at the time of a row already there, to the bit (the
// same steps from the same state), and supersede the rows from that time on. Any other row that is not after the
// one before, or whose t is not a number, is an InputError naming its line. A gap of more than kGapIntervals
// sampling intervals (rows lost, or series_interval changed) goes into `warnings`.
constexpr double kGapIntervals = 5;

// The invariant monitor's events of the run (series/events.csv, io/run.hpp), one warning line each: the nine
// cells before the message hold no comma, the message is the rest of the row (quoted by RFC 4180).
void read_events(const fs::path& path, std::vector<std::string>& warnings) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // the header
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    std::vector<std::string> cells;
    std::size_t at = 0;
    for (int k = 0; k < 9 && at != std::string::npos; ++k) {
      const std::size_t comma = line.find(',', at);
      cells.push_back(line.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
      at = comma == std::string::npos ? comma : comma + 1;
    }
    if (cells.size() < 9 || at == std::string::npos) {
      warnings.push_back(fmt::format("{}:{}: not an event row", path.string(), n));
      continue;
    }
    std::string message = line.substr(at);
    if (message.size() >= 2 && message.front() == '"' && message.back() == '"') {
      message = message.substr(1, message.size() - 2);
      for (std::size_t q = message.find("\"\""); q != std::string::npos; q = message.find("\"\"", q + 1)) {
        message.erase(q, 1);
      }
    }
    warnings.push_back(fmt::format("{}:{}: the invariant monitor ({} {}): {}", path.string(), n, cells[3], cells[2],
                                   message));
  }
}

CsvTable read_series(const fs::path& path, std::vector<std::string>& warnings) {
  CsvTable csv = read_csv_table(path.string());
  const std::vector<double>& t = csv["t"];
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) {
      throw InputError(fmt::format("{}:{}: t is not a number ({})", path.string(), csv.lines[i], t[i]));
    }
    if (!keep.empty() && !(t[i] > t[keep.back()])) {
      const auto again = std::lower_bound(keep.begin(), keep.end(), t[i],
                                          [&](std::size_t k, double tq) { return t[k] < tq; });
      if (again == keep.end() || t[*again] != t[i]) {
        throw InputError(fmt::format(
            "{}:{}: t = {:.17g} s is not after the row before (t = {:.17g} s) and repeats the time of no earlier "
            "row, as a resumed run writing its rows again would: the rows are out of order",
            path.string(), csv.lines[i], t[i], t[keep.back()]));
      }
      keep.erase(again, keep.end());
    }
    keep.push_back(i);
  }
  if (keep.size() != t.size()) {
    for (auto& [name, v] : csv.data) {
      std::vector<double> w;
      w.reserve(keep.size());
      for (std::size_t i : keep) w.push_back(v[i]);
      v = std::move(w);
    }
    std::vector<std::size_t> lines;
    for (std::size_t i : keep) lines.push_back(csv.lines[i]);
    csv.lines = std::move(lines);
  }
  const std::vector<double>& kept = csv["t"];
  const double interval = median_interval(kept);
  for (std::size_t i = 1; i < kept.size(); ++i) {
    if (kept[i] - kept[i - 1] > kGapIntervals * interval) {
      warnings.push_back(fmt::format("{}:{}: no rows from t = {:.6g} s to t = {:.6g} s, a gap of {:.3g} s ({:.3g} "
                                     "times the series' interval of {:.3g} s)",
                                     path.string(), csv.lines[i], kept[i - 1], kept[i], kept[i] - kept[i - 1],
                                     (kept[i] - kept[i - 1]) / interval, interval));
    }
  }
  return csv;
}

std::size_t nearest_sample(const std::vector<double>& t, double tq) {
  const auto it = std::lower_bound(t.begin(), t.end(), tq);
  if (it == t.begin()) return 0;
  if (it == t.end()) return t.size() - 1;
  const std::size_t i = static_cast<std::size_t>(it - t.begin());
  return tq - t[i - 1] <= t[i] - tq ? i - 1 : i;
}

// v(t) by linear interpolation, held constant outside the series.
double interpolate(const std::vector<double>& t, const std::vector<double>& v, double tq) {
  const auto it = std::lower_bound(t.begin(), t.end(), tq);
  if (it == t.begin()) return v.front();
  if (it == t.end()) return v.back();
  const std::size_t i = static_cast<std::size_t>(it - t.begin());
  return v[i - 1] + (v[i] - v[i - 1]) * (tq - t[i - 1]) / (t[i] - t[i - 1]);
}

fs::path required_file(const fs::path& dir, const char* name, const char* why) {
  const fs::path p = dir / name;
  if (!fs::is_regular_file(p)) throw InputError(fmt::format("{}: missing ({})", p.string(), why));
  return p;
}

void analyze_force(RunAnalysis& r, const CsvTable& f) {
  r.t = f["t"];
  r.cv_raw = f["force_cv"];
  const std::vector<double>& cv = r.cv_raw;
  r.samples = r.t.size();
  if (r.samples < 3) throw InputError(fmt::format("{}: {} rows: not a series", f.path, r.samples));
  for (const char* column : {"force_cv", "force_wall"}) {
    if (!f.has(column)) continue;
    const std::vector<double>& v = f[column];
    const auto bad = std::find_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); });
    if (bad != v.end()) {
      throw InputError(fmt::format("{}: {} is not a number at t = {:g} s", f.path, column, r.t[static_cast<std::size_t>(bad - v.begin())]));
    }
  }
  r.t_first = r.t.front();
  r.t_last = r.t.back();
  r.dt = median_interval(r.t);
  r.cv_filtered = moving_average(cv, kFilterWindow, kFilterPasses);
  r.has_wall = f.has("force_wall");
  if (r.has_wall) {
    r.wall_raw = f["force_wall"];
    r.wall_filtered = moving_average(r.wall_raw, kFilterWindow, kFilterPasses);
  }

  r.windows = force_wave_windows(r.t, r.cv_filtered, r.period, r.options.t_from);
  std::vector<double> f1, f2, raw, f1w, f2w;
  for (const WaveWindow& w : r.windows) {
    WaveRow row;
    row.index = r.waves.size();
    row.t_start = w.t_start;
    row.t_end = w.t_end;
    row.counted = w.t_start >= r.options.t_from;
    row.cv = wave_peaks(r.t, r.cv_filtered, w, r.period, r.options.rule);
    if (r.has_wall) row.wall = wave_peaks(r.t, r.wall_filtered, w, r.period, r.options.rule);
    row.raw_max = *std::max_element(cv.begin() + static_cast<std::ptrdiff_t>(w.begin),
                                    cv.begin() + static_cast<std::ptrdiff_t>(w.end) + 1);
    row.overtopping = kNaN;
    if (row.counted) {
      if (row.cv.f1) f1.push_back(row.cv.f1->value);
      if (row.cv.f2) f2.push_back(row.cv.f2->value);
      if (row.wall.f1) f1w.push_back(row.wall.f1->value);
      if (row.wall.f2) f2w.push_back(row.wall.f2->value);
      raw.push_back(row.raw_max);
    }
    r.waves.push_back(row);
  }
  if (f1.empty()) {
    throw InputError(fmt::format("{}: no waves found from t = {:g} s (the series covers t = {:g} to {:g} s, "
                                 "T = {:g} s){}", f.path, r.options.t_from, r.t_first, r.t_last, r.period,
                                 r.t_last > r.t_first + 3 * r.period ? "; an earlier --from may find some" : ""));
  }
  r.cv = {peak_stats(f1), peak_stats(f2), peak_stats(raw)};
  r.wall = {peak_stats(f1w), peak_stats(f2w), peak_stats({})};
}

// Each variant's force, filtered and cut into the waves of force_cv; the statistics over the counted waves.
void analyze_variants(RunAnalysis& r, const CsvTable& v) {
  if (v["t"] != r.t) throw InputError(fmt::format("{}: its times are not those of caisson_force.csv", v.path));
  for (const std::string& col : v.columns) {
    if (col == "t") continue;
    const std::vector<double> filtered = moving_average(v[col], kFilterWindow, kFilterPasses);
    std::vector<double> f1, f2, raw;
    for (const WaveWindow& w : r.windows) {
      if (w.t_start < r.options.t_from) continue;
      const WavePeaks p = wave_peaks(r.t, filtered, w, r.period, r.options.rule);
      if (p.f1) f1.push_back(p.f1->value);
      if (p.f2) f2.push_back(p.f2->value);
      raw.push_back(*std::max_element(v[col].begin() + static_cast<std::ptrdiff_t>(w.begin),
                                      v[col].begin() + static_cast<std::ptrdiff_t>(w.end) + 1));
    }
    r.variants.push_back({col, {peak_stats(f1), peak_stats(f2), peak_stats(raw)}});
  }
}

// RunAnalysis::incident: the first harmonic at each gauge where the depth is d, then the least-squares
// separation over the window and over each of its halves.
void separate_waves(RunAnalysis& r, const CsvTable& g, const Case& c) {
  const std::vector<double>& t = g["t"];
  if (t.empty() || t.back() - r.options.t_from < 2 * r.period) {
    r.separation_note = fmt::format("less than two periods of the gauges' series after t = {:g} s", r.options.t_from);
    return;
  }
  const double omega = 2 * std::numbers::pi / r.period, k = 2 * std::numbers::pi / r.length;
  const double t0 = r.options.t_from, t1 = t.back(), mid = 0.5 * (t0 + t1);
  const auto in_window = static_cast<std::size_t>(std::count_if(t.begin(), t.end(), [&](double v) { return v >= t0; }));
  std::vector<std::string> names;
  std::vector<double> xs;
  std::vector<std::complex<double>> zs;
  double harmonic_var = 0, total_var = 0;  // Σ A²/2 and Σ var(η) over the gauges, whole window [m²]
  for (const GaugeHeights& h : r.gauges) {
    if (!std::isfinite(h.x) || (r.breakwater && !(h.x < r.breakwater->face_x))) continue;
    const double depth = r.z_swl - bed_z_at(c.walls, h.x, r.z_swl);
    if (!(std::abs(depth - r.depth) <= RunAnalysis::kLevelBed * r.depth)) continue;
    const Harmonic a = fit_harmonic(t, g[h.name], omega, t0, t1);
    if (2 * a.samples < in_window) continue;  // finite values in less than half the window: a dry gauge
    names.push_back(h.name);
    xs.push_back(h.x);
    zs.push_back(a.complex_amplitude());
    harmonic_var += 0.5 * a.amplitude * a.amplitude;
    total_var += a.variance;
  }
  // H_I over one half of the window (NaN where the separation is refused).
  const auto half = [&](double from, double to) {
    std::vector<std::complex<double>> zh;
    for (const std::string& name : names) {
      const Harmonic a = fit_harmonic(t, g[name], omega, from, to);
      zh.push_back(a.complex_amplitude());
    }
    const std::optional<IncidentReflected> s = separate_incident_reflected(xs, zh, k);
    return s ? s->incident : kNaN;
  };
  const std::optional<IncidentReflected> whole = separate_incident_reflected(xs, zs, k);
  const std::string where = fmt::format("{}", fmt::join(names, ", "));
  if (!whole) {
    r.separation_note = names.size() < 2 ? "fewer than two gauges where the depth is d"
                                         : fmt::format("the spacing of {} is too close to a multiple of L/2", where);
    return;
  }
  const double first = half(t0, mid), second = half(mid, t1);
  if (!(whole->incident > 0) || !(harmonic_var >= RunAnalysis::kMinHarmonicShare * total_var)) {
    r.separation_note = fmt::format("the first harmonic carries only {:.0f} % of the variance of η at {}, not a "
                                    "regular wave but a transient or noise",
                                    total_var > 0 ? 100 * harmonic_var / total_var : 0.0, where);
  } else if (!(whole->coefficient <= RunAnalysis::kMaxReflection)) {
    r.separation_note = fmt::format("K_r = {:.2f} > {}, more reflected than incident, not a steady train of "
                                    "incident and reflected waves",
                                    whole->coefficient, RunAnalysis::kMaxReflection);
  } else if (!(std::abs(first - second) <= RunAnalysis::kSteadyIncident * 0.5 * (first + second))) {
    r.separation_note = fmt::format("the incident height is not steady: H_I = {:.4f} m over {:g}–{:g} s, {:.4f} m "
                                    "over {:g}–{:g} s",
                                    first, t0, mid, second, mid, t1);
  } else {
    r.incident = whole;
    r.incident_halves = {first, second};
    r.separation_gauges = names;
  }
}

void analyze_gauges(RunAnalysis& r, const CsvTable& g, const Case& c) {
  if (g["t"].empty()) return;  // a header without rows: a run stopped before its first sample
  for (const std::string& name : g.columns) {
    if (name == "t") continue;
    GaugeHeights h;
    h.name = name;
    h.x = kNaN;
    for (const GaugeSpec& spec : c.gauges) {
      if (spec.name == name) h.x = spec.x;
    }
    const std::vector<Wave> waves = zero_upcrossing_waves(g["t"], g[name], r.options.t_from, g["t"].back());
    std::vector<double> heights, periods;
    for (const Wave& w : waves) {
      heights.push_back(w.height);
      periods.push_back(w.t_end - w.t_start);
    }
    const PeakStats s = peak_stats(heights);
    h.count = s.count;
    h.mean = s.mean;
    h.std = s.std;
    h.max = s.max;
    h.period = peak_stats(periods).mean;
    r.gauges.push_back(h);
    // The structure's gauge: the one with the largest x in front of the caisson (when its face is known).
    const bool seaward = !r.breakwater || !(h.x >= r.breakwater->face_x);
    const bool nearer = !r.structure_gauge || r.gauges[*r.structure_gauge].x < h.x;
    if (h.count > 0 && std::isfinite(h.x) && seaward && nearer) r.structure_gauge = r.gauges.size() - 1;
  }
  separate_waves(r, g, c);
}

void analyze_overtopping(RunAnalysis& r, const CsvTable& d) {
  const std::vector<double>& t = d["t"];
  const std::vector<double>& v = d["overtopping"];
  if (t.empty()) return;
  r.has_overtopping = true;
  r.overtopping_total = v.back();
  for (WaveRow& w : r.waves) {
    w.overtopping = interpolate(t, v, w.t_end) - interpolate(t, v, w.t_start);
    if (w.counted) r.overtopping_counted += w.overtopping;
  }
}

void analyze_pressure(RunAnalysis& r, const CsvTable& p) {
  std::vector<const std::vector<double>*> cols;
  std::vector<std::vector<double>> filtered;
  for (const std::string& name : p.columns) {
    if (name.rfind("p@", 0) != 0) continue;
    char* end = nullptr;
    const double z = std::strtod(name.c_str() + 2, &end);
    if (end == name.c_str() + 2 || *end != '\0') {
      throw InputError(fmt::format("{}: column '{}': expected p@<z of the element midpoint in m>", p.path, name));
    }
    r.element_z.push_back(z);
    cols.push_back(&p[name]);
    filtered.push_back(moving_average(p[name], kFilterWindow, kFilterPasses));
  }
  const std::vector<double>& t = p["t"];
  if (cols.empty() || t.empty()) return;
  for (const WaveRow& w : r.waves) {
    if (!w.counted || !w.cv.f1) continue;
    const std::size_t i = nearest_sample(t, w.cv.f1->t);
    PressureProfile prof;
    prof.wave = w.index;
    prof.t = t[i];
    for (std::size_t k = 0; k < cols.size(); ++k) {
      prof.p_filtered.push_back(filtered[k][i]);
      prof.p_raw.push_back((*cols[k])[i]);
    }
    if (!r.largest_f1 || w.cv.f1->value > r.waves[r.f1_profiles[*r.largest_f1].wave].cv.f1->value) {
      r.largest_f1 = r.f1_profiles.size();
    }
    r.f1_profiles.push_back(std::move(prof));
  }
}

// ---- writing ----------------------------------------------------------------------------------------------

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw OutputError(fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
}

void make_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(fmt::format("cannot create {}: {}", dir.string(), ec.message()));
}

// A number for the tables: fixed decimals, "—" when absent.
std::string num(double v, int decimals) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : "—"; }
std::string sig(double v, int digits = 4) { return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : "—"; }
double value_or_nan(const std::optional<Peak>& p) { return p ? p->value : kNaN; }
double time_or_nan(const std::optional<Peak>& p) { return p ? p->t : kNaN; }

std::string stats_row(const std::string& label, const PeakStats& s) {
  return fmt::format("| {} | {} | {} | {} | {} | {} |\n", label, s.count, num(s.mean, 1), num(s.std, 1),
                     num(s.max, 1), num(s.min, 1));
}

void stats_json(JsonWriter& j, std::string_view key, const PeakStats& s) {
  j.begin_object(key).field("count", s.count).field("mean", s.mean).field("std", s.std).field("max", s.max);
  j.field("min", s.min).end_object();
}

// The formulas block: the marked place of breakwater_formulas() in the report (Markdown and JSON).
std::string formulas_markdown(const std::optional<FormulaComparison>& f, const RunAnalysis& r) {
  std::string s = "## Formulas and loading regime\n\n";
  if (!f) {
    return s + "Not available in this build: the PROVERBS regime and the Goda / Goda–Takahashi forces join "
               "this report with src/physics/breakwater_formulas.* (DESIGN.md §4).\n\n";
  }
  s += fmt::format("PROVERBS regime: **{}** with the target height H = {} m, **{}** with the measured height "
                   "H = {} m (h_b* = {}, H_s* = {}, B* = {}).\n\n",
                   f->regime_target, num(r.height, 4), f->regime_measured, num(r.structure_height(), 4),
                   sig(f->h_b_star), sig(f->H_s_star), sig(f->B_star));
  s += fmt::format("| F [N/m] | target H_D = {} m | measured H_D = {} m |\n|---|---|---|\n", num(f->design_height, 4),
                   num(f->measured_height, 4));
  s += fmt::format("| Goda (1974/2000) | {} | {} |\n", num(f->goda_F, 1), num(f->goda_F_measured, 1));
  s += fmt::format("| Goda–Takahashi (1994) | {} (α_I = {}) | {} (α_I = {}) |\n", num(f->takahashi_F, 1),
                   sig(f->takahashi_alpha_I), num(f->takahashi_F_measured, 1), sig(f->takahashi_alpha_I_measured));
  s += fmt::format("\nSimulated F1: mean {} N/m, max {} N/m.\n\n", num(r.cv.f1.mean, 1), num(r.cv.f1.max, 1));
  return s;
}

void formulas_json(JsonWriter& j, const std::optional<FormulaComparison>& f) {
  if (!f) {
    j.null_field("formulas");
    return;
  }
  j.begin_object("formulas").field("regime_target", f->regime_target).field("regime_measured", f->regime_measured);
  j.field("h_b_star", f->h_b_star).field("H_s_star", f->H_s_star).field("B_star", f->B_star);
  j.field("design_height", f->design_height).field("goda_F", f->goda_F).field("takahashi_F", f->takahashi_F);
  j.field("takahashi_alpha_I", f->takahashi_alpha_I).field("measured_height", f->measured_height);
  j.field("goda_F_measured", f->goda_F_measured).field("takahashi_F_measured", f->takahashi_F_measured);
  j.field("takahashi_alpha_I_measured", f->takahashi_alpha_I_measured).end_object();
}

std::string rule_text(const RunAnalysis& r) {
  const PeakRule& p = r.options.rule;
  return fmt::format(
      "The force series are smoothed by a moving average over {} samples applied {} times (the reference's "
      "filter; {:.3g} s wide at this series' interval of {:.4g} s, lagging the raw series by half a sample). "
      "Waves are cut at the troughs of the force's fitted fundamental (period T = {:g} s), each moved to the "
      "lowest filtered force within ±T/4. In each wave, the local maxima of the filtered force with a "
      "prominence of at least {:g} and a height above the wave's minimum of at least {:g} of the wave's range "
      "are significant; F1 is the highest of those within {:g} T of the first one (two close impact spikes are "
      "one F1), F2 the highest later one at least {:g} T after F1 with a dip of {:g} of the range between them. "
      "A single-hump wave has no F2: it counts for F1 only. Statistics over the waves starting at t ≥ {:g} s "
      "(std: sample standard deviation).\n",
      kFilterWindow, kFilterPasses, 46 * r.dt, r.dt, r.period, p.min_prominence, p.min_height, p.min_separation,
      p.min_separation, p.min_prominence, r.options.t_from);
}

std::string run_markdown(const RunAnalysis& r) {
  std::size_t counted = 0;
  for (const WaveRow& w : r.waves) counted += w.counted;
  std::string s = fmt::format("# Analysis of {}\n\nRun directory `{}`.\n\n", r.name, r.dir);
  s += fmt::format("Target wave: H = {} m, T = {:g} s in d = {} m; L = {} m (linear theory).\n", num(r.height, 4),
                   r.period, num(r.depth, 4), num(r.length, 4));
  if (r.breakwater) {
    const BreakwaterSpec& b = *r.breakwater;
    s += fmt::format("Breakwater: mound toe x = {} m, mound height {} m, berm {} m, caisson face x = {} m, crest "
                     "z = {} m; control volumes l_int = {} m, d_int = {} m, dy = {} m.\n",
                     sig(b.toe_x), sig(b.mound_height), sig(b.berm_width), sig(b.face_x),
                     sig(b.crest_z), sig(b.l_int), sig(b.d_int), sig(b.dy));
  }
  s += fmt::format("Force series: {} samples every {:.4g} s, t = {:g} to {:g} s; {} whole waves, {} from t = {:g} s "
                   "in the statistics.\n\n",
                   r.samples, r.dt, r.t_first, r.t_last, r.waves.size(), counted, r.options.t_from);
  if (!r.warnings.empty()) {
    s += "## Warnings\n\n";
    for (const std::string& w : r.warnings) s += fmt::format("- {}\n", w);
    s += "\n";
  }

  s += "## Horizontal force on the caisson [N/m]\n\n| | waves | mean | std | max | min |\n|---|---|---|---|---|---|\n";
  s += stats_row("F1, control volume", r.cv.f1) + stats_row("F2, control volume", r.cv.f2);
  if (r.has_wall) s += stats_row("F1, wall reaction", r.wall.f1) + stats_row("F2, wall reaction", r.wall.f2);
  s += stats_row("raw maximum per wave, control volume", r.cv.raw_max);
  s += "\nF1, F2 from the filtered series (the raw impact peaks are higher and shorter); one row per wave in "
       "`waves.csv`.\n\n";

  s += "## Wave heights at the gauges (zero up-crossing)\n\n";
  if (r.gauges.empty()) {
    s += "No gauges (series/gauges.csv).\n\n";
  } else {
    s += "| gauge | x [m] | waves | H mean [m] | H std [m] | H max [m] | T mean [s] |\n|---|---|---|---|---|---|---|\n";
    for (const GaugeHeights& g : r.gauges) {
      s += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", g.name, num(g.x, 3), g.count, num(g.mean, 4),
                       num(g.std, 4), num(g.max, 4), num(g.period, 3));
    }
    if (r.incident) {
      const IncidentReflected& w = *r.incident;
      s += fmt::format("\nIncident and reflected waves, from the first harmonic at {} (the gauges where the depth is "
                       "d; least squares of Mansard & Funke 1980, for two gauges that of Goda & Suzuki 1976): "
                       "H_I = {} m ({} and {} m over the two halves of the window), H_R = {} m, K_r = {:.3f}.\n",
                       fmt::join(r.separation_gauges, ", "), num(w.incident, 4), num(r.incident_halves[0], 4),
                       num(r.incident_halves[1], 4), num(w.reflected, 4), w.coefficient);
      s += fmt::format("\nHeight reaching the structure: the incident H_I = {} m, {:.2f} × the target (a "
                       "first-harmonic height). The zero-crossing heights above hold the reflected wave too, and "
                       "near a node of the standing wave a gauge counts two waves a period.\n\n",
                       num(w.incident, 4), w.incident / r.height);
    } else {
      s += fmt::format("\nIncident and reflected waves not separated: {}.\n", r.separation_note);
      if (r.structure_gauge) {
        const GaugeHeights& g = r.gauges[*r.structure_gauge];
        s += fmt::format("\nHeight reaching the structure: H = {} m at {} (the gauge nearest the structure), "
                         "{:.2f} × the target; it holds the reflected wave too.\n",
                         num(g.mean, 4), g.name, g.mean / r.height);
      }
      s += "\n";
    }
  }

  s += "## Overtopping\n\n";
  if (r.has_overtopping) {
    s += fmt::format("Total {} m²/m at the end of the series; {} m²/m over the counted waves, {} m²/m per wave.\n\n",
                     sig(r.overtopping_total), sig(r.overtopping_counted),
                     sig(counted ? r.overtopping_counted / static_cast<double>(counted) : kNaN));
  } else {
    s += "Not recorded (no column `overtopping` in series/diagnostics.csv).\n\n";
  }

  s += "## Pressure on the caisson face at the largest F1\n\n";
  if (r.largest_f1) {
    const PressureProfile& p = r.f1_profiles[*r.largest_f1];
    s += fmt::format("Wave {}, t = {:.3f} s (F1 = {} N/m). Hydrostatic: ρg(z_swl − z), the still water.\n\n| z [m] | "
                     "P filtered [Pa] | P raw [Pa] | hydrostatic [Pa] |\n|---|---|---|---|\n",
                     p.wave, p.t, num(r.waves[p.wave].cv.f1->value, 1));
    for (std::size_t k = r.element_z.size(); k-- > 0;) {
      const double z = r.element_z[k];
      s += fmt::format("| {:.4f} | {} | {} | {} |\n", z, num(p.p_filtered[k], 1), num(p.p_raw[k], 1),
                       num(r.rho0 * r.gravity * std::max(0.0, r.z_swl - z), 1));
    }
    s += "\nThe profiles at every F1 are in `pressure_F1.csv`.\n\n";
  } else {
    s += "No pressure series (series/caisson_pressure.csv).\n\n";
  }
  s += formulas_markdown(r.formulas, r);
  if (!r.variants.empty()) {
    s += "## Sensitivity to the control volumes\n\nThe force of other control volumes "
         "(`[[breakwater.force.variant]]`, depth l_int, height d_int, element dy in m), cut into the same waves:\n\n";
    s += "| control volumes | waves | mean | std | max | min |\n|---|---|---|---|---|---|\n";
    s += stats_row(fmt::format("F1, l_int = {}, d_int = {}, dy = {} (this run's)", sig(r.breakwater ? r.breakwater->l_int : kNaN),
                               sig(r.breakwater ? r.breakwater->d_int : kNaN), sig(r.breakwater ? r.breakwater->dy : kNaN)),
                   r.cv.f1);
    for (const VariantStats& v : r.variants) s += stats_row("F1, " + v.name, v.stats.f1);
    s += stats_row("F2 (this run's)", r.cv.f2);
    for (const VariantStats& v : r.variants) s += stats_row("F2, " + v.name, v.stats.f2);
    s += "\n";
  }
  s += "## Method\n\n" + rule_text(r);
  return s;
}

std::string run_json(const RunAnalysis& r) {
  JsonWriter j;
  j.begin_object();
  j.begin_object("run").field("dir", r.dir).field("name", r.name).end_object();
  j.begin_object("wave").field("height", r.height).field("period", r.period).field("depth", r.depth);
  j.field("length", r.length).end_object();
  j.begin_object("fluid").field("rho0", r.rho0).field("gravity", r.gravity).field("z_swl", r.z_swl).end_object();
  if (r.breakwater) {
    const BreakwaterSpec& b = *r.breakwater;
    j.begin_object("breakwater").field("mound_toe_x", b.toe_x).field("mound_height", b.mound_height);
    j.field("berm_width", b.berm_width).field("caisson_face_x", b.face_x).field("caisson_crest_z", b.crest_z);
    j.field("l_int", b.l_int).field("d_int", b.d_int).field("dy", b.dy).end_object();
  } else {
    j.null_field("breakwater");
  }
  j.begin_object("series").field("samples", r.samples).field("dt", r.dt).field("t_first", r.t_first);
  j.field("t_last", r.t_last).begin_array("warnings");
  for (const std::string& w : r.warnings) j.item(w);
  j.end_array().end_object();
  j.begin_object("method").field("t_from", r.options.t_from).field("filter_window", kFilterWindow);
  j.field("filter_passes", kFilterPasses).field("min_prominence", r.options.rule.min_prominence);
  j.field("min_height", r.options.rule.min_height).field("min_separation", r.options.rule.min_separation);
  j.end_object();
  std::size_t counted = 0;
  for (const WaveRow& w : r.waves) counted += w.counted;
  j.begin_object("waves").field("whole", r.waves.size()).field("counted", counted).end_object();
  j.begin_object("force").begin_object("cv");
  stats_json(j, "F1", r.cv.f1);
  stats_json(j, "F2", r.cv.f2);
  stats_json(j, "raw_max", r.cv.raw_max);
  j.end_object();
  if (r.has_wall) {
    j.begin_object("wall");
    stats_json(j, "F1", r.wall.f1);
    stats_json(j, "F2", r.wall.f2);
    j.end_object();
  } else {
    j.null_field("wall");
  }
  j.end_object();
  j.begin_array("gauges");
  for (const GaugeHeights& g : r.gauges) {
    j.begin_object().field("name", g.name).field("x", g.x).field("count", g.count).field("H_mean", g.mean);
    j.field("H_std", g.std).field("H_max", g.max).field("T_mean", g.period).end_object();
  }
  j.end_array();
  j.begin_object("incident_reflected").field("separated", r.incident.has_value());
  j.begin_array("gauges");
  for (const std::string& name : r.separation_gauges) j.item(name);
  j.end_array();
  if (r.incident) {
    j.field("H_I", r.incident->incident).field("H_R", r.incident->reflected).field("K_r", r.incident->coefficient);
    j.begin_array("H_I_halves").item(r.incident_halves[0]).item(r.incident_halves[1]).end_array();
  } else {
    j.field("note", r.separation_note);
  }
  j.end_object();
  j.begin_object("structure_height").field("method", r.structure_height_method());
  if (!r.incident && r.structure_gauge) {
    const GaugeHeights& g = r.gauges[*r.structure_gauge];
    j.field("gauge", g.name).field("x", g.x);
  }
  j.field("H", r.structure_height()).end_object();
  if (r.has_overtopping) {
    j.begin_object("overtopping").field("total", r.overtopping_total).field("counted_waves", r.overtopping_counted);
    j.field("per_wave", counted ? r.overtopping_counted / static_cast<double>(counted) : kNaN).end_object();
  } else {
    j.null_field("overtopping");
  }
  if (r.largest_f1) {
    const PressureProfile& p = r.f1_profiles[*r.largest_f1];
    j.begin_object("pressure_at_largest_F1").field("wave", p.wave).field("t", p.t);
    j.field("F1", r.waves[p.wave].cv.f1->value);
    j.begin_array("z");
    for (double z : r.element_z) j.item(z);
    j.end_array().begin_array("p");
    for (double v : p.p_filtered) j.item(v);
    j.end_array().begin_array("p_raw");
    for (double v : p.p_raw) j.item(v);
    j.end_array().end_object();
  } else {
    j.null_field("pressure_at_largest_F1");
  }
  formulas_json(j, r.formulas);
  j.begin_array("variants");
  for (const VariantStats& v : r.variants) {
    j.begin_object().field("name", v.name);
    stats_json(j, "F1", v.stats.f1);
    stats_json(j, "F2", v.stats.f2);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  return j.str();
}

void write_waves_csv(const RunAnalysis& r, const fs::path& path) {
  CsvSeries csv(path.string(), {"index", "t_start", "t_end", "counted", "F1", "t_F1", "F2", "t_F2", "F_max_raw",
                                "F1_wall", "F2_wall", "overtopping"});
  for (const WaveRow& w : r.waves) {
    csv.row({static_cast<double>(w.index), w.t_start, w.t_end, w.counted ? 1.0 : 0.0, value_or_nan(w.cv.f1),
             time_or_nan(w.cv.f1), value_or_nan(w.cv.f2), time_or_nan(w.cv.f2), w.raw_max, value_or_nan(w.wall.f1),
             value_or_nan(w.wall.f2), w.overtopping});
  }
}

void write_force_csv(const RunAnalysis& r, const fs::path& path) {
  std::vector<std::string> cols{"t", "force_cv", "force_cv_filtered"};
  if (r.has_wall) cols.insert(cols.end(), {"force_wall", "force_wall_filtered"});
  CsvSeries csv(path.string(), cols);
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (r.has_wall) csv.row({r.t[i], r.cv_raw[i], r.cv_filtered[i], r.wall_raw[i], r.wall_filtered[i]});
    else csv.row({r.t[i], r.cv_raw[i], r.cv_filtered[i]});
  }
}

void write_profiles_csv(const RunAnalysis& r, const fs::path& path) {
  std::vector<std::string> cols{"z"};
  for (const PressureProfile& p : r.f1_profiles) cols.push_back(fmt::format("wave_{}", p.wave));
  CsvSeries csv(path.string(), cols);
  for (std::size_t k = 0; k < r.element_z.size(); ++k) {
    std::vector<double> row{r.element_z[k]};
    for (const PressureProfile& p : r.f1_profiles) row.push_back(p.p_filtered[k]);
    csv.row(row);
  }
}

// ---- the sweep --------------------------------------------------------------------------------------------

std::size_t counted_waves(const RunAnalysis& r) {
  std::size_t n = 0;
  for (const WaveRow& w : r.waves) n += w.counted;
  return n;
}

double overtopping_per_wave(const RunAnalysis& r) {
  const std::size_t n = counted_waves(r);
  return r.has_overtopping && n ? r.overtopping_counted / static_cast<double>(n) : kNaN;
}

double goda_F(const RunAnalysis& r) { return r.formulas ? r.formulas->goda_F : kNaN; }
double takahashi_F(const RunAnalysis& r) { return r.formulas ? r.formulas->takahashi_F : kNaN; }
double goda_F_measured(const RunAnalysis& r) { return r.formulas ? r.formulas->goda_F_measured : kNaN; }
double takahashi_F_measured(const RunAnalysis& r) { return r.formulas ? r.formulas->takahashi_F_measured : kNaN; }

// A CSV cell holding text: quoted when it must be (RFC 4180).
std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Runs with a common value of `key` (rounded to the µm) and at least two distinct values of `other`.
template <class Key, class Other>
std::map<long long, std::vector<const RunAnalysis*>> groups(const std::vector<const RunAnalysis*>& runs, Key key,
                                                            Other other) {
  std::map<long long, std::vector<const RunAnalysis*>> g;
  for (const RunAnalysis* r : runs) g[std::llround(key(*r) * 1e6)].push_back(r);
  std::erase_if(g, [&](const auto& kv) {
    for (const RunAnalysis* r : kv.second) {
      if (std::llround(other(*r) * 1e6) != std::llround(other(*kv.second.front()) * 1e6)) return false;
    }
    return true;
  });
  return g;
}

std::string sweep_table(const std::vector<const RunAnalysis*>& runs, const char* first_label,
                        double (*first)(const RunAnalysis&), bool formulas) {
  const char* formula_columns = " Goda F: target, measured H | Goda–Takahashi F: target, measured H |";
  std::string s = fmt::format("| {} | run | waves | F1 mean | F1 std | F1 max | F2 mean | F2 max | F2 waves |{}\n",
                              first_label, formulas ? formula_columns : "");
  s += fmt::format("|---|---|---|---|---|---|---|---|---|{}\n", formulas ? "---|---|" : "");
  for (const RunAnalysis* r : runs) {
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |", num(first(*r), 3), r->name, counted_waves(*r),
                     num(r->cv.f1.mean, 1), num(r->cv.f1.std, 1), num(r->cv.f1.max, 1), num(r->cv.f2.mean, 1),
                     num(r->cv.f2.max, 1), r->cv.f2.count);
    s += formulas ? fmt::format(" {}, {} | {}, {} |\n", num(goda_F(*r), 1), num(goda_F_measured(*r), 1),
                                num(takahashi_F(*r), 1), num(takahashi_F_measured(*r), 1))
                  : "\n";
  }
  return s;
}

// ---- the plots --------------------------------------------------------------------------------------------

// Runs `interpreter - args…` with `script` on its standard input; its exit status, or -1 if it could not run.
int run_script(const std::string& interpreter, const std::vector<std::string>& args, std::string_view script) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_addclose(&fa, fds[1]);
  std::vector<std::string> words{interpreter, "-"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, interpreter.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(fds[0]);
  if (spawned != 0) {
    close(fds[1]);
    return -1;
  }
  // An interpreter that exits before reading its script must not kill us with SIGPIPE.
  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &old);
  for (std::size_t done = 0; done < script.size();) {
    const ssize_t n = write(fds[1], script.data() + done, script.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  close(fds[1]);
  sigaction(SIGPIPE, &old, nullptr);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace


std::optional<FormulaComparison> breakwater_formulas(const RunAnalysis& r) {
  if (!r.section) return std::nullopt;
  const BreakwaterAssessment a = assess_breakwater(*r.section, r.height, r.period, 1.0, r.berm_width, r.rho0, r.gravity);
  FormulaComparison f;
  f.regime_target = std::string(regime_name(a.proverbs.regime));
  f.h_b_star = a.proverbs.hb_star;
  f.H_s_star = a.proverbs.Hs_star;
  f.B_star = a.proverbs.B_star;
  f.design_height = a.wave.H_D;
  f.goda_F = a.goda.F;
  f.takahashi_F = a.takahashi.pressure.F;
  f.takahashi_alpha_I = a.takahashi.coefficient.alpha_I;
  const double measured = r.structure_height();
  if (std::isfinite(measured) && measured > 0) {
    const BreakwaterAssessment m =
        assess_breakwater(*r.section, measured, r.period, 1.0, r.berm_width, r.rho0, r.gravity);
    f.regime_measured = std::string(regime_name(m.proverbs.regime));
    f.measured_height = measured;
    f.goda_F_measured = m.goda.F;
    f.takahashi_F_measured = m.takahashi.pressure.F;
    f.takahashi_alpha_I_measured = m.takahashi.coefficient.alpha_I;
  } else {
    f.regime_measured = "unknown (no gauge height)";
  }
  return f;
}

double RunAnalysis::structure_height() const {
  if (incident) return incident->incident;
  return structure_gauge ? gauges[*structure_gauge].mean : kNaN;
}

std::string RunAnalysis::structure_height_method() const {
  if (incident) return "incident";
  return structure_gauge ? "gauge" : "none";
}

RunAnalysis analyze_run(const std::string& dir, const AnalyzeOptions& opt) {
  const fs::path d(dir);
  if (!fs::is_directory(d)) throw InputError(fmt::format("{}: no such run directory", dir));
  const fs::path case_path = required_file(d, "case.toml", "not a run directory");
  const Case c = load_case(case_path.string());
  if (!c.wavemaker) {
    throw InputError(fmt::format("{}: the case has no [wavemaker]: analyze needs the wave period", case_path.string()));
  }
  const Scene scene = build_scene(c);  // the depth, and the wave at that depth
  RunAnalysis r;
  r.dir = dir;
  r.name = c.name;
  r.options = opt;
  r.height = scene.piston->wave.height;
  r.period = scene.piston->wave.period;
  r.depth = scene.piston->wave.depth;
  r.length = scene.piston->wave.length;
  r.z_swl = scene.sph.z_swl;
  r.rho0 = c.sph.rho0;
  r.gravity = c.gravity;
  r.breakwater = c.breakwater;
  r.section = scene.section;
  r.berm_width = scene.berm_width;

  if (fs::is_regular_file(d / "series" / "events.csv")) read_events(d / "series" / "events.csv", r.warnings);
  const fs::path force = required_file(d / "series", "caisson_force.csv", "the caisson force series");
  analyze_force(r, read_series(force, r.warnings));
  r.separation_note = "no gauge series (series/gauges.csv)";  // until analyze_gauges finds one
  if (fs::is_regular_file(d / "series" / "gauges.csv")) {
    analyze_gauges(r, read_series(d / "series" / "gauges.csv", r.warnings), c);
  }
  if (fs::is_regular_file(d / "series" / "diagnostics.csv")) {
    const CsvTable diag = read_series(d / "series" / "diagnostics.csv", r.warnings);
    if (diag.has("overtopping")) analyze_overtopping(r, diag);
  }
  if (fs::is_regular_file(d / "series" / "caisson_pressure.csv")) {
    analyze_pressure(r, read_series(d / "series" / "caisson_pressure.csv", r.warnings));
  }
  if (fs::is_regular_file(d / "series" / "caisson_force_variants.csv")) {
    analyze_variants(r, read_series(d / "series" / "caisson_force_variants.csv", r.warnings));
  }
  r.formulas = breakwater_formulas(r);
  return r;
}

void write_run_report(const RunAnalysis& r) {
  const fs::path out = fs::path(r.dir) / "report";
  make_dir(out);
  write_text(out / "summary.md", run_markdown(r));
  write_text(out / "summary.json", run_json(r));
  write_waves_csv(r, out / "waves.csv");
  write_force_csv(r, out / "force.csv");
  std::error_code ec;
  if (!r.f1_profiles.empty()) write_profiles_csv(r, out / "pressure_F1.csv");
  else fs::remove(out / "pressure_F1.csv", ec);
}

std::string default_sweep_dir(const std::string& first_run_dir) {
  fs::path p = fs::absolute(fs::path(first_run_dir)).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();  // a trailing '/'
  return (p.parent_path() / "sweep_report").string();
}

void write_sweep_report(const std::vector<RunAnalysis>& runs, const std::string& out_dir) {
  const fs::path out(out_dir);
  make_dir(out);
  std::vector<const RunAnalysis*> sorted;
  for (const RunAnalysis& r : runs) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(), [](const RunAnalysis* a, const RunAnalysis* b) {
    return a->depth != b->depth ? a->depth < b->depth : a->height < b->height;
  });
  const bool formulas = std::any_of(runs.begin(), runs.end(), [](const RunAnalysis& r) { return r.formulas; });
  const auto depth = [](const RunAnalysis& r) { return r.depth; };
  const auto height = [](const RunAnalysis& r) { return r.height; };

  std::string md = fmt::format("# Sweep of {} runs\n\nForces in N/m (filtered series, waves from t = {:g} s); heights "
                               "in m; overtopping in m²/m per wave. Each run's own report: DIR/report/summary.md.\n\n",
                               runs.size(), runs.front().options.t_from);
  md += "| run | d | H | T [s] | H at structure | waves | F1 mean | F1 std | F1 max | F2 mean | F2 std | F2 max | F2 "
        "waves | overtopping |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RunAnalysis* r : sorted) {
    md += fmt::format("| {} | {} | {} | {:g} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r->name,
                      num(r->depth, 3), num(r->height, 3), r->period, num(r->structure_height(), 4), counted_waves(*r),
                      num(r->cv.f1.mean, 1), num(r->cv.f1.std, 1), num(r->cv.f1.max, 1), num(r->cv.f2.mean, 1),
                      num(r->cv.f2.std, 1), num(r->cv.f2.max, 1), r->cv.f2.count, sig(overtopping_per_wave(*r)));
  }
  md += "\n";
  for (const auto& [key, group] : groups(sorted, height, depth)) {
    md += fmt::format("## Against depth, H = {} m\n\n", num(group.front()->height, 3));
    md += sweep_table(group, "d [m]", [](const RunAnalysis& r) { return r.depth; }, formulas) + "\n";
  }
  for (const auto& [key, group] : groups(sorted, depth, height)) {
    std::vector<const RunAnalysis*> by_height = group;
    std::stable_sort(by_height.begin(), by_height.end(),
                     [](const RunAnalysis* a, const RunAnalysis* b) { return a->height < b->height; });
    md += fmt::format("## Against wave height, d = {} m\n\n", num(group.front()->depth, 3));
    md += sweep_table(by_height, "H [m]", [](const RunAnalysis& r) { return r.height; }, formulas) + "\n";
  }
  if (!formulas) md += "The Goda / Goda–Takahashi forces and the PROVERBS regime are not available in this build.\n";
  write_text(out / "summary.md", md);

  std::string csv = "run,dir,depth,height,period,H_structure,H_structure_method,waves,F1_mean,F1_std,F1_max,"
                    "F1_min,F2_count,F2_mean,F2_std,F2_max,F2_min,overtopping_per_wave,goda_F,takahashi_F,"
                    "goda_F_measured,takahashi_F_measured\n";
  JsonWriter j;
  j.begin_object().field("t_from", runs.front().options.t_from).begin_array("runs");
  for (const RunAnalysis* r : sorted) {
    csv += fmt::format("{},{}", csv_text(r->name), csv_text(r->dir));
    for (double v : {r->depth, r->height, r->period, r->structure_height()}) csv += fmt::format(",{}", v);
    csv += ",";
    csv += r->structure_height_method();
    for (double v : {static_cast<double>(counted_waves(*r)), r->cv.f1.mean, r->cv.f1.std, r->cv.f1.max,
                     r->cv.f1.min, static_cast<double>(r->cv.f2.count), r->cv.f2.mean, r->cv.f2.std, r->cv.f2.max,
                     r->cv.f2.min, overtopping_per_wave(*r), goda_F(*r), takahashi_F(*r), goda_F_measured(*r),
                     takahashi_F_measured(*r)}) {
      csv += fmt::format(",{}", v);
    }
    csv += "\n";
    j.begin_object().field("name", r->name).field("dir", r->dir).field("depth", r->depth).field("height", r->height);
    j.field("period", r->period).field("H_structure", r->structure_height());
    j.field("H_structure_method", r->structure_height_method()).field("waves", counted_waves(*r));
    stats_json(j, "F1", r->cv.f1);
    stats_json(j, "F2", r->cv.f2);
    j.field("overtopping_per_wave", overtopping_per_wave(*r));
    formulas_json(j, r->formulas);
    j.end_object();
  }
  j.end_array().end_object();
  write_text(out / "sweep.csv", csv);
  write_text(out / "summary.json", j.str());
}

std::string draw_plots(const std::vector<std::string>& run_dirs, const std::string& sweep_dir) {
  const char* env = std::getenv("WAVESPH_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  if (access(python.c_str(), X_OK) != 0) {
    return fmt::format("plots skipped: no {} (the report's tables are complete; scripts/analyze_plots.py draws the "
                       "plots later)", python);
  }
  std::vector<std::string> args = run_dirs;
  if (!sweep_dir.empty()) args.insert(args.end(), {"--sweep", sweep_dir});
  const int status = run_script(python, args, kAnalyzePlotsScript);
  if (status == 0) return "";
  return fmt::format("plots incomplete: analyze_plots.py under {} {} (the report's tables are complete)", python,
                     status < 0 ? std::string("could not run") : fmt::format("exited with status {}", status));
}

}  // namespace wavesph
