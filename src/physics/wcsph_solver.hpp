// The WCSPH stepper: sort, optional Shepard filter, force evaluations and the integrator, once per step
// (DESIGN.md §2). Kernel, viscosity, XSPH and the kernel gradient correction are compile-time policies;
// the integrator is chosen once per run, the density diffusion once per force evaluation (both outside the
// pair loop).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/cell_index.hpp"
#include "core/error.hpp"
#include "core/integrators.hpp"
#include "core/stepper.hpp"
#include "physics/free_surface.hpp"
#include "physics/piston.hpp"
#include "physics/point_pressure.hpp"
#include "physics/shepard_filter.hpp"
#include "physics/wcsph_forces.hpp"

namespace wavesph {

// Cells are 2h plus a skin so that the neighbour lists stay complete while the particles move: they are
// rebuilt (with a sort) once a particle has moved half the skin from where they were built
// (core/cell_index.hpp). A wider skin rebuilds less often and lists more candidates beyond 2h.
// 0.1h: in case 8's waves a sort every 6–9 steps (every 3 at 0.04h, every 15 at 0.2h); the cells of
// 2.1h hold no more lattice neighbours than those of 2.04h, 2.2h four more of 24 (notes/performance.md).
inline constexpr double kCellSkin = 0.1;  // [h]

template <class Kernel, class Viscosity, bool kXsph, bool kKgc = false>
class WcsphSolver final : public Stepper {
 public:
  WcsphSolver(Particles particles, const SphParams& prm, const Viscosity& visc, CellGrid grid,
              std::optional<Piston> piston)
      : s_(std::move(particles)), prm_(prm), forces_(prm, visc), grid_(grid), piston_(std::move(piston)) {
    verlet_ = prm.integrator == Integrator::kVerlet;
    forces_.track_caisson(std::find(s_.kind.begin(), s_.kind.end(), Kind::kCaisson) != s_.kind.end());
    forces_.wall_types(wall_types_present(s_));
    // So that surface_level can be asked before the first step; refuses an escaped particle. What it
    // removes is counted at the first step. A store restored from a checkpoint keeps its list positions
    // (every particle is within half the skin of them between steps): the same order, cells and lists as
    // the run that wrote it.
    const bool listed = 2.0 * CellIndex::max_list_displacement(s_) <= kCellSkin * prm_.h;
    sort(pending_, listed ? ListPositions::kKept : ListPositions::kCurrent);
    times = {};  // the phases of the steps alone
  }

  Particles& particles() override { return s_; }
  const Particles& particles() const override { return s_; }
  std::string describe() const override {
    return fmt::format("{} / {} / {}{}{}{}{}{}", Kernel::kName, Viscosity::kName, name(prm_.integrator),
                       kXsph ? " / xsph" : "", kKgc ? " / " : "", kKgc ? KernelCorrection::kName : "",
                       forces_.diffusion().on() ? fmt::format(" / {} {:g} ({})", DensityDiffusion::kName,
                                                              forces_.diffusion().delta(), forces_.diffusion().form())
                                                : "",
                       prm_.droplet_relaxation ? " / droplet_relaxation" : "");
  }
  const CellIndex& cells() const { return cells_; }
  // Valid between steps too: every particle is within half the skin of its list position, so the 3×3
  // cells around a point still hold all within 2h.
  double surface_level(double x) const override {
    return wavesph::surface_level(s_, cells_, forces_.kernel(), x, gauge_buf_);
  }
  double pressure_at(double x, double z) const override {
    return point_pressure(s_, cells_, forces_.kernel(), forces_.eos(), x, z);
  }
  const Piston* piston() const override { return piston_ ? &*piston_ : nullptr; }
  void visit_state(StateVisitor& v) override {
    if (!piston_) return;
    PistonState st = piston_->state();
    st.visit_state(v);
    piston_->set_state(st);
  }
  const WcsphForces<Kernel, Viscosity, kXsph, kKgc>& forces() const { return forces_; }

  double evaluate_rates() override { return evaluate(Clock{}).dt; }

  void step(Clock& clock, double dt_max) override {
    const auto t0 = std::chrono::steady_clock::now();
    const double passes_before = times.passes();
    clock.n_lost += std::exchange(pending_.n_lost, 0);
    clock.n_overtopped += std::exchange(pending_.n_overtopped, 0);
    clock.overtopped_volume += std::exchange(pending_.overtopped_volume, 0.0);
    if (prm_.shepard.period > 0 && clock.step > 0 && clock.step % prm_.shepard.period == 0) {
      PhaseTimer filter(times.filter);
      shepard_filter(s_, cells_, forces_.kernel(), prm_.shepard, shepard_buf_);
    }
    if (piston_) keep_lists(clock, start_piston(clock));
    const ForceResult first = evaluate(clock);
    double dt = clock.dt_next > 0 ? clock.dt_next : first.dt;
    dt = std::min(dt, dt_max);
    double dt_next = first.dt;
    double disp = 0;  // the largest distance of a particle from its list position [m]
    if (verlet_) {
      const bool forward = prm_.verlet_reset <= 1 || clock.step % prm_.verlet_reset == 0;
      disp = verlet_step(s_, dt, forward, advection());
    } else {
      disp = pc_predict(s_, dt, advection());
      if (piston_) disp = std::max(disp, move_piston(clock.t + 0.5 * dt));
      keep_lists(clock, disp);
      const ForceResult second = evaluate(clock);
      dt_next = std::min(dt_next, second.dt);
      disp = pc_correct(s_, dt, advection());
    }
    if (piston_) {
      disp = std::max(disp, move_piston(clock.t + dt));
      piston_->end_step(clock.t + dt);
    }
    clock.t += dt;
    clock.dt = dt;
    clock.dt_next = dt_next;
    ++clock.step;
    keep_lists(clock, disp);
    // The rest of the step: the integrator, the wavemaker, the checks.
    times.integration +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - (times.passes() - passes_before);
  }

