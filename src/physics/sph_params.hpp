// Parameters of the weakly compressible SPH scheme, derived once from the case (DESIGN.md §2).
#pragma once

#include <limits>
#include <string>
#include <string_view>

namespace wavesph {

// The time integrators (core/integrators.hpp), as the case file names them (numerics.integrator), in
// the enum's order.
enum class Integrator { kPredictorCorrector, kVerlet };
inline constexpr std::string_view kIntegratorNames[] = {"predictor_corrector", "verlet"};
constexpr std::string_view name(Integrator i) { return kIntegratorNames[static_cast<int>(i)]; }

struct ShepardParams {
  int period = 30;  // steps between filter passes; 0 = off
  double x_min = -std::numeric_limits<double>::infinity(), x_max = std::numeric_limits<double>::infinity();
  double z_min = -std::numeric_limits<double>::infinity(), z_max = std::numeric_limits<double>::infinity();
  bool contains(double x, double z) const { return x >= x_min && x <= x_max && z >= z_min && z <= z_max; }
  // Whether (x, z) is within `reach` of the region (a particle with a neighbour inside it).
  bool near(double x, double z, double reach) const {
    return x >= x_min - reach && x <= x_max + reach && z >= z_min - reach && z <= z_max + reach;
  }
};

struct SphParams {
  // Resolution.
  double dx = 0;  // particle spacing (dx = dz) [m]
  double h = 0;   // smoothing length [m]
  // Fluid.
  double rho0 = 1000;      // reference density [kg/m^3]
  double c0 = 0;           // reference sound speed [m/s]
  double sound_coef = 16;  // c_s in c0 = c_s √(g d) [-]
  double g = -9.81;        // gravity along z [m/s^2]
  double depth = 0;        // still-water depth d (d_max) [m]
  double z_swl = 0;        // still-water level [m]
  // Viscosity.
  std::string kernel = "quadratic";
  std::string viscosity = "laminar_sps";
  double alpha = 0.01;     // artificial viscosity α [-]
  double nu0 = 1e-6;       // laminar kinematic viscosity [m^2/s]
  double sps_cs = 0.12;    // [-]
  double sps_ci = 0.0066;  // [-]
  // Walls.
  double wall_nu = 1e-5;  // wall viscosity ν_wall [m^2/s]; 0 = off
  // Time integration.
  Integrator integrator = Integrator::kPredictorCorrector;
  double cfl = 0.2;       // [-]
  int verlet_reset = 50;  // Verlet: a forward step every this many steps
  // Options.
  bool xsph = false;
  double xsph_eps = 0.5;           // [-]
  bool kernel_correction = false;  // kernel gradient correction of the pressure term (kernel_correction.hpp)
  double kernel_correction_x_min = -std::numeric_limits<double>::infinity();  // corrected only for x ≥ this [m]
  ShepardParams shepard;
  double density_diffusion = 0;                 // δ of the density diffusion term (density_diffusion.hpp) [-]; 0 = off
  bool density_diffusion_renormalised = false;  // its "antuono" form (renormalised gradients)
  // A fluid particle on which its neighbours exert nothing (a droplet in the air) relaxes its density to ρ0
  // at the rate c0/(2h), and one with no fluid neighbour (a drop running down a wall) its tension
  // (wcsph_forces.hpp).
  bool droplet_relaxation = false;

  double eta2() const { return 0.01 * h * h; }
  // The sound-speed step limit with the fluid at rest, CFL·h/c0 [s].
  double rest_step() const { return cfl * h / c0; }
};

}  // namespace wavesph
