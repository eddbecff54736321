// From a validated case to particles: walls as rows of particles along the polylines (normals from their
// neighbours along the wall; a dummy-particle wall has more rows behind it, physics/dummy_wall.hpp), fluid on a square
// lattice at dx with hydrostatic density (DESIGN.md §2, "Initial state"). Geometry errors (fluid outside the walls…)
// are InputErrors naming the table they come from.
#pragma once

#include <algorithm>

#include <cstddef>
#include <optional>

#include "core/cell_index.hpp"
#include "core/particles.hpp"
#include "io/case_file.hpp"
#include "physics/breakwater_formulas.hpp"
#include "physics/caisson_force.hpp"
#include "physics/piston.hpp"

namespace wavesph {

struct Scene {
  Particles particles;
  SphParams sph;  // with c0, depth and z_swl filled in
  CellGrid grid;
  std::size_t n_fluid = 0, n_wall = 0;
  std::size_t n_near_wall = 0;                // lattice points left empty because they were within dx/2 of a wall
  double lattice_shift = 0;                   // how far the dummy walls' vertices moved onto the lattice, at most [m]
  std::optional<PistonParams> piston;         // the wavemaker, with its wave at the scene's depth
  std::optional<CaissonFace> caisson;         // the breakwater's caisson face, where the force is measured
  std::vector<CaissonFace> caisson_variants;  // the same face with other control volumes (sensitivity)
  std::optional<BreakwaterSection> section;   // the breakwater as the design formulas see it
  BermWidth berm_width = BermWidth::kEquivalent;  // the B_eq its PROVERBS map uses
};

Scene build_scene(const Case& c);

// An axis-aligned box [m], empty until a point is added.
struct Box {
  double x_lo = 1e300, z_lo = 1e300, x_hi = -1e300, z_hi = -1e300;
  void add(const Point& p) {
    x_lo = std::min(x_lo, p[0]);
    z_lo = std::min(z_lo, p[1]);
    x_hi = std::max(x_hi, p[0]);
    z_hi = std::max(z_hi, p[1]);
  }
};

// The box of all the case's wall points.
Box walls_box(const Case& c);

// The walls of a composite breakwater, named "mound" and "caisson", of its wall type: the mound up the
// slope from the toe and along the berm to the face (fluid above, on the left going +x); the caisson up
// its face from the berm and along its crest to the back edge. The back face is never wetted (beyond the
// back edge is the lee, where overtopping water leaves), so it is not drawn.
std::vector<WallSpec> breakwater_walls(const BreakwaterSpec& b);

// The particles build_scene would make, estimated from above before any is made: each fluid region's area
// over dx² (a below_level region's box within the walls) and the walls' length over Δb, times their rows.
double particle_estimate(const Case& c);

// Signed distance of p to the walls [m]: positive on the fluid side (left of the direction of travel)
// of the nearest wall segment.
double signed_wall_distance(const std::vector<WallSpec>& walls, const Point& p);

// The bed under x: the highest point at x of the wall segments that are not vertical and lie at or below
// z_top [m] (the still-water level); NaN if none does.
double bed_z_at(const std::vector<WallSpec>& walls, double x, double z_top);

}  // namespace wavesph
