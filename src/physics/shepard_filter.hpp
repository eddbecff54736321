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

// rho_new is scratch (it ends holding the densities before the filter).
template <class Kernel>
void shepard_filter(Particles& s, const CellIndex& cells, const Kernel& kernel, const ShepardParams& region,
                    std::vector<double>& rho_new) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  const double four_h2 = 4.0 * kernel.h() * kernel.h();
  rho_new.resize(s.size());
  constexpr std::uint8_t kFluid = static_cast<std::uint8_t>(Kind::kFluid);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    rho_new[i] = s.rho[i];
    if (s.kind[i] != kFluid || !region.contains(s.x[i], s.z[i])) continue;
    double num = 0, den = 0;
    for_each_pair<WithSelf::kYes>(
        s, cells, static_cast<std::size_t>(i), four_h2,
        [&](const Pair& q) {
          const double w = s.m[q.j] * kernel.w(std::sqrt(q.r2));
          num += w;
          den += w / s.rho[q.j];
        },
        kNoWallTerm);
    rho_new[i] = num / den;
  }
  s.rho.swap(rho_new);
}

}  // namespace wavesph
