// `analyze_run` on synthetic run directories whose answers are known (synthetic_run.hpp): the force maxima,
// the gauges' heights and the incident and reflected waves, the overtopping per wave, the pressure profile at
// F1, the formulas with a breakwater; the series' rows out of order, gaps, and the one-line errors.
#include "analysis/run_analysis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/synthetic_run.hpp"
#include "core/error.hpp"
#include "io/case_file.hpp"
#include "io/csv_series.hpp"
#include "io/csv_table.hpp"
#include "io/run_report.hpp"
#include "physics/linear_waves.hpp"
#include "physics/steady_wave.hpp"

namespace fs = std::filesystem;

namespace wavesph {
namespace {

using namespace wavesph::testing;

// The filtered force's highest sample within 0.1 s of t0.
double filtered_peak(const RunAnalysis& r, double t0) {
  double best = -1e300;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (std::abs(r.t[i] - t0) <= 0.1) best = std::max(best, r.cv_filtered[i]);
  }
  return best;
}

TEST(AnalyzeRun, ForceMaximaHeightsOvertoppingAndPressureOfASyntheticRun) {
  const std::string dir = synthetic_run("one");
  const RunAnalysis r = analyze_run(dir, {});
  // The repeated rows of the resume and the half-written line are gone.
  ASSERT_EQ(r.samples, 3001u);
  for (std::size_t i = 1; i < r.t.size(); ++i) ASSERT_GT(r.t[i], r.t[i - 1]);
  EXPECT_NEAR(r.dt, kDt, 1e-12);
  EXPECT_EQ(r.name, "one");
  EXPECT_NEAR(r.height, 0.10, 1e-12);
  EXPECT_NEAR(r.period, kT, 1e-12);
  EXPECT_NEAR(r.depth, 0.326, 1e-9);
  EXPECT_NEAR(r.z_swl, 0.326, 1e-9);  // the bed at z = 0
  EXPECT_NEAR(r.length, 2.0232, 1e-3);
  EXPECT_FALSE(r.breakwater);

  // Whole waves between the troughs; the ones starting from 10 s are counted.
  ASSERT_GE(r.waves.size(), 21u);
  std::vector<double> f1, f2;
  std::size_t counted = 0;
  for (const WaveRow& w : r.waves) {
    ASSERT_TRUE(w.cv.f1 && w.cv.f2) << w.index;
    const int k = static_cast<int>(std::lround((w.cv.f1->t - 0.30) / kT));
    EXPECT_NEAR(w.cv.f1->t, k * kT + 0.30 + 0.5 * kDt, 0.011) << w.index;
    EXPECT_NEAR(w.cv.f2->t, k * kT + 0.75 + 0.5 * kDt, 0.011) << w.index;
    EXPECT_DOUBLE_EQ(w.cv.f1->value, filtered_peak(r, k * kT + 0.30));
    EXPECT_DOUBLE_EQ(w.cv.f2->value, filtered_peak(r, k * kT + 0.75));
    EXPECT_NEAR(w.cv.f1->value - kBase, 0.47 * f1_amplitude(k), 0.02 * f1_amplitude(k));  // the filter halves it
    ASSERT_TRUE(w.wall.f1 && w.wall.f2);
    EXPECT_NEAR(w.wall.f1->value, 0.9 * w.cv.f1->value, 1e-9 * w.cv.f1->value);
    EXPECT_NEAR(w.raw_max, kBase + f1_amplitude(k), 1.0);
    EXPECT_EQ(w.counted, w.t_start >= 10.0);
    EXPECT_NEAR(w.overtopping, overtopping_of(k), 1e-9) << w.index;
    if (!w.counted) continue;
    ++counted;
    f1.push_back(w.cv.f1->value);
    f2.push_back(w.cv.f2->value);
  }
  ASSERT_GE(counted, 14u);
  const PeakStats s1 = peak_stats(f1), s2 = peak_stats(f2);
  EXPECT_EQ(r.cv.f1.count, counted);
  EXPECT_DOUBLE_EQ(r.cv.f1.mean, s1.mean);
  EXPECT_DOUBLE_EQ(r.cv.f1.std, s1.std);
  EXPECT_DOUBLE_EQ(r.cv.f1.max, s1.max);
  EXPECT_DOUBLE_EQ(r.cv.f2.min, s2.min);
  EXPECT_EQ(r.cv.f2.count, counted);
  EXPECT_NEAR(r.wall.f1.mean, 0.9 * s1.mean, 1e-9 * s1.mean);
  EXPECT_NEAR(r.cv.raw_max.max, kBase + 1000, 1.0);

  // Gauges: the local heights of the standing wave; the structure's gauge is the last (largest x). All four
  // stand on the flume's level bed, so the separation uses them all and gives back the incident and the
  // reflected wave (a pure first harmonic: exact to the rounding of the series, written with 17 digits),
  // and the height reaching the structure is the incident one.
  ASSERT_EQ(r.gauges.size(), 4u);
  const double k = 2 * std::numbers::pi / r.length;
  for (std::size_t g = 0; g < 4; ++g) {
    EXPECT_NEAR(r.gauges[g].mean, gauge_height(r.gauges[g].x, k), 2e-4) << r.gauges[g].name;
    EXPECT_NEAR(r.gauges[g].period, kT, 0.01);
    EXPECT_GE(r.gauges[g].count, 14u);
  }
  ASSERT_TRUE(r.structure_gauge);
  EXPECT_EQ(r.gauges[*r.structure_gauge].name, "WALL");
  EXPECT_EQ(r.separation_gauges, (std::vector<std::string>{"G1", "G2", "G3", "WALL"}));
  ASSERT_TRUE(r.incident);
  EXPECT_NEAR(r.incident->incident, 2 * kIncident, 1e-9);
  EXPECT_NEAR(r.incident->reflected, 2 * kReflected, 1e-9);
  EXPECT_NEAR(r.incident->coefficient, kReflected / kIncident, 1e-8);
  EXPECT_NEAR(r.incident_halves[0], 2 * kIncident, 1e-9);
  EXPECT_NEAR(r.incident_halves[1], 2 * kIncident, 1e-9);
  // The height reaching the structure is the steady wave's (crest to trough) whose first harmonic is H_I:
  // higher than H_I, and its first harmonic H_I.
  EXPECT_DOUBLE_EQ(r.structure_height(), r.incident_steady_height);
  EXPECT_EQ(r.structure_height_method(), "incident_steady");
  EXPECT_GT(r.structure_height(), r.incident->incident);
  const std::optional<SteadyWave> steady = steady_wave(r.structure_height(), kT, r.depth, r.gravity);
  ASSERT_TRUE(steady);
  EXPECT_NEAR(2 * steady->harmonics[0], r.incident->incident, 1e-9);
  EXPECT_NEAR(r.steady_first_harmonic_share, steady_wave(r.height, kT, r.depth, r.gravity)->first_harmonic_share(),
              1e-12);

  ASSERT_TRUE(r.has_overtopping);
  double expected = 0;
  for (const WaveRow& w : r.waves) expected += w.counted ? w.overtopping : 0;
  EXPECT_NEAR(r.overtopping_counted, expected, 1e-12);

  // The pressure at each F1 is the filtered profile, which integrates to the filtered force.
  ASSERT_EQ(r.element_z.size(), static_cast<std::size_t>(kElements));
  EXPECT_NEAR(r.element_z[0], kZ0 + 0.5 * kDy, 1e-9);
  ASSERT_EQ(r.f1_profiles.size(), counted);
  ASSERT_TRUE(r.largest_f1);
  const PressureProfile& big = r.f1_profiles[*r.largest_f1];
  EXPECT_DOUBLE_EQ(r.waves[big.wave].cv.f1->value, r.cv.f1.max);
  double integral = 0, hydrostatic = 0;  // Σ P_e dy, and its still-water part
  for (int j = 0; j < kElements; ++j) {
    const double p_hydro = 1000 * 9.81 * std::max(0.0, 0.326 - element_z(j));
    integral += big.p_filtered[static_cast<std::size_t>(j)] * kDy;
    hydrostatic += p_hydro * kDy;
    EXPECT_NEAR(big.p_filtered[static_cast<std::size_t>(j)], p_hydro + (r.cv.f1.max - kBase) * shape(j) / shape_sum(),
                1e-6);
  }
  EXPECT_NEAR(integral, hydrostatic + r.cv.f1.max - kBase, 1e-6);
  EXPECT_FALSE(r.formulas);  // a flume without a breakwater: nothing to compare with
}

// Gauges that do not see a steady train of incident and reflected regular waves: the separation is
// refused, the report says why, and the height reaching the structure falls back to the structure's gauge.
TEST(AnalyzeRun, SeparationRefusedWithoutARegularIncidentAndReflectedWave) {
  const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/flume.toml", {"resolution.dx=0.05"});
  const double w = 2 * std::numbers::pi / kT, k = linear_wave(0.10, kT, 0.326, 9.81).k;
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.02);
  const auto with_gauges = [&](const std::string& name, auto eta) {
    const std::string dir = synthetic_run(name);
    CsvSeries g(dir + "/series/gauges.csv", {"t", "G1", "G2", "G3", "WALL"});
    for (int i = 0; i * kDt <= kEnd + 1e-9; ++i) {
      std::vector<double> row{i * kDt};
      for (const GaugeSpec& gauge : c.gauges) row.push_back(eta(i * kDt, gauge.x));
      g.row(row);
    }
    return analyze_run(dir, {});
  };
  // More reflected than incident (K_r = 1.5).
  const RunAnalysis more = with_gauges("more_reflected", [&](double t, double x) {
    return 0.02 * std::cos(w * t - k * x) + 0.03 * std::cos(w * t + k * x);
  });
  EXPECT_FALSE(more.incident);
  EXPECT_NE(more.separation_note.find("K_r = 1.50 > 1.2"), std::string::npos) << more.separation_note;
  EXPECT_TRUE(more.separation_gauges.empty());
  ASSERT_TRUE(more.structure_gauge);
  EXPECT_DOUBLE_EQ(more.structure_height(), more.gauges[*more.structure_gauge].mean);
  // Noise of 2 cm over a wave of 1 cm: the first harmonic holds 11 % of the variance.
  const RunAnalysis noisy =
      with_gauges("noisy", [&](double t, double x) { return 0.01 * std::cos(w * t - k * x) + noise(rng); });
  EXPECT_FALSE(noisy.incident);
  const std::size_t at = noisy.separation_note.find("the first harmonic carries only ");
  ASSERT_NE(at, std::string::npos) << noisy.separation_note;
  EXPECT_NEAR(std::stoi(noisy.separation_note.substr(at + 32)), 11, 2) << noisy.separation_note;  // 1/9 of the variance
  EXPECT_EQ(noisy.structure_height_method(), "gauge");
  write_run_report(noisy);
  EXPECT_NE(slurp(noisy.dir + "/report/summary.md").find("not separated: the first harmonic carries only"),
            std::string::npos);
  EXPECT_NE(slurp(noisy.dir + "/report/summary.json").find("\"separated\": false"), std::string::npos);
  // A train whose height grows over the window (a ramp still going on): the two halves differ.
  const RunAnalysis ramp = with_gauges(
      "ramping", [&](double t, double x) { return 0.05 * std::min(1.0, t / kEnd) * std::cos(w * t - k * x); });
  EXPECT_FALSE(ramp.incident);
  EXPECT_NE(ramp.separation_note.find("the incident height is not steady"), std::string::npos) << ramp.separation_note;
  // The target's steady wave is known whether or not the gauges' waves are separated.
  EXPECT_NEAR(ramp.steady_first_harmonic_share,
              steady_wave(ramp.height, kT, ramp.depth, ramp.gravity)->first_harmonic_share(), 1e-12);
  EXPECT_TRUE(std::isnan(ramp.incident_steady_height));
  // No gauge series at all.
  const std::string bare = synthetic_run("no_gauges");
  fs::remove(bare + "/series/gauges.csv");
  const RunAnalysis none = analyze_run(bare, {});
  EXPECT_FALSE(none.incident);
  EXPECT_EQ(none.separation_note, "no gauge series (series/gauges.csv)");
  EXPECT_EQ(none.structure_height_method(), "none");
  EXPECT_TRUE(std::isnan(none.structure_height()));
}

