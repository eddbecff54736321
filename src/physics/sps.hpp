// Sub-particle-scale (SPS) turbulence stress (Gotoh et al. 2001; Dalrymple & Rogers 2006, eq. 9):
//   τ_ij/ρ = ν_t (2 S_ij − (2/3) S_kk δ_ij) − (2/3) C_I Δ² δ_ij |S|²,
//   ν_t = (C_s Δ)² |S|,  |S| = √(2 S_ij S_ij),
// S_ij = ½(∂v_i/∂x_j + ∂v_j/∂x_i) from the SPH velocity gradient Σ_b (m_b/ρ_b)(v_b − v_a) ⊗ ∇_a W_ab.
#pragma once

#include <cmath>

namespace wavesph {

struct SpsStress {
  double xx, xz, zz;  // τ [Pa]
};

// g_ij = ∂v_i/∂x_j [1/s]; rho [kg/m^3].
inline SpsStress sps_stress(double gxx, double gxz, double gzx, double gzz, double rho, double cs, double ci,
                            double delta) {
  const double sxx = gxx, szz = gzz, sxz = 0.5 * (gxz + gzx);
  const double s2 = 2.0 * (sxx * sxx + szz * szz + 2.0 * sxz * sxz);  // |S|²
  const double s_norm = std::sqrt(s2);
  const double d2 = delta * delta;
  const double nu_t = cs * cs * d2 * s_norm;
  const double skk = sxx + szz;
  const double iso = (2.0 / 3.0) * ci * d2 * s2;
  return {rho * (nu_t * (2.0 * sxx - (2.0 / 3.0) * skk) - iso), rho * nu_t * 2.0 * sxz,
          rho * (nu_t * (2.0 * szz - (2.0 / 3.0) * skk) - iso)};
}

}  // namespace wavesph
