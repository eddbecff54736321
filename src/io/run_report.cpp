#include "io/run_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/csv_series.hpp"
#include "io/json_writer.hpp"
#include "io/report_text.hpp"

namespace fs = std::filesystem;

namespace wavesph {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double value_or_nan(const std::optional<Peak>& p) { return p ? p->value : kNaN; }
double time_or_nan(const std::optional<Peak>& p) { return p ? p->t : kNaN; }

std::string stats_row(const std::string& label, const PeakStats& s) {
  return fmt::format("| {} | {} | {} | {} | {} | {} |\n", label, s.count, num(s.mean, 1), num(s.std, 1), num(s.max, 1),
                     num(s.min, 1));
}

// The formulas block of a run with a [breakwater]: breakwater_formulas() in summary.md (in summary.json:
// formulas_json, io/report_text.hpp).
std::string formulas_markdown(const std::optional<FormulaComparison>& f, const RunAnalysis& r) {
  std::string s = "## Formulas and loading regime\n\n";
  if (!f) {
    return s + "Not available: the scene gives no breakwater section for the formulas (io/geometry.hpp).\n\n";
  }
  s += fmt::format(
      "PROVERBS regime: **{}** with the target height H = {} m, **{}** with the measured height "
      "H = {} m (h_b* = {}, H_s* = {}, B* = {}).\n\n",
      f->regime_target, num(r.height, 4), f->regime_measured, num(r.structure_height(), 4), sig(f->h_b_star),
      sig(f->H_s_star), sig(f->B_star));
  s += fmt::format("| F [N/m] | target H_D = {} m | measured H_D = {} m |\n|---|---|---|\n", num(f->design_height, 4),
                   num(f->measured_height, 4));
  s += fmt::format("| Goda (1974/2000) | {} | {} |\n", num(f->goda_F, 1), num(f->goda_F_measured, 1));
  s += fmt::format("| Goda–Takahashi (1994) | {} (α_I = {}) | {} (α_I = {}) |\n", num(f->takahashi_F, 1),
                   sig(f->takahashi_alpha_I), num(f->takahashi_F_measured, 1), sig(f->takahashi_alpha_I_measured));
  s += fmt::format("\nSimulated F1: mean {} N/m, max {} N/m.\n\n", num(r.cv.f1.mean, 1), num(r.cv.f1.max, 1));
  return s;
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

// The caisson force's statistics.
std::string force_markdown(const RunAnalysis& r) {
  std::string s =
      "## Horizontal force on the caisson [N/m]\n\n| | waves | mean | std | max | min |\n|---|---|---|---|---|---|\n";
  s += stats_row("F1, control volume", r.cv.f1) + stats_row("F2, control volume", r.cv.f2);
  if (r.has_wall) s += stats_row("F1, wall reaction", r.wall.f1) + stats_row("F2, wall reaction", r.wall.f2);
  s += stats_row("raw maximum per wave, control volume", r.cv.raw_max);
  s += "\nF1, F2 from the filtered series (the raw impact peaks are higher and shorter); one row per wave in "
       "`waves.csv`.\n\n";
  return s;
}

// How the paddle's wave was set: the target wave or a calibrated factor of it, by first- or second-order
// wavemaker theory.
std::string paddle_sentence(const RunAnalysis& r) {
  const char* theory =
      r.wavemaker_order == 2 ? "second-order wavemaker theory (Madsen 1971)" : "first-order wavemaker theory";
  if (r.height_factor == 1.0) return fmt::format(" The paddle made the target wave by {}; no calibration.", theory);
  return fmt::format(" The paddle made {:.4f} × the target (wavemaker.height_factor, from `wavesph calibrate`) by {}.",
                     r.height_factor, theory);
}

// H_I beside the steady nonlinear wave: the first harmonic a correct wave of the target height has, and the
// crest-to-trough height of the steady wave with H_I's first harmonic.
std::string steady_wave_sentence(const RunAnalysis& r) {
  std::string s;
  if (std::isfinite(r.steady_first_harmonic_share)) {
    s += fmt::format(
        " The steady wave of height H (Fourier approximation of the stream function, Rienecker & Fenton 1981) "
        "has a first harmonic of {:.3f} H.",
        r.steady_first_harmonic_share);
  }
  if (std::isfinite(r.incident_steady_height)) {
    s += fmt::format(
        " The steady wave whose first harmonic is H_I is {} m from crest to trough, {:.2f} × the target: the "
        "measured height the formulas and the sweep take.",
        num(r.incident_steady_height, 4), r.incident_steady_height / r.height);
  } else {
    s += " No steady wave has H_I as its first harmonic: the formulas and the sweep take H_I itself.";
  }
  return s;
}

// The wave heights at the gauges and the incident and reflected waves (a run with a wavemaker).
std::string gauges_markdown(const RunAnalysis& r) {
  std::string s = "## Wave heights at the gauges (zero up-crossing)\n\n";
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
      s += fmt::format(
          "\nIncident and reflected waves, from the first harmonic at {} (the gauges where the depth is "
          "d; least squares of Mansard & Funke 1980, for two gauges that of Goda & Suzuki 1976): "
          "H_I = {} m ({} and {} m over the two halves of the window), H_R = {} m, K_r = {:.3f}.\n",
          fmt::join(r.separation_gauges, ", "), num(w.incident, 4), num(r.incident_halves[0], 4),
          num(r.incident_halves[1], 4), num(w.reflected, 4), w.coefficient);
      s += fmt::format(
          "\nHeight reaching the structure: the incident H_I = {} m, {:.2f} × the target (a "
          "first-harmonic height). The zero-crossing heights above hold the reflected wave too, and "
          "near a node of the standing wave a gauge counts two waves a period.{}{}\n\n",
          num(w.incident, 4), w.incident / r.height, steady_wave_sentence(r), paddle_sentence(r));
    } else {
      s += fmt::format("\nIncident and reflected waves not separated: {}.\n", r.separation_note);
      if (r.structure_gauge) {
        const GaugeHeights& g = r.gauges[*r.structure_gauge];
        s += fmt::format(
            "\nHeight reaching the structure: H = {} m at {} (the gauge nearest the structure), "
            "{:.2f} × the target; it holds the reflected wave too.{}\n",
            num(g.mean, 4), g.name, g.mean / r.height, paddle_sentence(r));
      }
      s += "\n";
    }
  }
  return s;
}

