// Viscosity models of the momentum equation (DESIGN.md §2). Each is a value type holding its parameters,
// chosen at compile time, that owns its pair term; the force evaluation (wcsph_forces.hpp) takes each
// fluid pair (a, b) once and calls
//   pi_ab(a, pair, s)                 if the model has it: a term along ∇_a W_ab, added to P_a/ρ_a² + P_b/ρ_b²
//                                     (symmetric in the pair, so the one value serves both particles);
//   add_pair(a, own, pair, s, t)      if the model has it: its acceleration of a per unit mass of b, added to
//                                     the pair's (t.gx, t.gz: a receives m_b·g, b −m_a·g, once for all the
//                                     terms), and its own sums of both (PairTargets t, pair_record.hpp);
// own = begin(s, i) is what the model reads of a once before a's pairs; finish(s, i, rho, v) stores what
// a's sums v give once every pair is in. A new model is one struct here (kName, from(), its terms) and one
// line in solver_registry.cpp.
//
// artificial (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30, eq. 4.2):
//   Π_ab = −α c̄_ab μ_ab / ρ̄_ab  when v_ab·r_ab < 0, else 0,   μ_ab = h v_ab·r_ab / (|r_ab|² + η²)
// laminar (Morris, Fox & Zhu 1997, eq. 8; Lo & Shao 2002, eq. 10):
//   (dv_a/dt)_visc = Σ_b m_b · 4ν0 (r_ab·∇_a W_ab) / ((ρ_a + ρ_b)(|r_ab|² + η²)) · v_ab
// laminar + SPS (Gotoh, Shibahara & Sakai 2001; Dalrymple & Rogers 2006, eqs. 8–10): the laminar term plus
//   Σ_b m_b (τ_a/ρ_a² + τ_b/ρ_b²)·∇_a W_ab, with τ from sps.hpp, lagged one stage: the stress read is the
//   previous evaluation's, the one computed from this evaluation's velocity gradient is read by the next.
// η² = 0.01 h². The pair record gives every term inv_rr = 1/((ρ_a + ρ_b)(|r_ab|² + η²)), one division per
// pair for the viscosity and the time step's μ_ab.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/particles.hpp"
#include "physics/pair_record.hpp"
#include "physics/sph_params.hpp"
#include "physics/sps.hpp"

namespace wavesph {

// A model without per-particle sums, or without anything to read of a before its pairs.
struct NoViscositySums {
  void add(const NoViscositySums&) {}
};
struct NoViscosityOwn {};

struct ArtificialViscosity {
  static constexpr std::string_view kName = "artificial";
  static constexpr bool kNeedsSps = false;
  double alpha = 0.01;  // [-]
  double h = 0;         // [m]
  double eta2 = 0;      // [m^2]

  static ArtificialViscosity from(const SphParams& p) { return {p.alpha, p.h, p.eta2()}; }

  using Sums = NoViscositySums;
  using Own = NoViscosityOwn;
  Own begin(const Particles&, std::size_t) const { return {}; }
  void finish(Particles&, std::size_t, double, const Sums&) const {}

  // Π_ab [m^5/(kg s^2)], added to P_a/ρ_a² + P_b/ρ_b².
  double pi_ab(double vdotr, double r2, double c_a, double c_b, double rho_a, double rho_b) const {
    return pi_ab(vdotr, c_a, c_b, 1.0 / ((rho_a + rho_b) * (r2 + eta2)));
  }
  // The same with inv_rr = 1/((ρ_a + ρ_b)(r² + η²)): c̄/ρ̄ = (c_a + c_b)/(ρ_a + ρ_b).
  double pi_ab(double vdotr, double c_a, double c_b, double inv_rr) const {
    if (vdotr >= 0.0) return 0.0;
    return -alpha * (c_a + c_b) * h * vdotr * inv_rr;
  }
  double pi_ab(const FluidSelf& a, const FluidPair& q, const Particles& s) const {
    return pi_ab(q.vdotr, a.c, s.c[q.j], q.inv_rr);
  }
};

struct LaminarViscosity {
  static constexpr std::string_view kName = "laminar";
  static constexpr bool kNeedsSps = false;
  double nu0 = 1e-6;  // kinematic viscosity [m^2/s]
  double eta2 = 0;    // [m^2]

  static LaminarViscosity from(const SphParams& p) { return {p.nu0, p.eta2()}; }

  using Sums = NoViscositySums;
  using Own = NoViscosityOwn;
  Own begin(const Particles&, std::size_t) const { return {}; }
  void finish(Particles&, std::size_t, double, const Sums&) const {}

