#include "core/cell_index.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/morton.hpp"

namespace wavesph {

CellGrid CellGrid::covering(double x_lo, double z_lo, double x_hi, double z_hi, double cell) {
  CellGrid g;
  g.x_lo = x_lo;
  g.z_lo = z_lo;
  g.cell = cell;
  g.nx = std::max(1, static_cast<int>(std::ceil((x_hi - x_lo) / cell)));
  g.nz = std::max(1, static_cast<int>(std::ceil((z_hi - z_lo) / cell)));
  if (g.nx >= (1 << 16) || g.nz >= (1 << 16)) {
    throw std::invalid_argument("domain too large: more than 65535 cells along one axis");
  }
  g.x_hi = x_lo + g.nx * cell;
  g.z_hi = z_hi;  // the top is where particles are lost, not a cell boundary
  return g;
}

// Row of a cell from z in cell units (clamped: the top row reaches up to z_hi).
std::uint32_t CellIndex::cell_row(double fz) const {
  return std::min(static_cast<std::uint32_t>(fz), static_cast<std::uint32_t>(grid_.nz - 1));
}

SortResult CellIndex::sort(Particles& s, const CellGrid& grid, ListPositions at) {
  const auto t0 = std::chrono::steady_clock::now();
  grid_ = grid;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  constexpr std::uint32_t kLostKey = 0xffffffffu;  // above every Morton key of 16-bit cells
  constexpr std::uint32_t kEscapedKey = 0xfffffffeu;
  constexpr std::uint32_t kSunkKey = 0xfffffffdu;
  keys_.resize(n);
  const double inv = 1.0 / grid.cell;
  // Ids are unique, so the largest is at least n − 1: its bit width is enough room for every id.
  std::uint32_t max_id = 0;
#pragma omp parallel for schedule(static) reduction(max : max_id)
  for (std::ptrdiff_t i = 0; i < n; ++i) max_id = std::max(max_id, s.id[i]);
  const int shift = std::max(1, static_cast<int>(std::bit_width(max_id)));

#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (at == ListPositions::kCurrent) {
      s.x_list[i] = s.x[i];
      s.z_list[i] = s.z[i];
    }
    const double fx = (s.x_list[i] - grid.x_lo) * inv;
    const double fz = (s.z_list[i] - grid.z_lo) * inv;
    std::uint32_t key;
    if (s.z_list[i] > grid.z_hi) {
      key = kLostKey;
    } else if (s.x_list[i] >= grid.x_sink && s.kind[i] == Kind::kFluid) {
      key = kSunkKey;
    } else if (!(fx >= 0 && fz >= 0 && fx < grid.nx)) {  // also catches NaN
      key = kEscapedKey;
    } else {
      key = cell_key(static_cast<std::uint32_t>(fx), cell_row(fz));
    }
    keys_[i] = (static_cast<std::uint64_t>(key) << shift) | s.id[i];
  }
  radix_.sort(keys_, perm_);
  s.permute(perm_);

  SortResult r;
  std::ptrdiff_t n_keep = n;
  while (n_keep > 0 && (keys_[n_keep - 1] >> shift) >= kSunkKey) --n_keep;
  for (std::ptrdiff_t i = n_keep; i < n; ++i) {
    const std::uint64_t key = keys_[i] >> shift;
    if (key == kSunkKey) {  // in id order: the sum is the same bits for any thread count
      ++r.n_sunk;
      r.sunk_volume += s.m[i] / s.rho[i];
    } else if (key == kEscapedKey) {
      if (r.escaped < 0) {
        r.escaped = i;
        r.escaped_x = s.x_list[i];
        r.escaped_z = s.z_list[i];
        r.escaped_id = s.id[i];
      }
    } else {
      ++r.n_lost;
    }
  }
  if (r.escaped >= 0) return r;  // leave the store whole for the error report
  s.resize(static_cast<std::size_t>(n_keep));

  // Linear cell index of each sorted particle, then the begin/end range of each cell.
  cell_.resize(static_cast<std::size_t>(n_keep));
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n_keep; ++i) {
    const auto cx = static_cast<std::uint32_t>((s.x_list[i] - grid.x_lo) * inv);
    cell_[i] = cell_row((s.z_list[i] - grid.z_lo) * inv) * grid.nx + cx;
  }

  begin_.assign(grid.num_cells(), 0);
  end_.assign(grid.num_cells(), 0);
  for (std::ptrdiff_t i = 0; i < n_keep; ++i) {
    const std::uint32_t c = cell_[i];
    if (i == 0 || cell_[i - 1] != c) begin_[c] = static_cast<std::uint32_t>(i);
    end_[c] = static_cast<std::uint32_t>(i + 1);
  }
  r.sort_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  build_lists(s);
  r.list_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - r.sort_seconds;
  return r;
}

