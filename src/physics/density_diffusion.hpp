// Density diffusion (δ-SPH), an option beyond the reference scheme (DESIGN.md §2), added to continuity:
//   dρ_a/dt = Σ_b m_b v_ab·∇_a W_ab + D_a,
//   D_a = δ h c0 Σ_b ψ_ab (r_ba·∇_a W_ab) / (|r_ab|² + η²) · V_b,    V_b = m_b/ρ_b,  r_ba = −r_ab,
// Molteni & Colagrossi (2009, Comput. Phys. Commun. 180, 861–872) with ψ_ab = 2(ρ_b − ρ_a): a discrete
// Laplacian of ρ (∇_a W_ab = F_ab r_ab with F_ab < 0, so r_ba·∇_a W_ab = −F_ab |r_ab|² > 0 and a particle
// denser than its neighbours loses density). In still water that Laplacian is not zero: the hydrostatic
// density grows downwards, so the plain form drives a density flux upwards that the pressure has to fight
// (the column slowly sags). Fourtakas et al. (2019, Comput. Fluids 190, 346–361) diffuse only the
// departure from hydrostatics, ψ_ab = 2(ρ_ba^T − ρ_ba^H), with ρ_ba^H the hydrostatic density difference
// of the Tait EOS (eos.hpp). They write ρ_ba^H from z_ab alone, ρ0[(1 + ρ0 g z_ab/B)^(1/γ) − 1], exact only
// to first order and not antisymmetric in the pair beyond it; here each particle's hydrostatic density is
// taken at its own height instead,
//   ρ^H(z) = ρ0 (1 + ρ0 |g| (z_swl − z)/B)^(1/γ)   (the inverse EOS the initial state is built with),
//   ψ_ab = 2(ρ'_b − ρ'_a),   ρ'_a = ρ_a − ρ^H(z_a),
// so ψ_ab = −ψ_ba exactly (Σ_a V_a D_a = 0: the term moves density between particles and creates none) and
// D_a = 0 to rounding on the hydrostatic initial lattice. The reference level z_swl enters ψ_ab only at
// second order (a shift of z_swl by Δ changes ψ^H by (6/7)·ρ0|g|Δ/B of itself: 7 % per metre in the flume).
// With g = 0 it is Molteni–Colagrossi's form. One std::pow per fluid particle and evaluation. This is the
// form "fourtakas" (numerics.density_diffusion_form).
// Sums over fluid neighbours only, like the rest of continuity. δ ≈ 0.1 is the usual value (both papers).
//
// Form "antuono" (Antuono, Colagrossi, Marrone & Molteni 2010, Comput. Phys. Commun. 181, 532–549, the
// δ-SPH scheme proper): ψ_ab = 2(ρ'_b − ρ'_a) − (⟨∇ρ'⟩_a + ⟨∇ρ'⟩_b)·r_ba with the renormalised gradient
//   ⟨∇ρ'⟩_a = L_a Σ_b (ρ'_b − ρ'_a) ∇_a W_ab V_b,   L_a = (Σ_b r_ba ⊗ ∇_a W_ab V_b)⁻¹,
// exact for a linear field, so ψ_ab = 0 wherever ρ' is locally linear even where the kernel is cut (the
// free surface): the plain form there acts on the wave's own dynamic pressure, ρ' ≈ ρ0 g η/c0² under a
// crest, whose one-sided Laplacian is not zero. Still antisymmetric in the pair. One more neighbour pass;
// where L_a cannot be inverted (det below 1e-3 of its full-support value) ⟨∇ρ'⟩_a = 0.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/cell_index.hpp"
#include "core/pair_loop.hpp"
#include "core/particles.hpp"
#include "physics/eos.hpp"

namespace wavesph {

class DensityDiffusion {
 public:
  static constexpr std::string_view kName = "density_diffusion";

  // delta: δ [-], 0 = off; h [m], c0 [m/s], eta2 = η² [m²]; rho0 [kg/m³], g along z [m/s²] (negative),
  // z_swl the still-water level [m].
  // renormalised: the "antuono" form.
  DensityDiffusion(double delta, double h, double c0, double eta2, double rho0, double g, double z_swl,
                   bool renormalised = false)
      : delta_(delta),
        coef_(delta * h * c0),
        eta2_(eta2),
        rho0_g_(rho0 * std::abs(g)),
        z_swl_(z_swl),
        renormalised_(renormalised) {}

  bool on() const { return delta_ > 0.0; }
  double delta() const { return delta_; }
  bool renormalised() const { return renormalised_; }
  std::string_view form() const { return renormalised_ ? "antuono" : "fourtakas"; }