// The gauges' level ranges (a run without a wavemaker).
std::string levels_markdown(const RunAnalysis& r) {
  std::string s =
      "## Free surface at the gauges\n\nη = z_s − d [m]; the series in `series/gauges.csv`.\n\n"
      "| gauge | x [m] | η min | η max | η at the end |\n|---|---|---|---|---|\n";
  for (const GaugeLevels& l : r.levels) {
    s += fmt::format("| {} | {} | {} | {} | {} |\n", l.name, num(l.x, 3), num(l.min, 4), num(l.max, 4), num(l.last, 4));
  }
  return s + "\n";
}

// The pressure probes' peaks.
std::string probes_markdown(const RunAnalysis& r) {
  const double scale = r.rho0 * r.gravity * r.depth;
  std::string s = fmt::format(
      "## Pressure probes\n\nThe kernel-weighted pressure of the fluid around each point (src/physics/"
      "point_pressure.hpp), sampled every output time (`series/pressure_probes.csv`, plot `pressure_probes.png`); "
      "ρ0 g d = {} Pa.\n\n| probe | x [m] | z [m] | P max [Pa] | at t [s] | P max / (ρ0 g d) | P at the end [Pa] |\n"
      "|---|---|---|---|---|---|---|\n",
      num(scale, 1));
  for (const ProbePeak& p : r.pressure_probes) {
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", p.name, num(p.x, 4), num(p.z, 4), num(p.max, 1),
                     num(p.t_max, 4), num(p.max / scale, 3), num(p.last, 1));
  }
  return s + "\n";
}

