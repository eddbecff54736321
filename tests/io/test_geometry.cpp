// The geometry builders (io/geometry.hpp) on the shipped cases.
#include "io/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/case_file.hpp"

namespace wavesph {
namespace {

// The bed under a gauge, from case 8's walls: the flume's bed, then the mound's 1:2.9 slope from the toe
// (x = 3.62 m) up to the berm (z = 0.181 m at x = 4.14 m); nothing beyond the walls.
TEST(Geometry, BedUnderAPointFollowsTheWalls) {
  const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/breakwater/case08.toml", {});
  const double swl = 0.326, slope = 0.181 / (4.14 - 3.62);
  EXPECT_NEAR(bed_z_at(c.walls, 3.36, swl), 0.0, 1e-12);                   // SL1
  EXPECT_NEAR(bed_z_at(c.walls, 3.64, swl), slope * (3.64 - 3.62), 1e-9);  // SL2: 7 mm
  EXPECT_NEAR(bed_z_at(c.walls, 3.94, swl), slope * (3.94 - 3.62), 1e-9);  // SL3: 0.111 m
  EXPECT_NEAR(bed_z_at(c.walls, 4.25, swl), 0.181, 1e-9);                  // the berm
  EXPECT_TRUE(std::isnan(bed_z_at(c.walls, 3.94, 0.05)));  // no wall at or below z = 0.05 m there
  EXPECT_TRUE(std::isnan(bed_z_at(c.walls, 50.0, swl)));
}

}  // namespace
}  // namespace wavesph
