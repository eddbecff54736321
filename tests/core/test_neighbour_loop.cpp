// The cell-list neighbour loop against its slow twin, an O(N²) brute force (SWIFT tests/test27cells.c).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <vector>

#include "core/cell_index.hpp"
#include "core/morton.hpp"
#include "physics/solver_registry.hpp"
#include "physics/wcsph_solver.hpp"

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

// Every pair within 2h once: from its particle of lower index.
TEST(NeighbourLoop, FindsTheSamePairsAsBruteForce) {
  for (unsigned seed : {1u, 2u, 3u}) {
    Particles s = random_fluid(1500, seed);
    CellIndex ci;
    ci.sort(s, wcsph_grid(0.0, 0.0, 0.3, 0.3, kH));
    const double four_h2 = 4 * kH * kH;
    std::vector<std::vector<std::uint32_t>> fast(s.size()), slow(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      ci.for_each_fluid_candidate(i, [&](std::uint32_t j) {
        const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j];
        if (dx * dx + dz * dz < four_h2) {
          fast[i].push_back(j);
          fast[j].push_back(static_cast<std::uint32_t>(i));
        }
      });
      for (std::uint32_t j = 0; j < s.size(); ++j) {
        const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j];
        if (j != i && dx * dx + dz * dz < four_h2) slow[i].push_back(j);
      }
    }
    for (std::size_t i = 0; i < s.size(); ++i) {
      std::sort(fast[i].begin(), fast[i].end());
      ASSERT_EQ(fast[i], slow[i]) << "particle " << i << " seed " << seed;
    }
  }
}

// A fluid block with a dense clump (lists longer than the initial strides, so they are built again,
// longer) and wall particles of both kinds of list entry.
Particles clumped_scene() {
  Particles s = random_fluid(1500, 5);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> clump(0.1, 0.1 + 0.5 * kH), wall(0.0, 0.3);
  for (int k = 0; k < 120; ++k) s.push(Kind::kFluid, clump(rng), clump(rng), 0.1, 1000.0);
  for (int k = 0; k < 200; ++k) {
    const std::size_t j = s.push(k % 2 ? Kind::kWall : Kind::kPiston, wall(rng), wall(rng), 0.1, 1000.0);
    s.wall_type[j] = k % 3 == 0 ? 1 : 0;  // some dummy wall particles: kept within a cell side only
  }
  return s;
}

// The neighbour lists against the cells they are cut from: for every particle, the fluid particles of its
// 3×3 cells closer than one cell side (of higher index for a fluid particle, all for a wall particle) in
// one list, and the wall particles (a repulsive one at any distance, another within a cell side) in
// another, each in cell order, i itself in neither.
TEST(NeighbourLoop, ListsAreTheCellCandidatesByKindAndIndexInCellOrder) {
  Particles s = clumped_scene();
  CellIndex ci;
  ci.sort(s, wcsph_grid(0.0, 0.0, 0.3, 0.3, kH));
  const CellGrid& g = ci.grid();
  const double cell2 = g.cell * g.cell;
  std::size_t longest = 0, wall_lists = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::vector<std::uint32_t> fluid, walls, cells_fluid, cells_walls;
    ci.for_each_fluid_candidate(i, [&](std::uint32_t j) { fluid.push_back(j); });
    ci.for_each_wall_candidate(i, [&](std::uint32_t j) { walls.push_back(j); });
    const bool is_fluid = s.kind[i] == Kind::kFluid;
    const int c = static_cast<int>(ci.cell_of(i)), cx = c % g.nx, cz = c / g.nx;
    for (int jz = std::max(cz - 1, 0); jz <= std::min(cz + 1, g.nz - 1); ++jz) {
      for (int jx = std::max(cx - 1, 0); jx <= std::min(cx + 1, g.nx - 1); ++jx) {
        for (std::uint32_t j = ci.begin(jz * g.nx + jx); j < ci.end(jz * g.nx + jx); ++j) {
          if (j == i) continue;
          const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j];
          const bool near = dx * dx + dz * dz < cell2;
          if (s.kind[j] != Kind::kFluid) {
            if (s.wall_type[j] == 0 || near) cells_walls.push_back(j);
          } else if (near && (j > i || !is_fluid)) {
            cells_fluid.push_back(j);
          }
        }
      }
    }
    ASSERT_EQ(fluid, cells_fluid) << "particle " << i;
    ASSERT_EQ(walls, cells_walls) << "particle " << i;
    longest = std::max(longest, fluid.size());
    wall_lists += !is_fluid && !fluid.empty();
  }
  EXPECT_GT(longest, 60u);     // the clump's lists outgrew the initial stride (32 slots)
  EXPECT_GT(wall_lists, 50u);  // wall particles with fluid around them
}

