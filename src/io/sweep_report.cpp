#include "io/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/json_writer.hpp"
#include "io/report_text.hpp"

namespace fs = std::filesystem;

namespace wavesph {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t counted_waves(const RunAnalysis& r) {
  std::size_t n = 0;
  for (const WaveRow& w : r.waves) n += w.counted;
  return n;
}

double overtopping_per_wave(const RunAnalysis& r) {
  const std::size_t n = counted_waves(r);
  return r.has_overtopping && n ? r.overtopping_counted / static_cast<double>(n) : kNaN;
}

// The incident wave separated at the gauges in front of the structure: its first-harmonic height over the
// target's, and the reflection coefficient (NaN where the waves were not separated).
double incident_height(const RunAnalysis& r) { return r.incident ? r.incident->incident : kNaN; }
double incident_share(const RunAnalysis& r) { return incident_height(r) / r.height; }
double reflection(const RunAnalysis& r) { return r.incident ? r.incident->coefficient : kNaN; }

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

}  // namespace

std::string default_sweep_dir(const std::string& first_run_dir) {
  fs::path p = fs::absolute(fs::path(first_run_dir)).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();  // a trailing '/'
  return (p.parent_path() / "sweep_report").string();
}

void check_sweep_runs(const std::vector<RunAnalysis>& runs) {
  for (const RunAnalysis& r : runs) {
    if (!r.has_force) {
      throw InputError(fmt::format(
          "{}: no caisson force series: a sweep of several runs compares their force maxima (analyze it alone)",
          r.dir));
    }
  }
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

  std::string md = fmt::format(
      "# Sweep of {} runs\n\nForces in N/m (filtered series, waves from t = {:g} s); heights "
      "in m; overtopping in m²/m per wave. Each run's own report: DIR/report/summary.md.\n\n",
      runs.size(), runs.front().options.t_from);
  md +=
      "| run | d | H | T [s] | order | H_I / H | K_r | H at structure (measured as) | waves | F1 mean | F1 std | "
      "F1 max | F2 mean | F2 std | F2 max | F2 waves | overtopping |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string not_separated;
  for (const RunAnalysis* r : sorted) {
    md += fmt::format("| {} | {} | {} | {:g} | {} | {} | {} | {} ({}) | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                      r->name, num(r->depth, 3), num(r->height, 3), r->period, r->wavemaker_order,
                      num(incident_share(*r), 3), num(reflection(*r), 2), num(r->structure_height(), 4),
                      r->structure_height_method(), counted_waves(*r), num(r->cv.f1.mean, 1), num(r->cv.f1.std, 1),
                      num(r->cv.f1.max, 1), num(r->cv.f2.mean, 1), num(r->cv.f2.std, 1), num(r->cv.f2.max, 1),
                      r->cv.f2.count, sig(overtopping_per_wave(*r)));
    if (!r->incident) not_separated += fmt::format("- {}: {}\n", r->name, r->separation_note);
  }
  md +=
      "\nThe order is the wavemaker's generation: 1 (first order) or 2 (with Madsen's second-order motion). "
      "H_I is the incident wave's first-harmonic height, separated from the reflected wave (K_r) at the "
      "gauges in front of the structure; the height at the structure is the crest-to-trough height of the "
      "steady wave with that first harmonic (incident_steady), H_I itself (incident) or, where the waves are "
      "not separated, the zero-crossing height at the gauge nearest the structure (gauge; none without gauges).\n\n";
  if (!not_separated.empty()) md += "Not separated:\n\n" + not_separated + "\n";
  for (const auto& [key, group] : groups(sorted, height, depth)) {
    md += fmt::format("## Against depth, H = {} m\n\n", num(group.front()->height, 3));
    md += sweep_table(
              group, "d [m]", [](const RunAnalysis& r) { return r.depth; }, formulas) +
          "\n";
  }
  for (const auto& [key, group] : groups(sorted, depth, height)) {
    std::vector<const RunAnalysis*> by_height = group;
    std::stable_sort(by_height.begin(), by_height.end(),
                     [](const RunAnalysis* a, const RunAnalysis* b) { return a->height < b->height; });
    md += fmt::format("## Against wave height, d = {} m\n\n", num(group.front()->depth, 3));
    md += sweep_table(
              by_height, "H [m]", [](const RunAnalysis& r) { return r.height; }, formulas) +
          "\n";
  }
  if (!formulas) md += "The Goda / Goda–Takahashi forces and the PROVERBS regime are not available in this build.\n";
  write_text(out / "summary.md", md);

  std::string csv =
      "run,dir,depth,height,period,H_structure,H_structure_method,waves,F1_mean,F1_std,F1_max,"
      "F1_min,F2_count,F2_mean,F2_std,F2_max,F2_min,overtopping_per_wave,goda_F,takahashi_F,"
      "goda_F_measured,takahashi_F_measured,H_I,K_r,first_harmonic_share_of_steady_wave,wavemaker_order\n";
  JsonWriter j;
  j.begin_object().field("t_from", runs.front().options.t_from).begin_array("runs");
  for (const RunAnalysis* r : sorted) {
    csv += fmt::format("{},{}", csv_text(r->name), csv_text(r->dir));
    for (double v : {r->depth, r->height, r->period, r->structure_height()}) csv += fmt::format(",{}", v);
    csv += ",";
    csv += r->structure_height_method();
    for (double v : {static_cast<double>(counted_waves(*r)), r->cv.f1.mean, r->cv.f1.std, r->cv.f1.max, r->cv.f1.min,
                     static_cast<double>(r->cv.f2.count), r->cv.f2.mean, r->cv.f2.std, r->cv.f2.max, r->cv.f2.min,
                     overtopping_per_wave(*r), goda_F(*r), takahashi_F(*r), goda_F_measured(*r),
                     takahashi_F_measured(*r), incident_height(*r), reflection(*r), r->steady_first_harmonic_share}) {
      csv += fmt::format(",{}", v);
    }
    csv += fmt::format(",{}", r->wavemaker_order);
    csv += "\n";
    j.begin_object().field("name", r->name).field("dir", r->dir).field("depth", r->depth).field("height", r->height);
    j.field("period", r->period)
        .field("wavemaker_order", r->wavemaker_order)
        .field("H_structure", r->structure_height());
    j.field("H_structure_method", r->structure_height_method()).field("waves", counted_waves(*r));
    j.field("H_I", incident_height(*r)).field("K_r", reflection(*r));
    j.field("first_harmonic_share_of_steady_wave", r->steady_first_harmonic_share);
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

}  // namespace wavesph