  // Coefficient of v_ab in the laminar term; f_ab = (dW/dr)/r so r_ab·∇_a W_ab = f_ab·r².
  double coefficient(double m_b, double f_ab, double r2, double rho_a, double rho_b) const {
    return coefficient(m_b, f_ab, r2, 1.0 / ((rho_a + rho_b) * (r2 + eta2)));
  }
  // The same with inv_rr = 1/((ρ_a + ρ_b)(r² + η²)).
  double coefficient(double m_b, double f_ab, double r2, double inv_rr) const {
    return m_b * 4.0 * nu0 * f_ab * r2 * inv_rr;
  }
  // The pair's term per unit mass of the other particle, odd in the pair (v_ba = −v_ab).
  template <class Own, class Sums>
  void add_pair(const FluidSelf&, const Own&, const FluidPair& q, const Particles&, PairTargets<Sums>& t) const {
    const double lam = 4.0 * nu0 * q.f * q.r2 * q.inv_rr;
    t.gx += lam * q.dvx;
    t.gz += lam * q.dvz;
  }
};

struct LaminarSpsViscosity : LaminarViscosity {
  static constexpr std::string_view kName = "laminar_sps";
  static constexpr bool kNeedsSps = true;
  double cs = 0.12;    // Smagorinsky constant C_s [-]
  double ci = 0.0066;  // C_I [-]
  double delta = 0;    // filter width Δ = √(dx² + dz²)/2 [m]

  static LaminarSpsViscosity from(const SphParams& p) {
    LaminarSpsViscosity v;
    v.nu0 = p.nu0;
    v.eta2 = p.eta2();
    v.cs = p.sps_cs;
    v.ci = p.sps_ci;
    v.delta = std::sqrt(2.0) * p.dx / 2.0;  // Δ = √(dx² + dz²)/2 with dz = dx
    return v;
  }

  // The lagged stress of a over ρ_a², read once before a's pairs.
  struct Own {
    double txx, txz, tzz;  // τ_a/ρ_a² [m^5/(kg s^2)]
  };
  // The velocity gradient Σ_b V_b (v_b − v_a) ⊗ ∇_a W_ab.
  struct Sums {
    double gxx = 0, gxz = 0, gzx = 0, gzz = 0;  // ∂v_x/∂x, ∂v_x/∂z, ∂v_z/∂x, ∂v_z/∂z [1/s]
    void add(const Sums& o) {
      gxx += o.gxx;
      gxz += o.gxz;
      gzx += o.gzx;
      gzz += o.gzz;
    }
  };
  Own begin(const Particles& s, std::size_t i) const {
    const double inv = s.inv_rho2[i];
    return {s.tau_xx[i] * inv, s.tau_xz[i] * inv, s.tau_zz[i] * inv};
  }
  // The laminar term, then the gradient's share (even in the pair: v_ba ⊗ r_ba = v_ab ⊗ r_ab), weighted by
  // the other particle's volume, and the stress term (odd), by its mass.
  void add_pair(const FluidSelf& a, const Own& own, const FluidPair& q, const Particles& s,
                PairTargets<Sums>& t) const {
    LaminarViscosity::add_pair(a, own, q, s, t);
    const std::uint32_t j = q.j;
    const double fx = q.f * q.dx, fz = q.f * q.dz;  // ∇_a W_ab
    const double gxx = q.dvx * fx, gxz = q.dvx * fz, gzx = q.dvz * fx, gzz = q.dvz * fz;
    const double vol_j = s.vol[j];
    t.va.gxx -= vol_j * gxx;
    t.va.gxz -= vol_j * gxz;
    t.va.gzx -= vol_j * gzx;
    t.va.gzz -= vol_j * gzz;
    t.vb.gxx -= a.vol * gxx;
    t.vb.gxz -= a.vol * gxz;
    t.vb.gzx -= a.vol * gzx;
    t.vb.gzz -= a.vol * gzz;
    const double inv = s.inv_rho2[j];
    const double sxx = own.txx + s.tau_xx[j] * inv;
    const double sxz = own.txz + s.tau_xz[j] * inv;
    const double szz = own.tzz + s.tau_zz[j] * inv;
    t.gx += sxx * fx + sxz * fz;
    t.gz += sxz * fx + szz * fz;
  }
  // The stress of this evaluation, where the next one reads it (Particles::tau_new_*, swapped in after the
  // pass).
  void finish(Particles& s, std::size_t i, double rho, const Sums& v) const {
    const SpsStress t = sps_stress(v.gxx, v.gxz, v.gzx, v.gzz, rho, cs, ci, delta);
    s.tau_new_xx[i] = t.xx;
    s.tau_new_xz[i] = t.xz;
    s.tau_new_zz[i] = t.zz;
  }
};

// Whether model V has a term along ∇_a W_ab (pi_ab) or an acceleration of its own (add_pair).
template <class V>
concept HasPressureTerm = requires(const V v, const FluidSelf& a, const FluidPair& q, const Particles& s) {
  v.pi_ab(a, q, s);
};
template <class V>
concept HasPairTerm = requires(const V v, const FluidSelf& a, const typename V::Own& own, const FluidPair& q,
                               const Particles& s, PairTargets<typename V::Sums>& t) {
  v.add_pair(a, own, q, s, t);
};

}  // namespace wavesph
