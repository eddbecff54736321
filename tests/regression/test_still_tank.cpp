// Still water in a tank (DESIGN.md §5): after 2 s the pressure is hydrostatic, ρg(d − z′) with z′ measured
// from the bottom of the water, no particle has gone through a wall and the kinetic energy of the start-up
// transient is decaying.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "io/hdf5_snapshot.hpp"
#include "run_helpers.hpp"

namespace wavesph {
namespace {

using namespace wavesph::testing;

// One run per test process, shared by the checks below (ctest runs each test in its own process, so
// the enabled checks are one test).
struct StillTankRun {
  StillTankRun(const std::string& name, const std::vector<std::string>& sets, double end_time)
      : c(shipped_case("still_tank", sets)),
        summary(run_quiet(c, name, 0)),  // throws if a particle goes through a wall
        dir(std::string(WAVESPH_TEST_OUTPUT) + "/" + name),
        end(end_time) {}
  Case c;
  RunSummary summary;
  std::string dir;
  double end;
};
const StillTankRun& still_tank() {
  static const StillTankRun run("still_tank", {}, 2.0);
  return run;
}

void check_no_particle_through_a_wall(const StillTankRun& r) {
  ASSERT_NEAR(r.summary.clock.t, r.end, 1e-12);
  EXPECT_EQ(r.summary.clock.n_lost, 0u);
  const std::string last = snapshots(r.dir).back();
  ASSERT_NEAR(read_snapshot_time(last), r.end, 1e-12);
  const auto x = read_snapshot_field(last, "x"), z = read_snapshot_field(last, "z");
  const auto kind = read_snapshot_field(last, "kind");
  std::size_t n_fluid = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (kind[i] != 0) continue;
    ++n_fluid;
    ASSERT_GT(x[i], 0.0);
    ASSERT_LT(x[i], 0.5);
    ASSERT_GT(z[i], 0.0);
    ASSERT_LT(z[i], 0.45);
  }
  EXPECT_EQ(n_fluid, r.summary.n_fluid);
}

void check_kinetic_energy_decays(const StillTankRun& r) {
  // The start-up transient decays: the mean over the last 0.5 s is well below the peak of the first 0.5 s
  // and below the mean over [1, 1.5] s.
  const Csv diag = read_csv(r.dir + "/series/diagnostics.csv");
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
  const double mid = mean_over(1.0, 1.5), late = mean_over(1.5, 2.01);
  std::printf("[still tank] e_kin: peak %.3e J/m in [0, 0.5] s, mean %.3e in [1, 1.5] s, %.3e in [1.5, 2] s\n", peak,
              mid, late);
  EXPECT_LT(late, 0.25 * peak);
  EXPECT_LT(late, mid);
}

// Hydrostatic pressure within 2 % of ρgd away from the walls and the surface.
// The case has the kernel gradient correction on (numerics.kernel_gradient_correction): with the plain
// gradient the operator's moment −Σ V_b z_ab² F_ab is about 0.965 on the arrangement the tank settles to,
// the pressure grows 3.5 % too steeply and at 2 s it is up to 6.7 % of ρgd high (next to the bed; 0.8 %
// near the surface). With the correction: 0.9 %.
//
// The reference: the fluid fills the lattice rows z = j·dx, 0 < z ≤ d (io/geometry.cpp), each row standing
// for a layer dx thick, so the water column spans (dx/2, d + dx/2]: its surface is half a spacing above
// the top row and the weight of the water above a particle at z is ρg(d + dx/2 − z), i.e. ρg(d − z′) with
// z′ = z − dx/2 measured from the bottom of the water (1.25 % of ρgd above ρg(d − z)). Each particle is
// compared with the reference at its own height: the rows of a settled tank are not at the lattice heights,
// and a layer compared with ρg(d − z) at its nominal height is off by up to 1 % of ρgd.
void check_pressure_is_hydrostatic(const StillTankRun& r, double tolerance) {
  const std::string last = snapshots(r.dir).back();
  const double d = 0.40, rho0 = 1000.0, g = 9.81, dx = r.c.sph.dx, h = r.c.sph.h;
  const double z_surface = d + 0.5 * dx;
  auto hydrostatic = [&](double z) { return rho0 * g * (z_surface - z); };
  const auto x = read_snapshot_field(last, "x"), z = read_snapshot_field(last, "z");
  const auto p = read_snapshot_field(last, "p"), kind = read_snapshot_field(last, "kind");
  // Pressure error averaged over layers dx thick in the middle of the tank (≥ 0.1 m = 7.7 h from the side
  // walls, away from the corners), from 2h above the bed's wall particles to 2h below the surface (one
  // kernel support from both: the kernel is whole and the wall force does not reach). Tolerance (a fraction of
  // the bed pressure ρgd) by the caller.
  double worst = 0, worst_local = 0;
  for (double z_lo = 2 * h; z_lo + dx <= z_surface - 2 * h + 1e-12; z_lo += dx) {
    double sum_err = 0, sum_ref = 0;
    int n = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (kind[i] == 0 && x[i] > 0.1 && x[i] < 0.4 && z[i] >= z_lo && z[i] < z_lo + dx) {
        sum_err += p[i] - hydrostatic(z[i]);
        sum_ref += hydrostatic(z[i]);
        ++n;
      }
    }
    ASSERT_GT(n, 10) << "layer z = " << z_lo;
    const double err = sum_err / n / (rho0 * g * d);
    worst = std::max(worst, std::abs(err));
    worst_local = std::max(worst_local, std::abs(sum_err / sum_ref));
    EXPECT_LT(std::abs(err), tolerance) << "z in [" << z_lo << ", " << z_lo + dx
                                        << "): P − ρg(d + dx/2 − z) = " << sum_err / n << " Pa";
  }
  std::printf("[still tank] largest pressure error: %.2f %% of rho*g*d (%.2f %% of the local rho*g*(d - z'))\n",
              100 * worst, 100 * worst_local);
}

