// Same case, same build: the same bits for any thread count (gather loops, fixed-order sums).
#include <gtest/gtest.h>

#include "io/hdf5_snapshot.hpp"
#include "run_helpers.hpp"

namespace wavesph {
namespace {

using namespace wavesph::testing;

TEST(Determinism, DamBreakSnapshotIsIdenticalOnOneAndTwoThreads) {
  // CI resolution (a/20), SPS and the Shepard filter on; 300 steps take the surge well off the wall.
  const Case c = shipped_case("dam_break", {"resolution.dx=2.8575e-3", "output.snapshot_interval=0.002"});
  const RunSummary one = run_quiet(c, "determinism_1", 1, 300);
  const RunSummary two = run_quiet(c, "determinism_2", 2, 300);
  ASSERT_EQ(one.threads, 1);
  ASSERT_EQ(two.threads, 2);
  ASSERT_EQ(one.clock.step, 300u);
  EXPECT_EQ(one.clock.t, two.clock.t);
  const auto a = snapshots(std::string(WAVESPH_TEST_OUTPUT) + "/determinism_1");
  const auto b = snapshots(std::string(WAVESPH_TEST_OUTPUT) + "/determinism_2");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 2u);
  for (const char* field : {"id", "x", "z", "vx", "vz", "rho", "p"}) {
    EXPECT_EQ(read_snapshot_field(a.back(), field), read_snapshot_field(b.back(), field)) << field;
  }
  // The whole files and the series are the same bytes.
  EXPECT_EQ(read_file(a.back()), read_file(b.back()));
  EXPECT_EQ(read_file(std::string(WAVESPH_TEST_OUTPUT) + "/determinism_1/series/diagnostics.csv"),
            read_file(std::string(WAVESPH_TEST_OUTPUT) + "/determinism_2/series/diagnostics.csv"));
}

}  // namespace
}  // namespace wavesph
