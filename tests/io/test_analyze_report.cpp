// `analyze` on synthetic run directories whose answers are known: a resolved flume case, a caisson force
// with an impact (F1) and a fall-back (F2) in every wave of known, varying heights, a pressure profile that
// integrates to it, gauges in a partially standing wave of known incident and reflected heights, and a
// cumulative overtopping with a known volume per wave;
// with a resumed run's repeated rows and a half-written last line. Then the report files and the sweep.
#include "io/analyze_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/case_file.hpp"
#include "io/csv_series.hpp"
#include "io/csv_table.hpp"
#include "physics/linear_waves.hpp"

namespace fs = std::filesystem;

namespace wavesph {
namespace {

constexpr double kT = 1.3, kDt = 0.01, kEnd = 30.0;
constexpr double kBase = 150;            // force between the waves [N/m]
constexpr double kZ0 = 0.181, kDy = 0.02;  // the berm and the element height [m]
constexpr int kElements = 19;

double gaussian(double t, double t0, double w) { return std::exp(-((t - t0) / w) * ((t - t0) / w)); }

// The impact of wave k (0.30 s into its period) and its fall-back (0.75 s).
double f1_amplitude(int k) { return 800 + 100 * (k % 3); }
double f2_amplitude(int k) { return 400 + 50 * (k % 2); }
double overtopping_of(int k) { return 1e-4 * (1 + k % 2); }  // [m²/m]

double force(double t, double scale) {
  double f = kBase;
  for (int k = 0; k * kT < kEnd + kT; ++k) {
    f += scale * (f1_amplitude(k) * gaussian(t, k * kT + 0.30, 0.05) + f2_amplitude(k) * gaussian(t, k * kT + 0.75, 0.12));
  }
  return f;
}

// The gauges see η = a_I cos(ωt − kx) + a_R cos(ωt + kx + θ): at x, a wave of height 2|a_I e^{−ikx} + a_R e^{i(kx+θ)}|.
constexpr double kIncident = 0.05, kReflected = 0.02, kTheta = 0.4;  // [m], [m], [rad]
double gauge_eta(double t, double x, double k) {
  const double w = 2 * std::numbers::pi / kT;
  return kIncident * std::cos(w * t - k * x) + kReflected * std::cos(w * t + k * x + kTheta);
}
double gauge_height(double x, double k) {
  return 2 * std::abs(kIncident * std::polar(1.0, -k * x) + kReflected * std::polar(1.0, k * x + kTheta));
}

double element_z(int j) { return kZ0 + (j + 0.5) * kDy; }
// The dynamic part of the pressure is shaped like a hat around z = 0.3 m and integrates to F − kBase.
double shape(int j) { return std::max(0.05, 1 - std::abs(element_z(j) - 0.3) / 0.2); }
double shape_sum() {
  double s = 0;
  for (int j = 0; j < kElements; ++j) s += shape(j) * kDy;
  return s;
}

std::string test_dir(const std::string& name) {
  const fs::path d = fs::path(WAVESPH_TEST_OUTPUT) / "analyze" / name;
  fs::remove_all(d);
  fs::create_directories(d / "series");
  return d.string();
}

// A run directory of the flume case (coarse: its scene builds in no time) at depth `depth` and target
// height `height`, with force amplitudes scaled by `scale`.
std::string synthetic_run(const std::string& name, double depth = 0.326, double height = 0.10, double scale = 1,
                          const std::string& case_file = "flume.toml") {
  const std::string dir = test_dir(name);
  const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/" + case_file,
                           {"resolution.dx=0.05", fmt::format("geometry.fluid[0].level={}", depth),
                            fmt::format("wavemaker.height={}", height), fmt::format("case.name={}", name)});
  std::ofstream(dir + "/case.toml") << resolved_toml(c);
  const double rho_g = 1000 * 9.81, k = linear_wave(height, kT, depth, 9.81).k;
  {
    CsvSeries f(dir + "/series/caisson_force.csv", {"t", "force_cv", "force_wall"});
    std::vector<std::string> cols{"t"};
    for (int j = 0; j < kElements; ++j) cols.push_back(fmt::format("p@{:.5f}", element_z(j)));
    CsvSeries p(dir + "/series/caisson_pressure.csv", cols);
    std::vector<std::string> gauge_cols{"t"};
    for (const GaugeSpec& gauge : c.gauges) gauge_cols.push_back(gauge.name);
    CsvSeries g(dir + "/series/gauges.csv", gauge_cols);
    CsvSeries d(dir + "/series/diagnostics.csv", {"t", "step", "overtopping"});
    const auto row = [&](double t) {
      const double fc = force(t, scale);
      f.row({t, fc, 0.9 * fc});
      std::vector<double> pr{t};
      for (int j = 0; j < kElements; ++j) {
        pr.push_back(rho_g * std::max(0.0, depth - element_z(j)) + (fc - kBase) * shape(j) / shape_sum());
      }
      p.row(pr);
      std::vector<double> eta{t};
      for (const GaugeSpec& gauge : c.gauges) eta.push_back(gauge_eta(t, gauge.x, k));
      g.row(eta);
      double v = 0;  // each wave's volume goes over the crest around 0.8 s into its period
      for (int k = 0; k * kT < kEnd + kT; ++k) v += overtopping_of(k) * 0.5 * (1 + std::tanh((t - k * kT - 0.8) / 0.03));
      d.row({t, t / 1e-4, v});
    };
    for (int i = 0; i * kDt <= 20.5 + 1e-9; ++i) row(i * kDt);
    for (int i = 2000; i * kDt <= kEnd + 1e-9; ++i) row(i * kDt);  // resumed from t = 20 s: 0.5 s written again
  }
  std::ofstream(dir + "/series/caisson_force.csv", std::ios::app) << "30.01,1";  // being written
  return dir;
}

// The filtered force's highest sample within 0.1 s of t0.
double filtered_peak(const RunAnalysis& r, double t0) {
  double best = -1e300;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (std::abs(r.t[i] - t0) <= 0.1) best = std::max(best, r.cv_filtered[i]);
  }
  return best;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AnalyzeReport, ForceMaximaHeightsOvertoppingAndPressureOfASyntheticRun) {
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
  EXPECT_DOUBLE_EQ(r.structure_height(), r.incident->incident);
  EXPECT_EQ(r.structure_height_method(), "incident");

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
    EXPECT_NEAR(big.p_filtered[static_cast<std::size_t>(j)], p_hydro + (r.cv.f1.max - kBase) * shape(j) / shape_sum(), 1e-6);
  }
  EXPECT_NEAR(integral, hydrostatic + r.cv.f1.max - kBase, 1e-6);
  EXPECT_FALSE(r.formulas);  // a flume without a breakwater: nothing to compare with
}