 private:
  // Measures η in front of the paddle and places the paddle's particles at the start of the step with the
  // new correction velocity; returns the largest distance of one from its list position [m].
  double start_piston(const Clock& clock) {
    const double z_s = surface_level(piston_->gauge_x());
    const double eta = std::isfinite(z_s) ? z_s - prm_.z_swl : -prm_.depth;  // a dry gauge reads the bed
    piston_->begin_step(clock.t, clock.dt, eta);
    return move_piston(clock.t);
  }

  // Puts the paddle's particles at X(t) (plus their layer's offset) with velocity U(t), and gives the force
  // evaluation the paddle's acceleration there; returns the largest distance of one from its list
  // position [m].
  double move_piston(double t) {
    const double x = piston_->position(t), u = piston_->velocity(t);
    forces_.piston_acceleration(piston_->acceleration(t));
    const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(s_.size());
    double d2 = 0;
#pragma omp parallel for schedule(static) reduction(max : d2)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (s_.kind[i] != Kind::kPiston) continue;
      s_.x[i] = x + s_.wall_offset[i];  // the paddle's face, or one of its inner layers
      d2 = std::max(d2, s_.list_distance2(i));
      s_.vx[i] = u;
    }
    return std::sqrt(d2);
  }

  // Rebuilds the cells and the neighbour lists once a particle is `disp` from its list position and
  // that is more than half the skin.
  void keep_lists(Clock& clock, double disp) {
    if (2.0 * disp > kCellSkin * prm_.h) sort(clock);
  }

  Advection advection() const {
    if constexpr (kXsph) return {s_.ux, s_.uz};
    return {s_.vx, s_.vz};
  }

  void sort(Clock& clock, ListPositions at = ListPositions::kCurrent) {
    const SortResult r = cells_.sort(s_, grid_, at);
    times.sort += r.sort_seconds;
    times.lists += r.list_seconds;
    ++times.sorts;
    if (r.escaped >= 0) {
      NumericalEvent e{.name = "escaped",
                       .t = clock.t,
                       .step = clock.step,
                       .particle = r.escaped_id,
                       .x = r.escaped_x,
                       .z = r.escaped_z};
      e.message = fmt::format(
          "fluid particle {} escaped the domain at x = {:.6g} m, z = {:.6g} m, t = {:.6f} s (step {}): it went through "
          "a wall or the box [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m. Likely cause: a wall too thin or too soft for the "
          "particle's speed; lower numerics.cfl, raise fluid.sound_speed_coefficient, or give the wall more "
          "layers (geometry.wall layers)",
          r.escaped_id, r.escaped_x, r.escaped_z, clock.t, clock.step, grid_.x_lo, grid_.x_hi, grid_.z_lo, grid_.z_hi);
      throw NumericalFailure(std::move(e));
    }
    clock.n_lost += r.n_lost;
    clock.n_overtopped += r.n_sunk;
    clock.overtopped_volume += r.sunk_volume;
  }

  ForceResult evaluate(const Clock& clock) {
    const ForceResult r = forces_.evaluate(s_, cells_);
    times.pre_passes += r.pre_seconds;
    times.pairs += r.pair_seconds;
    if (r.leaked >= 0) {
      const std::size_t i = static_cast<std::size_t>(r.leaked);
      NumericalEvent e{
          .name = "through_wall", .t = clock.t, .step = clock.step, .particle = s_.id[i], .x = s_.x[i], .z = s_.z[i]};
      e.message = fmt::format(
          "fluid particle {} went through a wall at x = {:.6g} m, z = {:.6g} m, t = {:.6f} s (step {}). Likely cause: "
          "the wall's repulsion (or its dummy particles' pressure) too weak for the impact; lower numerics.cfl (a "
          "run goes on from its last checkpoint with the lower one set in DIR/case.toml: `wavesph resume DIR`) or "
          "raise fluid.sound_speed_coefficient (from the start)",
          s_.id[i], s_.x[i], s_.z[i], clock.t, clock.step);
      throw NumericalFailure(std::move(e));
    }
    if (!std::isfinite(r.dt) || r.dt <= 0) {
      NumericalEvent e{.name = "time_step", .t = clock.t, .step = clock.step, .value = r.dt};
      e.message = fmt::format(
          "the forces propose a time step of {} s at t = {:.6f} s (step {}): a value is not "
          "finite; the invariant monitor's last message (log.txt) says which",
          r.dt, clock.t, clock.step);
      throw NumericalFailure(std::move(e));
    }
    return r;
  }

  Particles s_;
  SphParams prm_;
  WcsphForces<Kernel, Viscosity, kXsph, kKgc> forces_;
  CellGrid grid_;
  CellIndex cells_;
  ShepardScratch shepard_buf_;
  std::optional<Piston> piston_;
  Clock pending_;  // particles removed by the constructor's sort, counted at the next step
  mutable std::vector<GaugeNeighbour> gauge_buf_;  // scratch of surface_level
  bool verlet_ = false;
};

}  // namespace wavesph
