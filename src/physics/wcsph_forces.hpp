// One force evaluation of weakly compressible SPH (DESIGN.md §2): for every fluid particle a, in one
// gather over its neighbours (each thread writes only its own particle, so the sums are the same bits
// for any thread count),
//   continuity   dρ_a/dt = Σ_b m_b v_ab·∇_a W_ab [+ D_a]                          (Monaghan 1992, eq. 3.8)
//   [D_a: density diffusion, δ-SPH with the hydrostatic part removed, density_diffusion.hpp; with the
//    plain gradient ∇_a W_ab also under kKgc]
//   momentum     dv_a/dt = −Σ_b m_b (P_a/ρ_a² + P_b/ρ_b² [+ Π_ab]) ∇_a W_ab        (Monaghan 1992, eq. 3.3)
//   [kKgc: continuity and the pressure part with ∇̃_a W_ab = ½(c_a + c_b)∇_a W_ab, kernel_correction.hpp]
//                          [+ laminar] [+ SPS] + Σ_k f_ak (repulsive walls) + g
//   XSPH         dr_a/dt = v_a + ε Σ_b m_b v_ba W_ab / ρ̄_ab                       (Monaghan 1989)
//   time step    Δt = CFL·min(min_a √(h/|f_a|), min_a h/(c0 + max_b |μ_ab|))      (Monaghan & Kos 1999)
// Sums over b run over fluid neighbours only; wall particles act only through the repulsive force.
// What the case does not name is not compiled in (Kernel, Viscosity, kXsph and kKgc are policies). The
// density diffusion is chosen once per evaluation: the pair loop is compiled with and without it (as a
// fifth policy it would double the registry's 36 solvers for one term of continuity).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "core/cell_index.hpp"
#include "core/particles.hpp"
#include "physics/density_diffusion.hpp"
#include "physics/eos.hpp"
#include "physics/kernel_correction.hpp"
#include "physics/repulsive_wall.hpp"
#include "physics/sph_params.hpp"
#include "physics/sps.hpp"
#include "physics/viscosity.hpp"

namespace wavesph {

struct ForceResult {
  double dt = std::numeric_limits<double>::infinity();  // proposed time step [s]
  std::int64_t leaked = -1;  // index of a fluid particle found behind a wall, or -1
};

template <class Kernel, class Viscosity, bool kXsph, bool kKgc = false>
class WcsphForces {
 public:
  WcsphForces(const SphParams& prm, const Viscosity& visc)
      : kernel_(prm.h),
        visc_(visc),
        wall_visc_{prm.wall_nu, prm.eta2()},
        eos_(prm.rho0, prm.c0),
        prm_(prm),
        diffusion_(prm.density_diffusion, prm.h, prm.c0, prm.eta2(), prm.rho0, prm.g, prm.z_swl,
                   prm.density_diffusion_renormalised) {
    const double beta = prm.sound_coef / 10.0;
    wall_.two_h = 2.0 * prm.h;
    wall_.a_over_c2 = 0.01 / (beta * beta * prm.h);
    wall_.inv_c0 = 1.0 / prm.c0;
    wall_.inv_2gd = 1.0 / (2.0 * std::abs(prm.g) * prm.depth);
    wall_.inv_rho_g_d = 1.0 / (prm.rho0 * std::abs(prm.g) * prm.depth);
  }

  // Records, per fluid particle, the caisson's share of the repulsion (Particles::ax_caisson).
  void track_caisson(bool on) { track_caisson_ = on; }

  const Kernel& kernel() const { return kernel_; }
  const TaitEos& eos() const { return eos_; }
  const DensityDiffusion& diffusion() const { return diffusion_; }

  // Pressure and sound speed of every fluid particle from the equation of state, and the per-particle
  // factors of the pair sums (P/ρ², 1/ρ², m/ρ).
  void update_pressure(Particles& s) const {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (s.kind[i] == static_cast<std::uint8_t>(Kind::kFluid)) {
        const double rho = s.rho[i];
        s.p[i] = eos_.pressure(rho);
        s.c[i] = eos_.sound_speed(rho);
        s.inv_rho2[i] = 1.0 / (rho * rho);
        s.p_rho2[i] = s.p[i] * s.inv_rho2[i];
        s.vol[i] = s.m[i] / rho;
      } else {
        s.p[i] = s.p_rho2[i] = s.inv_rho2[i] = s.vol[i] = 0.0;
        s.c[i] = eos_.c0();
      }
    }
  }

  // Rates ax, az, drho (and ux, uz; tau_new_* with SPS) of every fluid particle.
  ForceResult evaluate(Particles& s, const CellIndex& cells) const {
    if (diffusion_.on()) return evaluate_pass<true>(s, cells);
    return evaluate_pass<false>(s, cells);
  }

