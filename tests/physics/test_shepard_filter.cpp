// The Shepard filter (physics/shepard_filter.hpp).
#include "physics/shepard_filter.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "physics/kernels.hpp"
#include "physics/solver_registry.hpp"

namespace wavesph {
namespace {

// Shepard filter: a uniform density is kept exactly; noise is smoothed inside the region only.
TEST(ShepardFilter, KeepsUniformDensitySmoothsNoiseInsideTheRegionOnly) {
  SphParams prm;
  prm.dx = 0.01;
  prm.h = 0.013;
  prm.c0 = 20;
  prm.depth = 0.3;
  prm.shepard.x_min = 0.15;  // filter only the right half
  const QuadraticKernel kernel(prm.h);
  Particles s;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> noise(-3.0, 3.0);
  for (int i = 1; i < 30; ++i) {
    for (int j = 1; j < 30; ++j) s.push(Kind::kFluid, i * 0.01, j * 0.01, 1000.0 * 1e-4, 1000.0);
  }
  CellIndex ci;
  ci.sort(s, wcsph_grid(0.0, 0.0, 0.3, 0.3, prm.h));
  ShepardScratch buf;
  shepard_filter(s, ci, kernel, prm.shepard, buf);
  for (double r : s.rho) ASSERT_NEAR(r, 1000.0, 1e-9);
  for (double& r : s.rho) r += noise(rng);
  const std::vector<double> before = s.rho;
  shepard_filter(s, ci, kernel, prm.shepard, buf);
  double var_before = 0, var_after = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.x[i] < 0.15) {
      ASSERT_EQ(s.rho[i], before[i]);  // outside the region: untouched
    } else if (s.x[i] > 0.2 && s.x[i] < 0.26 && s.z[i] > 0.05 && s.z[i] < 0.25) {
      var_before += (before[i] - 1000) * (before[i] - 1000);
      var_after += (s.rho[i] - 1000) * (s.rho[i] - 1000);
    }
  }
  EXPECT_LT(var_after, 0.5 * var_before);  // interior noise smoothed
}

}  // namespace
}  // namespace wavesph
