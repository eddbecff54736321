// Dam break against Martin & Moyce (1952): surge front Z(T) and residual column height η(τ).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "io/hdf5_snapshot.hpp"
#include "run_helpers.hpp"

namespace wavesph {
namespace {

using namespace wavesph::testing;

constexpr double kA = 0.05715;  // column width a [m] (2.25 in)
constexpr double kG = 9.81;

// Linear interpolation of y(x) in a sorted table.
double interp(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const auto it = std::lower_bound(x.begin(), x.end(), at);
  if (it == x.begin()) return y.front();
  if (it == x.end()) return y.back();
  const std::size_t i = static_cast<std::size_t>(it - x.begin());
  const double w = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

TEST(DamBreak, SurgeFrontAndColumnHeightFollowMartinMoyce) {
  // CI resolution: a/20 (800 fluid particles), to T = t√(2g/a) = 3.4, the end of the surge data.
  const double t_end = 3.4 / std::sqrt(2 * kG / kA);
  const Case c = shipped_case("dam_break", {"resolution.dx=2.8575e-3", "output.snapshot_interval=0.004",
                                            "output.series_interval=0.001", "time.end=" + std::to_string(t_end)});
  const RunSummary sum = run_quiet(c, "dam_break", 0);
  EXPECT_EQ(sum.clock.n_lost, 0u);
  const std::string dir = std::string(WAVESPH_TEST_OUTPUT) + "/dam_break";
  const Csv diag = read_csv(dir + "/series/diagnostics.csv");
  const Csv front = read_csv(std::string(WAVESPH_SOURCE_DIR) + "/tests/data/martin_moyce_1952_n2.csv");
  const Csv height = read_csv(std::string(WAVESPH_SOURCE_DIR) + "/tests/data/martin_moyce_1952_n2_height.csv");

  // Surge front: the rightmost fluid particle. Acceptance: |Z_sph − Z_exp| ≤ 10 % of Z_exp for T ≥ 1.
  std::vector<double> T, Z;
  for (std::size_t i = 0; i < diag.rows(); ++i) {
    T.push_back(diag["t"][i] * std::sqrt(2 * kG / kA));
    Z.push_back(diag["x_max"][i] / kA);
  }
  double worst = 0;
  for (std::size_t k = 0; k < front.rows(); ++k) {
    const double Tk = front["T"][k], Zk = front["Z"][k];
    if (Tk < 1.0 || Tk > T.back()) continue;
    const double err = std::abs(interp(T, Z, Tk) - Zk) / Zk;
    worst = std::max(worst, err);
    EXPECT_LT(err, 0.10) << "T = " << Tk << ": Z = " << interp(T, Z, Tk) << ", experiment " << Zk;
  }
  std::printf("[dam break] surge front: largest relative error in Z for T >= 1: %.1f %%\n", 100 * worst);

  // Residual column height at the back wall: the highest fluid particle within 2dx of it.
  std::vector<double> tau, eta;
  for (const std::string& snap : snapshots(dir)) {
    const auto x = read_snapshot_field(snap, "x"), z = read_snapshot_field(snap, "z");
    const auto kind = read_snapshot_field(snap, "kind");
    double top = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (kind[i] == 0 && x[i] < 2 * 2.8575e-3) top = std::max(top, z[i]);
    }
    tau.push_back(read_snapshot_time(snap) * std::sqrt(kG / kA));
    eta.push_back(top / (2 * kA));
  }
  double worst_h = 0;
  for (std::size_t k = 0; k < height.rows(); ++k) {
    const double tk = height["tau"][k], ek = height["eta"][k];
    if (tk > tau.back()) continue;
    const double err = std::abs(interp(tau, eta, tk) - ek) / ek;
    worst_h = std::max(worst_h, err);
    EXPECT_LT(err, 0.10) << "tau = " << tk << ": eta = " << interp(tau, eta, tk) << ", experiment " << ek;
  }
  std::printf("[dam break] column height: largest relative error for tau <= %.2f: %.1f %%\n", tau.back(),
              100 * worst_h);
}

}  // namespace
}  // namespace wavesph