std::string run_markdown(const RunAnalysis& r) {
  std::size_t counted = 0;
  for (const WaveRow& w : r.waves) counted += w.counted;
  std::string s = fmt::format("# Analysis of {}\n\nRun directory `{}`.\n\n", r.name, r.dir);
  if (r.has_wave) {
    s += fmt::format("Target wave: H = {} m, T = {:g} s in d = {} m; L = {} m (linear theory).\n", num(r.height, 4),
                     r.period, num(r.depth, 4), num(r.length, 4));
  } else {
    s += fmt::format("No wavemaker; still-water depth d = {} m (the highest top of the fluid).\n", num(r.depth, 4));
  }
  if (r.breakwater) {
    const BreakwaterSpec& b = *r.breakwater;
    s += fmt::format(
        "Breakwater: mound toe x = {} m, mound height {} m, berm {} m, caisson face x = {} m, crest "
        "z = {} m; control volumes l_int = {} m, d_int = {} m, dy = {} m.\n",
        sig(b.toe_x), sig(b.mound_height), sig(b.berm_width), sig(b.face_x), sig(b.crest_z), sig(b.l_int), sig(b.d_int),
        sig(b.dy));
  }
  if (r.has_force) {
    s += fmt::format(
        "Force series: {} samples every {:.4g} s, t = {:g} to {:g} s; {} whole waves, {} from t = {:g} s "
        "in the statistics.\n",
        r.samples, r.dt, r.t_first, r.t_last, r.waves.size(), counted, r.options.t_from);
  }
  s += "\n";
  if (!r.warnings.empty()) {
    s += "## Warnings\n\n";
    for (const std::string& w : r.warnings) s += fmt::format("- {}\n", w);
    s += "\n";
  }

  if (r.has_force) s += force_markdown(r);
  if (r.has_wave)
    s += gauges_markdown(r);
  else if (!r.levels.empty())
    s += levels_markdown(r);
  if (!r.pressure_probes.empty()) s += probes_markdown(r);
  if (!r.has_force) return s;  // the rest is of the caisson force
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
    s += fmt::format(
        "Wave {}, t = {:.3f} s (F1 = {} N/m). Hydrostatic: ρg(z_swl − z), the still water.\n\n| z [m] | "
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
  if (r.breakwater) s += formulas_markdown(r.formulas, r);
  if (!r.variants.empty()) {
    s += "## Sensitivity to the control volumes\n\nThe force of other control volumes "
         "(`[[breakwater.force.variant]]`, depth l_int, height d_int, element dy in m), cut into the same waves:\n\n";
    s += "| control volumes | waves | mean | std | max | min |\n|---|---|---|---|---|---|\n";
    s += stats_row(
        fmt::format("F1, l_int = {}, d_int = {}, dy = {} (this run's)", sig(r.breakwater ? r.breakwater->l_int : kNaN),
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
  if (r.has_wave) {
    j.begin_object("wave").field("height", r.height).field("period", r.period).field("depth", r.depth);
    j.field("length", r.length).field("height_factor", r.height_factor).field("order", r.wavemaker_order);
    j.end_object();
  } else {
    j.null_field("wave");
  }
  j.begin_object("fluid").field("rho0", r.rho0).field("gravity", r.gravity).field("z_swl", r.z_swl);
  j.field("depth", r.depth).end_object();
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
  if (r.has_force) {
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
  } else {
    j.null_field("force");
  }
  j.begin_array("gauges");
  for (const GaugeHeights& g : r.gauges) {
    j.begin_object().field("name", g.name).field("x", g.x).field("count", g.count).field("H_mean", g.mean);
    j.field("H_std", g.std).field("H_max", g.max).field("T_mean", g.period).end_object();
  }
  j.end_array();
  j.begin_array("levels");
  for (const GaugeLevels& l : r.levels) {
    j.begin_object().field("name", l.name).field("x", l.x).field("eta_min", l.min).field("eta_max", l.max);
    j.field("eta_last", l.last).end_object();
  }
  j.end_array();
  j.begin_array("pressure_probes");
  for (const ProbePeak& p : r.pressure_probes) {
    j.begin_object().field("name", p.name).field("x", p.x).field("z", p.z).field("p_max", p.max);
    j.field("t_max", p.t_max).field("p_last", p.last).end_object();
  }
  j.end_array();
  j.begin_object("incident_reflected").field("separated", r.incident.has_value());
  j.begin_array("gauges");
  for (const std::string& name : r.separation_gauges) j.item(name);
  j.end_array();
  j.field("first_harmonic_share_of_steady_wave", r.steady_first_harmonic_share);
  if (r.incident) {
    j.field("H_I", r.incident->incident).field("H_R", r.incident->reflected).field("K_r", r.incident->coefficient);
    j.field("H_I_steady_crest_to_trough", r.incident_steady_height);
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
    if (r.has_wall)
      csv.row({r.t[i], r.cv_raw[i], r.cv_filtered[i], r.wall_raw[i], r.wall_filtered[i]});
    else
      csv.row({r.t[i], r.cv_raw[i], r.cv_filtered[i]});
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

}  // namespace

void write_run_report(const RunAnalysis& r) {
  const fs::path out = fs::path(r.dir) / "report";
  make_dir(out);
  write_text(out / "summary.md", run_markdown(r));
  write_text(out / "summary.json", run_json(r));
  std::error_code ec;
  if (r.has_force) {
    write_waves_csv(r, out / "waves.csv");
    write_force_csv(r, out / "force.csv");
  } else {
    fs::remove(out / "waves.csv", ec);
    fs::remove(out / "force.csv", ec);
  }
  if (!r.f1_profiles.empty())
    write_profiles_csv(r, out / "pressure_F1.csv");
  else
    fs::remove(out / "pressure_F1.csv", ec);
}

}  // namespace wavesph