// One 2 s run, all three checks (one test, so ctest runs the tank once).
TEST(StillTank, HydrostaticNoParticleThroughAWallKineticEnergyDecays) {
  const StillTankRun& r = still_tank();
  check_no_particle_through_a_wall(r);
  check_kinetic_energy_decays(r);
  check_pressure_is_hydrostatic(r, 0.02);
}

// The tank with dummy-particle walls (physics/dummy_wall.hpp), free-slip and no-slip, at dx = 0.02 m (20
// particles deep): 4 s, well past the start-up transient, with the checks and the tolerance of the
// repulsive tank above. (Measured: the largest layer error is 0.9–1.1 % at 2–4 s for both slips; it grows to
// 2.4 % by 10 s, notes/flume_decay.md §11.)
void check_dummy_tank(const char* type) {
  const std::string name = std::string("still_tank_") + type;
  const StillTankRun r(name,
                       {std::string("geometry.wall[0].type=\"") + type + "\"", "resolution.dx=0.02", "time.end=4",
                        "output.snapshot_interval=1"},
                       4.0);
  check_no_particle_through_a_wall(r);
  check_pressure_is_hydrostatic(r, 0.02);
}

TEST(StillTank, DummyFreeSlipWallsHydrostaticNoParticleThroughAWall) { check_dummy_tank("dummy_free_slip"); }
TEST(StillTank, DummyNoSlipWallsHydrostaticNoParticleThroughAWall) { check_dummy_tank("dummy_no_slip"); }

// The waves preset (numerics.preset = "waves": dummy free-slip walls, Wendland C2 at h/dx = 1.7, density
// diffusion δ = 0.1; the tank's own artificial viscosity and kernel correction kept) at dx = 0.02 m for the
// 10 s: hydrostatic within 1 % of ρgd (what a wall type for the wave flume must hold) and no
// particle through a wall.
TEST(StillTank, WavesPresetHydrostaticWithinOnePercentOver10s) {
  const StillTankRun r("still_tank_waves",
                       {"numerics.preset=\"waves\"", "resolution.dx=0.02", "time.end=10", "output.snapshot_interval=2"},
                       10.0);
  ASSERT_EQ(r.c.sph.kernel, "wendland_c2");
  ASSERT_EQ(r.c.walls.at(0).type, 1);  // dummy_free_slip
  check_no_particle_through_a_wall(r);
  check_pressure_is_hydrostatic(r, 0.01);
}

}  // namespace
}  // namespace wavesph
