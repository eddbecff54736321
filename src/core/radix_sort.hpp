// Stable least-significant-digit radix sort of 64-bit keys (8-bit digits), O(N) per digit. Digits that
// are the same in every key are skipped, so a key that uses few bits costs few passes.
#pragma once

#include <cstdint>
#include <vector>

namespace wavesph {

class RadixSort {
 public:
  // On return perm[i] is the index (into `keys` as given) of the i-th smallest key; ties keep their
  // input order. `keys` is left sorted.
  void sort(std::vector<std::uint64_t>& keys, std::vector<std::uint32_t>& perm);

 private:
  std::vector<std::uint64_t> key_buf_;
  std::vector<std::uint32_t> perm_buf_;
};

}  // namespace wavesph
