// Free-surface level on a vertical line (DESIGN.md §3, "Free-surface gauges"): at abscissa x_g the level
// z_s is the highest z at which the kernel-interpolated fluid fraction
//   φ(z) = Σ_b (m_b/ρ_b) W(|(x_g, z) − r_b|)
// is still ≥ ½. φ is scanned downwards from above the highest fluid particle near the line in steps of
// h/4, and the crossing refined by bisection to 1e−6 h; a layer of fluid thinner than h/4 above the first
// crossing (spray) is not seen. Returns NaN where no fluid particle is within 2h of the line (dry).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/cell_index.hpp"
#include "core/particles.hpp"

namespace wavesph {

// A fluid particle near the gauge's line: squared horizontal distance, height, volume m/ρ.
struct GaugeNeighbour {
  double dx2, z, vol;
};

// `near` is scratch space, reused between calls so that a gauge read every step allocates nothing.
template <class Kernel>
double surface_level(const Particles& s, const CellIndex& cells, const Kernel& kernel, double x_g,
                     std::vector<GaugeNeighbour>& near) {
  const CellGrid& g = cells.grid();
  const double h = kernel.h(), two_h = 2.0 * h;
  using Near = GaugeNeighbour;
  near.clear();
  const int cx = static_cast<int>(std::floor((x_g - g.x_lo) / g.cell));
  double z_max = -std::numeric_limits<double>::infinity(), z_min = -z_max;
  for (int jx = std::max(cx - 1, 0); jx <= std::min(cx + 1, g.nx - 1); ++jx) {
    for (int jz = 0; jz < g.nz; ++jz) {
      const int c = jz * g.nx + jx;
      for (std::uint32_t j = cells.begin(c), e = cells.end(c); j < e; ++j) {
        if (s.kind[j] != Kind::kFluid) continue;
        const double dx = s.x[j] - x_g;
        if (std::abs(dx) >= two_h) continue;
        near.push_back({dx * dx, s.z[j], s.m[j] / s.rho[j]});
        z_max = std::max(z_max, s.z[j]);
        z_min = std::min(z_min, s.z[j]);
      }
    }
  }
  if (near.empty()) return std::numeric_limits<double>::quiet_NaN();
  auto phi = [&](double z) {
    double sum = 0;
    for (const Near& b : near) {
      const double dz = z - b.z;
      const double r2 = b.dx2 + dz * dz;
      if (r2 < two_h * two_h) sum += b.vol * kernel.w(std::sqrt(r2));
    }
    return sum;
  };
  const double step = 0.25 * h;
  double above = z_max + two_h;  // φ = 0 there
  for (double z = above - step; z >= z_min - two_h; z -= step) {
    if (phi(z) >= 0.5) {
      double lo = z, hi = above;  // φ(lo) ≥ ½ > φ(hi)
      while (hi - lo > 1e-6 * h) {
        const double mid = 0.5 * (lo + hi);
        (phi(mid) >= 0.5 ? lo : hi) = mid;
      }
      return lo;
    }
    above = z;
  }
  return std::numeric_limits<double>::quiet_NaN();  // fluid too sparse to reach φ = ½ anywhere
}

}  // namespace wavesph