// Gauges that do not see a steady train of incident and reflected regular waves: the separation is
// refused, the report says why, and the height reaching the structure falls back to the structure's gauge.
TEST(AnalyzeReport, SeparationRefusedWithoutARegularIncidentAndReflectedWave) {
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
  const RunAnalysis noisy = with_gauges("noisy", [&](double t, double x) {
    return 0.01 * std::cos(w * t - k * x) + noise(rng);
  });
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
  const RunAnalysis ramp = with_gauges("ramping", [&](double t, double x) {
    return 0.05 * std::min(1.0, t / kEnd) * std::cos(w * t - k * x);
  });
  EXPECT_FALSE(ramp.incident);
  EXPECT_NE(ramp.separation_note.find("the incident height is not steady"), std::string::npos) << ramp.separation_note;
  // No gauge series at all.
  const std::string bare = synthetic_run("no_gauges");
  fs::remove(bare + "/series/gauges.csv");
  const RunAnalysis none = analyze_run(bare, {});
  EXPECT_FALSE(none.incident);
  EXPECT_EQ(none.separation_note, "no gauge series (series/gauges.csv)");
  EXPECT_EQ(none.structure_height_method(), "none");
  EXPECT_TRUE(std::isnan(none.structure_height()));
}

TEST(AnalyzeReport, WritesTheReportFiles) {
  const std::string dir = synthetic_run("files");
  const RunAnalysis r = analyze_run(dir, {});
  write_run_report(r);
  const CsvTable waves = read_csv_table(dir + "/report/waves.csv");
  EXPECT_EQ(waves.columns, (std::vector<std::string>{"index", "t_start", "t_end", "counted", "F1", "t_F1", "F2",
                                                     "t_F2", "F_max_raw", "F1_wall", "F2_wall", "overtopping"}));
  ASSERT_EQ(waves.rows(), r.waves.size());
  EXPECT_DOUBLE_EQ(waves["F1"][3], r.waves[3].cv.f1->value);
  EXPECT_DOUBLE_EQ(waves["t_F2"][3], r.waves[3].cv.f2->t);
  EXPECT_DOUBLE_EQ(waves["overtopping"][3], r.waves[3].overtopping);
  const CsvTable force = read_csv_table(dir + "/report/force.csv");
  EXPECT_EQ(force.columns, (std::vector<std::string>{"t", "force_cv", "force_cv_filtered", "force_wall",
                                                     "force_wall_filtered"}));
  ASSERT_EQ(force.rows(), r.samples);
  EXPECT_EQ(force["force_cv"][2500], r.cv_raw[2500]);  // the raw series in time order, after the resume
  EXPECT_EQ(force["t"][2500], 25.0);
  const CsvTable prof = read_csv_table(dir + "/report/pressure_F1.csv");
  EXPECT_EQ(prof.rows(), static_cast<std::size_t>(kElements));
  EXPECT_EQ(prof.columns.size(), 1 + r.f1_profiles.size());

  const std::string md = slurp(dir + "/report/summary.md");
  EXPECT_NE(md.find(fmt::format("| F1, control volume | {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} |", r.cv.f1.count,
                                r.cv.f1.mean, r.cv.f1.std, r.cv.f1.max, r.cv.f1.min)), std::string::npos) << md;
  EXPECT_NE(md.find(fmt::format("H_I = {:.4f} m ({:.4f} and {:.4f} m over the two halves of the window), H_R = "
                                "{:.4f} m, K_r = {:.3f}", r.incident->incident, r.incident_halves[0],
                                r.incident_halves[1], r.incident->reflected, r.incident->coefficient)),
            std::string::npos) << md;
  EXPECT_NE(md.find("at G1, G2, G3, WALL (the gauges where the depth is d;"), std::string::npos) << md;
  EXPECT_NE(md.find(fmt::format("Height reaching the structure: the incident H_I = {:.4f} m", r.incident->incident)),
            std::string::npos) << md;
  EXPECT_NE(md.find("Formulas and loading regime\n\nNot available"), std::string::npos);
  const std::string json = slurp(dir + "/report/summary.json");
  EXPECT_NE(json.find(fmt::format("\"count\": {}", r.cv.f1.count)), std::string::npos) << json;
  EXPECT_NE(json.find(fmt::format("\"mean\": {}", r.cv.f1.mean)), std::string::npos);
  EXPECT_NE(json.find("\"formulas\": null"), std::string::npos);
  EXPECT_NE(json.find("\"breakwater\": null"), std::string::npos);
  EXPECT_NE(json.find("\"separated\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"method\": \"incident\""), std::string::npos);
}

