// Pressure at a point, as a pressure transducer gives it: the kernel interpolation of the fluid particles'
// pressure, normalised by the kernel sum (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30, eq. 2.4, with
// Shepard's 1968 normalisation; DualSPHysics' MeasureTool gives its probes' pressure this way):
//   P(x) = Σ_b V_b P_b W(|x − r_b|) / Σ_b V_b W(|x − r_b|),   V_b = m_b/ρ_b,   P_b = P(ρ_b) (Tait),
// over the fluid particles within 2h of x, in cell order (the same bits for any thread count). A point on a
// wall has half its support in the fluid, a point in a corner a quarter; the normalisation makes up for
// the empty part (a full support of fluid sums Σ V_b W to 1, a point on a flat wall under water to about ½,
// the corner probe of cases/dam_break_impact.toml to 0.05–0.2 as the water moves), and being a weighted
// mean of the particles' pressures the value stays bounded however few are in reach. A point with no fluid
// particle within 2h is dry and reads 0, the gauge pressure of the air.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/cell_index.hpp"
#include "core/particles.hpp"
#include "physics/eos.hpp"

namespace wavesph {

// Valid between steps: every particle is within half the cell skin of its list position, so the 3×3
// cells around the point's cell hold every particle within 2h of it.
template <class Kernel>
double point_pressure(const Particles& s, const CellIndex& cells, const Kernel& kernel, const TaitEos& eos, double x,
                      double z) {
  const CellGrid& g = cells.grid();
  const double two_h = 2.0 * kernel.h(), four_h2 = two_h * two_h;
  const int cx = static_cast<int>(std::floor((x - g.x_lo) / g.cell));
  const int cz = static_cast<int>(std::floor((z - g.z_lo) / g.cell));
  double sum_w = 0, sum_pw = 0;
  for (int jz = std::max(cz - 1, 0); jz <= std::min(cz + 1, g.nz - 1); ++jz) {
    for (int jx = std::max(cx - 1, 0); jx <= std::min(cx + 1, g.nx - 1); ++jx) {
      const int c = jz * g.nx + jx;
      for (std::uint32_t j = cells.begin(c), e = cells.end(c); j < e; ++j) {
        if (s.kind[j] != Kind::kFluid) continue;
        const double dx = x - s.x[j], dz = z - s.z[j];
        const double r2 = dx * dx + dz * dz;
        if (r2 >= four_h2) continue;
        const double vw = s.m[j] / s.rho[j] * kernel.w(std::sqrt(r2));
        sum_w += vw;
        sum_pw += vw * eos.pressure(s.rho[j]);
      }
    }
  }
  return sum_w > 0.0 ? sum_pw / sum_w : 0.0;
}

}  // namespace wavesph
