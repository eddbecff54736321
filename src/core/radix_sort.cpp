#include "core/radix_sort.hpp"

#include <array>
#include <numeric>

namespace wavesph {

void RadixSort::sort(std::vector<std::uint64_t>& keys, std::vector<std::uint32_t>& perm) {
  const std::size_t n = keys.size();
  perm.resize(n);
  std::iota(perm.begin(), perm.end(), 0u);
  key_buf_.resize(n);
  perm_buf_.resize(n);
  for (int shift = 0; shift < 64; shift += 8) {
    std::array<std::size_t, 256> count{};
    for (std::size_t i = 0; i < n; ++i) ++count[(keys[i] >> shift) & 0xffu];
    bool constant = false;
    for (std::size_t c : count) constant = constant || c == n;
    if (constant) continue;
    std::size_t sum = 0;
    for (std::size_t& c : count) {
      const std::size_t k = c;
      c = sum;
      sum += k;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t dst = count[(keys[i] >> shift) & 0xffu]++;
      key_buf_[dst] = keys[i];
      perm_buf_[dst] = perm[i];
    }
    keys.swap(key_buf_);
    perm.swap(perm_buf_);
  }
}

}  // namespace wavesph
