#include "physics/fluid_state.hpp"

#include <cstddef>
#include <cstdint>

namespace wavesph {

void update_pressure(Particles& s, const TaitEos& eos) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (s.kind[i] == Kind::kFluid) {
      const double rho = s.rho[i];
      s.p[i] = eos.pressure(rho);
      s.c[i] = eos.sound_speed(rho);
      s.inv_rho2[i] = 1.0 / (rho * rho);
      s.p_rho2[i] = s.p[i] * s.inv_rho2[i];
      s.vol[i] = s.m[i] / rho;
    } else {
      s.p[i] = s.p_rho2[i] = s.inv_rho2[i] = s.vol[i] = 0.0;
      s.c[i] = eos.c0();
    }
  }
}

}  // namespace wavesph
