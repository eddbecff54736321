#include "physics/invariant_monitor.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wavesph {

namespace {

constexpr std::size_t npos = Diagnostics::npos;

std::string where(const Particles& s, std::size_t i, const Clock& clock) {
  return fmt::format("particle {} at x = {:.6g} m, z = {:.6g} m, t = {:.6f} s (step {})", s.id[i], s.x[i], s.z[i],
                     clock.t, clock.step);
}

NumericalEvent event_at(std::string name, bool fatal, const Particles& s, std::size_t i, const Clock& clock,
                        double value, double limit) {
  NumericalEvent e{
      .name = std::move(name), .fatal = fatal, .t = clock.t, .step = clock.step, .value = value, .limit = limit};
  if (i != npos) {
    e.particle = s.id[i];
    e.x = s.x[i];
    e.z = s.z[i];
  }
  return e;
}

}  // namespace

InvariantMonitor::InvariantMonitor(const MonitorLimits& limits, const MonitorScale& scale, const Particles& initial)
    : limits_(limits), scale_(scale), last_(scan(initial)) {
  n_fluid0_ = static_cast<double>(last_.n_fluid);
  energy0_ = last_.e_kin + last_.e_pot - last_.mass * scale.gravity * scale.z_bed;
}

Diagnostics InvariantMonitor::scan(const Particles& s) const {
  return compute_diagnostics(s, scale_.gravity, scale_.rho0, limits_.density_band);
}

void InvariantMonitor::visit_state(StateVisitor& v) {
  v.value("monitor/n_fluid0", n_fluid0_);
  v.value("monitor/energy0", energy0_);
  v.value("monitor/density_reported", density_reported_);
  v.value("monitor/lost_reported", lost_reported_);
}

