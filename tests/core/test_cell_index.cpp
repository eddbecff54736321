#include "core/cell_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <type_traits>

#include "core/morton.hpp"

namespace wavesph {
namespace {

CellGrid unit_grid() { return CellGrid::covering(0.0, 0.0, 1.0, 1.0, 0.1); }

// Random particles in the unit box, several per cell; ids shuffled.
Particles random_particles(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 0.999);
  Particles s;
  for (std::size_t i = 0; i < n; ++i) s.push(i % 5 ? Kind::kFluid : Kind::kWall, u(rng), u(rng), 1.0, 1000.0);
  std::vector<std::uint32_t> ids(n);
  std::iota(ids.begin(), ids.end(), 0u);
  std::shuffle(ids.begin(), ids.end(), rng);
  s.id = ids;
  return s;
}

// A value that tells field k of the particle with id `id` from every other (field, particle).
double tag(std::size_t field, std::uint32_t id) { return 1000.0 * static_cast<double>(field) + id + 0.5; }

// Every field, the scratch ones too: the outputs after a step read them, and a step may end with a sort.
TEST(CellIndex, SortMovesEveryField) {
  Particles s = random_particles(2000, 1);
  // Fill each field distinctly, keyed by id (the sort key uses x, z: keep them; they become
  // the list positions).
  std::size_t k = 0;
  std::map<std::uint32_t, Kind> kind_of;
  for (std::size_t i = 0; i < s.size(); ++i) kind_of[s.id[i]] = s.kind[i];
  s.for_each_field([&](std::string_view name, auto& f, unsigned) {
    ++k;
    using T = typename std::decay_t<decltype(f)>::value_type;
    if (name == "x" || name == "z" || name == "x_list" || name == "z_list" || name == "id" || name == "kind") return;
    if constexpr (std::is_same_v<T, double>) {
      for (std::size_t i = 0; i < s.size(); ++i) f[i] = tag(k, s.id[i]);
    }
  });
  std::map<std::uint32_t, std::pair<double, double>> pos;
  for (std::size_t i = 0; i < s.size(); ++i) pos[s.id[i]] = {s.x[i], s.z[i]};

  CellIndex ci;
  const SortResult r = ci.sort(s, unit_grid());
  ASSERT_EQ(r.n_lost, 0u);
  ASSERT_EQ(r.escaped, -1);
  ASSERT_EQ(s.size(), 2000u);
  k = 0;
  std::size_t checked = 0;
  s.for_each_field([&](std::string_view name, auto& f, unsigned) {
    ++k;
    using T = typename std::decay_t<decltype(f)>::value_type;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::uint32_t id = s.id[i];
      if constexpr (std::is_same_v<T, Kind>) {
        ASSERT_EQ(f[i], kind_of[id]);
      } else if (name == "x" || name == "x_list") {
        ASSERT_EQ(f[i], pos[id].first);
      } else if (name == "z" || name == "z_list") {
        ASSERT_EQ(f[i], pos[id].second);
      } else if constexpr (std::is_same_v<T, double>) {
        ASSERT_EQ(f[i], tag(k, id)) << name;
      }
    }
    ++checked;
  });
  EXPECT_GE(checked, 40u);  // every field of the list was looked at
}

// The cell key: strips of 4 columns along x, 4×4 tiles up each strip, Morton order inside a tile.
TEST(CellIndex, CellKeyOrdersStripsThenTilesThenMorton) {
  EXPECT_LT(cell_key(3, 60000), cell_key(4, 0));  // a whole strip before the next
  EXPECT_LT(cell_key(3, 3), cell_key(0, 4));      // a whole tile before the one above it
  // Inside a tile: Morton order, (0,0) (1,0) (0,1) (1,1) (2,0) …
  EXPECT_LT(cell_key(0, 0), cell_key(1, 0));
  EXPECT_LT(cell_key(1, 0), cell_key(0, 1));
  EXPECT_LT(cell_key(0, 1), cell_key(1, 1));
  EXPECT_LT(cell_key(1, 1), cell_key(2, 0));
  EXPECT_EQ(cell_key(5, 9) & 0xfu, morton_key(1, 1));
  EXPECT_LT(cell_key(65534, 65534), 0xfffffffdu);  // below the keys of lost, escaped and sunk particles
}