void CellIndex::build_lists(const Particles& s) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  const double cell2 = grid_.cell * grid_.cell;
  fluid_.count.resize(static_cast<std::size_t>(n));
  walls_.count.resize(static_cast<std::size_t>(n));
  for (;;) {
    fluid_.idx.resize(static_cast<std::size_t>(n) * fluid_.stride);
    walls_.idx.resize(static_cast<std::size_t>(n) * walls_.stride);
    std::uint32_t longest_fluid = 0, longest_walls = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(max : longest_fluid, longest_walls)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      // Branch-free for the fluid: every candidate is written, and the count advances past the kept ones;
      // the last slot is a spare that takes the writes once a list is full (then the lists are built again,
      // longer). The wall candidates, rarer and bunched along the walls, behind a branch. A fluid particle
      // keeps fluid candidates of higher index only: the cells sorted before its own (all their particles
      // of lower index) are searched for walls alone.
      std::uint32_t* fluid = fluid_.idx.data() + i * fluid_.stride;
      std::uint32_t* wall = walls_.idx.data() + i * walls_.stride;
      const std::size_t cap_fluid = fluid_.stride - 1, cap_wall = walls_.stride - 1;
      std::size_t n_fluid = 0, n_wall = 0;
      const double x_i = s.x_list[i], z_i = s.z_list[i];
      const int c = static_cast<int>(cell_[i]);
      const int cx = c % grid_.nx, cz = c / grid_.nx;
      const int x_first = cx > 0 ? cx - 1 : 0, x_last = cx + 1 < grid_.nx ? cx + 1 : cx;
      const int z_first = cz > 0 ? cz - 1 : 0, z_last = cz + 1 < grid_.nz ? cz + 1 : cz;
      // A fluid particle keeps j > i, a wall particle every j ≠ i (j ≥ lowest, without i itself).
      const auto self = static_cast<std::uint32_t>(i);
      const bool is_fluid = s.kind[i] == Kind::kFluid;
      const std::uint32_t lowest = is_fluid ? self + 1 : 0;
      auto add_wall = [&](std::uint32_t j, double dx, double dz) {
        // A repulsive wall particle (wall_type 0) acts through its normal distance: kept at any distance.
        wall[std::min(n_wall, cap_wall)] = j;
        n_wall += ((s.wall_type[j] == 0) | (dx * dx + dz * dz < cell2)) & (j != self);
      };
      for (int jz = z_first; jz <= z_last; ++jz) {
        for (int jx = x_first; jx <= x_last; ++jx) {
          const int cj = jz * grid_.nx + jx;
          std::uint32_t j = begin_[cj];
          const std::uint32_t e = end_[cj];
          for (const std::uint32_t below = std::min(e, lowest); j < below; ++j) {  // walls only
            if (s.kind[j] != Kind::kFluid) add_wall(j, x_i - s.x_list[j], z_i - s.z_list[j]);
          }
          for (; j < e; ++j) {
            const double dx = x_i - s.x_list[j], dz = z_i - s.z_list[j];
            if (s.kind[j] != Kind::kFluid) {
              add_wall(j, dx, dz);
              continue;
            }
            fluid[std::min(n_fluid, cap_fluid)] = j;
            n_fluid += (dx * dx + dz * dz < cell2) & (j != self);
          }
        }
      }
      fluid_.count[i] = static_cast<std::uint32_t>(n_fluid);
      walls_.count[i] = static_cast<std::uint32_t>(n_wall);
      longest_fluid = std::max(longest_fluid, static_cast<std::uint32_t>(n_fluid));
      longest_walls = std::max(longest_walls, static_cast<std::uint32_t>(n_wall));
    }
    const bool fluid_full = longest_fluid > fluid_.stride - 1, walls_full = longest_walls > walls_.stride - 1;
    // Denser than ever before: longer lists, built again.
    if (fluid_full) fluid_.stride = longest_fluid + 9;
    if (walls_full) walls_.stride = longest_walls + 9;
    if (!fluid_full && !walls_full) break;
  }
  build_strips();
}

void CellIndex::build_strips() {
  // The particles are sorted strip by strip (cell_key): each strip's range starts where its first
  // particle is; an empty strip starts where the next one does.
  const std::size_t n = cell_.size();
  const auto nx = static_cast<std::uint32_t>(grid_.nx);
  const std::size_t n_strips = (nx + kStripColumns - 1) / kStripColumns;
  strip_begin_.assign(n_strips + 1, static_cast<std::uint32_t>(n));
  for (std::size_t i = n; i-- > 0;) strip_begin_[(cell_[i] % nx) / kStripColumns] = static_cast<std::uint32_t>(i);
  for (std::size_t k = n_strips; k-- > 0;) strip_begin_[k] = std::min(strip_begin_[k], strip_begin_[k + 1]);
}

double CellIndex::max_list_displacement(const Particles& s) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  double d2 = 0;
#pragma omp parallel for schedule(static) reduction(max : d2)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double e2 = s.list_distance2(i);
    d2 = std::max(d2, e2 == e2 ? e2 : std::numeric_limits<double>::infinity());  // NaN: never listed
  }
  return std::sqrt(d2);
}

}  // namespace wavesph
