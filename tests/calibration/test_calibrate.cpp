// The calibration's edits of a case: the flume without its structure (io/case_file.hpp) and the factor
// written into the case file (calibration/calibrate.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "calibration/calibrate.hpp"
#include "core/error.hpp"
#include "io/case_file.hpp"

namespace wavesph {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void put(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string case_path(const std::string& name) { return std::string(WAVESPH_SOURCE_DIR) + "/cases/" + name; }

TEST(FlumeWithoutStructure, TheStructureGivesWayToAWallAtItsFace) {
  const Case c = load_case(case_path("breakwater/demo.toml"));
  ASSERT_TRUE(c.breakwater);
  const Case f = flume_without_structure(c);
  EXPECT_FALSE(f.breakwater);
  EXPECT_EQ(f.name, "demo_case08_calibration");
  ASSERT_EQ(f.walls.size(), 3u);
  EXPECT_EQ(f.walls[0].name, "flume");
  EXPECT_EQ(f.walls[1].name, "paddle");
  const WallSpec& end = f.walls[2];
  EXPECT_EQ(end.name, "calibration_end");
  ASSERT_EQ(end.points.size(), 3u);
  EXPECT_EQ(end.points[0], (Point{3.62, 0.0}));  // from the mound's toe, where the flume's bed ends
  EXPECT_EQ(end.points[1], (Point{4.34, 0.0}));  // to the caisson's face
  EXPECT_EQ(end.points[2], (Point{4.34, 0.8}));  // as high as the flume's walls
  EXPECT_EQ(end.type, c.breakwater->wall_type);
  EXPECT_EQ(f.gauges.size(), c.gauges.size());
  EXPECT_DOUBLE_EQ(f.depth(), c.depth());
  // Farther, on request; not in front of a gauge.
  EXPECT_EQ(flume_without_structure(c, 6.0).walls[2].points[1], (Point{6.0, 0.0}));
  EXPECT_THROW(flume_without_structure(c, 3.9), InputError);  // SL3 stands at 3.94 m
  // A case without a structure is its own flume.
  const Case flume = load_case(case_path("flume.toml"));
  EXPECT_EQ(flume_without_structure(flume).walls.size(), flume.walls.size());
}

TEST(CalibrationTarget, TheFirstHarmonicOrTheSteadyWavesShareOfIt) {
  const Case c = load_case(case_path("breakwater/demo.toml"));  // case 8's wave: H = 0.12 m, T = 1.3 s, d = 0.326 m
  EXPECT_EQ(calibration_target(c, CalibrationMeasure::kFirstHarmonic), 0.12);
  // From crest to trough: the first harmonic of the steady wave of height H, 0.9313 H
  // (tests/physics/test_steady_wave.cpp).
  EXPECT_NEAR(calibration_target(c, CalibrationMeasure::kCrestToTrough), 0.9313 * 0.12, 1e-5);
  // A gentler wave's share is nearer 1 (case 10's, H = 0.06 m: 0.984).
  const Case gentle = load_case(case_path("breakwater/demo.toml"), {"wavemaker.height=0.06"});
  EXPECT_NEAR(calibration_target(gentle, CalibrationMeasure::kCrestToTrough) / 0.06, 0.9836, 5e-4);
}

class WriteHeightFactor : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(WAVESPH_TEST_OUTPUT) / "write_height_factor";
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    put((dir_ / "base.toml").string(), slurp(case_path("flume.toml")));
  }
  std::string file(const std::string& text) {
    const std::string p = (dir_ / "case.toml").string();
    put(p, text);
    return p;
  }
  std::filesystem::path dir_;
};

TEST_F(WriteHeightFactor, IntoTheWavemakerTableOrANewOne) {
  // A case whose [wavemaker] is in its base: the table is added, the base's keys stay.
  const std::string p = file("base = \"base.toml\"\n");
  write_height_factor(p, 1.2345, "test");
  Case c = load_case(p);
  EXPECT_NEAR(c.wavemaker->height_factor, 1.2345, 1e-12);
  EXPECT_DOUBLE_EQ(c.wavemaker->height, 0.10);
  // Again: the line is replaced, not repeated.
  write_height_factor(p, 1.1, "again");
  EXPECT_NEAR(load_case(p).wavemaker->height_factor, 1.1, 1e-12);
  const std::string text = slurp(p);
  EXPECT_EQ(text.find("height_factor"), text.rfind("height_factor"));
  EXPECT_NE(text.find("# again"), std::string::npos);
  // A [wavemaker] table of its own, with a later table: the line goes under its header.
  const std::string q = file("base = \"base.toml\"\n[wavemaker]\nheight = 0.08\n\n[time]\nend = 2.0\n");
  write_height_factor(q, 0.9, "q");
  c = load_case(q);
  EXPECT_NEAR(c.wavemaker->height_factor, 0.9, 1e-12);
  EXPECT_DOUBLE_EQ(c.wavemaker->height, 0.08);
  EXPECT_DOUBLE_EQ(c.t_end, 2.0);
}

TEST_F(WriteHeightFactor, AFileItCannotEditIsLeftAsItWas) {
  // The wavemaker as an inline table of its base's: a [wavemaker] header would define it twice (invalid TOML).
  const std::string text = "base = \"base.toml\"\nwavemaker = { wall = \"paddle\", height = 0.08, period = 1.3 }\n";
  const std::string p = file(text);
  ASSERT_DOUBLE_EQ(load_case(p).wavemaker->height, 0.08);
  EXPECT_THROW(write_height_factor(p, 1.2, "test"), InputError);
  EXPECT_EQ(slurp(p), text);
}

}  // namespace
}  // namespace wavesph
