// The shipped dam break against a wall (cases/dam_break_impact.toml) at a coarse resolution, through the
// run's pressure probes on the far wall: what the flow must do, not the laboratory's values (which are
// kept aside for an independent check).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "run_helpers.hpp"

namespace wavesph {
namespace {

using namespace wavesph::testing;

TEST(DamBreakImpact, TheFrontReachesTheWallNoFasterThanRittersAndThePressureThenGrowsWithDepth) {
  // dx = 10 mm (1 800 fluid particles), to t = 0.6 s: T = t·√(g/H) = 3.43, past the impact (T ≈ 2.5 in
  // this run, 2.46 at the case's 5 mm).
  const double H = 0.3, g = 9.81, rho_g_h = 1000 * g * H, scale = std::sqrt(g / H);
  const Case c = shipped_case("dam_break_impact", {"resolution.dx=0.01", "time.end=0.6", "output.snapshot_interval=0"});
  run_quiet(c, "dam_break_impact", 1);
  const Csv p = read_csv(std::string(WAVESPH_TEST_OUTPUT) + "/dam_break_impact/series/pressure_probes.csv");
  const std::vector<std::string> probes{"P1", "P2", "P3", "P4"};  // at z = 3, 15, 30, 80 mm
  const std::vector<double>& t = p["t"];
  // Ritter's (1892) dry-bed front, the fastest an ideal fluid released from rest runs (2√(gH)), reaches the
  // wall 1.01 m from the column at T = 1.01/(2H) = 1.68: no probe reads water before. The front must
  // arrive by T = 3 all the same (the bed's friction and the repulsive wall's layer slow it, not stop it).
  const double t_ritter = 1.01 / (2.0 * H) / scale;
  std::vector<double> arrival(probes.size(), NAN), mean_after(probes.size(), 0.0);
  std::size_t n_after = 0, p4_dry_after = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    for (std::size_t i = 0; i < probes.size(); ++i) {
      const double v = p[probes[i]][k];
      if (t[k] < t_ritter) {
        EXPECT_EQ(v, 0.0) << probes[i] << " at T = " << t[k] * scale;
      }
      if (v != 0.0 && std::isnan(arrival[i])) arrival[i] = t[k] * scale;
      if (t[k] * scale >= 2.7) mean_after[i] += v;
    }
    n_after += t[k] * scale >= 2.7;
    p4_dry_after += t[k] * scale >= 2.7 && p["P4"][k] == 0.0;
  }
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LT(arrival[i], 3.0) << probes[i];
  // The impact at the foot of the wall exceeds the column's hydrostatic pressure ρgH: the front's
  // momentum stops there (its dynamic pressure ½ρu², u ≈ 2√(gH) at the toe, is several ρgH).
  double peak = 0;
  for (double v : p["P1"]) peak = std::max(peak, v);
  EXPECT_GT(peak, rho_g_h);
  // After the impact (T from 2.7 to 3.43) the water piles up against the wall: the mean pressure falls
  // with the probe's height (this run: 0.94, 0.75, 0.48, −0.04 ρgH at 3, 15, 30, 80 mm; at dx = 9.9 and
  // 10.1 mm 0.65, 0.53, 0.43, 0.05 and 0.52, 0.39, 0.26, −0.05: the pressure noise, ±1 ρgH at this
  // resolution, leaves the highest probe's mean within 0.05 ρgH of zero, either sign), and the highest
  // probe is under water all the while (it reads fluid within 2h at every sample).
  ASSERT_GT(n_after, 100u);
  for (std::size_t i = 0; i + 1 < probes.size(); ++i) {
    EXPECT_GT(mean_after[i], mean_after[i + 1]) << probes[i] << " against " << probes[i + 1];
  }
  EXPECT_EQ(p4_dry_after, 0u) << "samples of P4 without fluid after T = 2.7";
}

}  // namespace
}  // namespace wavesph