std::vector<NumericalEvent> InvariantMonitor::check(const Particles& s, const Clock& clock) {
  last_ = scan(s);
  const Diagnostics& r = last_;
  const double rho0 = scale_.rho0, c0 = scale_.c0;
  if (r.non_finite != npos) {
    const std::size_t i = r.non_finite;
    NumericalEvent e = event_at("non_finite", true, s, i, clock, std::numeric_limits<double>::quiet_NaN(), 0);
    e.message = fmt::format(
        "{} {} is not finite: x = {}, z = {}, vx = {}, vz = {}, rho = {}. Likely cause: a time step too long for "
        "the forces; lower numerics.cfl",
        s.kind[i] == Kind::kFluid ? "fluid" : "wall", where(s, i, clock), s.x[i], s.z[i], s.vx[i], s.vz[i], s.rho[i]);
    throw NumericalFailure(std::move(e));
  }
  if (r.n_fluid == 0) return {};
  const double dt_floor = limits_.dt_floor * scale_.dt_rest;
  if (clock.dt_next > 0 && clock.dt_next < dt_floor) {
    NumericalEvent e = event_at("time_step", true, s, r.fastest, clock, clock.dt_next, dt_floor);
    e.message = fmt::format(
        "the time step collapsed to {:.3g} s at t = {:.6f} s (step {}), {:.2g} of CFL·h/c0 = {:.3g} s (the floor is "
        "{:g} of it, monitor.dt_floor): the flow is no longer resolved; the fastest is fluid {}, {:.3g} m/s (c0 = "
        "{:.4g} m/s). Likely cause: a blow-up, or particles pressed together at a wall; lower numerics.cfl",
        clock.dt_next, clock.t, clock.step, clock.dt_next / scale_.dt_rest, scale_.dt_rest, limits_.dt_floor,
        where(s, r.fastest, clock), r.v_max, c0);
    throw NumericalFailure(std::move(e));
  }
  const double speed_limit = limits_.max_mach * c0;
  if (r.v_max > speed_limit) {
    NumericalEvent e = event_at("speed", true, s, r.fastest, clock, r.v_max, speed_limit);
    e.message = fmt::format(
        "fluid {} moves at {:.4g} m/s, faster than {:g} × c0 = {:.4g} m/s (monitor.max_mach): the weakly "
        "compressible model no longer holds. Likely cause: an instability, or an impact the sound speed cannot "
        "carry; lower numerics.cfl or raise fluid.sound_speed_coefficient",
        where(s, r.fastest, clock), r.v_max, limits_.max_mach, speed_limit);
    throw NumericalFailure(std::move(e));
  }
  const double available = energy0_ + scale_.paddle_power * clock.t;
  const double energy_limit = limits_.energy_factor * available;
  if (available > 0 && r.e_kin > energy_limit) {
    NumericalEvent e = event_at("kinetic_energy", true, s, r.fastest, clock, r.e_kin, energy_limit);
    e.message = fmt::format(
        "the fluid's kinetic energy is {:.4g} J/m at t = {:.6f} s (step {}), more than {:g} × the {:.4g} J/m the "
        "scene can give it (monitor.energy_factor; the potential energy above the bed at the start{}): the scheme "
        "creates energy; the fastest is fluid {}, {:.3g} m/s. Likely cause: a numerical instability; lower "
        "numerics.cfl",
        r.e_kin, clock.t, clock.step, limits_.energy_factor, available,
        scale_.paddle_power > 0 ? ", plus a bound of the paddle's work since" : "", where(s, r.fastest, clock),
        r.v_max);
    throw NumericalFailure(std::move(e));
  }
  std::vector<NumericalEvent> warnings;
  const double n_out = static_cast<double>(r.n_out_of_band);
  const double out_limit = limits_.density_fraction * static_cast<double>(r.n_fluid);
  const bool negative = r.rho_min <= 0, fatal = negative || n_out > out_limit;
  if (fatal || (n_out > 0 && n_out >= 2 * density_reported_)) {
    const bool low = rho0 - r.rho_min >= r.rho_max - rho0;
    const std::size_t i = low ? r.rho_min_at : r.rho_max_at;
    const double rho = low ? r.rho_min : r.rho_max;
    NumericalEvent e =
        event_at("density", fatal, s, i, clock, rho / rho0 - 1, low ? -limits_.density_band : limits_.density_band);
    e.message = fmt::format(
        "fluid {} has density {:.5g} kg/m³ ({:+.3g} % of ρ0 = {:g} kg/m³); {} fluid particles ({:.3g} % of the "
        "fluid) are outside ρ0 ± {:g} % (monitor.density_band){}. Likely cause: {}",
        where(s, i, clock), rho, 100 * (rho / rho0 - 1), rho0, r.n_out_of_band,
        100 * n_out / static_cast<double>(r.n_fluid), 100 * limits_.density_band,
        negative ? "; a density ≤ 0 is a negative volume: the state is not physical"
        : fatal  ? fmt::format(", more than the {:g} % a run may have (monitor.density_fraction)",
                               100 * limits_.density_fraction)
                 : std::string(),
        low ? "fluid torn apart (spray, a jet, a particle alone), harmless for a few particles; for many, lower "
              "numerics.cfl or turn on numerics.density_diffusion"
            : "compression the sound speed cannot carry (an impact); raise fluid.sound_speed_coefficient");
    if (fatal) throw NumericalFailure(std::move(e));
    density_reported_ = n_out;
    warnings.push_back(std::move(e));
  }
  const double lost = static_cast<double>(clock.n_lost);
  if (lost > limits_.lost_fraction * n_fluid0_ && lost >= 2 * lost_reported_) {
    NumericalEvent e{.name = "fluid_lost",
                     .fatal = false,
                     .t = clock.t,
                     .step = clock.step,
                     .value = lost / n_fluid0_,
                     .limit = limits_.lost_fraction};
    e.message = fmt::format(
        "{} fluid particles ({:.3g} % of the fluid) have left over the top of the box by t = {:.6f} s (step {}), "
        "more than {:g} % (monitor.lost_fraction): their mass is gone from the run. Likely cause: spray or "
        "overtopping thrown above the box; raise geometry.headroom",
        clock.n_lost, 100 * lost / n_fluid0_, clock.t, clock.step, 100 * limits_.lost_fraction);
    lost_reported_ = lost;
    warnings.push_back(std::move(e));
  }
  return warnings;
}

}  // namespace wavesph
