// Cell sort and cell index (STYLE.md "Neighbour search").
//
// Space is cut into square cells of side `cell` (≥ 2h, the kernel support). Once per step each particle's
// cell and its Morton key are computed (once, not in a comparator), the particles are sorted by the
// composite key (Morton key, particle id) with a stable radix sort — the id makes every key unique, so
// the order is the same whatever the input order or thread count — and one permutation is applied to
// every field. Cell lookup then uses begin/end arrays over a plain linear cell index (row-major, x
// fastest): a long, shallow flume would leave a Morton-indexed table mostly empty.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/particles.hpp"
#include "core/radix_sort.hpp"

namespace wavesph {

// The box covered by cells. Particles above `z_hi` have left the domain over the walls (lost); fluid
// particles at or beyond `x_sink` have left it over a structure into its lee (overtopping: removed and
// counted, DESIGN.md §4); particles beyond any other side have escaped.
struct CellGrid {
  double x_lo = 0, z_lo = 0;  // lower-left corner [m]
  double x_hi = 0, z_hi = 0;  // upper-right corner [m]
  double x_sink = std::numeric_limits<double>::infinity();  // [m]
  double cell = 0;            // cell side [m]
  int nx = 0, nz = 0;         // number of cells

  static CellGrid covering(double x_lo, double z_lo, double x_hi, double z_hi, double cell);
  int num_cells() const { return nx * nz; }
};

struct SortResult {
  std::size_t n_lost = 0;           // particles removed because they left through the top of the box
  std::size_t n_sunk = 0;           // fluid particles removed because they reached x_sink
  double sunk_volume = 0;           // their volume Σ m/ρ [m² per metre of width]
  std::int64_t escaped = -1;        // index (after the sort) of the lowest-id particle that left the box
                                    // through a side or the bottom, or -1
  double escaped_x = 0, escaped_z = 0;
  std::uint32_t escaped_id = 0;
  double sort_seconds = 0, list_seconds = 0;  // wall-clock time of the sort and of the lists [s]
};

class CellIndex {
 public:
  // Sorts `s` by cell, removes lost particles and rebuilds the index.
  SortResult sort(Particles& s, const CellGrid& grid);

  const CellGrid& grid() const { return grid_; }
  std::uint32_t cell_of(std::size_t i) const { return cell_[i]; }
  std::uint32_t begin(int c) const { return begin_[c]; }
  std::uint32_t end(int c) const { return end_[c]; }

  // Calls f(j) for every candidate neighbour j of particle i (i itself included): the particles of the
  // 3×3 cells around i's cell that are closer than one cell side or are not fluid (i's neighbour list,
  // below), in cell order.
  template <class F>
  void for_each_candidate(std::size_t i, F&& f) const {
    const std::uint32_t* j = list_.data() + i * list_stride_;
    for (const std::uint32_t* e = j + list_count_[i]; j < e; ++j) f(*j);
  }

 private:
  std::uint32_t cell_row(double fz) const;
  void build_lists(const Particles& s);

  CellGrid grid_;
  std::vector<std::uint32_t> cell_;         // linear cell index of each (sorted) particle
  std::vector<std::uint32_t> begin_, end_;  // particle range of each cell
  // Neighbour lists, built by every sort: for each particle, the particles of its 3×3 cells that are
  // closer than one cell side (2h + skin: every pair within 2h at both force evaluations of a step, as
  // the solver re-sorts when a particle would move more than half the skin before the second; after
  // the corrector's full step that no longer holds, so between steps search the cells, as
  // free_surface.hpp does) or are not fluid (a wall particle acts
  // through its normal distance, up to √(4h² + Δb²) away), in cell order: the passes see the same
  // neighbours in the same order as from the cells, so the sums are the same bits, but skip the two
  // thirds of the cells' particles beyond the support, whose unpredictable rejection dominated the
  // passes once the particles leave the initial lattice (notes/performance.md). Fixed stride.
  std::vector<std::uint32_t> list_;
  std::vector<std::uint32_t> list_count_;  // entries of each particle's list
  std::size_t list_stride_ = 48;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> perm_;
  RadixSort radix_;
};

}  // namespace wavesph
