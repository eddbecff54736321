// Dummy wall particles with the pressure extrapolated from the fluid (Adami, Hu & Adams 2012, "A
// generalized wall boundary condition for smoothed particle hydrodynamics", J. Comput. Phys. 231, 7057):
// several layers of wall particles, fixed or moved with their wall, that enter the fluid's sums like fluid
// particles, with a pressure and a velocity set before every force evaluation from the fluid around them.
//
// Before the pair loop (prepare), for every dummy wall particle w with fluid neighbours f within 2h
// (eq. 27, with r_wf = r_w − r_f and a_w the wall's acceleration):
//   P_w = max(0, (Σ_f P_f W_wf + (g − a_w)·Σ_f ρ_f r_wf W_wf) / Σ_f W_wf),   ρ_w = ρ(P_w) (Tait, inverted),
//   no-slip: ṽ_w = 2 v_w − Σ_f v_f W_wf / Σ_f W_wf (eq. 23), the velocity the viscous term sees;
// a wall particle with no fluid within 2h keeps P_w = 0, ρ_w = ρ0, ṽ_w = v_w.
// In the pair loop, wall particle b on fluid particle a within 2h, in the form of the fluid pairs
// (wcsph_forces.hpp), with the wall particle's constant mass m_b = ρ0 Δb dx:
//   continuity  dρ_a/dt += m_b (v_a − v_b)·∇_a W_ab            (the wall's own velocity, Adami §2.3)
//   momentum    dv_a/dt −= m_b (max(P_a, 0)/ρ_a² + P_w/ρ_w²) ∇_a W_ab
//   no-slip     dv_a/dt += m_b 4ν0 (r_ab·∇_a W_ab)/((ρ_a + ρ_w)(|r_ab|² + η²)) (v_a − ṽ_w)   (laminar form)
//   free-slip   no viscous term.
// The time step's μ_ab counts these pairs too. The kernel correction and the density diffusion act between
// fluid particles only; XSPH does not see the walls. A fluid particle half a spacing beyond the last row
// (WallFrame::behind_by with the particle's wall_leak_depth; every layer carries its row's normal) is flagged
// as leaked.
// The guard: a fluid particle that has crossed a row (behind a wall particle by less than a spacing, within
// the footprint |ξ| < Δb of it) is pushed back out along the row's normal by the repulsive wall's force at
// contact (repulsive_wall.hpp, R at q → 0, with ε = 0.02 + ε(u⊥)): the dummy particles' pressure alone does
// not hold a particle that the front of an impact drives into the rows, since rows on both sides of it push
// it and, in tension in the run-up with no fluid around it, it has no pressure of its own; such a particle
// was carried up the caisson's face through all three rows (notes/flume_decay.md §31). A fluid particle at
// rest stands a spacing in front of the first row, never behind one, so the guard acts only on particles
// that have crossed and leaves every other state as it is.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/cell_index.hpp"
#include "core/pair_loop.hpp"
#include "core/particles.hpp"
#include "physics/eos.hpp"
#include "physics/pair_record.hpp"
#include "physics/repulsive_wall.hpp"
#include "physics/sph_params.hpp"
#include "physics/viscosity.hpp"

namespace wavesph {

enum class Slip : bool { kFree = false, kNo = true };

template <Slip kSlip>
struct DummyWall {
  static constexpr std::string_view kName = kSlip == Slip::kNo ? "dummy_no_slip" : "dummy_free_slip";
  double h = 0;                // [m]
  double four_h2 = 0;          // (2h)² [m²]
  double eta2 = 0;             // η² [m²]
  double g = 0;                // gravity along z [m/s²]
  double dx = 0;               // the rows' spacing [m]
  LaminarViscosity viscosity;  // the no-slip wall's viscous term, with the fluid's ν0
  RepulsiveWall guard;         // its force at contact pushes a particle that has crossed a row back out

  static DummyWall from(const SphParams& p) {
    DummyWall w;
    w.h = p.h;
    w.four_h2 = 4.0 * p.h * p.h;
    w.eta2 = p.eta2();
    w.g = p.g;
    w.dx = p.dx;
    w.viscosity = {p.nu0, p.eta2()};
    w.guard = RepulsiveWall::from(p);
    return w;
  }