  // Shepard filter (Colagrossi & Landrini 2003; DESIGN.md §2) on the fluid particles inside the region:
  //   ρ_a ← Σ_b m_b W_ab / Σ_b (m_b/ρ_b) W_ab, the sums over fluid particles including a itself.
  void shepard(Particles& s, const CellIndex& cells, std::vector<double>& rho_new) const {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
    const double four_h2 = 4.0 * prm_.h * prm_.h;
    const ShepardParams& region = prm_.shepard;
    rho_new.resize(s.size());
    constexpr std::uint8_t kFluid = static_cast<std::uint8_t>(Kind::kFluid);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      rho_new[i] = s.rho[i];
      if (s.kind[i] != kFluid || !region.contains(s.x[i], s.z[i])) continue;
      double num = 0, den = 0;
      const double x_i = s.x[i], z_i = s.z[i];
      cells.for_each_candidate(i, [&](std::uint32_t j) {
        if (s.kind[j] != kFluid) return;
        const double dx = x_i - s.x[j], dz = z_i - s.z[j];
        const double r2 = dx * dx + dz * dz;
        if (r2 >= four_h2) return;
        const double w = s.m[j] * kernel_.w(std::sqrt(r2));
        num += w;
        den += w / s.rho[j];
      });
      rho_new[i] = num / den;
    }
    s.rho.swap(rho_new);
  }

 private:
  template <bool kDiffusion>
  ForceResult evaluate_pass(Particles& s, const CellIndex& cells) const {
    update_pressure(s);
    if constexpr (kKgc) correction_.compute(s, cells, kernel_, prm_.kernel_correction_x_min);
    if constexpr (kDiffusion) diffusion_.compute(s, cells, kernel_, eos_);
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
    const double h = prm_.h, four_h2 = 4.0 * h * h, eta2 = prm_.eta2(), g = prm_.g;
    constexpr std::uint8_t kFluid = static_cast<std::uint8_t>(Kind::kFluid);
    constexpr std::uint8_t kCaisson = static_cast<std::uint8_t>(Kind::kCaisson);
    double dt_f = std::numeric_limits<double>::infinity();
    double dt_cv = std::numeric_limits<double>::infinity();
    std::int64_t leaked = std::numeric_limits<std::int64_t>::max();

#pragma omp parallel for schedule(dynamic, 256) reduction(min : dt_f, dt_cv, leaked)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (s.kind[i] != kFluid) {
        if constexpr (Viscosity::kNeedsSps) s.tau_new_xx[i] = s.tau_new_xz[i] = s.tau_new_zz[i] = 0.0;
        continue;
      }
      const double x_i = s.x[i], z_i = s.z[i], vx_i = s.vx[i], vz_i = s.vz[i];
      const double rho_i = s.rho[i], c_i = s.c[i], p_i = s.p[i];
      const double pr_i = s.p_rho2[i];
      double ax = 0, az = g, drho = 0, mu_max = 0;
      double uxs = 0, uzs = 0;                     // XSPH sums
      double gxx = 0, gxz = 0, gzx = 0, gzz = 0;   // velocity gradient (SPS)
      double txx_i = 0, txz_i = 0, tzz_i = 0;
      if constexpr (Viscosity::kNeedsSps) {
        const double inv = s.inv_rho2[i];
        txx_i = s.tau_xx[i] * inv;
        txz_i = s.tau_xz[i] * inv;
        tzz_i = s.tau_zz[i] * inv;
      }
      double ax_caisson = 0;  // the part of the repulsion that the caisson exerts
      bool leak = false;

      cells.for_each_candidate(i, [&](std::uint32_t j) {
        const double dx = x_i - s.x[j], dz = z_i - s.z[j];
        const double r2 = dx * dx + dz * dz;
        if (s.kind[j] != kFluid) {
          // Repulsive wall particle j.
          const double nx = s.nx[j], nz = s.nz[j];
          const double psi = dx * nx + dz * nz;
          const double xi = dx * nz - dz * nx;  // along t = (n_z, −n_x)
          const double db = s.wall_db[j];
          if (psi > 0.0) {
            const double dvx = vx_i - s.vx[j], dvz = vz_i - s.vz[j];
            const double vk2 = s.vx[j] * s.vx[j] + s.vz[j] * s.vz[j];
            const double eps_z = pressure_depth_factor(s.wall_eps_z[j], s.wall_eps_p[j], p_i, wall_.inv_rho_g_d);
            const double f = wall_.magnitude(psi, xi, db, c_i, eps_z, dvx * nx + dvz * nz, vk2);
            ax += f * nx;
            az += f * nz;
            if (track_caisson_ && s.kind[j] == kCaisson) ax_caisson += f * nx;
            if (wall_visc_.nu0 > 0.0 && r2 < four_h2) {
              // Laminar-type wall viscosity; a wall particle has mass ρ0·dx² and density ρ0.
              const double lam = wall_visc_.coefficient(s.m[j], kernel_.f(std::sqrt(r2)), r2, rho_i, s.rho[j]);
              ax += lam * dvx;
              az += lam * dvz;
            }
          } else if (psi < -0.5 * db && psi > -2.0 * h && std::abs(xi) < 0.5 * db) {
            leak = true;  // behind the wall, inside the footprint of one wall particle
          }
          return;
        }
        if (r2 >= four_h2 || j == static_cast<std::uint32_t>(i)) return;
        const double dvx = vx_i - s.vx[j], dvz = vz_i - s.vz[j];
        const double r = std::sqrt(r2);
        const double f = kernel_.f(r);  // ∇_a W_ab = f·r_ab
        const double m_j = s.m[j], rho_j = s.rho[j];
        const double vdotr = dvx * dx + dvz * dz;
        const double inv_rr = 1.0 / ((rho_i + rho_j) * (r2 + eta2));  // the pair's one division
        double coef = pr_i + s.p_rho2[j];
        if constexpr (kKgc) {
          // Continuity and the pressure term with the corrected gradient ∇̃_a W_ab = f_c·r_ab, the viscous
          // terms with the plain one (kernel_correction.hpp).
          const double f_c = f * correction_.factor(i, j);
          drho += m_j * f_c * vdotr;
          ax -= m_j * coef * f_c * dx;
          az -= m_j * coef * f_c * dz;
          coef = 0.0;
        } else {
          drho += m_j * f * vdotr;
        }
        if constexpr (kDiffusion) drho += diffusion_.pair(i, j, dx, dz, f, r2, s.vol[j]);
        if constexpr (Viscosity::kArtificial) coef += visc_.pi_ab(vdotr, c_i, s.c[j], inv_rr);
        ax -= m_j * coef * f * dx;
        az -= m_j * coef * f * dz;
        if constexpr (Viscosity::kLaminar) {
          const double lam = visc_.coefficient(m_j, f, r2, inv_rr);
          ax += lam * dvx;
          az += lam * dvz;
        }
        if constexpr (Viscosity::kNeedsSps) {
          const double vol_f = s.vol[j] * f;  // (m_b/ρ_b) ∇W = vol_f·r_ab
          gxx -= vol_f * dvx * dx;
          gxz -= vol_f * dvx * dz;
          gzx -= vol_f * dvz * dx;
          gzz -= vol_f * dvz * dz;
          const double inv = s.inv_rho2[j];
          const double sxx = txx_i + s.tau_xx[j] * inv;
          const double sxz = txz_i + s.tau_xz[j] * inv;
          const double szz = tzz_i + s.tau_zz[j] * inv;
          ax += m_j * f * (sxx * dx + sxz * dz);
          az += m_j * f * (sxz * dx + szz * dz);
        }
        if constexpr (kXsph) {
          const double w = m_j * kernel_.w(r) * 2.0 / (rho_i + rho_j);
          uxs -= w * dvx;
          uzs -= w * dvz;
        }
        mu_max = std::max(mu_max, std::abs(h * vdotr * (rho_i + rho_j) * inv_rr));  // h v·r/(r² + η²)
      });

      s.ax[i] = ax;
      s.az[i] = az;
      s.drho[i] = drho;
      if (track_caisson_) s.ax_caisson[i] = ax_caisson;
      if constexpr (kXsph) {
        s.ux[i] = vx_i + prm_.xsph_eps * uxs;
        s.uz[i] = vz_i + prm_.xsph_eps * uzs;
      }
      if constexpr (Viscosity::kNeedsSps) {
        const SpsStress t = sps_stress(gxx, gxz, gzx, gzz, rho_i, visc_.cs, visc_.ci, visc_.delta);
        s.tau_new_xx[i] = t.xx;
        s.tau_new_xz[i] = t.xz;
        s.tau_new_zz[i] = t.zz;
      }
      const double fa = std::sqrt(ax * ax + az * az);
      if (fa > 0.0) dt_f = std::min(dt_f, std::sqrt(h / fa));
      dt_cv = std::min(dt_cv, h / (prm_.c0 + mu_max));
      if (leak) leaked = std::min<std::int64_t>(leaked, i);
    }
    if constexpr (Viscosity::kNeedsSps) {
      s.tau_xx.swap(s.tau_new_xx);
      s.tau_xz.swap(s.tau_new_xz);
      s.tau_zz.swap(s.tau_new_zz);
    }
    ForceResult res;
    res.dt = prm_.cfl * std::min(dt_f, dt_cv);
    res.leaked = leaked == std::numeric_limits<std::int64_t>::max() ? -1 : leaked;
    return res;
  }

  Kernel kernel_;
  Viscosity visc_;
  LaminarViscosity wall_visc_;  // fluid–wall viscosity ν_wall (DESIGN.md §2, "An optional wall viscosity")
  TaitEos eos_;
  RepulsiveWall wall_;
  SphParams prm_;
  bool track_caisson_ = false;
  // c_a of the current evaluation, filled at its start (scratch: it holds no state).
  struct NoCorrection {};
  [[no_unique_address]] mutable std::conditional_t<kKgc, KernelCorrection, NoCorrection> correction_;
  mutable DensityDiffusion diffusion_;  // δ and ρ'_a of the current evaluation (scratch)
};

}  // namespace wavesph
