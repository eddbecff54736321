// Morton (Z-order) key of a 2-D cell: the bits of the cell's column and row interleaved, column in the
// even bits. Cells close in space get close keys, so particles sorted by key are close in memory.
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

}  // namespace wavesph
