// Shepard filter (Colagrossi & Landrini 2003, J. Comput. Phys. 191, eq. 9; DESIGN.md §2), a density
// re-initialisation on the fluid particles inside a region:
//   ρ_a ← Σ_b m_b W_ab / Σ_b (m_b/ρ_b) W_ab,
// the sums over fluid particles including a itself. It depends on the kernel alone, so it is compiled once
// per kernel, not once per solver.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/cell_index.hpp"
#include "core/pair_loop.hpp"
#include "core/particles.hpp"
#include "physics/sph_params.hpp"

namespace wavesph {

// The filter's scratch, kept by its caller between passes: the sums of each particle, and the new
// densities (which end holding the densities before the filter).
struct ShepardScratch {
  struct Sums {
    double num = 0, den = 0;  // Σ_b m_b W_ab [kg/m²], Σ_b (m_b/ρ_b) W_ab [-]
  };
  std::vector<Sums> sums;
  std::vector<double> rho;
};

// Each fluid pair once, its m W_ab and W_ab/ρ shares added to both particles strip by strip
// (for_each_fluid_particle_by_strips: the same bits for any number of threads).
template <class Kernel>
void shepard_filter(Particles& s, const CellIndex& cells, const Kernel& kernel, const ShepardParams& region,
                    ShepardScratch& scratch) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  const double four_h2 = 4.0 * kernel.h() * kernel.h();
  std::vector<ShepardScratch::Sums>& sums = scratch.sums;
  sums.assign(s.size(), {});
  auto inside = [&](std::size_t i) { return region.contains(s.x[i], s.z[i]); };
  const double w0 = kernel.w(0.0), two_h = 2.0 * kernel.h();
  for_each_fluid_particle_by_strips(s, cells, [&](std::uint32_t i) {
    if (!region.near(s.x[i], s.z[i], two_h)) return;  // neither it nor a neighbour is filtered
    const bool in_i = inside(i);
    const double m_i = s.m[i], inv_rho_i = 1.0 / s.rho[i];
    ShepardScratch::Sums a;
    a.num = m_i * w0;  // a itself
    a.den = m_i * w0 * inv_rho_i;
    for_each_pair(
        s, cells, i, four_h2,
        [&](const Pair& q) {
          const double w = kernel.w(std::sqrt(q.r2));
          const double m_j = s.m[q.j];
          a.num += m_j * w;
          a.den += m_j * w / s.rho[q.j];
          if (inside(q.j)) {
            ShepardScratch::Sums& b = sums[q.j];
            b.num += m_i * w;
            b.den += m_i * w * inv_rho_i;
          }
        },
        kNoWallTerm);
    if (in_i) {
      sums[i].num += a.num;
      sums[i].den += a.den;
    }
  });
  std::vector<double>& rho_new = scratch.rho;
  rho_new.resize(s.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const bool filtered = s.kind[i] == Kind::kFluid && inside(static_cast<std::size_t>(i));
    rho_new[i] = filtered ? sums[i].num / sums[i].den : s.rho[i];
  }
  s.rho.swap(rho_new);
}

}  // namespace wavesph
