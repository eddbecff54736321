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
      key = morton_key(static_cast<std::uint32_t>(fx), cell_row(fz));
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
  list_count_.resize(static_cast<std::size_t>(n));
  for (;;) {
    list_.resize(static_cast<std::size_t>(n) * list_stride_);
    std::uint32_t longest = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(max : longest)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      std::uint32_t* out = list_.data() + i * list_stride_;
      // Branch-free: every candidate is written, the count advances past the kept ones; the last slot is
      // a spare that takes the writes once a list is full (then it is built again, longer).
      const std::size_t cap = list_stride_ - 1;
      std::size_t count = 0;
      const double x_i = s.x[i], z_i = s.z[i];
      const int c = static_cast<int>(cell_[i]);
      const int cx = c % grid_.nx, cz = c / grid_.nx;
      const int x_first = cx > 0 ? cx - 1 : 0, x_last = cx + 1 < grid_.nx ? cx + 1 : cx;
      const int z_first = cz > 0 ? cz - 1 : 0, z_last = cz + 1 < grid_.nz ? cz + 1 : cz;
      for (int jz = z_first; jz <= z_last; ++jz) {
        for (int jx = x_first; jx <= x_last; ++jx) {
          const int cj = jz * grid_.nx + jx;
          for (std::uint32_t j = begin_[cj], e = end_[cj]; j < e; ++j) {
            const double dx = x_i - s.x[j], dz = z_i - s.z[j];
            // A repulsive wall particle (wall_type 0) acts through its normal distance: kept at any distance.
            const bool keep = ((s.kind[j] != kFluid) & (s.wall_type[j] == 0)) | (dx * dx + dz * dz < cell2);
            out[std::min(count, cap)] = j;
            count += keep;
          }
        }
      }
      list_count_[i] = static_cast<std::uint32_t>(count);
      longest = std::max(longest, static_cast<std::uint32_t>(count));
    }
    if (longest <= list_stride_ - 1) return;
    list_stride_ = longest + 17;  // denser than ever before: longer lists, built again
  }
}

}  // namespace wavesph
