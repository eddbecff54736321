#include "core/integrators.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace wavesph {

double pc_predict(Particles& s, double dt, Advection u) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  const double half = 0.5 * dt;
  double max_disp2 = 0;
#pragma omp parallel for schedule(static) reduction(max : max_disp2)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (s.kind[i] != Kind::kFluid) continue;
    s.x_n[i] = s.x[i];
    s.z_n[i] = s.z[i];
    s.vx_n[i] = s.vx[i];
    s.vz_n[i] = s.vz[i];
    s.rho_n[i] = s.rho[i];
    s.x[i] += half * u.ux[i];
    s.z[i] += half * u.uz[i];
    s.vx[i] += half * s.ax[i];
    s.vz[i] += half * s.az[i];
    s.rho[i] += half * s.drho[i];
    max_disp2 = std::max(max_disp2, s.list_distance2(i));
  }
  return std::sqrt(max_disp2);
}

double pc_correct(Particles& s, double dt, Advection u) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  double max_disp2 = 0;
#pragma omp parallel for schedule(static) reduction(max : max_disp2)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (s.kind[i] != Kind::kFluid) continue;
    s.x[i] = s.x_n[i] + dt * u.ux[i];  // u at n+½ (read before v is overwritten)
    s.z[i] = s.z_n[i] + dt * u.uz[i];
    s.vx[i] = s.vx_n[i] + dt * s.ax[i];
    s.vz[i] = s.vz_n[i] + dt * s.az[i];
    s.rho[i] = s.rho_n[i] + dt * s.drho[i];
    max_disp2 = std::max(max_disp2, s.list_distance2(i));
  }
  return std::sqrt(max_disp2);
}

double verlet_step(Particles& s, double dt, bool forward, Advection u) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
  const double half_dt2 = 0.5 * dt * dt;
  double max_disp2 = 0;
#pragma omp parallel for schedule(static) reduction(max : max_disp2)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (s.kind[i] != Kind::kFluid) continue;
    s.x[i] += dt * u.ux[i] + half_dt2 * s.ax[i];
    s.z[i] += dt * u.uz[i] + half_dt2 * s.az[i];
    const double vx = s.vx[i], vz = s.vz[i], rho = s.rho[i];
    if (forward) {
      s.vx[i] = vx + dt * s.ax[i];
      s.vz[i] = vz + dt * s.az[i];
      s.rho[i] = rho + dt * s.drho[i];
    } else {
      s.vx[i] = s.vx_n[i] + 2.0 * dt * s.ax[i];
      s.vz[i] = s.vz_n[i] + 2.0 * dt * s.az[i];
      s.rho[i] = s.rho_n[i] + 2.0 * dt * s.drho[i];
    }
    s.vx_n[i] = vx;
    s.vz_n[i] = vz;
    s.rho_n[i] = rho;
    max_disp2 = std::max(max_disp2, s.list_distance2(i));
  }
  return std::sqrt(max_disp2);
}

}  // namespace wavesph
