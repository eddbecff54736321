#include "physics/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wavesph {

Diagnostics compute_diagnostics(const Particles& s, double gravity) {
  Diagnostics d;
  d.rho_min = std::numeric_limits<double>::infinity();
  d.rho_max = -d.rho_min;
  d.x_max = d.z_max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != static_cast<std::uint8_t>(Kind::kFluid)) {
      ++d.n_wall;
      continue;
    }
    ++d.n_fluid;
    const double v2 = s.vx[i] * s.vx[i] + s.vz[i] * s.vz[i];
    d.mass += s.m[i];
    d.e_kin += 0.5 * s.m[i] * v2;
    d.e_pot += s.m[i] * gravity * s.z[i];
    d.rho_min = std::min(d.rho_min, s.rho[i]);
    d.rho_max = std::max(d.rho_max, s.rho[i]);
    d.x_max = std::max(d.x_max, s.x[i]);
    d.z_max = std::max(d.z_max, s.z[i]);
    d.v_max = std::max(d.v_max, v2);
  }
  d.v_max = std::sqrt(d.v_max);
  return d;
}

}  // namespace wavesph
