// Kernel gradient correction, isotropic form: an option beyond the reference scheme (DESIGN.md §2).
//
//   A_a = −Σ_b V_b F_ab r_ab ⊗ r_ab   (= Σ_b V_b ∇_a W_ab ⊗ r_ba),  V_b = m_b/ρ_b [m²],
//   c_a = 2 / tr A_a,   ∇̃_a W_ab = ½(c_a + c_b) ∇_a W_ab,
// with F = (dW/dr)/r, so ∇_a W_ab = F r_ab. A_a is the moment matrix of Bonet & Lok (1999, CMAME 180,
// the corrected gradient L_a = A_a⁻¹; Randles & Libersky 1996); c_a is its isotropic part, the whole
// of A_a⁻¹ where the support is isotropic, as CSPM (Chen, Beraun & Carney 1999, IJNME 46) normalises each
// direction by its own moment. It restores the moment −Σ_b V_b z_ab² F_ab = 1 that the gradient of a
// linear (hydrostatic) pressure needs: 1.02 on a square lattice at h = 1.30 dx with the quadratic kernel,
// about 0.96 on the arrangement a still tank settles to, so that without it the pressure grows 3–4 % too
// steeply. The corrected gradient enters continuity and the pressure term alike:
//   dρ_a/dt = Σ_b m_b v_ab·∇̃_a W_ab,   dv_a/dt = −Σ_b m_b (P_a/ρ_a² + P_b/ρ_b²) ∇̃_a W_ab + …
// The pair factor is symmetric and scalar, so the pair forces stay equal, opposite and central (linear and
// angular momentum are conserved) and the pressure forces do exactly the work that changes the internal
// energy Σ_a m_a e(ρ_a); the full matrix L_a does not (notes/kernel_correction.md).
//
// The support counted in A_a includes the wall particles (volume m_k/ρ_k = dx²): the repulsive force,
// calibrated for the plain gradient, carries the fluid missing beyond a wall, and c_a corrects only the
// moment of the fluid's arrangement (notes/kernel_correction.md). Near a free surface (smallest eigenvalue
// λ of A_a ≤ 0.75, the threshold of Marrone et al. 2010, JCP 229) the support is truncated and c_a = 1.
// A case may restrict the correction to x ≥ x_min (`kernel_gradient_correction_x_min`): before it c_a = 1, so
// there a hydrostatic pressure settles 2–4 % steeper; the pair factor stays symmetric, so the conservation
// laws hold across the edge.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "core/cell_index.hpp"
#include "core/pair_loop.hpp"
#include "core/particles.hpp"

namespace wavesph {

class KernelCorrection {
 public:
  static constexpr std::string_view kName = "kernel_gradient_correction";
  static constexpr double kSurfaceLambda = 0.75;  // λ(A_a) at or below which a is near a free surface [-]

  // Whether particle i is corrected when the correction starts at x_min: fluid at x ≥ x_min.
  static bool corrects(const Particles& s, std::size_t i, double x_min) {
    return s.kind[i] == Kind::kFluid && s.x[i] >= x_min;
  }

  // c_a of every particle (1 where `corrects` is false), from the current positions and densities. Each
  // fluid pair once: its share −F_ab r_ab ⊗ r_ab (even in the pair) goes to A_a weighted by V_b and to A_b
  // weighted by V_a, strip by strip (for_each_fluid_particle_by_strips: the same bits for any number of
  // threads); a particle more than 2h before x_min has no corrected neighbour and is skipped.
  template <class Kernel>
  void compute(const Particles& s, const CellIndex& cells, const Kernel& kernel,
               double x_min = -std::numeric_limits<double>::infinity()) {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
    const double two_h = 2.0 * kernel.h(), four_h2 = two_h * two_h;
    c_.resize(s.size());
    moments_.resize(s.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) moments_[i] = Moment{};
    for_each_fluid_particle_by_strips(s, cells, [&](std::uint32_t i) {
      if (s.x[i] < x_min - two_h) return;
      const double vol_i = s.m[i] / s.rho[i];
      Moment a;
      for_each_pair(
          s, cells, i, four_h2,
          [&](const Pair& q) {
            const double f = -kernel.f(std::sqrt(q.r2));
            const double xx = f * q.dx * q.dx, xz = f * q.dx * q.dz, zz = f * q.dz * q.dz;
            const double vol_j = s.m[q.j] / s.rho[q.j];
            a.xx += vol_j * xx;
            a.xz += vol_j * xz;
            a.zz += vol_j * zz;
            if (corrects(s, q.j, x_min)) {
              Moment& b = moments_[q.j];
              b.xx += vol_i * xx;
              b.xz += vol_i * xz;
              b.zz += vol_i * zz;
            }
          },
          [&](const Pair& q) {  // the walls within 2h count in a's support (the header)
            if (q.r2 >= four_h2) return;
            const double vf = -s.m[q.j] / s.rho[q.j] * kernel.f(std::sqrt(q.r2));
            a.xx += vf * q.dx * q.dx;
            a.xz += vf * q.dx * q.dz;
            a.zz += vf * q.dz * q.dz;
          });
      Moment& own = moments_[i];
      own.xx += a.xx;
      own.xz += a.xz;
      own.zz += a.zz;
    });
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      c_[i] = 1.0;
      if (!corrects(s, static_cast<std::size_t>(i), x_min)) continue;
      const Moment& m = moments_[i];
      const double half_tr = 0.5 * (m.xx + m.zz), half_diff = 0.5 * (m.xx - m.zz);
      const double lambda = half_tr - std::sqrt(half_diff * half_diff + m.xz * m.xz);
      if (lambda > kSurfaceLambda) c_[i] = 1.0 / half_tr;
    }
  }

  // ½(c_i + c_j): ∇̃_i W_ij = factor(i, j)·∇_i W_ij.
  double factor(std::size_t i, std::size_t j) const { return 0.5 * (c_[i] + c_[j]); }
  double c(std::size_t i) const { return c_[i]; }

 private:
  struct Moment {
    double xx = 0, xz = 0, zz = 0;  // A_a [-]
  };
  std::vector<double> c_;        // c_a [-]
  std::vector<Moment> moments_;  // A_a of the current computation (scratch)
};

}  // namespace wavesph
