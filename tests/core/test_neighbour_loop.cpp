// The cell-list neighbour loop against its slow twin, an O(N²) brute force (SWIFT tests/test27cells.c).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/cell_index.hpp"
#include "physics/solver_registry.hpp"

namespace wavesph {
namespace {

constexpr double kH = 0.013;

Particles random_fluid(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 0.3), v(-0.5, 0.5), r(995.0, 1010.0);
  Particles s;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = s.push(Kind::kFluid, u(rng), u(rng), 0.1 + 0.01 * (i % 7), r(rng));
    s.vx[j] = v(rng);
    s.vz[j] = v(rng);
  }
  return s;
}

TEST(NeighbourLoop, FindsTheSamePairsAsBruteForce) {
  for (unsigned seed : {1u, 2u, 3u}) {
    Particles s = random_fluid(1500, seed);
    CellIndex ci;
    ci.sort(s, wcsph_grid(0.0, 0.0, 0.3, 0.3, kH));
    const double four_h2 = 4 * kH * kH;
    for (std::size_t i = 0; i < s.size(); ++i) {
      std::vector<std::uint32_t> fast, slow;
      ci.for_each_candidate(i, [&](std::uint32_t j) {
        const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j];
        if (j != i && dx * dx + dz * dz < four_h2) fast.push_back(j);
      });
      for (std::uint32_t j = 0; j < s.size(); ++j) {
        const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j];
        if (j != i && dx * dx + dz * dz < four_h2) slow.push_back(j);
      }
      std::sort(fast.begin(), fast.end());
      ASSERT_EQ(fast, slow) << "particle " << i << " seed " << seed;
    }
  }
}

// The neighbour lists against the cells they are cut from: for every particle, exactly the particles of
// its 3×3 cells that are closer than one cell side or are not fluid, in cell order (so every pass sums
// in the order it did over the cells: the same bits). A dense clump makes some lists longer than the
// initial stride, so they are built again, longer.
TEST(NeighbourLoop, ListsAreTheCellCandidatesWithinACellSideOrNotFluidInCellOrder) {
  Particles s = random_fluid(1500, 5);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> clump(0.1, 0.1 + 0.5 * kH), wall(0.0, 0.3);
  for (int k = 0; k < 120; ++k) s.push(Kind::kFluid, clump(rng), clump(rng), 0.1, 1000.0);
  for (int k = 0; k < 200; ++k) s.push(k % 2 ? Kind::kWall : Kind::kPiston, wall(rng), wall(rng), 0.1, 1000.0);
  CellIndex ci;
  ci.sort(s, wcsph_grid(0.0, 0.0, 0.3, 0.3, kH));
  const CellGrid& g = ci.grid();
  const double cell2 = g.cell * g.cell;
  std::size_t longest = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::vector<std::uint32_t> list, cells;
    ci.for_each_candidate(i, [&](std::uint32_t j) { list.push_back(j); });
    const int c = static_cast<int>(ci.cell_of(i)), cx = c % g.nx, cz = c / g.nx;
    for (int jz = std::max(cz - 1, 0); jz <= std::min(cz + 1, g.nz - 1); ++jz) {
      for (int jx = std::max(cx - 1, 0); jx <= std::min(cx + 1, g.nx - 1); ++jx) {
        for (std::uint32_t j = ci.begin(jz * g.nx + jx); j < ci.end(jz * g.nx + jx); ++j) {
          const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j];
          if (s.kind[j] != static_cast<std::uint8_t>(Kind::kFluid) || dx * dx + dz * dz < cell2) cells.push_back(j);
        }
      }
    }
    ASSERT_EQ(list, cells) << "particle " << i;
    longest = std::max(longest, list.size());
  }
  EXPECT_GT(longest, 100u);  // the clump's lists outgrew the initial stride (48 slots)
}

}  // namespace
}  // namespace wavesph
