// Repulsive wall particles (Monaghan & Kos 1999, eqs. 2.3–2.6; Rogers & Dalrymple 2008; as SPHysics 2-D
// implements them), DESIGN.md §2. A wall particle k with unit normal n (into the fluid) exerts on fluid
// particle a, per unit mass,
//   f = n · R(ψ) · P(ξ) · ε,   ψ = (r_a − r_k)·n,  ξ = (r_a − r_k)·t,  q = ψ/(2h),
//   R = A (1 − q)/√q for 0 < q < 1,  A = 0.01 c_a²/(β² h),  β = c_s/10,
//   P = ½(1 + cos(π|ξ|/Δb)) for |ξ| < Δb,
//   ε = ε(z) + ε(u⊥): ε(z) from the wall particle's depth (see wall_depth_factor), plus |v_k|²/(2g d) for
//   a moving wall; ε(u⊥) = min(1, 40|u⊥|/c0) when u⊥ = (v_a − v_k)·n < 0, else 0.
// Beyond the reference, a wall may let ε(z) follow the pressure it holds (pressure_depth_factor).
// The reaction on the wall particle is −m_a f.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "core/pair_loop.hpp"
#include "core/particles.hpp"
#include "physics/kernels.hpp"
#include "physics/pair_record.hpp"
#include "physics/sph_params.hpp"
#include "physics/viscosity.hpp"

namespace wavesph {

// ε(z) at and above the still-water level (DESIGN.md §2); both depth factors below start from it.
inline constexpr double kSurfaceDepthFactor = 0.02;

// ε(z) for a wall particle at depth D = z_swl − z below the still-water level of a depth d.
inline double wall_depth_factor(double z, double z_swl, double depth) {
  const double D = z_swl - z;
  if (D < 0.0) return kSurfaceDepthFactor;
  if (D / depth > 0.98) return 1.0;
  return kSurfaceDepthFactor + D / depth;
}

// ε(z) that follows the pressure (a wall option beyond DESIGN.md §2, `depth_factor = "pressure"`): the
// larger of the still-water factor eps_z and 0.02 + P_a/(ρ0 g d), P_a the fluid particle's pressure, at
// most 1 (inv_rho_g_d = 1/(ρ0 g d)). The still-water factor is the hydrostatic pressure at the wall
// particle's depth over ρ0 g d: it holds the fluid at rest, but under a crest, or where the paddle pushes,
// the wall holds more than that, and with the still-water factor the fluid there crowds into the wall and
// the wave loses height (notes/flume_decay.md §8). on = 0 gives eps_z unchanged.
// With eps_z = kSurfaceDepthFactor (`depth_factor = "pressure_only"`) the factor is the pressure's alone: for
// a flow that has no still water to take a depth from. In the dam break the column's pressure falls far below
// hydrostatic as soon as it is released (to 0.37 ρ0 g d at the centre of the bed); a bed that keeps holding
// the hydrostatic load lifts the column off itself and delays its fall (notes/dam_break.md).
inline double pressure_depth_factor(double eps_z, double on, double p_a, double inv_rho_g_d) {
  return std::max(eps_z, on * std::min(1.0, kSurfaceDepthFactor + p_a * inv_rho_g_d));
}

// The repulsive wall as a policy of the force evaluation: its constants, built once from the parameters,
// and its pair term. A wall of another kind is a type with the same `from` and `add_pair`.
struct RepulsiveWall {
  static constexpr std::string_view kName = "repulsive";
  double two_h = 0;            // 2h [m]
  double a_over_c2 = 0;        // A/c_a² = 0.01/(β² h) [1/m]
  double inv_c0 = 0;           // 1/c0 [s/m]
  double inv_2gd = 0;          // 1/(2 g d) [s²/m²]
  double inv_rho_g_d = 0;      // 1/(ρ0 g d) [1/Pa]
  LaminarViscosity viscosity;  // fluid–wall viscosity ν_wall (DESIGN.md §2, "An optional wall viscosity")
  // The singularity of R at ψ → 0 is cut at q = kQMin; a fluid particle never comes that close in a
  // healthy run (the force there is already 30 times its value at q = 1/2).
  static constexpr double kQMin = 1e-3;

