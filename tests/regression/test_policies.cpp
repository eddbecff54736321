// Every combination the registry compiles runs a short dam break without failing, conserves mass exactly
// and stays stable (no particle faster than the flow allows) over 200 steps; likewise with the density
// diffusion.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "physics/solver_registry.hpp"
#include "run_helpers.hpp"

namespace wavesph {
namespace {

using namespace wavesph::testing;

void expect_short_dam_break_runs(const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"resolution.dx=5e-3", "output.snapshot_interval=0"};
  all.insert(all.end(), sets.begin(), sets.end());
  const Case c = shipped_case("dam_break", all);
  // A directory of the test's own: ctest -j2 runs the tests of this file side by side.
  const std::string name = std::string("policies_") + ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const RunSummary s = run_quiet(c, name, 1, 200);
  ASSERT_EQ(s.clock.step, 200u);
  const Csv d = read_csv(std::string(WAVESPH_TEST_OUTPUT) + "/" + name + "/series/diagnostics.csv");
  // Mass: particles keep their mass and none is lost (the sum's order follows the sort: rounding).
  EXPECT_NEAR(d["mass"].front(), d["mass"].back(), 1e-12 * d["mass"].front());
  EXPECT_EQ(d["n_fluid"].front(), d["n_fluid"].back());
  // Stability: no particle faster than the dam-break front can be, 2√(gH) (Ritter 1892) with H = 2a.
  const double v_bound = 2.0 * std::sqrt(9.81 * 0.1143);
  for (double v : d["v_max"]) ASSERT_LT(v, v_bound);
  EXPECT_GT(d["e_kin"].back(), 0.0);
}

TEST(Policies, EveryCombinationRuns) {
  for (std::string_view kernel : kKernelNames) {
    for (std::string_view visc : kViscosityNames) {
      for (std::string_view integ : kIntegratorNames) {
        for (const char* xsph : {"false", "true"}) {
          for (const char* kgc : {"false", "true"}) {
            SCOPED_TRACE(fmt::format("{}_{}_{}_xsph={}_kgc={}", kernel, visc, integ, xsph, kgc));
            expect_short_dam_break_runs(
                {fmt::format("numerics.kernel={}", kernel), fmt::format("numerics.viscosity={}", visc),
                 fmt::format("numerics.integrator={}", integ), fmt::format("numerics.xsph={}", xsph),
                 fmt::format("numerics.kernel_gradient_correction={}", kgc)});
          }
        }
      }
    }
  }
}

// The density diffusion is compiled into every solver's force pass (chosen per evaluation): each kernel and
// viscosity with it, and the other options on, with the Shepard filter off as it would be used.
TEST(Policies, DensityDiffusionRunsWithEveryKernelAndViscosity) {
  for (std::string_view kernel : kKernelNames) {
    for (std::string_view visc : kViscosityNames) {
      SCOPED_TRACE(fmt::format("{}_{}_delta", kernel, visc));
      expect_short_dam_break_runs({fmt::format("numerics.kernel={}", kernel),
                                   fmt::format("numerics.viscosity={}", visc), "numerics.density_diffusion=0.1",
                                   "numerics.filter.type=none"});
    }
  }
  SCOPED_TRACE("verlet_xsph_kgc_delta_antuono");
  expect_short_dam_break_runs({"numerics.integrator=verlet", "numerics.xsph=true",
                               "numerics.kernel_gradient_correction=true", "numerics.density_diffusion=0.1",
                               "numerics.density_diffusion_form=antuono"});
}

}  // namespace
}  // namespace wavesph