  // ρ'_a = ρ_a − ρ^H(z_a) of every fluid particle (0 for wall particles, which never enter the sum), and
  // with the "antuono" form ⟨∇ρ'⟩_a. Needs Particles::vol of this evaluation (WcsphForces::update_pressure).
  template <class Kernel>
  void compute(const Particles& s, const CellIndex& cells, const Kernel& kernel, const TaitEos& eos) {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
    rho_dyn_.resize(s.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      rho_dyn_[i] = s.kind[i] == Kind::kFluid ? s.rho[i] - eos.density(rho0_g_ * (z_swl_ - s.z[i])) : 0.0;
    }
    if (!renormalised_) return;
    grad_x_.resize(s.size());
    grad_z_.resize(s.size());
    // L_a⁻¹ and the raw gradient sum, each fluid pair once: r_ab ⊗ r_ab F_ab and (ρ'_b − ρ'_a) F_ab r_ab
    // are even in the pair, added to a weighted by V_b and to b by V_a, strip by strip (the same bits for
    // any number of threads).
    std::vector<Moments>& sums = moments_;
    sums.assign(s.size(), Moments{});
    const double four_h2 = 4.0 * kernel.h() * kernel.h();
    for_each_fluid_particle_by_strips(s, cells, [&](std::uint32_t i) {
      Moments a;
      const double rho_i = rho_dyn_[i], vol_i = s.vol[i];
      for_each_pair(
          s, cells, i, four_h2,
          [&](const Pair& q) {
            const double f = kernel.f(std::sqrt(q.r2));  // ∇_a W_ab = F_ab r_ab
            const double xx = f * q.dx * q.dx, xz = f * q.dx * q.dz, zz = f * q.dz * q.dz;
            const double d = (rho_dyn_[q.j] - rho_i) * f;
            a.add(s.vol[q.j], xx, xz, zz, d * q.dx, d * q.dz);
            sums[q.j].add(vol_i, xx, xz, zz, d * q.dx, d * q.dz);
          },
          kNoWallTerm);
      Moments& own = sums[i];
      own.m_xx += a.m_xx;
      own.m_xz += a.m_xz;
      own.m_zz += a.m_zz;
      own.g_x += a.g_x;
      own.g_z += a.g_z;
    });
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      grad_x_[i] = grad_z_[i] = 0.0;
      if (s.kind[i] != Kind::kFluid) continue;
      const Moments& m = sums[i];
      const double det = m.m_xx * m.m_zz - m.m_xz * m.m_xz;
      if (det <= kMinDet) continue;
      grad_x_[i] = (m.m_zz * m.g_x - m.m_xz * m.g_z) / det;
      grad_z_[i] = (m.m_xx * m.g_z - m.m_xz * m.g_x) / det;
    }
  }

  // What the pair (i, j) shares of D_i and D_j [kg/m⁴/s]: D_i += V_j·share, D_j −= V_i·share (ψ_ji = −ψ_ij).
  // r_ij = (dx, dz), ∇_i W_ij = f·r_ij, r2 = |r_ij|².
  double share(std::size_t i, std::size_t j, double dx, double dz, double f, double r2) const {
    double psi = 2.0 * (rho_dyn_[j] - rho_dyn_[i]);
    if (renormalised_) psi += (grad_x_[i] + grad_x_[j]) * dx + (grad_z_[i] + grad_z_[j]) * dz;  // −(…)·r_ji
    return -coef_ * psi * f * r2 / (r2 + eta2_);  // r_ji·∇_i W_ij = −f·r2
  }

 private:
  double delta_;   // δ [-]
  double coef_;    // δ h c0 [m²/s]
  double eta2_;    // η² [m²]
  double rho0_g_;  // ρ0 |g| [Pa/m]
  double z_swl_;   // still-water level [m]
  bool renormalised_;
  // det L_a⁻¹ is 1 in a full support (L_a⁻¹ ≈ I); below this the gradient is not trusted [-].
  static constexpr double kMinDet = 1e-3;
  // Of the current evaluation (scratch: they hold no state).
  std::vector<double> rho_dyn_;          // ρ'_a [kg/m³]
  std::vector<double> grad_x_, grad_z_;  // ⟨∇ρ'⟩_a [kg/m⁴]
  // L_a⁻¹ and the raw gradient sum of each particle, while ⟨∇ρ'⟩ is computed.
  struct Moments {
    double m_xx = 0, m_xz = 0, m_zz = 0, g_x = 0, g_z = 0;
    void add(double v, double xx, double xz, double zz, double gx, double gz) {
      m_xx -= v * xx;  // r_ba ⊗ ∇_a W_ab = −F r_ab ⊗ r_ab
      m_xz -= v * xz;
      m_zz -= v * zz;
      g_x += v * gx;
      g_z += v * gz;
    }
  };
  std::vector<Moments> moments_;
};

}  // namespace wavesph
