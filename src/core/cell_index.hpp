// Cell sort and cell index (STYLE.md "Neighbour search").
//
// Space is cut into square cells of side `cell` (2h, the kernel support, plus a skin). At every sort each
// particle's cell and its key are computed (once, not in a comparator: Morton order within tiles of
// narrow strips, core/morton.hpp), the particles are sorted by the composite key (cell key, particle id)
// with a stable radix sort — the id makes every key unique, so the order is the same whatever the input
// order or thread count — and one permutation is applied to every field. The owner sorts again only when
// a particle has moved half the skin (CellIndex::sort). Cell lookup then uses begin/end arrays over a
// plain linear cell index (row-major, x fastest): a long, shallow flume would leave a Morton-indexed
// table mostly empty.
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
  double x_lo = 0, z_lo = 0;                                // lower-left corner [m]
  double x_hi = 0, z_hi = 0;                                // upper-right corner [m]
  double x_sink = std::numeric_limits<double>::infinity();  // [m]
  double cell = 0;                                          // cell side [m]
  int nx = 0, nz = 0;                                       // number of cells

  static CellGrid covering(double x_lo, double z_lo, double x_hi, double z_hi, double cell);
  int num_cells() const { return nx * nz; }
};

struct SortResult {
  std::size_t n_lost = 0;     // particles removed because they left through the top of the box
  std::size_t n_sunk = 0;     // fluid particles removed because they reached x_sink
  double sunk_volume = 0;     // their volume Σ m/ρ [m² per metre of width]
  std::int64_t escaped = -1;  // index (after the sort) of the lowest-id particle that left the box
                              // through a side or the bottom, or -1
  double escaped_x = 0, escaped_z = 0;
  std::uint32_t escaped_id = 0;
  double sort_seconds = 0, list_seconds = 0;  // wall-clock time of the sort and of the lists [s]
};

// Where a sort places the particles: at their current positions, which become their list positions (a
// new build), or at the list positions they keep from the last build (a store restored from a checkpoint:
// the same order, cells and lists as the run that wrote it had).
enum class ListPositions { kCurrent, kKept };

class CellIndex {
 public:
  // Sorts `s` by cell, removes lost particles and rebuilds the index, all at the list positions (x_list,
  // z_list). The cells and the lists stay valid while every particle is within half the cell skin of its
  // list position (max_list_displacement): a pair within 2h then was within 2h + skin, one cell side,
  // when the lists were built, and a particle within 2h of a point is in the 3×3 cells around the point's
  // cell. So the owner re-sorts only when a particle has moved that far: Verlet's (1967) neighbour list
  // with a skin, which Domínguez et al. (2011, Int. J. Numer. Meth. Fluids 67, 2026–2042) weigh against
  // cell lists rebuilt every step for SPH.
  SortResult sort(Particles& s, const CellGrid& grid, ListPositions at = ListPositions::kCurrent);
  // The largest distance of a particle from its list position [m]; infinite if one has never been listed.
  static double max_list_displacement(const Particles& s);

  const CellGrid& grid() const { return grid_; }
  std::uint32_t cell_of(std::size_t i) const { return cell_[i]; }
  std::uint32_t begin(int c) const { return begin_[c]; }
  std::uint32_t end(int c) const { return end_[c]; }

  // Particle i's candidate neighbours come in two lists cut from the 3×3 cells around i's cell, each in
  // cell order, i itself in neither: its fluid candidates closer than one cell side — for a fluid
  // particle only those of higher index, since every pass over the fluid takes each fluid pair once, from
  // its particle of lower index (core/pair_loop.hpp); for a wall particle all of them — and its wall
  // candidates (a repulsive wall particle at any distance, since it acts through its normal distance, the
  // others within one cell side).
  template <class F>
  void for_each_fluid_candidate(std::size_t i, F&& f) const {
    const std::uint32_t* row = fluid_.first(i);
    for (const std::uint32_t *j = row, *e = row + fluid_.count[i]; j < e; ++j) f(*j);
  }
  template <class F>
  void for_each_wall_candidate(std::size_t i, F&& f) const {
    const std::uint32_t* row = walls_.first(i);
    for (const std::uint32_t *j = row, *e = row + walls_.count[i]; j < e; ++j) f(*j);
  }

  // The strips of a pass that takes each fluid pair once (for_each_fluid_candidate) and writes to both
  // particles of a pair: the cell columns in strips of kStripColumns (core/morton.hpp), numbered along x,
  // each a contiguous range of the sorted particles. The fluid neighbours of higher index of a particle
  // in strip k lie in strip k or k + 1, so the particles that two strips of the same parity write to are
  // disjoint, and each particle receives, while the strips of one parity are walked, from one strip only.
  // Walking the even strips (in parallel, each strip in order), then the odd ones, each particle's sums
  // add up in an order that depends on the particles alone, not on the number of threads.
  struct IndexRange {
    std::uint32_t begin, end;
  };
  std::size_t num_strips() const { return strip_begin_.empty() ? 0 : strip_begin_.size() - 1; }
  IndexRange strip(std::size_t k) const { return {strip_begin_[k], strip_begin_[k + 1]}; }

 private:
  std::uint32_t cell_row(double fz) const;
  void build_lists(const Particles& s);

  CellGrid grid_;
  std::vector<std::uint32_t> cell_;         // linear cell index of each (sorted) particle
  std::vector<std::uint32_t> begin_, end_;  // particle range of each cell
  // Neighbour lists, built by every sort (the two lists above): the candidates closer than one cell
  // side, 2h + skin, are every pair within 2h while no particle has moved half the skin. The passes skip
  // the two thirds of the cells' particles beyond the support, whose unpredictable rejection dominated
  // them once the particles leave the initial lattice (notes/performance.md). Fixed stride per list.
  struct CandidateList {
    std::vector<std::uint32_t> idx;
    std::vector<std::uint32_t> count;  // entries of each particle's list
    std::size_t stride = 0;
    const std::uint32_t* first(std::size_t i) const { return idx.data() + i * stride; }
  };
  CandidateList fluid_{{}, {}, 32}, walls_{{}, {}, 16};
  void build_strips();
  std::vector<std::uint32_t> strip_begin_;  // the first particle of each strip, and the end
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> perm_;
  RadixSort radix_;
};

}  // namespace wavesph
