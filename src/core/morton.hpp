// Morton (Z-order) key of a 2-D cell: the bits of the cell's column and row interleaved, column in the
// even bits. Cells close in space get close keys, so particles sorted by key are close in memory. And the
// key the cell sort uses, Morton order within tiles of narrow strips (cell_key).
#pragma once

#include <cstdint>

namespace wavesph {

// Spreads the low 16 bits of v to the even bit positions of a 32-bit word.
constexpr std::uint32_t morton_spread(std::uint32_t v) {
  v &= 0x0000ffffu;
  v = (v | (v << 8)) & 0x00ff00ffu;
  v = (v | (v << 4)) & 0x0f0f0f0fu;
  v = (v | (v << 2)) & 0x33333333u;
  v = (v | (v << 1)) & 0x55555555u;
  return v;
}

// Key of cell (cx, cz); both must be below 2^16.
constexpr std::uint32_t morton_key(std::uint32_t cx, std::uint32_t cz) {
  return morton_spread(cx) | (morton_spread(cz) << 1);
}

// The order the cells are sorted in: the columns in strips of kStripColumns, numbered along x; each strip
// cut into tiles of kStripColumns × kStripColumns cells, numbered upwards; the cells of a tile in Morton
// order. Within a tile the Morton order keeps close cells close in memory, a tile's neighbours are one
// tile row or one strip away, and each strip is one contiguous range of the sorted particles, which the
// pass that takes each pair once walks strip by strip (CellIndex::strip). cx, cz below 2^16 − 1; the key
// stays below 0xfffffffd.
inline constexpr std::uint32_t kStripColumns = 4;
constexpr std::uint32_t cell_key(std::uint32_t cx, std::uint32_t cz) {
  static_assert(kStripColumns == 4, "the key's bit layout is for strips of 4 columns");
  return ((cx >> 2) << 18) | ((cz >> 2) << 4) | morton_key(cx & 3u, cz & 3u);
}

}  // namespace wavesph
