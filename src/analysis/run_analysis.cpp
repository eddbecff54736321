#include "analysis/run_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.hpp"
#include "io/case_file.hpp"
#include "io/csv_table.hpp"
#include "io/geometry.hpp"
#include "physics/steady_wave.hpp"
#include "physics/wave_analysis.hpp"

namespace fs = std::filesystem;

namespace wavesph {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- reading ----------------------------------------------------------------------------------------------

double median_interval(const std::vector<double>& t) {
  std::vector<double> d;
  for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
  if (d.empty()) return kNaN;
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

// The invariant monitor's events of the run (series/events.csv, run/run.hpp), one warning line each: the nine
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
    warnings.push_back(
        fmt::format("{}:{}: the invariant monitor ({} {}): {}", path.string(), n, cells[3], cells[2], message));
  }
}

// A series of the run directory with its rows in time order. A series that a resumed run continued without cutting
// it back to the checkpoint (`resume` cuts it back; a series appended to by other means may not be) holds the rows
// after the checkpoint twice: the second time they start again at the time of a row already there, to the bit (the
// same steps from the same state), and supersede the rows from that time on. Any other row that is not after the
// one before, or whose t is not a number, is an InputError naming its line. A gap of more than kGapIntervals
// sampling intervals (rows lost, or series_interval changed) goes into `warnings`.
constexpr double kGapIntervals = 5;
CsvTable read_series(const fs::path& path, std::vector<std::string>& warnings) {
  CsvTable csv = read_csv_table(path.string());
  const std::vector<double>& t = csv["t"];
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) {
      throw InputError(fmt::format("{}:{}: t is not a number ({})", path.string(), csv.lines[i], t[i]));
    }
    if (!keep.empty() && !(t[i] > t[keep.back()])) {
      const auto again =
          std::lower_bound(keep.begin(), keep.end(), t[i], [&](std::size_t k, double tq) { return t[k] < tq; });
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
      warnings.push_back(
          fmt::format("{}:{}: no rows from t = {:.6g} s to t = {:.6g} s, a gap of {:.3g} s ({:.3g} "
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

// ---- the analysis -----------------------------------------------------------------------------------------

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
      throw InputError(fmt::format("{}: {} is not a number at t = {:g} s", f.path, column,
                                   r.t[static_cast<std::size_t>(bad - v.begin())]));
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
    throw InputError(
        fmt::format("{}: no waves found from t = {:g} s (the series covers t = {:g} to {:g} s, "
                    "T = {:g} s){}",
                    f.path, r.options.t_from, r.t_first, r.t_last, r.period,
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
// The gauge or probe of the case a column of a series is of; none if the case no longer names it.
template <class Spec>
const Spec* spec_named(const std::vector<Spec>& specs, const std::string& name) {
  for (const Spec& s : specs) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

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
    r.separation_note = fmt::format(
        "the first harmonic carries only {:.0f} % of the variance of η at {}, not a "
        "regular wave but a transient or noise",
        total_var > 0 ? 100 * harmonic_var / total_var : 0.0, where);
  } else if (!(whole->coefficient <= RunAnalysis::kMaxReflection)) {
    r.separation_note = fmt::format(
        "K_r = {:.2f} > {}, more reflected than incident, not a steady train of "
        "incident and reflected waves",
        whole->coefficient, RunAnalysis::kMaxReflection);
  } else if (!(std::abs(first - second) <= RunAnalysis::kSteadyIncident * 0.5 * (first + second))) {
    r.separation_note = fmt::format(
        "the incident height is not steady: H_I = {:.4f} m over {:g}–{:g} s, {:.4f} m "
        "over {:g}–{:g} s",
        first, t0, mid, second, mid, t1);
  } else {
    r.incident = whole;
    r.incident_halves = {first, second};
    r.separation_gauges = names;
    r.incident_steady_height =
        steady_wave_height_with_first_harmonic(whole->incident, r.period, r.depth, r.gravity).value_or(kNaN);
  }
}

void analyze_gauges(RunAnalysis& r, const CsvTable& g, const Case& c) {
  if (g["t"].empty()) return;  // a header without rows: a run stopped before its first sample
  for (const std::string& name : g.columns) {
    if (name == "t") continue;
    GaugeHeights h;
    h.name = name;
    const GaugeSpec* spec = spec_named(c.gauges, name);
    h.x = spec ? spec->x : kNaN;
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

void analyze_levels(RunAnalysis& r, const CsvTable& g, const Case& c) {
  if (g["t"].empty()) return;
  for (const std::string& name : g.columns) {
    if (name == "t") continue;
    const GaugeSpec* spec = spec_named(c.gauges, name);
    GaugeLevels l{name, spec ? spec->x : kNaN, kNaN, kNaN, g[name].back()};
    for (double v : g[name]) {
      if (!std::isfinite(v)) continue;  // a dry gauge
      l.min = std::isfinite(l.min) ? std::min(l.min, v) : v;
      l.max = std::isfinite(l.max) ? std::max(l.max, v) : v;
    }
    r.levels.push_back(l);
  }
}

void analyze_pressure_probes(RunAnalysis& r, const CsvTable& p, const Case& c) {
  const std::vector<double>& t = p["t"];
  if (t.empty()) return;
  for (const std::string& name : p.columns) {
    if (name == "t") continue;
    const PressureProbeSpec* spec = spec_named(c.pressure_probes, name);
    const std::vector<double>& v = p[name];
    const auto top = std::max_element(v.begin(), v.end());  // the first of equal maxima
    r.pressure_probes.push_back({name, spec ? spec->x : kNaN, spec ? spec->z : kNaN, *top,
                                 t[static_cast<std::size_t>(top - v.begin())], v.back()});
  }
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

// The gauge pressure at which water at 20 °C boils: the standard atmosphere, 101 325 Pa, less the vapour
// pressure, 2 339 Pa (IAPWS-95, Wagner & Pruss 2002). A control volume's mean pressure below it is no
// pressure water in a flume holds: fluid particles in tension (a film or spray torn off the face at an impact,
// the equation of state's negative branch) alone in the volume.
constexpr double kCavitationGaugePressure = -(101325.0 - 2339.0);  // [Pa]

// One warning per event — the samples in which some element's raw mean pressure is below
// kCavitationGaugePressure, less than a tenth of a period apart (a drop running down the face passes from
// element to element) —: when, where, how low, and the two force estimates over that time (the control
// volumes' takes the tension as a pull on the caisson, the wall reaction does not).
void warn_pressure_below_cavitation(RunAnalysis& r, const CsvTable& p,
                                    const std::vector<const std::vector<double>*>& cols) {
  struct Event {
    double t0, t1, z_lo, z_hi, p_low, z_low, t_low;
    std::size_t samples = 0;
  };
  const std::vector<double>& t = p["t"];
  const double gap = 0.1 * (r.period > 0 ? r.period : 1.0);
  std::vector<Event> events;
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double v = (*cols[k])[i];
      if (!(v < kCavitationGaugePressure)) continue;
      const double z = r.element_z[k];
      if (events.empty() || t[i] - events.back().t1 > gap) events.push_back({t[i], t[i], z, z, v, z, t[i]});
      Event& e = events.back();
      e.t1 = t[i];
      e.z_lo = std::min(e.z_lo, z);
      e.z_hi = std::max(e.z_hi, z);
      if (v < e.p_low) {
        e.p_low = v;
        e.z_low = z;
        e.t_low = t[i];
      }
      ++e.samples;
    }
  }
  for (const Event& e : events) {
    // The force series' samples over the event (r.t is in time order).
    const auto lo = static_cast<std::ptrdiff_t>(std::lower_bound(r.t.begin(), r.t.end(), e.t0) - r.t.begin());
    const auto hi = static_cast<std::ptrdiff_t>(std::upper_bound(r.t.begin(), r.t.end(), e.t1) - r.t.begin());
    std::string forces;
    if (lo < hi) {
      forces = fmt::format("; the control-volume force goes down to {:.4g} N/m",
                           *std::min_element(r.cv_raw.begin() + lo, r.cv_raw.begin() + hi));
      if (r.has_wall) {
        const auto [w_lo, w_hi] = std::minmax_element(r.wall_raw.begin() + lo, r.wall_raw.begin() + hi);
        forces += fmt::format(", the wall reaction stays within {:.4g} to {:.4g} N/m", *w_lo, *w_hi);
      }
    }
    const std::string where = e.z_lo == e.z_hi
                                  ? fmt::format("the control volume at z = {:.4g} m holds", e.z_lo)
                                  : fmt::format("the control volumes at z = {:.4g}–{:.4g} m hold", e.z_lo, e.z_hi);
    r.warnings.push_back(fmt::format(
        "{}: {} a mean pressure below water's cavitation limit ({:.1f} kPa gauge) from t = {:.6g} to {:.6g} s "
        "({} samples), lowest {:.1f} kPa at z = {:.4g} m, t = {:.6g} s: fluid particles in tension (torn off the "
        "face at an impact) alone in the volume, not a pressure on the caisson{}",
        p.path, where, kCavitationGaugePressure / 1e3, e.t0, e.t1, e.samples, e.p_low / 1e3, e.z_low, e.t_low, forces));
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
  warn_pressure_below_cavitation(r, p, cols);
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

}  // namespace

std::optional<FormulaComparison> breakwater_formulas(const RunAnalysis& r) {
  if (!r.section) return std::nullopt;
  const BreakwaterAssessment a =
      assess_breakwater(*r.section, r.height, r.period, 1.0, r.berm_width, r.rho0, r.gravity);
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
  if (incident) return std::isfinite(incident_steady_height) ? incident_steady_height : incident->incident;
  return structure_gauge ? gauges[*structure_gauge].mean : kNaN;
}

std::string RunAnalysis::structure_height_method() const {
  if (incident) return std::isfinite(incident_steady_height) ? "incident_steady" : "incident";
  return structure_gauge ? "gauge" : "none";
}

RunAnalysis analyze_run(const std::string& dir, const AnalyzeOptions& opt) {
  const fs::path d(dir);
  if (!fs::is_directory(d)) throw InputError(fmt::format("{}: no such run directory", dir));
  const fs::path case_path = required_file(d, "case.toml", "not a run directory");
  const Case c = load_case(case_path.string());
  const fs::path series = d / "series";
  const auto has = [&](const char* name) { return fs::is_regular_file(series / name); };
  const bool has_force = has("caisson_force.csv") || c.breakwater.has_value();  // a breakwater's run must have it
  if (has_force && !c.wavemaker) {
    throw InputError(
        fmt::format("{}: the case has no [wavemaker]: analyze needs the wave period to cut the "
                    "caisson force into waves",
                    case_path.string()));
  }
  if (!has_force && !has("gauges.csv") && !has("pressure_probes.csv")) {
    throw InputError(
        fmt::format("{}: nothing to analyse: no caisson force, gauge or pressure probe series", series.string()));
  }
  const Scene scene = build_scene(c);  // the depth, and the wave at that depth
  RunAnalysis r;
  r.dir = dir;
  r.name = c.name;
  r.options = opt;
  r.has_wave = scene.piston.has_value();
  r.depth = scene.sph.depth;
  if (r.has_wave) {
    r.height = scene.piston->wave.height;
    r.period = scene.piston->wave.period;
    r.depth = scene.piston->wave.depth;
    r.length = scene.piston->wave.length;
    r.height_factor = scene.piston->height_factor;
    r.wavemaker_order = scene.piston->order;
  }
  r.z_swl = scene.sph.z_swl;
  r.rho0 = c.sph.rho0;
  r.gravity = c.gravity;
  if (r.has_wave) {  // the target's steady wave, whatever the gauges show
    if (const std::optional<SteadyWave> w = steady_wave(r.height, r.period, r.depth, r.gravity)) {
      r.steady_first_harmonic_share = w->first_harmonic_share();
    }
  }
  r.breakwater = c.breakwater;
  r.section = scene.section;
  r.berm_width = scene.berm_width;

  if (has("events.csv")) read_events(series / "events.csv", r.warnings);
  if (has_force) {
    const fs::path force = required_file(series, "caisson_force.csv", "the caisson force series");
    r.has_force = true;
    analyze_force(r, read_series(force, r.warnings));
  }
  r.separation_note = "no gauge series (series/gauges.csv)";  // until analyze_gauges finds one
  if (has("gauges.csv")) {
    const CsvTable g = read_series(series / "gauges.csv", r.warnings);
    if (r.has_wave)
      analyze_gauges(r, g, c);
    else
      analyze_levels(r, g, c);
  }
  if (has("pressure_probes.csv"))
    analyze_pressure_probes(r, read_series(series / "pressure_probes.csv", r.warnings), c);
  if (has("diagnostics.csv")) {
    const CsvTable diag = read_series(series / "diagnostics.csv", r.warnings);
    if (diag.has("overtopping") && r.has_force) analyze_overtopping(r, diag);
  }
  if (r.has_force && has("caisson_pressure.csv")) {
    analyze_pressure(r, read_series(series / "caisson_pressure.csv", r.warnings));
  }
  if (r.has_force && has("caisson_force_variants.csv")) {
    analyze_variants(r, read_series(series / "caisson_force_variants.csv", r.warnings));
  }
  r.formulas = breakwater_formulas(r);
  return r;
}

}  // namespace wavesph
