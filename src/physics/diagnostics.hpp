// Whole-scene diagnostics written to series/diagnostics.csv. Sums run serially in particle order (the
// sorted order does not depend on the thread count), so they are the same bits for any thread count.
#pragma once

#include <cstddef>

#include "core/particles.hpp"

namespace wavesph {

struct Diagnostics {
  std::size_t n_fluid = 0, n_wall = 0;
  double mass = 0;      // fluid mass per metre of width [kg/m]
  double e_kin = 0;     // Σ ½ m |v|² [J/m]
  double e_pot = 0;     // Σ m |g| z [J/m]
  double rho_min = 0, rho_max = 0;  // [kg/m^3]
  double x_max = 0;     // rightmost fluid particle (surge front) [m]
  double z_max = 0;     // highest fluid particle [m]
  double v_max = 0;     // largest fluid speed [m/s]
};

Diagnostics compute_diagnostics(const Particles& s, double gravity);

}  // namespace wavesph
