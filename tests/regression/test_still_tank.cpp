// Still water in a tank (DESIGN.md §5): after 2 s the pressure is hydrostatic, ρg(d − z), no particle has
// gone through a wall and the kinetic energy of the start-up transient is decaying.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "io/hdf5_snapshot.hpp"
#include "run_helpers.hpp"

namespace wavesph {
namespace {

using namespace wavesph::testing;

TEST(StillTank, HydrostaticAfterTwoSeconds) {
  const Case c = shipped_case("still_tank");
  const RunSummary sum = run_quiet(c, "still_tank", 0);  // throws if a particle goes through a wall
  ASSERT_NEAR(sum.clock.t, 2.0, 1e-12);
  EXPECT_EQ(sum.clock.n_lost, 0u);
  const std::string dir = std::string(WAVESPH_TEST_OUTPUT) + "/still_tank";
  const std::string last = snapshots(dir).back();
  ASSERT_NEAR(read_snapshot_time(last), 2.0, 1e-12);

  const double d = 0.40, rho0 = 1000.0, g = 9.81, dx = c.sph.dx, h = c.sph.h;
  const auto x = read_snapshot_field(last, "x"), z = read_snapshot_field(last, "z");
  const auto p = read_snapshot_field(last, "p"), kind = read_snapshot_field(last, "kind");
  // Every fluid particle is inside the tank.
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (kind[i] != 0) continue;
    ASSERT_GT(x[i], 0.0);
    ASSERT_LT(x[i], 0.5);
    ASSERT_GT(z[i], 0.0);
  }
  // Pressure profile, averaged over each lattice row in the middle of the tank (≥ 0.1 m = 7.7 h from the
  // side walls, away from the corners), from 2h above the bed to 2h below the surface (where the kernel
  // is whole). Tolerance: 2 % of the bed pressure ρgd (issue 2's acceptance).
  double worst = 0;
  for (double zr = 2 * h; zr <= d - 2 * h; zr += dx) {
    double sum_p = 0;
    int n = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (kind[i] == 0 && x[i] > 0.1 && x[i] < 0.4 && std::abs(z[i] - zr) < 0.5 * dx) {
        sum_p += p[i];
        ++n;
      }
    }
    ASSERT_GT(n, 10) << "row z = " << zr;
    const double err = (sum_p / n - rho0 * g * (d - zr)) / (rho0 * g * d);
    worst = std::max(worst, std::abs(err));
    EXPECT_LT(std::abs(err), 0.02) << "z = " << zr << ": P = " << sum_p / n << " Pa, ρg(d − z) = "
                                   << rho0 * g * (d - zr) << " Pa";
  }
  std::printf("[still tank] largest pressure error: %.2f %% of rho*g*d\n", 100 * worst);

  // Kinetic energy: the start-up transient decays (mean over the last 0.5 s well below its peak in the
  // first 0.5 s, and still falling from [1, 1.5] to [1.5, 2] s).
  const Csv diag = read_csv(dir + "/series/diagnostics.csv");
  auto mean_over = [&](double a, double b) {
    double s = 0;
    int n = 0;
    for (std::size_t i = 0; i < diag.rows(); ++i) {
      if (diag["t"][i] >= a && diag["t"][i] < b) {
        s += diag["e_kin"][i];
        ++n;
      }
    }
    return s / n;
  };
  double peak = 0;
  for (std::size_t i = 0; i < diag.rows() && diag["t"][i] < 0.5; ++i) peak = std::max(peak, diag["e_kin"][i]);
  const double late = mean_over(1.5, 2.01);
  std::printf("[still tank] e_kin: peak %.3e J/m in [0, 0.5] s, mean %.3e in [1, 1.5] s, %.3e in [1.5, 2] s\n", peak,
              mean_over(1.0, 1.5), late);
  EXPECT_LT(late, 0.25 * peak);
  EXPECT_LT(late, mean_over(1.0, 1.5));
}

}  // namespace
}  // namespace wavesph
