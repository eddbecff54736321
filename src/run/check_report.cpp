#include "run/check_report.hpp"

#include <cmath>
#include <cstddef>

#include <fmt/format.h>

#include "io/formulas_report.hpp"
#include "io/geometry.hpp"
#include "physics/caisson_force.hpp"
#include "physics/eos.hpp"
#include "physics/kernel_correction.hpp"
#include "run/progress.hpp"

namespace wavesph {

std::string check_report(const Case& c, int threads) {
  std::string s;
  const Scene sc = build_scene(c);
  const SphParams& p = sc.sph;
  const double dt_cv = p.rest_step();
  const double steps = c.t_end / dt_cv;
  const int evals = p.integrator == Integrator::kVerlet ? 1 : 2;
  s += fmt::format("case            {} ({})\n", c.name, c.file);
  if (!c.description.empty()) s += fmt::format("                {}\n", c.description);
  s += fmt::format("particles       {} fluid + {} wall = {}\n", sc.n_fluid, sc.n_wall, sc.n_fluid + sc.n_wall);
  if (sc.n_near_wall)
    s += fmt::format("                ({} lattice points left empty within dx/2 of a wall)\n", sc.n_near_wall);
  if (sc.lattice_shift > 0) {
    s += fmt::format(
        "                (dummy walls' horizontal and vertical segments moved onto the fluid's lattice, "
        "by up to {:.3g} mm)\n",
        1e3 * sc.lattice_shift);
  }
  s += fmt::format("dx, h           {:g} m, {:.5g} m (h/dx = {:.4g})\n", p.dx, p.h, p.h / p.dx);
  s += fmt::format("depth d         {:.5g} m (still-water level z = {:.5g} m)\n", p.depth, p.z_swl);
  s += fmt::format("c0              {:.5g} m/s (c_s = {:g}), B = {:.5g} Pa\n", p.c0, p.sound_coef,
                   p.c0 * p.c0 * p.rho0 / 7.0);
  s += fmt::format("scheme          {} kernel, {} viscosity, {} integrator, CFL {:g}{}{}\n", p.kernel, p.viscosity,
                   name(p.integrator), p.cfl, p.xsph ? ", XSPH" : "",
                   !p.kernel_correction ? ""
                   : std::isfinite(p.kernel_correction_x_min)
                       ? fmt::format(", kernel gradient correction for x ≥ {:g} m", p.kernel_correction_x_min)
                       : ", kernel gradient correction");
  s += fmt::format("Shepard filter  {}\n",
                   p.shepard.period > 0 ? fmt::format("every {} steps", p.shepard.period) : "off");
  s += fmt::format("diffusion       {}\n", p.density_diffusion > 0
                                               ? fmt::format("density (δ-SPH), δ = {:g}, form {}", p.density_diffusion,
                                                             p.density_diffusion_renormalised ? "antuono" : "fourtakas")
                                               : "off");
  s += fmt::format("droplets        {}\n",
                   p.droplet_relaxation ? "relaxed to ρ0 (numerics.droplet_relaxation)" : "as they are");
  s += fmt::format("expected dt     {:.4g} s (CFL·h/c0; the run adapts it)\n", dt_cv);
  s += fmt::format("time.end        {:g} s → about {:.0f} steps, {:.3g} particle-steps ({} force evaluations each)\n",
                   c.t_end, steps, steps * (sc.n_fluid + sc.n_wall), evals);
  // A rough guide, not a promise: the rate per thread measured on this project's 2-core machine once the
  // particles have left the initial lattice (notes/performance.md, the wavesph_throughput --warmup table:
  // the dam break 1.85·10⁶ on one thread, 3.46·10⁶ on two); the run prints its own rate and ETA.
  constexpr double kRatePerThread = 1.6e6;  // [particle-steps/s per thread]
  // The kernel gradient correction's own pass costs about 1.5 times the time per step (the same
  // measurement: the dam break 3.5·10⁶ without, 2.2·10⁶ with it), in proportion to the fluid it covers.
  std::size_t n_corrected = 0;
  for (std::size_t i = 0; p.kernel_correction && i < sc.particles.size(); ++i) {
    n_corrected += KernelCorrection::corrects(sc.particles, i, p.kernel_correction_x_min);
  }
  const double rate = kRatePerThread / (1.0 + 0.5 * static_cast<double>(n_corrected) / sc.particles.size());
  const std::string measured = "as measured on a 2-core machine, notes/performance.md";
  s += fmt::format(
      "wall time       about {} on {} threads, a rough guide at {:.2g} particle-steps/s per thread ({}); "
      "the run prints its own rate\n",
      Progress::format_duration(steps * (sc.n_fluid + sc.n_wall) / (rate * threads)), threads, rate,
      n_corrected ? fmt::format("{:.2g} {}, less the kernel correction's pass", kRatePerThread, measured) : measured);
  s += fmt::format("domain          [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m, {} x {} cells of {:.4g} m\n", sc.grid.x_lo,
                   sc.grid.x_hi, sc.grid.z_lo, sc.grid.z_hi, sc.grid.nx, sc.grid.nz, sc.grid.cell);
  if (sc.caisson) {
    const CaissonFace& f = *sc.caisson;
    const ControlVolumeIntegrator cv(f, TaitEos(p.rho0, p.c0));
    s += fmt::format(
        "caisson face    x = {:g} m from the berm z = {:g} m to the crest z = {:g} m; lee (overtopping) from "
        "x = {:g} m\n",
        f.x, f.z_bottom, f.z_top, sc.grid.x_sink);
    s += fmt::format("force           {} elements of {:.4g} m, control volumes {:.4g} m deep x {:.4g} m high\n",
                     cv.element_z().size(), cv.element_height(), f.l_int, f.d_int);
  }
  if (sc.piston) {
    const PistonParams& pp = *sc.piston;
    s += fmt::format("{}", formulas_text(pp, sc.section, {.berm_width = sc.berm_width, .rho = p.rho0}));
    if (pp.height_factor != 1.0) s += fmt::format("calibration    {}\n", height_factor_text(pp));
    s += fmt::format("ramp            {:g} s; absorption {}\n", pp.ramp,
                     pp.absorption ? fmt::format("on, η measured {:.4g} m in front of the paddle, drift time {:g} s",
                                                 pp.gauge_offset, pp.drift_time)
                                   : std::string("off"));
    s += fmt::format("resolution      {:.3g} particles per wave height, {:.3g} per wavelength, {:.3g} per depth\n",
                     pp.wave.height / p.dx, pp.wave.length / p.dx, pp.wave.depth / p.dx);
  }
  for (const GaugeSpec& g : c.gauges) {
    s += fmt::format("gauge           {} at x = {:g} m{}\n", g.name, g.x,
                     sc.piston
                         ? fmt::format(" ({:.3f} L from the paddle)", (g.x - sc.piston->x0) / sc.piston->wave.length)
                         : std::string());
  }
  for (const PressureProbeSpec& q : c.pressure_probes) {
    s += fmt::format("pressure probe  {} at (x, z) = ({:g}, {:g}) m\n", q.name, q.x, q.z);
  }
  return s;
}

}  // namespace wavesph
