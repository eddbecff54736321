// Whole-scene diagnostics: one pass over the particles, after every step, that the invariant monitor judges
// (physics/invariant_monitor.hpp) and series/diagnostics.csv records. The pass runs over a fixed number of
// chunks whatever the thread count and combines them in chunk order, so its sums are the same bits for any
// thread count.
#pragma once

#include <cstddef>

#include "core/particles.hpp"

namespace wavesph {

struct Diagnostics {
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::size_t n_fluid = 0, n_wall = 0;
  double mass = 0;                  // fluid mass per metre of width [kg/m]
  double e_kin = 0;                 // Σ ½ m |v|² [J/m]
  double e_pot = 0;                 // Σ m |g| z [J/m]
  double rho_min = 0, rho_max = 0;  // [kg/m^3]
  double x_max = 0;                 // rightmost fluid particle (surge front) [m]
  double z_max = 0;                 // highest fluid particle [m]
  double v_max = 0;                 // largest fluid speed [m/s]
  // Where the extremes are (particle indices; the earliest on ties), and what is out of bounds.
  std::size_t rho_min_at = npos, rho_max_at = npos, fastest = npos;
  std::size_t non_finite = npos;  // the first particle with a position, velocity or density not finite
  std::size_t n_out_of_band = 0;  // fluid particles with ρ outside rho0 (1 ± density_band)
};

// Sums and extremes over the fluid particles (finite ones; `non_finite` names the first other).
Diagnostics compute_diagnostics(const Particles& s, double gravity, double rho0, double density_band);

}  // namespace wavesph
