#include "core/cell_index.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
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

SortResult CellIndex::sort(Particles& s, const CellGrid& grid) {
  const auto t0 = std::chrono::steady_clock::now();
  grid_ = grid;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  constexpr std::uint32_t kLostKey = 0xffffffffu;  // above every Morton key of 16-bit cells
  constexpr std::uint32_t kEscapedKey = 0xfffffffeu;
  constexpr std::uint32_t kSunkKey = 0xfffffffdu;
  constexpr std::uint8_t kFluid = static_cast<std::uint8_t>(Kind::kFluid);
  keys_.resize(n);
  const double inv = 1.0 / grid.cell;
  // Ids are unique, so the largest is at least n − 1: its bit width is enough room for every id.
  std::uint32_t max_id = 0;
#pragma omp parallel for schedule(static) reduction(max : max_id)
  for (std::ptrdiff_t i = 0; i < n; ++i) max_id = std::max(max_id, s.id[i]);
  const int shift = std::max(1, static_cast<int>(std::bit_width(max_id)));

#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double fx = (s.x[i] - grid.x_lo) * inv;
    const double fz = (s.z[i] - grid.z_lo) * inv;
    std::uint32_t key;
    if (s.z[i] > grid.z_hi) {
      key = kLostKey;
    } else if (s.x[i] >= grid.x_sink && s.kind[i] == kFluid) {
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
        r.escaped_x = s.x[i];
        r.escaped_z = s.z[i];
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
    const auto cx = static_cast<std::uint32_t>((s.x[i] - grid.x_lo) * inv);
    cell_[i] = cell_row((s.z[i] - grid.z_lo) * inv) * grid.nx + cx;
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
  constexpr std::uint8_t kFluid = static_cast<std::uint8_t>(Kind::kFluid);
  const double cell2 = grid_.cell * grid_.cell;
  fluid_.above.resize(static_cast<std::size_t>(n));
  fluid_.below.resize(static_cast<std::size_t>(n));
  walls_.count.resize(static_cast<std::size_t>(n));
  for (;;) {
    fluid_.idx.resize(static_cast<std::size_t>(n) * fluid_.stride);
    walls_.idx.resize(static_cast<std::size_t>(n) * walls_.stride);
    std::uint32_t longest_fluid = 0, longest_walls = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(max : longest_fluid, longest_walls)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      // The fluid candidates branch-free, in one row of fluid_.stride slots filled from both ends: those of
      // higher index from the front, those of lower index from the back. Every candidate is written, at
      // the front or the back, and that end's count advances past it if it is kept; while the two ends
      // leave a slot between them the writes land there (once they meet, the lists are built again,
      // longer). The wall candidates, rarer and bunched along the walls, behind a branch.
      std::uint32_t* fluid = fluid_.idx.data() + i * fluid_.stride;
      std::uint32_t* wall = walls_.idx.data() + i * walls_.stride;
      const std::size_t last = fluid_.stride - 1, cap_wall = walls_.stride - 1;
      std::size_t n_up = 0, n_down = 0, n_wall = 0;
      const double x_i = s.x[i], z_i = s.z[i];
      const int c = static_cast<int>(cell_[i]);
      const int cx = c % grid_.nx, cz = c / grid_.nx;
      const int x_first = cx > 0 ? cx - 1 : 0, x_last = cx + 1 < grid_.nx ? cx + 1 : cx;
      const int z_first = cz > 0 ? cz - 1 : 0, z_last = cz + 1 < grid_.nz ? cz + 1 : cz;
      const auto self = static_cast<std::uint32_t>(i);
      for (int jz = z_first; jz <= z_last; ++jz) {
        for (int jx = x_first; jx <= x_last; ++jx) {
          const int cj = jz * grid_.nx + jx;
          for (std::uint32_t j = begin_[cj], e = end_[cj]; j < e; ++j) {
            const double dx = x_i - s.x[j], dz = z_i - s.z[j];
            const bool near = dx * dx + dz * dz < cell2;
            if (s.kind[j] != kFluid) {
              // A repulsive wall particle (wall_type 0) acts through its normal distance: kept at any distance.
              wall[std::min(n_wall, cap_wall)] = j;
              n_wall += (s.wall_type[j] == 0) | near;
              continue;
            }
            const bool up = j > self;
            const std::size_t front = std::min(n_up, last), back = last - std::min(n_down, last);
            fluid[up ? front : back] = j;
            n_up += near & up;
            n_down += near & (j < self);
          }
        }
      }
      fluid_.above[i] = static_cast<std::uint32_t>(n_up);
      fluid_.below[i] = static_cast<std::uint32_t>(n_down);
      walls_.count[i] = static_cast<std::uint32_t>(n_wall);
      longest_fluid = std::max(longest_fluid, static_cast<std::uint32_t>(n_up + n_down));
      longest_walls = std::max(longest_walls, static_cast<std::uint32_t>(n_wall));
    }
    // Valid if a slot was left between the ends (fluid) or the spare slot was not needed (walls).
    const bool fluid_full = longest_fluid > fluid_.stride - 1, walls_full = longest_walls > walls_.stride - 1;
    // Denser than ever before: longer lists, built again.
    if (fluid_full) fluid_.stride = longest_fluid + 17;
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

}  // namespace wavesph
