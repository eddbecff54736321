// Dummy walls on the fluid's lattice (io/wall_lattice.hpp): each axis-aligned segment on its nearest lattice
// line, one spacing from the fluid's first row.
#include "io/wall_lattice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/particles.hpp"
#include "io/case_file.hpp"
#include "io/geometry.hpp"
#include "physics/wall_set.hpp"

namespace wavesph {
namespace {

// Case 8's caisson face x = 4.34 m is a tie at dx = 8 mm (542.5 dx): the wall goes away from the fluid, to
// 4.344 m, since the fluid keeps 4.336 m (dx/2 from the line). At 12.5 mm (347.2 dx) both sides round to
// 4.3375 m. The berm z = 0.181 m (22.6 dx) goes to 0.184 m seen from above and from below.
TEST(WallLattice, NearestLineAndAtATieTheOneAwayFromTheFluid) {
  EXPECT_NEAR(nearest_lattice_line(4.34, -1, 0.008), 4.344, 1e-12);
  EXPECT_NEAR(nearest_lattice_line(4.34, +1, 0.008), 4.336, 1e-12);
  EXPECT_NEAR(nearest_lattice_line(4.34, -1, 0.0125), 4.3375, 1e-12);
  EXPECT_NEAR(nearest_lattice_line(4.34, +1, 0.0125), 4.3375, 1e-12);
  EXPECT_NEAR(nearest_lattice_line(0.181, +1, 0.008), 0.184, 1e-12);
  EXPECT_NEAR(nearest_lattice_line(0.181, -1, 0.008), 0.184, 1e-12);
  EXPECT_NEAR(nearest_lattice_line(0.0, +1, 0.008), 0.0, 1e-12);
  EXPECT_NEAR(nearest_lattice_line(-0.3, -1, 0.008), -0.296, 1e-12);  // -37.5 dx: a tie, away from x < -0.3
}

// Two dummy walls meeting where one turns from the bed (horizontal) up a slope and the other rises
// vertically from the slope's top: every vertex moves with the axis-aligned segments through it, the shared
// one alike in both walls; the slope's far end does not move; a repulsive wall stays where it is.
TEST(WallLattice, SharedVerticesMoveAlikeAndRepulsiveWallsStay) {
  const double dx = 0.01;
  WallSpec bed, face;
  bed.points = {{0.0, 0.0034}, {1.0, 0.0034}, {1.5034, 0.2}};  // fluid above (on the left going +x)
  face.points = {{1.5034, 0.2}, {1.5034, 0.5}};                // fluid at x < 1.5034 (on the left going up)
  bed.type = face.type = 1;
  WallSpec stays = bed;
  stays.type = kRepulsiveWallType;
  const std::vector<WallSpec> out = dummy_walls_on_lattice({bed, face, stays}, dx);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].points[0], (Point{0.0, 0.0}));  // the bed onto z = 0
  EXPECT_EQ(out[0].points[1], (Point{1.0, 0.0}));
  EXPECT_NEAR(out[1].points[0][0], 1.5, 1e-12);  // the face onto x = 1.5
  EXPECT_NEAR(out[1].points[1][0], 1.5, 1e-12);
  EXPECT_EQ(out[1].points[1][1], 0.5);
  EXPECT_EQ(out[0].points[2], out[1].points[0]);  // the slope's top follows the face, alike in both walls
  EXPECT_EQ(out[0].points[2][1], 0.2);
  EXPECT_EQ(out[2].points, stays.points);
}

// A step of the bed shorter than dx/2 (z = 0.001 to 0.004 m at dx = 0.01 m) would shrink to nothing on the
// lattice: refused with the wall named, not a wall with a segment of no length.
TEST(WallLattice, ASegmentThatShrinksToNothingIsRefused) {
  WallSpec bed;
  bed.name = "bed";
  bed.points = {{0.0, 0.001}, {1.0, 0.001}, {1.0, 0.004}, {2.0, 0.004}};
  bed.type = 1;
  EXPECT_THROW(dummy_walls_on_lattice({bed}, 0.01), InputError);
  bed.type = kRepulsiveWallType;  // a repulsive wall stays as drawn
  EXPECT_EQ(dummy_walls_on_lattice({bed}, 0.01)[0].points, bed.points);
}

// Case 8 with the waves preset at dx = 8 mm, where the fluid next to the caisson's face stood dx/2 from its
// first row and broke through the wall at the berm at 0.41 s: now the fluid's first column in front of the
// face, its first row over the berm and over the bed stand exactly one spacing from the wall's first row.
TEST(WallLattice, Case8FluidStandsOneSpacingFromTheFaceBermAndBed) {
  const double dx = 0.008, inf = std::numeric_limits<double>::infinity();
  const Case c =
      load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/breakwater/case08_waves.toml", {"resolution.dx=0.008"});
  const Scene sc = build_scene(c);
  const Particles& s = sc.particles;
  // The first row (nearest the fluid) of the walls, and the fluid's particles nearest them.
  double face_wall = inf, face_fluid = -inf, berm_wall = -inf, berm_fluid = inf, bed_wall = -inf, bed_fluid = inf;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool fluid = i < sc.n_fluid;
    const double x = s.x[i], z = s.z[i];
    if (z > 0.2 && z < 0.3 && x > 4.3 && x < 4.4) {
      if (fluid)
        face_fluid = std::max(face_fluid, x);
      else
        face_wall = std::min(face_wall, x);
    }
    if (x > 4.15 && x < 4.33 && z < 0.25) {
      if (fluid)
        berm_fluid = std::min(berm_fluid, z);
      else
        berm_wall = std::max(berm_wall, z);
    }
    if (x > 0.5 && x < 3.5) {
      if (fluid)
        bed_fluid = std::min(bed_fluid, z);
      else
        bed_wall = std::max(bed_wall, z);
    }
  }
  EXPECT_NEAR(face_wall, 4.344, 1e-9);  // x = 4.34 m, a tie at 542.5 dx: away from the fluid
  EXPECT_NEAR(face_wall - face_fluid, dx, 1e-9);
  EXPECT_NEAR(berm_wall, 0.184, 1e-9);  // z = 0.181 m: 22.6 dx
  EXPECT_NEAR(berm_fluid - berm_wall, dx, 1e-9);
  EXPECT_NEAR(bed_wall, 0.0, 1e-9);
  EXPECT_NEAR(bed_fluid - bed_wall, dx, 1e-9);
}

}  // namespace
}  // namespace wavesph
