// write_run_report on a synthetic run directory (analysis/synthetic_run.hpp): the files of DIR/report/.
#include "io/run_report.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/run_analysis.hpp"
#include "analysis/synthetic_run.hpp"
#include "io/case_file.hpp"
#include "io/csv_table.hpp"

namespace wavesph {
namespace {

using namespace wavesph::testing;

TEST(AnalyzeRunReport, WritesTheReportFiles) {
  const std::string dir = synthetic_run("files");
  const RunAnalysis r = analyze_run(dir, {});
  write_run_report(r);
  const CsvTable waves = read_csv_table(dir + "/report/waves.csv");
  EXPECT_EQ(waves.columns, (std::vector<std::string>{"index", "t_start", "t_end", "counted", "F1", "t_F1", "F2", "t_F2",
                                                     "F_max_raw", "F1_wall", "F2_wall", "overtopping"}));
  ASSERT_EQ(waves.rows(), r.waves.size());
  EXPECT_DOUBLE_EQ(waves["F1"][3], r.waves[3].cv.f1->value);
  EXPECT_DOUBLE_EQ(waves["t_F2"][3], r.waves[3].cv.f2->t);
  EXPECT_DOUBLE_EQ(waves["overtopping"][3], r.waves[3].overtopping);
  const CsvTable force = read_csv_table(dir + "/report/force.csv");
  EXPECT_EQ(force.columns,
            (std::vector<std::string>{"t", "force_cv", "force_cv_filtered", "force_wall", "force_wall_filtered"}));
  ASSERT_EQ(force.rows(), r.samples);
  EXPECT_EQ(force["force_cv"][2500], r.cv_raw[2500]);  // the raw series in time order, after the resume
  EXPECT_EQ(force["t"][2500], 25.0);
  const CsvTable prof = read_csv_table(dir + "/report/pressure_F1.csv");
  EXPECT_EQ(prof.rows(), static_cast<std::size_t>(kElements));
  EXPECT_EQ(prof.columns.size(), 1 + r.f1_profiles.size());

  const std::string md = slurp(dir + "/report/summary.md");
  EXPECT_NE(md.find(fmt::format("| F1, control volume | {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} |", r.cv.f1.count,
                                r.cv.f1.mean, r.cv.f1.std, r.cv.f1.max, r.cv.f1.min)),
            std::string::npos)
      << md;
  EXPECT_NE(md.find(fmt::format("H_I = {:.4f} m ({:.4f} and {:.4f} m over the two halves of the window), H_R = "
                                "{:.4f} m, K_r = {:.3f}",
                                r.incident->incident, r.incident_halves[0], r.incident_halves[1], r.incident->reflected,
                                r.incident->coefficient)),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("at G1, G2, G3, WALL (the gauges where the depth is d;"), std::string::npos) << md;
  EXPECT_NE(md.find(fmt::format("Height reaching the structure: the incident H_I = {:.4f} m", r.incident->incident)),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("The paddle made the target wave by first-order wavemaker theory; no calibration."),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("Formulas and loading regime"), std::string::npos)
      << "a flume has no [breakwater] for the formulas";
  const std::string json = slurp(dir + "/report/summary.json");
  EXPECT_NE(json.find(fmt::format("\"count\": {}", r.cv.f1.count)), std::string::npos) << json;
  EXPECT_NE(json.find(fmt::format("\"mean\": {}", r.cv.f1.mean)), std::string::npos);
  EXPECT_NE(json.find("\"formulas\": null"), std::string::npos);
  EXPECT_NE(json.find("\"breakwater\": null"), std::string::npos);
  EXPECT_NE(json.find("\"height_factor\": 1,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"order\": 1\n"), std::string::npos) << json;
  EXPECT_NE(json.find("\"separated\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"method\": \"incident_steady\""), std::string::npos);
  EXPECT_NE(json.find(fmt::format("\"H_I_steady_crest_to_trough\": {}", r.incident_steady_height)), std::string::npos);
}

// The report says how the paddle made its wave: the order of generation and the calibration factor, read
// from the run's case.
TEST(AnalyzeRunReport, SaysHowThePaddleMadeItsWave) {
  const std::string dir = synthetic_run("paddle");
  const Case c = load_case(dir + "/case.toml", {"wavemaker.order=2", "wavemaker.height_factor=1.05"});
  std::ofstream(dir + "/case.toml") << resolved_toml(c);
  const RunAnalysis r = analyze_run(dir, {});
  EXPECT_EQ(r.wavemaker_order, 2);
  write_run_report(r);
  const std::string md = slurp(dir + "/report/summary.md");
  EXPECT_NE(md.find("The paddle made 1.0500 × the target (wavemaker.height_factor, from `wavesph calibrate`) by "
                    "second-order wavemaker theory (Madsen 1971)."),
            std::string::npos)
      << md;
  const std::string json = slurp(dir + "/report/summary.json");
  EXPECT_NE(json.find("\"height_factor\": 1.05,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"order\": 2\n"), std::string::npos) << json;
}

}  // namespace
}  // namespace wavesph