  // P_w, ρ_w (and ṽ_w for no-slip) of every wall particle whose wall_type is `type`, from the fluid around it
  // (s.p of the fluid must be current). Writes p, rho, p_rho2, inv_rho2, c, vol and, no-slip, ux, uz of those
  // particles only; each particle sums its own neighbours in list order, so the values are the same bits for
  // any thread count. piston_ax: the paddle's acceleration [m/s²] (its particles are Kind::kPiston).
  template <class Kernel>
  void prepare(Particles& s, const CellIndex& cells, const Kernel& kernel, const TaitEos& eos, double piston_ax,
               std::uint8_t type) const {
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (s.kind[i] == Kind::kFluid || s.wall_type[i] != type) continue;
      const std::size_t w = static_cast<std::size_t>(i);
      double sw = 0, spw = 0, srx = 0, srz = 0, svx = 0, svz = 0;
      for_each_pair(
          s, cells, w, four_h2,
          [&](const Pair& q) {  // q.dx, q.dz = r_w − r_f
            const double wk = kernel.w(std::sqrt(q.r2));
            const std::uint32_t f = q.j;
            sw += wk;
            spw += s.p[f] * wk;
            const double rw = s.rho[f] * wk;
            srx += rw * q.dx;
            srz += rw * q.dz;
            if constexpr (kSlip == Slip::kNo) {
              svx += s.vx[f] * wk;
              svz += s.vz[f] * wk;
            }
          },
          kNoWallTerm);
      double p = 0;
      double ux = s.vx[w], uz = s.vz[w];
      if (sw > 0.0) {
        const double ax = s.kind[w] == Kind::kPiston ? piston_ax : 0.0;
        p = (spw + (0.0 - ax) * srx + g * srz) / sw;
        if constexpr (kSlip == Slip::kNo) {
          ux = 2.0 * s.vx[w] - svx / sw;
          uz = 2.0 * s.vz[w] - svz / sw;
        }
      }
      // The wall pushes and never pulls: a negative P_w (under a trough, or where the paddle draws back from
      // the water) would hold the fluid particles to the wall, and in the flume that grew, from the fluid's
      // own pressure noise next to the paddle, into an instability within 4 s (notes/flume_decay.md §11).
      p = std::max(p, 0.0);
      const double rho = eos.density(p);
      s.p[w] = p;
      s.rho[w] = rho;
      s.inv_rho2[w] = 1.0 / (rho * rho);
      s.p_rho2[w] = p * s.inv_rho2[w];
      s.c[w] = eos.sound_speed(rho);
      s.vol[w] = s.m[w] / rho;
      if constexpr (kSlip == Slip::kNo) {
        s.ux[w] = ux;
        s.uz[w] = uz;
      }
    }
  }

  template <class Kernel>
  void add_pair(const FluidSelf& a, const Pair& q, const Particles& s, const Kernel& kernel, bool track_caisson,
                PairSums& sums) const {
    const std::uint32_t j = q.j;
    const WallFrame w = WallFrame::of(q, s);
    if (w.behind_by(s.wall_leak_depth[j])) sums.leak = true;
    if (w.crossed(dx)) add_guard(a, w, s, j, track_caisson, sums);
    if (q.r2 >= four_h2) return;
    const FluidPair p = FluidPair::of(a, q, s, kernel, eta2);  // with the wall's own velocity and ρ_w
    sums.drho += p.m_j * p.f * p.vdotr;
    // The wall never pulls: a fluid particle in tension (P_a < 0, a lone particle that has left the bulk,
    // or the free surface under a trough) would be drawn into the wall's rows by its own P_a, since P_w
    // is never negative; on the caisson's crest such a particle sank through the rows
    // (notes/flume_decay.md §12). Its P_a counts as 0 in the wall pair.
    const double coef = std::max(a.p_rho2, 0.0) + s.p_rho2[j];
    double fx = -p.m_j * coef * p.f * q.dx, fz = -p.m_j * coef * p.f * q.dz;
    if constexpr (kSlip == Slip::kNo) {
      const double lam = viscosity.coefficient(p.m_j, p.f, q.r2, p.inv_rr);
      fx += lam * (a.vx - s.ux[j]);
      fz += lam * (a.vz - s.uz[j]);
    }
    sums.add_wall(fx, fz, track_caisson && s.kind[j] == Kind::kCaisson);
    sums.mu_max = std::max(sums.mu_max, p.mu(h, a.rho));
  }

  // The guard's push on fluid particle a, which has crossed wall particle j's row (frame w).
  void add_guard(const FluidSelf& a, const WallFrame& w, const Particles& s, std::uint32_t j, bool track_caisson,
                 PairSums& sums) const {
    const double u_perp = (a.vx - s.vx[j]) * w.nx + (a.vz - s.vz[j]) * w.nz;
    const double f = guard.radial(w.psi, a.c) * RepulsiveWall::footprint(w.xi, w.db) *
                     (kSurfaceDepthFactor + guard.approach_factor(u_perp));
    sums.add_wall(f * w.nx, f * w.nz, track_caisson && s.kind[j] == Kind::kCaisson);
  }
};

using DummyFreeSlipWall = DummyWall<Slip::kFree>;
using DummyNoSlipWall = DummyWall<Slip::kNo>;

}  // namespace wavesph