// The strips of the pass that takes each pair once: consecutive ranges of the sorted particles that cover
// them all, each holding the particles of its kStripColumns cell columns; and the property the determinism
// rests on: the particles that two strips of the same parity write to (their own fluid particles and
// their fluid neighbours of higher index) are disjoint, so a particle is written to by one strip per parity.
TEST(NeighbourLoop, StripsOfOneParityWriteToDisjointParticles) {
  Particles s = clumped_scene();
  CellIndex ci;
  ci.sort(s, wcsph_grid(0.0, 0.0, 0.3, 0.3, kH));
  const CellGrid& g = ci.grid();
  ASSERT_EQ(ci.num_strips(), static_cast<std::size_t>((g.nx + kStripColumns - 1) / kStripColumns));
  std::vector<int> strip_of(s.size(), -1);
  std::uint32_t next = 0;
  for (std::size_t k = 0; k < ci.num_strips(); ++k) {
    const CellIndex::IndexRange r = ci.strip(k);
    ASSERT_EQ(r.begin, next);
    for (std::uint32_t i = r.begin; i < r.end; ++i) {
      strip_of[i] = static_cast<int>(k);
      ASSERT_EQ((ci.cell_of(i) % static_cast<std::uint32_t>(g.nx)) / kStripColumns, k) << "particle " << i;
    }
    next = r.end;
  }
  ASSERT_EQ(next, s.size());
  // Who writes to each particle, per parity.
  std::vector<std::vector<int>> writers(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != Kind::kFluid) continue;
    writers[i].push_back(strip_of[i]);
    ci.for_each_fluid_candidate(i, [&](std::uint32_t j) { writers[j].push_back(strip_of[i]); });
  }
  std::size_t across = 0;  // writes from a neighbouring strip
  for (std::size_t j = 0; j < s.size(); ++j) {
    for (const int k : writers[j]) across += k != strip_of[j];
    for (int parity = 0; parity < 2; ++parity) {
      int writer = -1;
      for (const int k : writers[j]) {
        if (k % 2 != parity) continue;
        ASSERT_TRUE(writer == -1 || writer == k) << "particle " << j << " written by strips " << writer << " and " << k;
        writer = k;
      }
    }
  }
  EXPECT_GT(across, 100u);  // the property was tested across strips, not only within them
}

// The pairs within 2h found through the lists, each once, against brute force at the current positions.
std::size_t pairs_missed(const Particles& s, const CellIndex& ci) {
  const double four_h2 = 4 * kH * kH;
  std::size_t missed = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::vector<std::uint32_t> fast, slow;
    ci.for_each_fluid_candidate(i, [&](std::uint32_t j) {
      const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j];
      if (dx * dx + dz * dz < four_h2) fast.push_back(j);
    });
    for (std::uint32_t j = static_cast<std::uint32_t>(i) + 1; j < s.size(); ++j) {
      const double dx = s.x[i] - s.x[j], dz = s.z[i] - s.z[j];
      if (dx * dx + dz * dz < four_h2) slow.push_back(j);
    }
    std::sort(fast.begin(), fast.end());
    std::vector<std::uint32_t> lost;
    std::set_difference(slow.begin(), slow.end(), fast.begin(), fast.end(), std::back_inserter(lost));
    missed += lost.size();
  }
  return missed;
}

// Moves every particle by `d` in a random direction.
void jostle(Particles& s, double d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double a = angle(rng);
    s.x[i] += d * std::cos(a);
    s.z[i] += d * std::sin(a);
  }
}

// The lists hold while every particle is within half the skin of its list position: every pair within 2h
// at the moved positions is found, and max_list_displacement says how far they went. A store sorted again
// at its kept list positions (a restored checkpoint) has the order, cells and lists it had. The control:
// moved three times as far, pairs are missed, so the first check has teeth.
TEST(NeighbourLoop, ListsHoldWithinHalfTheSkinAndAreRebuiltAtTheirKeptPositions) {
  const double half_skin = 0.5 * kCellSkin * kH;
  Particles s = random_fluid(1500, 4);
  const CellGrid g = wcsph_grid(-0.01, -0.01, 0.31, 0.31, kH);
  CellIndex ci;
  ci.sort(s, g);
  EXPECT_TRUE(std::isinf(CellIndex::max_list_displacement(random_fluid(3, 4))));  // never listed
  EXPECT_EQ(CellIndex::max_list_displacement(s), 0.0);
  Particles moved = s;
  jostle(moved, 0.999 * half_skin, 6);
  EXPECT_NEAR(CellIndex::max_list_displacement(moved), 0.999 * half_skin, 1e-12);
  EXPECT_EQ(pairs_missed(moved, ci), 0u);

  Particles kept = moved;
  CellIndex again;
  again.sort(kept, g, ListPositions::kKept);
  EXPECT_EQ(kept.id, moved.id);
  EXPECT_EQ(kept.x, moved.x);
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::vector<std::uint32_t> a, b;
    ci.for_each_fluid_candidate(i, [&](std::uint32_t j) { a.push_back(j); });
    again.for_each_fluid_candidate(i, [&](std::uint32_t j) { b.push_back(j); });
    ASSERT_EQ(a, b) << "particle " << i;
    ASSERT_EQ(ci.cell_of(i), again.cell_of(i));
  }

  Particles far = s;
  jostle(far, 3.0 * half_skin, 6);
  EXPECT_GT(pairs_missed(far, ci), 0u);
}

}  // namespace
}  // namespace wavesph