std::string error_of(const std::string& dir, double t_from = 10) {
  try {
    AnalyzeOptions opt;
    opt.t_from = t_from;
    analyze_run(dir, opt);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AnalyzeRun, OneLineErrors) {
  const std::string missing = (fs::path(WAVESPH_TEST_OUTPUT) / "analyze" / "no_such_run").string();
  EXPECT_EQ(error_of(missing), missing + ": no such run directory");
  const std::string empty = test_dir("empty");
  EXPECT_EQ(error_of(empty), empty + "/case.toml: missing (not a run directory)");
  const std::string dir = synthetic_run("errors");
  EXPECT_NE(error_of(dir, 40).find("caisson_force.csv: no waves found from t = 40 s (the series covers t = 0 to "
                                   "30 s, T = 1.3 s); an earlier --from may find some"),
            std::string::npos)
      << error_of(dir, 40);
  // A breakwater's run must have its force series; a flume's (no [breakwater]) is analysed without one.
  const std::string bw = synthetic_run("errors_breakwater", 0.326, 0.12, 1.0, "breakwater/case08.toml");
  fs::remove(bw + "/series/caisson_force.csv");
  EXPECT_EQ(error_of(bw), bw + "/series/caisson_force.csv: missing (the caisson force series)");
  fs::remove(dir + "/series/caisson_force.csv");
  EXPECT_EQ(error_of(dir), "");
  fs::remove(dir + "/series/gauges.csv");
  EXPECT_EQ(error_of(dir), dir + "/series: nothing to analyse: no caisson force, gauge or pressure probe series");
  for (const std::string& e : {error_of(missing), error_of(dir, 40)}) EXPECT_EQ(e.find('\n'), std::string::npos);
}

// A run without a caisson force: a flume's gauges give the wave heights as before; a dam break's (no
// wavemaker) the range of their levels; the pressure probes their peaks; the report has those sections and
// no force files, and summary.json has null force and wave.
TEST(AnalyzeRun, GaugesAndPressureProbesOfARunWithoutACaisson) {
  const std::string flume = synthetic_run("no_caisson_flume");
  fs::remove(flume + "/series/caisson_force.csv");
  fs::remove(flume + "/series/caisson_pressure.csv");
  const RunAnalysis f = analyze_run(flume, {});
  EXPECT_FALSE(f.has_force);
  EXPECT_TRUE(f.has_wave);
  ASSERT_FALSE(f.gauges.empty());
  for (const GaugeHeights& g : f.gauges)
    EXPECT_NEAR(g.mean, gauge_height(g.x, 2 * std::numbers::pi / f.length), 2e-3) << g.name;

  // The dam break with a gauge in the column and two probes: P rises to a peak of 5000 Pa at t = 0.43 s
  // at the first, 4000 Pa at t = 0.5 s at the second, and falls back; η falls from 0 to −0.2 m.
  const std::string dam = test_dir("no_caisson_dam");
  const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/dam_break_impact.toml");
  {
    std::ofstream(dam + "/case.toml") << resolved_toml(c);
    CsvSeries p(dam + "/series/pressure_probes.csv", {"t", "P1", "P2", "P3", "P4"});
    CsvSeries g(dam + "/series/gauges.csv", {"t", "H1"});
    for (int i = 0; i <= 1000; ++i) {
      const double t = 1e-3 * i;
      const auto bump = [&](double t0, double w, double a) { return a * std::exp(-std::pow((t - t0) / w, 2)); };
      p.row({t, bump(0.43, 0.005, 5000), bump(0.5, 0.02, 4000), 0.0, 100.0});
      g.row({t, 0.0 - 0.2 * t + 0.0});
    }
  }
  const RunAnalysis d = analyze_run(dam, {});
  EXPECT_FALSE(d.has_force);
  EXPECT_FALSE(d.has_wave);
  EXPECT_DOUBLE_EQ(d.depth, 0.3);
  ASSERT_EQ(d.pressure_probes.size(), 4u);
  EXPECT_EQ(d.pressure_probes[0].name, "P1");
  EXPECT_DOUBLE_EQ(d.pressure_probes[0].x, 1.61);
  EXPECT_DOUBLE_EQ(d.pressure_probes[0].z, 0.003);
  EXPECT_NEAR(d.pressure_probes[0].max, 5000, 1e-9);
  EXPECT_NEAR(d.pressure_probes[0].t_max, 0.43, 1e-12);
  EXPECT_NEAR(d.pressure_probes[1].max, 4000, 1e-9);
  EXPECT_NEAR(d.pressure_probes[1].t_max, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(d.pressure_probes[3].last, 100.0);
  ASSERT_EQ(d.levels.size(), 1u);
  EXPECT_DOUBLE_EQ(d.levels[0].x, 0.3);
  EXPECT_NEAR(d.levels[0].min, -0.2, 1e-12);
  EXPECT_NEAR(d.levels[0].max, 0.0, 1e-12);
  EXPECT_TRUE(d.gauges.empty());
  write_run_report(d);
  const std::string md = slurp(dam + "/report/summary.md");
  EXPECT_NE(md.find("| P1 | 1.6100 | 0.0030 | 5000.0 | 0.4300 | 1.699 |"), std::string::npos)
      << md;  // 5000/(1000·9.81·0.3)
  EXPECT_NE(md.find("| H1 | 0.300 | -0.2000 | 0.0000 | -0.2000 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("## Horizontal force"), std::string::npos) << md;
  EXPECT_EQ(md.find("## Formulas"), std::string::npos) << md;
  EXPECT_FALSE(fs::exists(dam + "/report/force.csv"));
  EXPECT_FALSE(fs::exists(dam + "/report/waves.csv"));
  const std::string js = slurp(dam + "/report/summary.json");
  EXPECT_NE(js.find("\"force\": null"), std::string::npos) << js;
  EXPECT_NE(js.find("\"wave\": null"), std::string::npos) << js;
}

// The force series of a synthetic run rewritten with the rows `times` (force_cv 150, force_wall 135).
void write_force_rows(const std::string& dir, const std::vector<double>& times) {
  CsvSeries f(dir + "/series/caisson_force.csv", {"t", "force_cv", "force_wall"});
  for (double t : times) f.row({t, force(t, 1), 0.9 * force(t, 1)});
}

std::vector<double> sample_times(int from, int to) {  // i·kDt for i in [from, to]
  std::vector<double> t;
  for (int i = from; i <= to; ++i) t.push_back(i * kDt);
  return t;
}

// Only a resumed run's rewrite (rows that start again at a time already there, to the bit) supersedes
// rows; rows out of order otherwise, or without a time, are refused naming the line; a gap is a warning.
TEST(AnalyzeRun, RowsOutOfOrderAreRefusedAndGapsReported) {
  const std::string dir = synthetic_run("order");
  std::vector<double> t = sample_times(0, 3000);
  std::swap(t[1500], t[1501]);  // 15.01 s before 15.00 s: line 1503 (the header is line 1) goes back
  write_force_rows(dir, t);
  const std::string swapped = error_of(dir);
  EXPECT_NE(swapped.find("caisson_force.csv:1503: t = 15"), std::string::npos) << swapped;
  EXPECT_NE(swapped.find("out of order"), std::string::npos) << swapped;

  write_force_rows(dir, sample_times(0, 3000));
  std::ofstream(dir + "/series/caisson_force.csv", std::ios::app) << "nan,150,135\n30.01,150,135\n";
  const std::string nan = error_of(dir);
  EXPECT_NE(nan.find("caisson_force.csv:3003: t is not a number"), std::string::npos) << nan;

  // 3 s without a row, from 12 to 15 s: analysed, with a warning in the report naming the file and line.
  std::vector<double> gap = sample_times(0, 1200), after = sample_times(1500, 3000);
  gap.insert(gap.end(), after.begin(), after.end());
  write_force_rows(dir, gap);
  const RunAnalysis r = analyze_run(dir, {});
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("caisson_force.csv:1203: no rows from t = 12 s to t = 15 s, a gap of 3 s"),
            std::string::npos)
      << r.warnings[0];
  write_run_report(r);
  const std::string md = slurp(dir + "/report/summary.md");
  EXPECT_NE(md.find("## Warnings\n\n- " + r.warnings[0]), std::string::npos) << md;
  EXPECT_NE(slurp(dir + "/report/summary.json").find("\"warnings\": ["), std::string::npos);
}

// A control volume whose mean pressure goes below water's cavitation limit (−99.0 kPa gauge) holds particles
// in tension, not a pressure on the caisson: a warning per event (the samples less than 0.1 T apart, over
// the elements a drop passes) names the elements, the time and the two force estimates. −98 kPa, above the
// limit, is not warned of.
TEST(AnalyzeRun, APressureBelowCavitationInAControlVolumeIsWarnedOf) {
  const std::string dir = synthetic_run("tension");
  const std::string path = dir + "/series/caisson_pressure.csv";
  CsvTable p = read_csv_table(path);
  const std::vector<double> t = p["t"];
  const auto set = [&](int element, double t0, double t1, double value) {
    std::vector<double>& v = p.data.at(p.columns[1 + static_cast<std::size_t>(element)]);
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] > t0 - 0.005 && t[i] < t1 + 0.005) v[i] = value;
    }
  };
  set(kElements - 1, 16.0, 16.2, -105000);  // the top element
  set(kElements - 1, 16.1, 16.1, -116900);
  set(0, 16.0, 16.2, -98000);                 // the lowest: above the limit
  set(kElements - 2, 16.21, 16.25, -105000);  // the drop runs on into the element below: the same event
  set(5, 25.0, 25.02, -100000);               // another, 9 s later
  {
    CsvSeries out(path, p.columns);
    for (std::size_t i = 0; i < t.size(); ++i) {
      std::vector<double> row;
      for (const std::string& c : p.columns) row.push_back(p.data.at(c)[i]);
      out.row(row);
    }
  }

  const RunAnalysis r = analyze_run(dir, {});
  ASSERT_EQ(r.warnings.size(), 2u);
  const std::string& w = r.warnings[0];
  EXPECT_NE(w.find(fmt::format("caisson_pressure.csv: the control volumes at z = {:.4g}–{:.4g} m hold a mean "
                               "pressure below water's cavitation limit (-99.0 kPa gauge) from t = 16 to 16.25 s "
                               "(26 samples), lowest -116.9 kPa at z = {:.4g} m, t = 16.1 s",
                               element_z(kElements - 2), element_z(kElements - 1), element_z(kElements - 1))),
            std::string::npos)
      << w;
  EXPECT_NE(w.find("the control-volume force goes down to"), std::string::npos) << w;
  EXPECT_NE(w.find("the wall reaction stays within"), std::string::npos) << w;
  EXPECT_NE(r.warnings[1].find(fmt::format("the control volume at z = {:.4g} m holds a mean pressure below water's "
                                           "cavitation limit (-99.0 kPa gauge) from t = 25 to 25.02 s (3 samples), "
                                           "lowest -100.0 kPa",
                                           element_z(5))),
            std::string::npos)
      << r.warnings[1];
}

