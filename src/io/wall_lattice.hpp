// Dummy walls on the fluid's lattice. The fluid starts on the lattice (i dx, j dx) (geometry.cpp), its
// first row the first lattice line at least dx/2 from the wall line, so between dx/2 and 3dx/2 from it. A
// dummy wall (physics/dummy_wall.hpp) is a continuation of the fluid's particles: its first row must stand
// one spacing from the fluid's, or the fluid next to it starts too dense or too thin. Next to a vertical
// wall that does not heal: at dx = 8 mm the column at case 8's caisson face (dx/2 from the wall's row) sank
// at a growing rate and broke through at the berm at 0.41 s; 3dx/2 from it, it rose; one spacing from it,
// it stays at rest (notes/flume_decay.md §13). So each horizontal or vertical segment of a dummy wall moves
// to the lattice line nearest to it (at a tie, away from the fluid): at most dx/2, to exactly dx from the
// fluid's first row. Sloping segments stay where they are; a vertex moves with the axis-aligned segments
// that meet at it, in any dummy wall, so that dummy walls that meet at a vertex still meet. Repulsive walls do
// not move: where one meets a dummy wall, or where a vertex lies inside another wall's segment, the two may
// part by up to dx/2 (not so in the shipped cases). A segment that shrinks to nothing is refused.
#pragma once

#include <vector>

#include "io/case_file.hpp"

namespace wavesph {

// The lattice line (a multiple of dx) nearest to c; at a tie the one away from the fluid, which lies on the
// side `fluid_side` (+1: towards larger coordinates, −1: smaller).
double nearest_lattice_line(double c, double fluid_side, double dx);

// The walls with every dummy wall's axis-aligned segments on their lattice lines; repulsive walls as given.
std::vector<WallSpec> dummy_walls_on_lattice(const std::vector<WallSpec>& walls, double dx);

}  // namespace wavesph
