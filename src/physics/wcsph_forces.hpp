// One force evaluation of weakly compressible SPH (DESIGN.md §2): for every fluid particle a,
//   continuity   dρ_a/dt = Σ_b m_b v_ab·∇_a W_ab [+ D_a]                          (Monaghan 1992, eq. 3.8)
//   [D_a: density diffusion, δ-SPH with the hydrostatic part removed, density_diffusion.hpp; with the
//    plain gradient ∇_a W_ab also under kKgc]
//   momentum     dv_a/dt = −Σ_b m_b (P_a/ρ_a² + P_b/ρ_b² [+ Π_ab]) ∇_a W_ab        (Monaghan 1992, eq. 3.3)
//   [kKgc: continuity and the pressure part with ∇̃_a W_ab = ½(c_a + c_b)∇_a W_ab, kernel_correction.hpp]
//                          [+ laminar] [+ SPS] + the walls' terms + g
//   XSPH         dr_a/dt = v_a + ε Σ_b m_b v_ba W_ab / ρ̄_ab                       (Monaghan 1989)
//   time step    Δt = CFL·min(min_a √(h/|f_a|), min_a h/(c0 + max_b |μ_ab|))      (Monaghan & Kos 1999)
// Sums over b run over fluid neighbours only; wall particles act only through their wall type's term.
// The pairs come from the one traversal (core/pair_loop.hpp). Each fluid pair is taken once, from the
// particle of lower index: it is set up once as a FluidPair (pair_record.hpp), and its terms — continuity
// and pressure here, the viscosity's in its model (viscosity.hpp) — compute what a and b share once and add
// it to both (PairTargets; the accelerations summed over the terms first). The pairs are walked strip by strip, the
// even strips then the odd ones (CellIndex::strip), so that the sums are the same bits for any thread count; a last
// pass over the particles turns the sums into the rates. The wall's terms, in the wall type of the particle
// (wall_set.hpp: repulsive_wall.hpp, dummy_wall.hpp), act on the fluid particle alone. What the case does not name is
// not compiled in (Kernel, Viscosity, kXsph, kKgc and Wall are policies). The density diffusion is chosen once per
// evaluation: the pair loop is compiled with and without it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "core/cell_index.hpp"
#include "core/pair_loop.hpp"
#include "core/particles.hpp"
#include "core/phase_times.hpp"
#include "physics/density_diffusion.hpp"
#include "physics/eos.hpp"
#include "physics/fluid_state.hpp"
#include "physics/kernel_correction.hpp"
#include "physics/pair_record.hpp"
#include "physics/repulsive_wall.hpp"
#include "physics/sph_params.hpp"
#include "physics/sps.hpp"
#include "physics/viscosity.hpp"
#include "physics/wall_set.hpp"

namespace wavesph {

struct ForceResult {
  double dt = std::numeric_limits<double>::infinity();  // proposed time step [s]
  std::int64_t leaked = -1;                             // index of a fluid particle found behind a wall, or -1
  double pre_seconds = 0;                               // wall-clock time of the passes before the pair loop [s]
  double pair_seconds = 0;                              // wall-clock time of the pair loop [s]
};

template <class Kernel, class Viscosity, bool kXsph, bool kKgc = false, class Wall = Walls>
class WcsphForces {
 public:
  WcsphForces(const SphParams& prm, const Viscosity& visc)
      : kernel_(prm.h),
        visc_(visc),
        wall_(Wall::from(prm)),
        eos_(prm.rho0, prm.c0),
        prm_(prm),
        diffusion_(prm.density_diffusion, prm.h, prm.c0, prm.eta2(), prm.rho0, prm.g, prm.z_swl,
                   prm.density_diffusion_renormalised) {}

  // Records, per fluid particle, the caisson's share of the repulsion (Particles::ax_caisson).
  void track_caisson(bool on) { track_caisson_ = on; }
  // The wall types the scene has (a bit per index of Walls; wall_types_present): the others' set-up is
  // skipped. All by default.
  void wall_types(unsigned present) { wall_types_ = present; }
  // The paddle's acceleration where its particles now stand (set with their position), for walls that
  // extrapolate the pressure onto their particles [m/s²].
  void piston_acceleration(double ax) { piston_ax_ = ax; }

  const Kernel& kernel() const { return kernel_; }
  const TaitEos& eos() const { return eos_; }
  const DensityDiffusion& diffusion() const { return diffusion_; }

  // Rates ax, az, drho (and ux, uz; tau_new_* with SPS) of every fluid particle.
  ForceResult evaluate(Particles& s, const CellIndex& cells) const {
    if (diffusion_.on()) return evaluate_pass<true>(s, cells);
    return evaluate_pass<false>(s, cells);
  }

