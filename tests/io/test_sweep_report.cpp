// write_sweep_report on three synthetic run directories (analysis/synthetic_run.hpp): the sweep's order and
// its tables against depth and wave height.
#include "io/sweep_report.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/run_analysis.hpp"
#include "analysis/synthetic_run.hpp"

namespace fs = std::filesystem;

namespace wavesph {
namespace {

using namespace wavesph::testing;

TEST(AnalyzeSweepReport, SweepTablesAgainstDepthAndHeight) {
  std::vector<RunAnalysis> runs;
  runs.push_back(analyze_run(synthetic_run("sweep_b", 0.326, 0.10, 1.0), {}));
  runs.push_back(analyze_run(synthetic_run("sweep_a", 0.286, 0.10, 0.8), {}));
  runs.push_back(analyze_run(synthetic_run("sweep_c", 0.326, 0.12, 1.3), {}));
  const std::string no_gauges = synthetic_run("sweep_d", 0.346, 0.14, 1.0);  // a depth and a height of its own
  fs::remove(no_gauges + "/series/gauges.csv");
  runs.push_back(analyze_run(no_gauges, {}));
  ASSERT_TRUE(runs[1].incident);
  ASSERT_FALSE(runs[3].incident);
  runs[3].wavemaker_order = 2;  // as a run with second-order generation reads (test_run_report.cpp)
  const std::string out = (fs::path(WAVESPH_TEST_OUTPUT) / "analyze" / "sweep_report").string();
  EXPECT_EQ(default_sweep_dir(runs[0].dir + "/"), out);
  write_sweep_report(runs, out);
  const std::string csv = slurp(out + "/sweep.csv");
  std::istringstream lines(csv);
  std::string header, first, second, third, fourth;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  std::getline(lines, third);
  std::getline(lines, fourth);
  EXPECT_EQ(header.rfind("run,dir,depth,height,period,H_structure,H_structure_method,waves,F1_mean", 0), 0u);
  EXPECT_NE(first.find(fmt::format(",{},incident_steady,", runs[1].structure_height())), std::string::npos) << first;
  EXPECT_EQ(first.rfind("sweep_a,", 0), 0u);  // by depth, then height
  EXPECT_EQ(second.rfind("sweep_b,", 0), 0u);
  EXPECT_EQ(third.rfind("sweep_c,", 0), 0u);
  EXPECT_EQ(fourth.rfind("sweep_d,", 0), 0u);
  for (const std::string& row : {first, second, third, fourth}) {  // as many cells as the header names
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(header.begin(), header.end(), ',')) << row;
  }
  // The incident wave's first harmonic and the reflection, last in each row (NaN where not separated).
  EXPECT_NE(header.find(",H_I,K_r"), std::string::npos) << header;
  EXPECT_NE(first.find(fmt::format(",{},{}", runs[1].incident->incident, runs[1].incident->coefficient)),
            std::string::npos)
      << first;
  EXPECT_NE(first.find(fmt::format(",{}", runs[1].steady_first_harmonic_share)), std::string::npos) << first;
  EXPECT_NE(fourth.find(",nan,nan"), std::string::npos) << fourth;
  EXPECT_TRUE(header.ends_with(",wavemaker_order")) << header;  // the wavemaker's order, last
  EXPECT_TRUE(first.ends_with(",1")) << first;
  EXPECT_TRUE(fourth.ends_with(",2")) << fourth;
  EXPECT_NE(first.find(fmt::format(",{},", runs[1].cv.f1.mean)), std::string::npos);
  const std::string md = slurp(out + "/summary.md");
  EXPECT_NE(md.find("## Against depth, H = 0.100 m"), std::string::npos) << md;
  EXPECT_NE(md.find("## Against wave height, d = 0.326 m"), std::string::npos);
  EXPECT_EQ(md.find("## Against depth, H = 0.120 m"), std::string::npos);  // one run only
  EXPECT_NE(md.find(fmt::format("| 0.286 | sweep_a | {} | {:.1f} |", runs[1].cv.f1.count, runs[1].cv.f1.mean)),
            std::string::npos);
  // The main table: H_I / H and K_r beside the height at the structure and how it was measured; the runs
  // not separated listed with the reason.
  EXPECT_NE(md.find(fmt::format("| sweep_a | 0.286 | 0.100 | 1.3 | 1 | {:.3f} | {:.2f} | {:.4f} (incident_steady) |",
                                runs[1].incident->incident / 0.10, runs[1].incident->coefficient,
                                runs[1].structure_height())),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| sweep_d | 0.346 | 0.140 | 1.3 | 2 | — | — | — (none) |"), std::string::npos) << md;
  EXPECT_NE(md.find("- sweep_d: no gauge series (series/gauges.csv)"), std::string::npos) << md;
  EXPECT_GT(runs[2].cv.f1.mean, runs[0].cv.f1.mean);
  const std::string json = slurp(out + "/summary.json");
  EXPECT_NE(json.find("\"name\": \"sweep_c\""), std::string::npos);
}

}  // namespace
}  // namespace wavesph
