// The geometry builders (io/geometry.hpp) on the shipped cases.
#include "io/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/particles.hpp"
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
  EXPECT_TRUE(std::isnan(bed_z_at(c.walls, 3.94, 0.05)));                  // no wall at or below z = 0.05 m there
  EXPECT_TRUE(std::isnan(bed_z_at(c.walls, 50.0, swl)));
}

// A dummy-particle wall (physics/dummy_wall.hpp): the tank's walls as three rows 1 dx apart behind the wall
// line (h/dx = 1.3: the kernel's 2h reaches 2.1 dx behind the first fluid row), the corners' wedges filled on
// the lattice, no two wall particles closer than half a spacing; every particle of the wall carries its type,
// its row's normal, and the mass ρ0 Δb dx.
TEST(Geometry, DummyWallHasItsRowsAndFilledCornersWithoutDuplicates) {
  const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/still_tank.toml",
                           {"geometry.wall[0].type=\"dummy_no_slip\"", "resolution.dx=0.02"});
  const Scene sc = build_scene(c);
  const Particles& s = sc.particles;
  const double dx = 0.02;
  // The polyline [0, 0.6] → [0, 0] → [0.5, 0] → [0.5, 0.6]: 30 + 25 + 30 + 1 points in the row; the 84 off
  // the corners with 2 rows behind them; each corner with the 3 × 3 − 1 lattice points behind it instead.
  EXPECT_EQ(sc.n_wall, 86u + 2u * 84u + 2u * 8u);
  int behind_corner = 0;
  for (std::size_t i = sc.n_fluid; i < s.size(); ++i) {
    EXPECT_EQ(s.wall_type[i], 2);
    EXPECT_NEAR(s.m[i], 1000.0 * dx * dx, 1e-9);
    EXPECT_NEAR(std::hypot(s.nx[i], s.nz[i]), 1.0, 1e-12);
    EXPECT_GE(s.x[i], -2 * dx - 1e-9);
    EXPECT_LE(s.x[i], 0.5 + 2 * dx + 1e-9);
    EXPECT_GE(s.z[i], -2 * dx - 1e-9);
    behind_corner += s.x[i] < -0.5 * dx && s.z[i] < -0.5 * dx;
    for (std::size_t j = sc.n_fluid; j < i; ++j) {
      ASSERT_GT(std::hypot(s.x[i] - s.x[j], s.z[i] - s.z[j]), 0.5 * dx) << "wall particles " << i << " and " << j;
    }
  }
  EXPECT_EQ(behind_corner, 4);  // (−dx, −dx), (−2dx, −dx), (−dx, −2dx), (−2dx, −2dx)
}

// The paddle's rows move with it: their offsets from the face are those of the rows, 0, −dx, −2dx; each
// row's leak depth reaches half a spacing beyond the last.
TEST(Geometry, DummyPaddleRowsCarryTheirOffsetFromTheFace) {
  const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/flume_empty.toml",
                           {"geometry.wall[1].type=\"dummy_free_slip\"", "resolution.dx=0.05"});
  const Scene sc = build_scene(c);
  const Particles& s = sc.particles;
  int rows[3] = {0, 0, 0};
  for (std::size_t i = sc.n_fluid; i < s.size(); ++i) {
    if (s.kind[i] != Kind::kPiston) {
      EXPECT_EQ(s.wall_type[i], 0);  // the flume's own wall stays repulsive
      continue;
    }
    EXPECT_EQ(s.wall_type[i], 1);
    EXPECT_NEAR(s.x[i], s.wall_offset[i], 1e-12);  // the face at x = 0
    const long k = std::lround(-s.wall_offset[i] / 0.05);
    ASSERT_TRUE(k >= 0 && k < 3) << s.wall_offset[i];
    // A fluid particle has leaked through once it is half a spacing beyond the last row.
    EXPECT_NEAR(s.wall_leak_depth[i], (2 - k) * 0.05 + 0.5 * s.wall_db[i], 1e-12);
    ++rows[k];
  }
  // The paddle from z = 0.8 down to 0 at dx = 0.05: 17 points in each row (a repulsive wall's particles
  // are not merged with a dummy wall's).
  EXPECT_EQ(rows[0], 17);
  EXPECT_EQ(rows[1], 17);
  EXPECT_EQ(rows[2], 17);
}

}  // namespace
}  // namespace wavesph