TEST(AnalyzeReport, SweepTablesAgainstDepthAndHeight) {
  std::vector<RunAnalysis> runs;
  runs.push_back(analyze_run(synthetic_run("sweep_b", 0.326, 0.10, 1.0), {}));
  runs.push_back(analyze_run(synthetic_run("sweep_a", 0.286, 0.10, 0.8), {}));
  runs.push_back(analyze_run(synthetic_run("sweep_c", 0.326, 0.12, 1.3), {}));
  const std::string out = (fs::path(WAVESPH_TEST_OUTPUT) / "analyze" / "sweep_report").string();
  EXPECT_EQ(default_sweep_dir(runs[0].dir + "/"), out);
  write_sweep_report(runs, out);
  const std::string csv = slurp(out + "/sweep.csv");
  std::istringstream lines(csv);
  std::string header, first, second, third;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  std::getline(lines, third);
  EXPECT_EQ(header.rfind("run,dir,depth,height,period,H_structure,H_structure_method,waves,F1_mean", 0), 0u);
  EXPECT_NE(first.find(fmt::format(",{},incident,", runs[1].structure_height())), std::string::npos) << first;
  EXPECT_EQ(first.rfind("sweep_a,", 0), 0u);  // by depth, then height
  EXPECT_EQ(second.rfind("sweep_b,", 0), 0u);
  EXPECT_EQ(third.rfind("sweep_c,", 0), 0u);
  EXPECT_NE(first.find(fmt::format(",{},", runs[1].cv.f1.mean)), std::string::npos);
  const std::string md = slurp(out + "/summary.md");
  EXPECT_NE(md.find("## Against depth, H = 0.100 m"), std::string::npos) << md;
  EXPECT_NE(md.find("## Against wave height, d = 0.326 m"), std::string::npos);
  EXPECT_EQ(md.find("## Against depth, H = 0.120 m"), std::string::npos);  // one run only
  EXPECT_NE(md.find(fmt::format("| 0.286 | sweep_a | {} | {:.1f} |", runs[1].cv.f1.count, runs[1].cv.f1.mean)),
            std::string::npos);
  EXPECT_GT(runs[2].cv.f1.mean, runs[0].cv.f1.mean);
  const std::string json = slurp(out + "/summary.json");
  EXPECT_NE(json.find("\"name\": \"sweep_c\""), std::string::npos);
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

TEST(AnalyzeReport, OneLineErrors) {
  const std::string missing = (fs::path(WAVESPH_TEST_OUTPUT) / "analyze" / "no_such_run").string();
  EXPECT_EQ(error_of(missing), missing + ": no such run directory");
  const std::string empty = test_dir("empty");
  EXPECT_EQ(error_of(empty), empty + "/case.toml: missing (not a run directory)");
  const std::string dir = synthetic_run("errors");
  EXPECT_NE(error_of(dir, 40).find("caisson_force.csv: no waves found from t = 40 s (the series covers t = 0 to "
                                   "30 s, T = 1.3 s); an earlier --from may find some"),
            std::string::npos)
      << error_of(dir, 40);
  fs::remove(dir + "/series/caisson_force.csv");
  EXPECT_EQ(error_of(dir), dir + "/series/caisson_force.csv: missing (the caisson force series)");
  for (const std::string& e : {error_of(missing), error_of(dir, 40)}) EXPECT_EQ(e.find('\n'), std::string::npos);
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
TEST(AnalyzeReport, RowsOutOfOrderAreRefusedAndGapsReported) {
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
            std::string::npos) << r.warnings[0];
  write_run_report(r);
  const std::string md = slurp(dir + "/report/summary.md");
  EXPECT_NE(md.find("## Warnings\n\n- " + r.warnings[0]), std::string::npos) << md;
  EXPECT_NE(slurp(dir + "/report/summary.json").find("\"warnings\": ["), std::string::npos);
}

TEST(AnalyzeReport, FormulasAndRegimeBesideTheMaximaWithABreakwater) {
  const std::string dir = synthetic_run("breakwater", 0.326, 0.12, 1.0, "breakwater/case08.toml");
  const RunAnalysis r = analyze_run(dir, {});
  ASSERT_TRUE(r.breakwater && r.section && r.formulas);
  // The same numbers as the formulas for case 8 with H_D = H (physics/breakwater_formulas.hpp; its tests
  // check them against the worked example).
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
  EXPECT_NE(md.find(fmt::format("| Goda (1974/2000) | {:.1f} | {:.1f} |", a.goda.F, m.goda.F)), std::string::npos) << md;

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