 private:
  template <bool kDiffusion>
  ForceResult evaluate_pass(Particles& s, const CellIndex& cells) const {
    ForceResult res;
    PhaseTimer pre(res.pre_seconds);
    update_pressure(s, eos_);
    wall_.prepare(s, cells, kernel_, eos_, piston_ax_, wall_types_);
    if constexpr (kKgc) correction_.compute(s, cells, kernel_, prm_.kernel_correction_x_min);
    if constexpr (kDiffusion) diffusion_.compute(s, cells, kernel_, eos_);
    pre.stop();
    PhaseTimer pairs(res.pair_seconds);
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s.size());
    const double h = prm_.h, four_h2 = 4.0 * h * h;
    sums_.resize(s.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) sums_[i] = ParticleSums{};
    // Each fluid pair once, from the particle of lower index, into the sums of both (the same bits for any
    // number of threads).
    for_each_fluid_particle_by_strips(s, cells,
                                      [&](std::uint32_t i) { add_particle<kDiffusion>(s, cells, i, four_h2); });
    double dt_f = std::numeric_limits<double>::infinity();
    double dt_cv = std::numeric_limits<double>::infinity();
    std::int64_t leaked = std::numeric_limits<std::int64_t>::max();
#pragma omp parallel for schedule(static) reduction(min : dt_f, dt_cv, leaked)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (s.kind[i] != Kind::kFluid) {
        if constexpr (Viscosity::kNeedsSps) s.tau_new_xx[i] = s.tau_new_xz[i] = s.tau_new_zz[i] = 0.0;
        continue;
      }
      const PairSums& sums = sums_[i].p;
      const double ax = sums.ax, az = prm_.g + sums.az;
      s.ax[i] = ax;
      s.az[i] = az;
      s.drho[i] = sums.drho;
      // A droplet: no neighbour within 2h exerts anything on it (its sums are exact zeros, which a pair
      // within 2h does not give but by an exact cancellation; a particle in tension at rest beside a
      // dummy wall, whose P_w follows the particle's own pressure and is then 0, counts too). Its density
      // is what continuity left when it was torn off (down to 0.2 ρ0 for spray thrown over the caisson),
      // a tension that a droplet in the air does not hold, and with it a dummy wall never pushes it: it
      // fell through the berm in case 13 (notes/flume_decay.md §25). It relaxes to ρ0 at the rate
      // c0/(2h), the time sound takes across the kernel; CFL·h/c0 bounds the step, so rate·dt ≤ CFL/2.
      // A drop with wall particles but no fluid particle within 2h (running down the caisson's face) keeps
      // its rate from the wall, and its tension alone relaxes at the same rate: in the control volumes in
      // front of the face its pressure, down to −117 kPa, reads as a pull of several kN/m on the caisson
      // (§27), while the compression the wall gives a drop that lands on it, which makes the wall push it
      // back, stays.
      if (prm_.droplet_relaxation) {
        const double relax = (prm_.rho0 - s.rho[i]) * prm_.c0 / (2.0 * h);
        if (sums.drho == 0.0 && sums.ax == 0.0 && sums.az == 0.0) {
          s.drho[i] = relax;
        } else if (!sums.fluid && relax > 0.0) {
          s.drho[i] += relax;
        }
      }
      if (track_caisson_) s.ax_caisson[i] = sums.ax_caisson;
      if constexpr (kXsph) {
        s.ux[i] = s.vx[i] + prm_.xsph_eps * sums.uxs;
        s.uz[i] = s.vz[i] + prm_.xsph_eps * sums.uzs;
      }
      visc_.finish(s, static_cast<std::size_t>(i), s.rho[i], sums_[i].v);
      const double fa = std::sqrt(ax * ax + az * az);
      if (fa > 0.0) dt_f = std::min(dt_f, std::sqrt(h / fa));
      dt_cv = std::min(dt_cv, h / (prm_.c0 + sums.mu_max));
      if (sums.leak) leaked = std::min<std::int64_t>(leaked, i);
    }
    if constexpr (Viscosity::kNeedsSps) {
      s.tau_xx.swap(s.tau_new_xx);
      s.tau_xz.swap(s.tau_new_xz);
      s.tau_zz.swap(s.tau_new_zz);
    }
    pairs.stop();
    res.dt = prm_.cfl * std::min(dt_f, dt_cv);
    res.leaked = leaked == std::numeric_limits<std::int64_t>::max() ? -1 : leaked;
    return res;
  }

  // Fluid particle i's pairs: with each fluid neighbour of higher index (into both particles' sums) and
  // with its wall particles (into its own); its own part, summed here, joins what earlier particles left in
  // its sums.
  template <bool kDiffusion>
  void add_particle(const Particles& s, const CellIndex& cells, std::uint32_t i, double four_h2) const {
    const FluidSelf a = FluidSelf::of(s, i);
    const typename Viscosity::Own own = visc_.begin(s, i);
    // The walls' terms go to a sum of their own: with one sum for both, GCC keeps it in memory and every
    // fluid pair's terms go through a store and a load (notes/performance.md).
    PairSums sums, wall_sums;
    typename Viscosity::Sums v;
    for_each_pair(
        s, cells, i, four_h2,
        [&](const Pair& q) {
          ParticleSums& b = sums_[q.j];
          PairTargets<typename Viscosity::Sums> t{sums, v, b.p, b.v};
          add_fluid_pair<kDiffusion>(a, own, q, s, t);
        },
        [&](const Pair& q) { wall_.add_pair(a, q, s, kernel_, track_caisson_, wall_sums); });
    sums_[i].p.add(sums);
    sums_[i].p.add(wall_sums);
    sums_[i].v.add(v);
  }

  // The terms of one fluid pair (a, b), into both: the pair set up once, then continuity (even in the
  // pair), the pressure term with the viscosity's part along ∇W (odd) and the viscosity's own term, summed
  // into the pair's acceleration per unit mass (PairTargets::gx, gz) and added to a and b once, XSPH (odd)
  // and the time step's μ_ab.
  template <bool kDiffusion>
  void add_fluid_pair(const FluidSelf& a, const typename Viscosity::Own& own, const Pair& q, const Particles& s,
                      PairTargets<typename Viscosity::Sums>& t) const {
    const std::uint32_t j = q.j;
    const FluidPair p = FluidPair::of(a, q, s, kernel_, prm_.eta2());
    double coef = a.p_rho2 + s.p_rho2[j];
    // Continuity and the pressure term with the corrected gradient ∇̃_a W_ab = f_c·r_ab under kKgc, the
    // viscous terms with the plain one (kernel_correction.hpp).
    double f_c = p.f;
    if constexpr (kKgc) f_c = p.f * correction_.factor(a.i, j);
    const double cont = f_c * p.vdotr;
    if constexpr (kDiffusion) {
      const double d = diffusion_.share(a.i, j, q.dx, q.dz, p.f, q.r2);
      t.a.drho += p.m_j * cont + s.vol[j] * d;
      t.b.drho += a.m * cont - a.vol * d;
    } else {
      t.a.drho += p.m_j * cont;
      t.b.drho += a.m * cont;
    }
    double fx, fz;
    if constexpr (kKgc) {
      fx = coef * f_c * q.dx;
      fz = coef * f_c * q.dz;
      if constexpr (HasPressureTerm<Viscosity>) {
        const double pi_f = visc_.pi_ab(a, p, s) * p.f;
        fx += pi_f * q.dx;
        fz += pi_f * q.dz;
      }
    } else {
      if constexpr (HasPressureTerm<Viscosity>) coef += visc_.pi_ab(a, p, s);
      fx = coef * p.f * q.dx;
      fz = coef * p.f * q.dz;
    }
    t.gx = -fx;
    t.gz = -fz;
    if constexpr (HasPairTerm<Viscosity>) visc_.add_pair(a, own, p, s, t);
    t.a.ax += p.m_j * t.gx;
    t.a.az += p.m_j * t.gz;
    t.b.ax -= a.m * t.gx;
    t.b.az -= a.m * t.gz;
    if constexpr (kXsph) {
      const double w = kernel_.w(p.r) * 2.0 / (a.rho + p.rho_j);
      const double wx = w * p.dvx, wz = w * p.dvz;
      t.a.uxs -= p.m_j * wx;
      t.a.uzs -= p.m_j * wz;
      t.b.uxs += a.m * wx;
      t.b.uzs += a.m * wz;
    }
    // The time step needs only the largest |μ_ab| of all pairs (min_a h/(c0 + max_b |μ_ab|) is h/(c0 + the
    // largest of all)): the pair's goes to a's alone.
    t.a.mu_max = std::max(t.a.mu_max, p.mu(prm_.h, a.rho));
    t.a.fluid = t.b.fluid = true;
  }

  // A fluid particle's sums of one evaluation: its pairs' and its viscosity model's.
  struct ParticleSums {
    PairSums p;
    [[no_unique_address]] typename Viscosity::Sums v;
  };

  Kernel kernel_;
  Viscosity visc_;
  Wall wall_;
  TaitEos eos_;
  SphParams prm_;
  bool track_caisson_ = false;
  unsigned wall_types_ = ~0u;
  double piston_ax_ = 0;
  // c_a of the current evaluation, filled at its start (scratch: it holds no state).
  struct NoCorrection {};
  [[no_unique_address]] mutable std::conditional_t<kKgc, KernelCorrection, NoCorrection> correction_;
  mutable DensityDiffusion diffusion_;      // δ and ρ'_a of the current evaluation (scratch)
  mutable std::vector<ParticleSums> sums_;  // of the current evaluation, per particle (scratch)
};

}  // namespace wavesph