  static RepulsiveWall from(const SphParams& p) {
    const double beta = p.sound_coef / 10.0;
    RepulsiveWall w;
    w.two_h = 2.0 * p.h;
    w.a_over_c2 = 0.01 / (beta * beta * p.h);
    w.inv_c0 = 1.0 / p.c0;
    w.inv_2gd = 1.0 / (2.0 * std::abs(p.g) * p.depth);
    w.inv_rho_g_d = 1.0 / (p.rho0 * std::abs(p.g) * p.depth);
    w.viscosity = {p.wall_nu, p.eta2()};
    return w;
  }

  // R [m/s²] at normal distance psi < 2h (below kQMin·2h, behind the wall too, its value at kQMin) for a
  // fluid particle of sound speed c_a.
  double radial(double psi, double c_a) const {
    const double qc = std::max(psi / two_h, kQMin);
    return a_over_c2 * c_a * c_a * (1.0 - qc) / std::sqrt(qc);
  }
  // P at tangential offset xi, |xi| < db.
  static double footprint(double xi, double db) { return 0.5 * (1.0 + std::cos(kPi * std::abs(xi) / db)); }
  // ε(u⊥) for the normal relative velocity u_perp.
  double approach_factor(double u_perp) const { return u_perp < 0.0 ? std::min(1.0, -40.0 * u_perp * inv_c0) : 0.0; }

  // Magnitude of f along n [m/s²] for normal distance psi > 0 and tangential offset xi.
  double magnitude(double psi, double xi, double db, double c_a, double eps_z, double u_perp, double vk2) const {
    if (psi / two_h >= 1.0 || std::abs(xi) >= db) return 0.0;
    return radial(psi, c_a) * footprint(xi, db) * (eps_z + vk2 * inv_2gd + approach_factor(u_perp));
  }

  // Wall particle q.j on fluid particle a: the push f (and the caisson's share of it when track_caisson),
  // the wall viscosity within 2h, both on the fluid side of the wall only; behind the wall, inside the
  // footprint of one wall particle (more than half a spacing behind it, less than 2h), a is flagged as
  // leaked.
  template <class Kernel>
  void add_pair(const FluidSelf& a, const Pair& q, const Particles& s, const Kernel& kernel, bool track_caisson,
                PairSums& sums) const {
    const std::uint32_t j = q.j;
    const WallFrame w = WallFrame::of(q, s);
    const double nx = w.nx, nz = w.nz, psi = w.psi;
    if (psi > 0.0) {
      const double dvx = a.vx - s.vx[j], dvz = a.vz - s.vz[j];
      const double vk2 = s.vx[j] * s.vx[j] + s.vz[j] * s.vz[j];
      const double eps_z = pressure_depth_factor(s.wall_eps_z[j], s.wall_eps_p[j], a.p, inv_rho_g_d);
      const double f = magnitude(psi, w.xi, w.db, a.c, eps_z, dvx * nx + dvz * nz, vk2);
      sums.add_wall(f * nx, f * nz, track_caisson && s.kind[j] == Kind::kCaisson);
      if (viscosity.nu0 > 0.0 && q.r2 < two_h * two_h) {
        // Laminar in form; a wall particle has mass ρ0·dx² and density ρ0.
        const double lam = viscosity.coefficient(s.m[j], kernel.f(std::sqrt(q.r2)), q.r2, a.rho, s.rho[j]);
        sums.ax += lam * dvx;
        sums.az += lam * dvz;
      }
    } else if (w.behind(two_h)) {
      sums.leak = true;
    }
  }
};

}  // namespace wavesph