TEST(CellIndex, OrderIsTheCellKeyThenIdWhateverTheInputOrder) {
  Particles a = random_particles(3000, 2);
  Particles b = a;
  // b: the same particles in another order.
  std::vector<std::uint32_t> perm(b.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(3));
  b.permute(perm);
  CellIndex ca, cb;
  ca.sort(a, unit_grid());
  cb.sort(b, unit_grid());
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.x, b.x);
  // Sorted by (key of the cell, id): ties (same cell) broken by id.
  const CellGrid g = unit_grid();
  auto key = [&](std::size_t i) {
    const auto cx = static_cast<std::uint32_t>((a.x[i] - g.x_lo) / g.cell);
    const auto cz = static_cast<std::uint32_t>((a.z[i] - g.z_lo) / g.cell);
    return std::pair{cell_key(cx, cz), a.id[i]};
  };
  for (std::size_t i = 1; i < a.size(); ++i) ASSERT_LT(key(i - 1), key(i));
  // Sorting a sorted store again changes nothing.
  Particles again = a;
  ca.sort(again, unit_grid());
  EXPECT_EQ(again.id, a.id);
}

TEST(CellIndex, CellRangesHoldExactlyTheirParticles) {
  Particles s = random_particles(1500, 4);
  CellIndex ci;
  ci.sort(s, unit_grid());
  const CellGrid& g = ci.grid();
  std::size_t total = 0;
  for (int c = 0; c < g.num_cells(); ++c) {
    for (std::uint32_t j = ci.begin(c); j < ci.end(c); ++j) {
      const int cx = static_cast<int>((s.x[j] - g.x_lo) / g.cell), cz = static_cast<int>((s.z[j] - g.z_lo) / g.cell);
      ASSERT_EQ(cz * g.nx + cx, c);
      ++total;
    }
  }
  EXPECT_EQ(total, s.size());
}

TEST(CellIndex, ParticlesAboveTheTopAreLostAndOthersEscape) {
  Particles s = random_particles(100, 5);
  s.z[10] = 1.5;  // above the top: lost over the walls
  s.z[20] = 2.0;
  CellIndex ci;
  SortResult r = ci.sort(s, unit_grid());
  EXPECT_EQ(r.n_lost, 2u);
  EXPECT_EQ(r.escaped, -1);
  EXPECT_EQ(s.size(), 98u);
  s.x[3] = -0.5;  // through the left side
  const std::uint32_t id = s.id[3];
  r = ci.sort(s, unit_grid());
  ASSERT_GE(r.escaped, 0);
  EXPECT_EQ(r.escaped_id, id);
  EXPECT_EQ(r.escaped_x, -0.5);
}

TEST(CellIndexSink, FluidBeyondTheSinkIsRemovedAndItsVolumeCounted) {
  CellGrid g = CellGrid::covering(0.0, 0.0, 1.0, 1.0, 0.1);
  g.x_sink = 0.7;
  Particles s;
  s.push(Kind::kFluid, 0.5, 0.5, 2.0, 1000);   // kept
  s.push(Kind::kFluid, 0.75, 0.5, 2.0, 1000);  // sunk: 0.002 m²
  s.push(Kind::kWall, 0.8, 0.5, 2.0, 1000);    // walls stay
  s.push(Kind::kFluid, 0.9, 0.2, 3.0, 1000);   // sunk: 0.003 m²
  CellIndex ci;
  const SortResult r = ci.sort(s, g);
  EXPECT_EQ(r.n_sunk, 2u);
  EXPECT_EQ(r.n_lost, 0u);
  EXPECT_EQ(r.escaped, -1);
  EXPECT_NEAR(r.sunk_volume, 0.005, 1e-15);
  ASSERT_EQ(s.size(), 2u);
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_TRUE(s.kind[i] != Kind::kFluid || s.x[i] < 0.7);
}

}  // namespace
}  // namespace wavesph
