#include "physics/diagnostics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace wavesph {

namespace {

// The pass runs over this many chunks whatever the thread count.
constexpr std::size_t kChunks = 64;
constexpr std::size_t npos = Diagnostics::npos;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Merges b (the later chunk) into a: sums added, the extremes kept with the earlier on ties.
void merge(Diagnostics& a, const Diagnostics& b) {
  if (a.non_finite == npos) a.non_finite = b.non_finite;
  if (b.rho_min < a.rho_min) {
    a.rho_min = b.rho_min;
    a.rho_min_at = b.rho_min_at;
  }
  if (b.rho_max > a.rho_max) {
    a.rho_max = b.rho_max;
    a.rho_max_at = b.rho_max_at;
  }
  if (b.fastest != npos && (a.fastest == npos || b.v_max > a.v_max)) {
    a.v_max = b.v_max;
    a.fastest = b.fastest;
  }
  a.x_max = std::max(a.x_max, b.x_max);
  a.z_max = std::max(a.z_max, b.z_max);
  a.n_fluid += b.n_fluid;
  a.n_wall += b.n_wall;
  a.n_out_of_band += b.n_out_of_band;
  a.mass += b.mass;
  a.e_kin += b.e_kin;
  a.e_pot += b.e_pot;
}

}  // namespace

Diagnostics compute_diagnostics(const Particles& s, double gravity, double rho0, double density_band) {
  const std::size_t n = s.size();
  const double lo = rho0 * (1 - density_band), hi = rho0 * (1 + density_band);
  std::array<Diagnostics, kChunks> part;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < kChunks; ++k) {
    Diagnostics& d = part[k];
    d.rho_min = kInf;
    d.rho_max = d.x_max = d.z_max = -kInf;
    double v2_max = -1;  // so that the first fluid particle is the fastest so far, even at rest
    for (std::size_t i = n * k / kChunks, end = n * (k + 1) / kChunks; i < end; ++i) {
      const bool fluid = s.kind[i] == Kind::kFluid;
      d.n_fluid += fluid;
      d.n_wall += !fluid;
      const double vx = s.vx[i], vz = s.vz[i], rho = s.rho[i];
      if (!std::isfinite(s.x[i] + s.z[i] + vx + vz + rho)) {
        if (d.non_finite == npos) d.non_finite = i;
        continue;
      }
      if (!fluid) continue;
      const double v2 = vx * vx + vz * vz;
      d.mass += s.m[i];
      d.e_kin += 0.5 * s.m[i] * v2;
      d.e_pot += s.m[i] * gravity * s.z[i];
      d.n_out_of_band += (rho < lo) | (rho > hi);
      if (rho < d.rho_min) {
        d.rho_min = rho;
        d.rho_min_at = i;
      }
      if (rho > d.rho_max) {
        d.rho_max = rho;
        d.rho_max_at = i;
      }
      d.x_max = std::max(d.x_max, s.x[i]);
      d.z_max = std::max(d.z_max, s.z[i]);
      if (v2 > v2_max) {
        v2_max = v2;
        d.fastest = i;
      }
    }
    d.v_max = v2_max > 0 ? std::sqrt(v2_max) : 0;
  }
  Diagnostics all = part[0];
  for (std::size_t k = 1; k < kChunks; ++k) merge(all, part[k]);
  return all;
}

}  // namespace wavesph
