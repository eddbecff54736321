#include "core/radix_sort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace wavesph {
namespace {

// Slow twin: std::stable_sort of the indices by key.
TEST(RadixSort, MatchesStableSortWithDuplicateKeys) {
  std::mt19937_64 rng(7);
  for (int bits : {4, 20, 40, 64}) {
    std::vector<std::uint64_t> keys(5000);
    for (auto& k : keys) k = bits == 64 ? rng() : rng() & ((1ull << bits) - 1);
    std::vector<std::uint32_t> expect(keys.size());
    std::iota(expect.begin(), expect.end(), 0u);
    std::stable_sort(expect.begin(), expect.end(), [&](auto a, auto b) { return keys[a] < keys[b]; });
    std::vector<std::uint64_t> sorted = keys;
    std::vector<std::uint32_t> perm;
    RadixSort().sort(sorted, perm);
    EXPECT_EQ(perm, expect) << bits << " bits";
    EXPECT_TRUE(std::is_sorted(sorted.begin(), sorted.end()));
  }
}

TEST(RadixSort, EmptyAndConstant) {
  std::vector<std::uint64_t> keys;
  std::vector<std::uint32_t> perm;
  RadixSort r;
  r.sort(keys, perm);
  EXPECT_TRUE(perm.empty());
  keys.assign(10, 42);
  r.sort(keys, perm);
  for (std::uint32_t i = 0; i < 10; ++i) EXPECT_EQ(perm[i], i);
}

}  // namespace
}  // namespace wavesph
