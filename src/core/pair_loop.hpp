// The one pair traversal: every pass over a particle's neighbours (the force evaluation, the kernel
// correction's moments, the density diffusion's gradient, the Shepard filter) goes through
// `for_each_pair`, which sets each pair up once (r_ij, |r_ij|², fluid or wall, the cut-off, the particle
// itself) and hands it to the pass's terms. A pass's terms are the two functors; the traversal is here.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/cell_index.hpp"
#include "core/particles.hpp"

namespace wavesph {

// One neighbour j of particle i, seen from i: r_ij = r_i − r_j.
struct Pair {
  std::uint32_t j;
  double dx, dz;  // r_ij [m]
  double r2;      // |r_ij|² [m²]
};

// |r|² = dx² + dz², rounded the same way in every pass: where the machine fuses multiply-adds, GCC
// contracts dx·dx + dz·dz into fma(dx, dx, dz·dz) or into fma(dz, dz, dx·dx) depending on the code
// around it, which changes the last bit; the fused form written out leaves it no choice.
inline double squared_distance(double dx, double dz) {
#ifdef __FMA__
  return std::fma(dx, dx, dz * dz);
#else
  return dx * dx + dz * dz;
#endif
}

// Calls on_fluid(pair) for each fluid neighbour j of particle i with |r_ij|² < four_h2 — for a fluid
// particle those of higher index (a pass over the fluid takes each fluid pair once and adds to both
// particles: for_each_fluid_particle_by_strips), for a wall particle all of them — then on_wall(pair) for
// each wall particle among i's candidates at any distance (a repulsive wall acts through its normal
// distance; a pass that wants a cut-off tests pair.r2 itself), in the order of i's neighbour lists, so
// that every pass sums in the same order. Each functor is called from one place: with two call sites GCC
// stops inlining the pair terms (notes/performance.md).
template <class OnFluid, class OnWall>
inline void for_each_pair(const Particles& s, const CellIndex& cells, std::size_t i, double four_h2, OnFluid&& on_fluid,
                          OnWall&& on_wall) {
  const double x_i = s.x[i], z_i = s.z[i];
  cells.for_each_fluid_candidate(i, [&](std::uint32_t j) {
    const double dx = x_i - s.x[j], dz = z_i - s.z[j];
    const double r2 = squared_distance(dx, dz);
    if (r2 < four_h2) on_fluid(Pair{j, dx, dz, r2});
  });
  cells.for_each_wall_candidate(i, [&](std::uint32_t j) {
    const double dx = x_i - s.x[j], dz = z_i - s.z[j];
    on_wall(Pair{j, dx, dz, squared_distance(dx, dz)});
  });
}

// Calls on_particle(i) for every fluid particle i, strip by strip: the even strips in parallel, each in
// increasing index, then the odd ones (CellIndex::strip). A pass that takes each fluid pair once, from its
// particle of lower index (for_each_pair), and adds to both particles' sums, sums each particle's
// contributions in an order that depends on the particles alone: the same bits for any number of threads.
template <class OnParticle>
inline void for_each_fluid_particle_by_strips(const Particles& s, const CellIndex& cells, OnParticle&& on_particle) {
  const std::ptrdiff_t n_strips = static_cast<std::ptrdiff_t>(cells.num_strips());
  for (std::ptrdiff_t parity = 0; parity < 2; ++parity) {
#pragma omp parallel for schedule(dynamic, 1)
    for (std::ptrdiff_t k = parity; k < n_strips; k += 2) {
      const CellIndex::IndexRange strip = cells.strip(static_cast<std::size_t>(k));
      for (std::uint32_t i = strip.begin; i < strip.end; ++i) {
        if (s.kind[i] == Kind::kFluid) on_particle(i);
      }
    }
  }
}

// A pass that does not sum over wall particles.
inline constexpr auto kNoWallTerm = [](const Pair&) {};

}  // namespace wavesph
