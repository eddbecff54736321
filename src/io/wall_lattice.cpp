#include "io/wall_lattice.hpp"

#include <cmath>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "core/error.hpp"
#include "physics/wall_set.hpp"

namespace wavesph {

double nearest_lattice_line(double c, double fluid_side, double dx) {
  // The fluid keeps the lattice points at least dx/2 from the line (tol as geometry.cpp's), so its first
  // line is one spacing beyond the line returned here: round to nearest, a tie away from the fluid.
  const double tol = 1e-9 * dx;
  if (fluid_side > 0) return dx * std::ceil((c + 0.5 * dx - tol) / dx) - dx;
  return dx * std::floor((c - 0.5 * dx + tol) / dx) + dx;
}

std::vector<WallSpec> dummy_walls_on_lattice(const std::vector<WallSpec>& walls, double dx) {
  // The shift of each vertex along x (from vertical segments through it) and z (horizontal ones), by its
  // position, so that the same vertex of two walls moves alike.
  struct Shift {
    std::optional<double> dx, dz;
  };
  std::map<Point, Shift> shifts;
  const double tol = 1e-9 * dx;
  for (const WallSpec& w : walls) {
    if (w.type == kRepulsiveWallType) continue;
    for (std::size_t k = 0; k + 1 < w.points.size(); ++k) {
      const Point& a = w.points[k];
      const Point& b = w.points[k + 1];
      const double ex = b[0] - a[0], ez = b[1] - a[1];
      // The fluid is on the left of the direction of travel: normal (−ez, ex).
      if (std::abs(ex) <= tol && std::abs(ez) > tol) {
        const double d = nearest_lattice_line(a[0], -ez, dx) - a[0];
        for (const Point& p : {a, b}) {
          if (!shifts[p].dx) shifts[p].dx = d;
        }
      } else if (std::abs(ez) <= tol && std::abs(ex) > tol) {
        const double d = nearest_lattice_line(a[1], ex, dx) - a[1];
        for (const Point& p : {a, b}) {
          if (!shifts[p].dz) shifts[p].dz = d;
        }
      }
    }
  }
  std::vector<WallSpec> out = walls;
  for (WallSpec& w : out) {
    if (w.type == kRepulsiveWallType) continue;
    for (Point& p : w.points) {
      const auto it = shifts.find(p);
      if (it == shifts.end()) continue;
      p = {p[0] + it->second.dx.value_or(0.0), p[1] + it->second.dz.value_or(0.0)};
    }
    for (std::size_t k = 0; k + 1 < w.points.size(); ++k) {
      if (std::hypot(w.points[k + 1][0] - w.points[k][0], w.points[k + 1][1] - w.points[k][1]) > tol) continue;
      throw InputError(
          fmt::format("{}: geometry.wall '{}': its segment {} is shorter than dx/2 across, and on the "
                      "fluid's lattice (dummy walls, io/wall_lattice.hpp) it shrinks to nothing at dx = "
                      "{} m: a smaller dx, or a repulsive wall",
                      w.where, w.name, k + 1, dx));
    }
  }
  return out;
}

}  // namespace wavesph
