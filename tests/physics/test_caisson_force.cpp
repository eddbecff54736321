// The caisson force integrators against a slow obvious twin and against hydrostatics; the overtopping
// sink of the cell sort.
#include "physics/caisson_force.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/cell_index.hpp"

namespace wavesph {
namespace {

constexpr double kRho0 = 1000, kC0 = 30, kG = 9.81;

// Slow twin: for each element, every particle tested against its volume.
std::vector<double> slow_pressures(const Particles& s, const CaissonFace& f, std::span<const double> z_e,
                                   const TaitEos& eos) {
  std::vector<double> p;
  for (double ze : z_e) {
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const bool inside = s.kind[i] == Kind::kFluid && s.x[i] >= f.x - f.l_int && s.x[i] <= f.x &&
                          s.z[i] >= ze - 0.5 * f.d_int && s.z[i] < ze + 0.5 * f.d_int;
      if (inside) {
        sum += eos.pressure(s.rho[i]);
        ++n;
      }
    }
    p.push_back(n ? sum / n : 0.0);
  }
  return p;
}

TEST(CaissonForce, ControlVolumesMatchTheSlowTwinOnRandomParticles) {
  const TaitEos eos(kRho0, kC0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.8, 1.02), uz(0.0, 0.5), ur(995, 1010);
  Particles s;
  for (int i = 0; i < 3000; ++i) s.push(i % 7 ? Kind::kFluid : Kind::kWall, ux(rng), uz(rng), 1.0, ur(rng));
  // Volumes that overlap (d_int > dy), that leave gaps (d_int < dy), and that match (d_int = dy).
  for (double d_int : {0.05, 0.013, 0.02}) {
    const CaissonFace f{1.0, 0.1, 0.45, 0.005, 0.06, d_int, 0.02};
    const ControlVolumeIntegrator cv(f, eos);
    std::vector<double> p;
    const double force = cv.evaluate(s, p);
    const std::vector<double> twin = slow_pressures(s, f, cv.element_z(), eos);
    ASSERT_EQ(p.size(), twin.size());
    ASSERT_EQ(p.size(), 17u);  // round((0.45 − 0.1 − 0.005)/0.02)
    double sum = 0;
    for (std::size_t e = 0; e < p.size(); ++e) {
      EXPECT_NEAR(p[e], twin[e], 1e-9 * std::abs(twin[e]) + 1e-12) << "element " << e << ", d_int " << d_int;
      sum += twin[e] * cv.element_height();
    }
    EXPECT_NEAR(force, sum, 1e-9 * std::abs(sum));
    EXPECT_NEAR(cv.element_z().front(), 0.105 + 0.5 * cv.element_height(), 1e-15);
    EXPECT_NEAR(cv.element_z().back() + 0.5 * cv.element_height(), 0.45, 1e-12);
  }
}

TEST(CaissonForce, HydrostaticLatticeGivesTheHydrostaticThrust) {
  // Water at rest on a lattice (rows z = j·dx up to the level d, each standing for the square around it,
  // so the surface is at d + dx/2), density from the equation of state of ρ0·g·(d + dx/2 − z): the face
  // from the berm's wall particles at z_b carries ½ρ0·g·(d − z_b)² (the wetted face starts dx/2 up).
  const double dx = 0.005, d = 0.325, z_b = 0.18;  // d and z_b on the lattice's rows
  const TaitEos eos(kRho0, kC0);
  Particles s;
  for (int j = 1; j * dx <= d + 1e-12; ++j) {
    for (int i = 1; i <= 20; ++i) {
      const double z = j * dx;
      s.push(Kind::kFluid, 1.0 - i * dx, z, 1.0, eos.density(kRho0 * kG * (d + 0.5 * dx - z)));
    }
  }
  const double exact = 0.5 * kRho0 * kG * (d - z_b) * (d - z_b);
  for (const auto& [dy, d_int] : {std::pair{dx, dx}, std::pair{2 * dx, 2 * dx}, std::pair{2 * dx, 3 * dx}}) {
    const ControlVolumeIntegrator cv({1.0, z_b, 0.566, 0.5 * dx, 4 * dx, d_int, dy}, eos);
    std::vector<double> p;
    const double f = cv.evaluate(s, p);
    // Left: where an element's volume is part dry at the surface (about ρg·d_int²/8 per metre) and where
    // the element edges do not fall on the lattice rows: a few ρg·dx² in all.
    EXPECT_NEAR(f, exact, 3 * kRho0 * kG * d_int * d_int) << "dy " << dy << ", d_int " << d_int;
    EXPECT_EQ(p.back(), 0.0) << "dry elements carry no pressure";
  }
}

TEST(CaissonForce, WallReactionIsMinusTheMassTimesTheCaissonsPush) {
  Particles s;
  s.push(Kind::kFluid, 0, 0, 2.0, 1000);
  s.push(Kind::kFluid, 0, 0, 3.0, 1000);
  s.push(Kind::kCaisson, 0, 0, 5.0, 1000);
  s.ax_caisson = {-1.5, -0.5, 99.0};  // the wall particle's entry is not a force on fluid
  EXPECT_DOUBLE_EQ(caisson_wall_reaction(s), 2.0 * 1.5 + 3.0 * 0.5);
}

}  // namespace
}  // namespace wavesph