TEST(AnalyzeRun, FormulasAndRegimeBesideTheMaximaWithABreakwater) {
  const std::string dir = synthetic_run("breakwater", 0.326, 0.12, 1.0, "breakwater/case08.toml");
  const RunAnalysis r = analyze_run(dir, {});
  ASSERT_TRUE(r.breakwater && r.section && r.formulas);
  // The same numbers as the formulas for case 8 with H_D = H (physics/breakwater_formulas.hpp; its tests
  // check them against the hand-worked example).
  const BreakwaterAssessment a = assess_breakwater(*r.section, 0.12, 1.3, 1.0, BermWidth::kEquivalent, 1000, 9.81);
  EXPECT_EQ(r.formulas->regime_target, regime_name(a.proverbs.regime));
  EXPECT_DOUBLE_EQ(r.formulas->goda_F, a.goda.F);
  EXPECT_DOUBLE_EQ(r.formulas->takahashi_F, a.takahashi.pressure.F);
  EXPECT_DOUBLE_EQ(r.formulas->design_height, 0.12);
  EXPECT_NEAR(r.formulas->h_b_star, 0.181 / 0.326, 1e-12);
  write_run_report(r);
  const std::string md = slurp(dir + "/report/summary.md");
  EXPECT_NE(md.find("PROVERBS regime: **slightly-breaking**"), std::string::npos) << md;
  EXPECT_NE(md.find("Goda–Takahashi (1994)"), std::string::npos);
  // SL3 (x = 3.94 m) stands on the mound's slope, 0.11 m above the bed: only SL1 and SL2 (2 cm past the toe,
  // 7 mm above the bed: the depth within 5 % of d) enter the separation. Their 0.28 m spacing is 0.14 L.
  EXPECT_EQ(r.separation_gauges, (std::vector<std::string>{"SL1", "SL2"}));
  ASSERT_TRUE(r.incident);
  EXPECT_NEAR(r.incident->incident, 2 * kIncident, 1e-9);
  EXPECT_NEAR(r.incident->coefficient, kReflected / kIncident, 1e-8);
  // Beside them the formulas for the measured height (here 0.10 m, the incident wave).
  const BreakwaterAssessment m =
      assess_breakwater(*r.section, r.structure_height(), 1.3, 1.0, BermWidth::kEquivalent, 1000, 9.81);
  EXPECT_DOUBLE_EQ(r.formulas->measured_height, r.structure_height());
  EXPECT_DOUBLE_EQ(r.formulas->goda_F_measured, m.goda.F);
  EXPECT_DOUBLE_EQ(r.formulas->takahashi_F_measured, m.takahashi.pressure.F);
  EXPECT_EQ(r.formulas->regime_measured, regime_name(m.proverbs.regime));
  EXPECT_LT(r.formulas->goda_F_measured, r.formulas->goda_F);  // a lower wave pushes less
  EXPECT_NE(md.find(fmt::format("| Goda (1974/2000) | {:.1f} | {:.1f} |", a.goda.F, m.goda.F)), std::string::npos)
      << md;

  // Other control volumes: the same force, and twice it, give the same and twice the statistics.
  {
    CsvSeries v(dir + "/series/caisson_force_variants.csv", {"t", "same", "double"});
    for (std::size_t i = 0; i < r.t.size(); ++i) v.row({r.t[i], r.cv_raw[i], 2 * r.cv_raw[i]});
  }
  const RunAnalysis rv = analyze_run(dir, {});
  ASSERT_EQ(rv.variants.size(), 2u);
  EXPECT_EQ(rv.variants[0].name, "same");
  EXPECT_EQ(rv.variants[0].stats.f1.count, rv.cv.f1.count);
  EXPECT_DOUBLE_EQ(rv.variants[0].stats.f1.mean, rv.cv.f1.mean);
  EXPECT_NEAR(rv.variants[1].stats.f1.mean, 2 * rv.cv.f1.mean, 1e-9 * rv.cv.f1.mean);
  EXPECT_NEAR(rv.variants[1].stats.f2.max, 2 * rv.cv.f2.max, 1e-9 * rv.cv.f2.max);
}

}  // namespace
}  // namespace wavesph
