// The force evaluation of every solver the registry makes against its slow twin: each term of DESIGN.md §2
// written again here as a plain O(N²) sum over all particles, straight from the formulas (no cell index,
// no neighbour list, none of the solver's helpers), on a scene with fixed walls, a moving wall, a sloping
// wall and a caisson, each with another depth factor (SWIFT tests/test27cells.c).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "physics/repulsive_wall.hpp"
#include "physics/solver_registry.hpp"

namespace wavesph {
namespace {

constexpr double kDx = 0.01;       // [m]
constexpr double kH = 1.3 * kDx;   // [m]
constexpr double kDepth = 0.1;     // still-water depth [m]
constexpr double kWidth = 0.2;     // tank [m]
constexpr double kRho0 = 1000.0;   // [kg/m³]
constexpr double kG = -9.81;       // [m/s²]
constexpr double kPistonU = 0.3;   // the moving wall's velocity [m/s]
constexpr double kSlopeX0 = 0.13;  // the sloping wall runs from (kSlopeX0, 0) to (kSlopeX1, kSlopeZ1) [m]
constexpr double kSlopeX1 = 0.19, kSlopeZ1 = 0.03;

// How a wall particle's depth factor ε(z) is made (cases' `depth_factor`).
enum class DepthFactor { kStillWater, kPressure, kPressureOnly };

struct Scene {
  Particles s;
  std::vector<DepthFactor> factor;  // per particle (walls only)
};

SphParams params(std::string_view kernel, std::string_view viscosity, bool xsph, bool kgc, double delta, bool antuono) {
  SphParams p;
  p.dx = kDx;
  p.h = kH;
  p.depth = kDepth;
  p.z_swl = kDepth;
  p.g = kG;
  p.sound_coef = 16;
  p.c0 = p.sound_coef * std::sqrt(std::abs(kG) * kDepth);
  p.kernel = std::string(kernel);
  p.viscosity = std::string(viscosity);
  p.alpha = 0.05;
  p.nu0 = 1e-6;
  p.wall_nu = 1e-5;
  p.xsph = xsph;
  p.xsph_eps = 0.5;
  p.kernel_correction = kgc;
  p.kernel_correction_x_min = 0.07;  // half the tank corrected, half not
  p.density_diffusion = delta;
  p.density_diffusion_renormalised = antuono;
  return p;
}

double tait_pressure(const SphParams& p, double rho) {
  const double b = p.c0 * p.c0 * p.rho0 / 7.0;
  return b * (std::pow(rho / p.rho0, 7.0) - 1.0);
}
double tait_sound_speed(const SphParams& p, double rho) { return p.c0 * std::pow(rho / p.rho0, 3.0); }
double hydrostatic_density(const SphParams& p, double z) {
  const double b = p.c0 * p.c0 * p.rho0 / 7.0;
  return p.rho0 * std::pow(1.0 + p.rho0 * std::abs(p.g) * (p.z_swl - z) / b, 1.0 / 7.0);
}

// A line of wall particles from a to b at spacing kDx, the fluid on its left (normal = direction turned
// anticlockwise), as the geometry builder makes them.
void add_wall(Scene& sc, Kind kind, DepthFactor factor, double ax, double az, double bx, double bz, double vx) {
  const double len = std::hypot(bx - ax, bz - az);
  const int n = static_cast<int>(std::round(len / kDx));
  const double tx = (bx - ax) / len, tz = (bz - az) / len;
  for (int k = 0; k <= n; ++k) {
    const double x = ax + (bx - ax) * k / n, z = az + (bz - az) * k / n;
    const std::size_t i = sc.s.push(kind, x, z, kRho0 * kDx * kDx, kRho0);
    sc.s.nx[i] = -tz;
    sc.s.nz[i] = tx;
    sc.s.wall_db[i] = len / n;
    sc.s.vx[i] = vx;
    sc.s.wall_eps_z[i] =
        factor == DepthFactor::kPressureOnly ? kSurfaceDepthFactor : wall_depth_factor(z, kDepth, kDepth);
    sc.s.wall_eps_p[i] = factor == DepthFactor::kStillWater ? 0.0 : 1.0;
    sc.factor.resize(sc.s.size(), factor);
  }
}

// Signed distance of (x, z) above the sloping wall [m].
double above_slope(double x, double z) {
  const double len = std::hypot(kSlopeX1 - kSlopeX0, kSlopeZ1);
  return (z * (kSlopeX1 - kSlopeX0) - (x - kSlopeX0) * kSlopeZ1) / len;
}

// Fluid on a jittered lattice below the still-water level with random velocities, a density near the
// hydrostatic one and a random lagged SPS stress; the walls around it: the bed (still-water factor), the
// moving left wall (kPiston, "pressure"), the right wall (kCaisson, "pressure_only") and the sloping wall
// in the right corner (still-water factor).
Scene tank(const SphParams& p, unsigned seed) {
  Scene sc;
  add_wall(sc, Kind::kWall, DepthFactor::kStillWater, 0.0, 0.0, kWidth, 0.0, 0.0);
  add_wall(sc, Kind::kPiston, DepthFactor::kPressure, 0.0, 0.15, 0.0, kDx, kPistonU);
  add_wall(sc, Kind::kCaisson, DepthFactor::kPressureOnly, kWidth, kDx, kWidth, 0.15, 0.0);
  add_wall(sc, Kind::kWall, DepthFactor::kStillWater, kSlopeX0, 0.0, kSlopeX1, kSlopeZ1, 0.0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.25 * kDx, 0.25 * kDx), v(-0.4, 0.4), drho(-2.0, 2.0),
      tau(-20.0, 20.0);
  for (double x = 0.5 * kDx; x < kWidth; x += kDx) {
    for (double z = 0.5 * kDx; z < kDepth; z += kDx) {
      const double xj = x + jitter(rng), zj = z + jitter(rng);
      if (above_slope(xj, zj) < 0.5 * kDx) continue;
      const double rho = hydrostatic_density(p, zj) + drho(rng);
      const std::size_t i = sc.s.push(Kind::kFluid, xj, zj, rho * kDx * kDx, rho);
      sc.s.vx[i] = v(rng);
      sc.s.vz[i] = v(rng);
      sc.s.tau_xx[i] = tau(rng);
      sc.s.tau_xz[i] = tau(rng);
      sc.s.tau_zz[i] = tau(rng);
    }
  }
  sc.factor.resize(sc.s.size(), DepthFactor::kStillWater);
  return sc;
}

// W and F = (dW/dr)/r of DESIGN.md §2's kernels.
struct TwinKernel {
  std::string name;
  double h;
  double w(double r) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    if (name == "quadratic") return 3.0 / (2.0 * std::numbers::pi * h * h) * (q * q / 4.0 - q + 1.0);
    if (name == "cubic_spline") {
      const double a = 10.0 / (7.0 * std::numbers::pi * h * h);
      return q < 1.0 ? a * (1.0 - 1.5 * q * q + 0.75 * q * q * q) : a * 0.25 * std::pow(2.0 - q, 3);
    }
    return 7.0 / (4.0 * std::numbers::pi * h * h) * std::pow(1.0 - q / 2.0, 4) * (2.0 * q + 1.0);
  }
  // By a central difference of w: independent of the kernels' own derivatives.
  double f(double r) const {
    const double e = 1e-5 * h;
    return (w(r + e) - w(r - e)) / (2.0 * e) / r;
  }
};

// The rates of every fluid particle from the formulas of DESIGN.md §2, O(N²).
struct TwinRates {
  std::vector<double> ax, az, drho, ux, uz, tau_xx, tau_xz, tau_zz, ax_caisson;
  std::vector<double> scale_a, scale_rho;  // Σ of the terms' magnitudes: the scale of rounding
  double dt = std::numeric_limits<double>::infinity();
};

TwinRates twin(const Scene& sc, const SphParams& p) {
  const Particles& s = sc.s;
  const std::size_t n = s.size();
  const TwinKernel k{p.kernel, p.h};
  const double h = p.h, eta2 = 0.01 * h * h, four_h2 = 4.0 * h * h;
  const bool artificial = p.viscosity == "artificial", sps = p.viscosity == "laminar_sps";
  auto fluid = [&](std::size_t i) { return s.kind[i] == Kind::kFluid; };
  std::vector<double> pr(n, 0.0), c(n, p.c0), corr(n, 1.0), rho_dyn(n, 0.0), gx(n, 0.0), gz(n, 0.0);
  for (std::size_t a = 0; a < n; ++a) {
    if (!fluid(a)) continue;
    pr[a] = tait_pressure(p, s.rho[a]);
    c[a] = tait_sound_speed(p, s.rho[a]);
    rho_dyn[a] = s.rho[a] - hydrostatic_density(p, s.z[a]);
  }
  // Kernel correction: c_a = 2/tr A_a, A_a = −Σ_b V_b F_ab r_ab ⊗ r_ab over every neighbour (walls with
  // V = m/ρ), where the smallest eigenvalue of A_a is above 0.75 and x_a ≥ x_min.
  if (p.kernel_correction) {
    for (std::size_t a = 0; a < n; ++a) {
      if (!fluid(a) || s.x[a] < p.kernel_correction_x_min) continue;
      double axx = 0, axz = 0, azz = 0;
      for (std::size_t b = 0; b < n; ++b) {
        const double dx = s.x[a] - s.x[b], dz = s.z[a] - s.z[b], r2 = dx * dx + dz * dz;
        if (b == a || r2 >= four_h2) continue;
        const double vf = -s.m[b] / s.rho[b] * k.f(std::sqrt(r2));
        axx += vf * dx * dx;
        axz += vf * dx * dz;
        azz += vf * dz * dz;
      }
      const double lambda_min = 0.5 * (axx + azz) - std::sqrt(0.25 * (axx - azz) * (axx - azz) + axz * axz);
      if (lambda_min > 0.75) corr[a] = 2.0 / (axx + azz);
    }
  }
  // Density diffusion, "antuono" form: ⟨∇ρ'⟩_a = L_a Σ_b (ρ'_b − ρ'_a) ∇_a W_ab V_b over fluid neighbours.
  if (p.density_diffusion > 0 && p.density_diffusion_renormalised) {
    for (std::size_t a = 0; a < n; ++a) {
      if (!fluid(a)) continue;
      double mxx = 0, mxz = 0, mzz = 0, sx = 0, sz = 0;
      for (std::size_t b = 0; b < n; ++b) {
        const double dx = s.x[a] - s.x[b], dz = s.z[a] - s.z[b], r2 = dx * dx + dz * dz;
        if (b == a || !fluid(b) || r2 >= four_h2) continue;
        const double vf = s.m[b] / s.rho[b] * k.f(std::sqrt(r2));
        mxx -= vf * dx * dx;
        mxz -= vf * dx * dz;
        mzz -= vf * dz * dz;
        sx += (rho_dyn[b] - rho_dyn[a]) * vf * dx;
        sz += (rho_dyn[b] - rho_dyn[a]) * vf * dz;
      }
      const double det = mxx * mzz - mxz * mxz;
      if (det <= 1e-3) continue;
      gx[a] = (mzz * sx - mxz * sz) / det;
      gz[a] = (mxx * sz - mxz * sx) / det;
    }
  }
  const double beta = p.sound_coef / 10.0;
  const double delta_sps = std::sqrt(2.0 * kDx * kDx) / 2.0;
  TwinRates t;
  for (auto* v : {&t.ax, &t.az, &t.drho, &t.ux, &t.uz, &t.tau_xx, &t.tau_xz, &t.tau_zz, &t.ax_caisson, &t.scale_a,
                  &t.scale_rho}) {
    v->assign(n, 0.0);
  }
  double dt_f = std::numeric_limits<double>::infinity(), dt_cv = dt_f;
  for (std::size_t a = 0; a < n; ++a) {
    if (!fluid(a)) continue;
    double ax = 0, az = p.g, drho = 0, uxs = 0, uzs = 0, mu_max = 0;
    double sa = std::abs(p.g), sr = 0;
    double g_xx = 0, g_xz = 0, g_zx = 0, g_zz = 0;  // ∂v_x/∂x, ∂v_x/∂z, ∂v_z/∂x, ∂v_z/∂z
    for (std::size_t b = 0; b < n; ++b) {
      const double dx = s.x[a] - s.x[b], dz = s.z[a] - s.z[b], r2 = dx * dx + dz * dz;
      const double dvx = s.vx[a] - s.vx[b], dvz = s.vz[a] - s.vz[b];
      if (!fluid(b)) {
        // Repulsive wall particle b (Monaghan & Kos 1999 as DESIGN.md §2 gives it).
        const double nx = s.nx[b], nz = s.nz[b];
        const double psi = dx * nx + dz * nz, xi = dx * nz - dz * nx;  // t = (n_z, −n_x)
        const double q = psi / (2.0 * h);
        if (psi <= 0.0) continue;
        if (q < 1.0 && std::abs(xi) < s.wall_db[b]) {
          const double big_r = 0.01 * c[a] * c[a] / (beta * beta * h) * (1.0 - q) / std::sqrt(q);
          const double big_p = 0.5 * (1.0 + std::cos(std::numbers::pi * std::abs(xi) / s.wall_db[b]));
          const double depth = kDepth - s.z[b];
          double eps_z = depth < 0 ? 0.02 : depth / kDepth > 0.98 ? 1.0 : 0.02 + depth / kDepth;
          const double eps_p = std::min(1.0, 0.02 + pr[a] / (p.rho0 * std::abs(p.g) * kDepth));
          if (sc.factor[b] == DepthFactor::kPressure) eps_z = std::max(eps_z, eps_p);
          if (sc.factor[b] == DepthFactor::kPressureOnly) eps_z = std::max(0.02, eps_p);
          const double vk2 = s.vx[b] * s.vx[b] + s.vz[b] * s.vz[b];
          const double u_perp = dvx * nx + dvz * nz;
          const double eps_u = u_perp < 0 ? std::min(1.0, 40.0 * std::abs(u_perp) / p.c0) : 0.0;
          const double f = big_r * big_p * (eps_z + vk2 / (2.0 * std::abs(p.g) * kDepth) + eps_u);
          ax += f * nx;
          az += f * nz;
          sa += std::abs(f);
          if (s.kind[b] == Kind::kCaisson) t.ax_caisson[a] += f * nx;
        }
        if (r2 < four_h2) {  // the wall viscosity, laminar in form, on the fluid side of the wall
          const double fw = k.f(std::sqrt(r2));
          const double lam = s.m[b] * 4.0 * p.wall_nu * fw * r2 / ((s.rho[a] + s.rho[b]) * (r2 + eta2));
          ax += lam * dvx;
          az += lam * dvz;
          sa += std::abs(lam) * std::hypot(dvx, dvz);
        }
        continue;
      }
      if (b == a || r2 >= four_h2) continue;
      const double r = std::sqrt(r2), f = k.f(r), w = k.w(r);
      const double m_b = s.m[b], rho_a = s.rho[a], rho_b = s.rho[b];
      const double fc = f * 0.5 * (corr[a] + corr[b]);  // the (corrected) gradient ∇̃W = fc·r_ab
      const double vdotr = dvx * dx + dvz * dz;
      // Continuity (corrected gradient), with the density diffusion.
      drho += m_b * fc * vdotr;
      sr += std::abs(m_b * fc) * std::hypot(dvx, dvz) * r;
      if (p.density_diffusion > 0) {
        double psi = 2.0 * (rho_dyn[b] - rho_dyn[a]);
        if (p.density_diffusion_renormalised) psi += (gx[a] + gx[b]) * dx + (gz[a] + gz[b]) * dz;
        const double d = p.density_diffusion * h * p.c0 * psi * (-f * r2) / (r2 + eta2) * m_b / rho_b;
        drho += d;
        sr += std::abs(d);
      }
      // Pressure (corrected gradient).
      const double pc = pr[a] / (rho_a * rho_a) + pr[b] / (rho_b * rho_b);
      ax -= m_b * pc * fc * dx;
      az -= m_b * pc * fc * dz;
      sa += std::abs(m_b * pc * fc) * r;
      const double mu = h * vdotr / (r2 + eta2);
      mu_max = std::max(mu_max, std::abs(mu));
      if (artificial) {
        const double pi = vdotr < 0 ? -p.alpha * 0.5 * (c[a] + c[b]) * mu / (0.5 * (rho_a + rho_b)) : 0.0;
        ax -= m_b * pi * f * dx;
        az -= m_b * pi * f * dz;
        sa += std::abs(m_b * pi * f) * r;
      } else {
        const double lam = m_b * 4.0 * p.nu0 * (f * r2) / ((rho_a + rho_b) * (r2 + eta2));
        ax += lam * dvx;
        az += lam * dvz;
        sa += std::abs(lam) * std::hypot(dvx, dvz);
      }
      if (sps) {
        // σ = −P·I + τ: Σ_b m_b (τ_a/ρ_a² + τ_b/ρ_b²)·∇_a W_ab, the lagged stress.
        const double txx = s.tau_xx[a] / (rho_a * rho_a) + s.tau_xx[b] / (rho_b * rho_b);
        const double txz = s.tau_xz[a] / (rho_a * rho_a) + s.tau_xz[b] / (rho_b * rho_b);
        const double tzz = s.tau_zz[a] / (rho_a * rho_a) + s.tau_zz[b] / (rho_b * rho_b);
        ax += m_b * (txx * f * dx + txz * f * dz);
        az += m_b * (txz * f * dx + tzz * f * dz);
        sa += m_b * std::abs(f) * r * (std::abs(txx) + 2 * std::abs(txz) + std::abs(tzz));
        // Σ_b V_b (v_b − v_a) ⊗ ∇_a W_ab.
        const double vol = m_b / rho_b;
        g_xx += vol * -dvx * f * dx;
        g_xz += vol * -dvx * f * dz;
        g_zx += vol * -dvz * f * dx;
        g_zz += vol * -dvz * f * dz;
      }
      uxs += m_b * -dvx * w / (0.5 * (rho_a + rho_b));
      uzs += m_b * -dvz * w / (0.5 * (rho_a + rho_b));
    }
    t.ax[a] = ax;
    t.az[a] = az;
    t.drho[a] = drho;
    t.scale_a[a] = sa;
    t.scale_rho[a] = sr;
    t.ux[a] = s.vx[a] + (p.xsph ? p.xsph_eps * uxs : 0.0);
    t.uz[a] = s.vz[a] + (p.xsph ? p.xsph_eps * uzs : 0.0);
    if (sps) {
      // τ/ρ = ν_t(2S − (2/3)tr S·I) − (2/3) C_I Δ² |S|² I, ν_t = (C_s Δ)²|S|, |S| = √(2 S:S).
      const double sxx = g_xx, szz = g_zz, sxz = 0.5 * (g_xz + g_zx);
      const double s_abs = std::sqrt(2.0 * (sxx * sxx + 2.0 * sxz * sxz + szz * szz));
      const double nu_t = std::pow(p.sps_cs * delta_sps, 2) * s_abs;
      const double iso = 2.0 / 3.0 * p.sps_ci * delta_sps * delta_sps * s_abs * s_abs;
      t.tau_xx[a] = s.rho[a] * (nu_t * (2.0 * sxx - 2.0 / 3.0 * (sxx + szz)) - iso);
      t.tau_xz[a] = s.rho[a] * nu_t * 2.0 * sxz;
      t.tau_zz[a] = s.rho[a] * (nu_t * (2.0 * szz - 2.0 / 3.0 * (sxx + szz)) - iso);
    }
    dt_f = std::min(dt_f, std::sqrt(h / std::hypot(ax, az)));
    dt_cv = std::min(dt_cv, h / (p.c0 + mu_max));
  }
  t.dt = p.cfl * std::min(dt_f, dt_cv);
  return t;
}

// The solver's evaluation of one scheme against the twin, term by term.
void expect_rates_match_twin(std::string_view kernel, std::string_view viscosity, bool xsph, bool kgc, double delta,
                             bool antuono) {
  const SphParams p = params(kernel, viscosity, xsph, kgc, delta, antuono);
  Scene sc = tank(p, 3);
  const CellGrid grid = wcsph_grid(-0.05, -0.05, kWidth + 0.05, 0.25, p.h);
  // The solver sorts its particles; the twin takes them in the solver's order (the sort keeps each
  // particle's id, which indexes the depth factors).
  std::vector<DepthFactor> by_id = sc.factor;
  std::unique_ptr<Stepper> solver = make_wcsph_solver(sc.s, p, grid);
  Scene sorted{solver->particles(), {}};
  for (std::uint32_t id : sorted.s.id) sorted.factor.push_back(by_id[id]);
  const TwinRates want = twin(sorted, p);
  const double dt = solver->evaluate_rates();
  const Particles& s = solver->particles();
  // Rounding: the two sums add the same terms in other orders and other groupings (1e-16 of the largest
  // term, a few hundred terms); F is a central difference here (truncation O(e²/h²) = 1e-12).
  constexpr double kRel = 1e-9;
  std::size_t n_fluid = 0, n_caisson = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != Kind::kFluid) continue;
    ++n_fluid;
    const std::string at = fmt::format("particle {} at ({:.4f}, {:.4f})", s.id[i], s.x[i], s.z[i]);
    ASSERT_NEAR(s.ax[i], want.ax[i], kRel * want.scale_a[i]) << at;
    ASSERT_NEAR(s.az[i], want.az[i], kRel * want.scale_a[i]) << at;
    ASSERT_NEAR(s.drho[i], want.drho[i], kRel * want.scale_rho[i] + 1e-12) << at;
    ASSERT_NEAR(s.ax_caisson[i], want.ax_caisson[i], kRel * want.scale_a[i]) << at;
    if (want.ax_caisson[i] != 0.0) ++n_caisson;
    if (xsph) {
      ASSERT_NEAR(s.ux[i], want.ux[i], kRel * (std::abs(want.ux[i]) + 1.0)) << at;
      ASSERT_NEAR(s.uz[i], want.uz[i], kRel * (std::abs(want.uz[i]) + 1.0)) << at;
    }
    if (viscosity == "laminar_sps") {
      // The stress of this evaluation is where the next one reads it.
      const double scale = std::abs(want.tau_xx[i]) + std::abs(want.tau_xz[i]) + std::abs(want.tau_zz[i]) + 1e-9;
      ASSERT_NEAR(s.tau_xx[i], want.tau_xx[i], 1e-6 * scale) << at;
      ASSERT_NEAR(s.tau_xz[i], want.tau_xz[i], 1e-6 * scale) << at;
      ASSERT_NEAR(s.tau_zz[i], want.tau_zz[i], 1e-6 * scale) << at;
    }
  }
  EXPECT_GT(n_fluid, 150u);
  EXPECT_GT(n_caisson, 5u);  // the caisson's share was exercised
  EXPECT_NEAR(dt, want.dt, 1e-9 * want.dt);
}

TEST(WcsphForces, EveryRegistrySolverMatchesTheSlowTwin) {
  for (std::string_view kernel : kKernelNames) {
    for (std::string_view visc : kViscosityNames) {
      for (bool xsph : {false, true}) {
        for (bool kgc : {false, true}) {
          for (int diffusion : {0, 1, 2}) {  // off, "fourtakas", "antuono"
            SCOPED_TRACE(fmt::format("{} / {} / xsph {} / kgc {} / diffusion {}", kernel, visc, xsph, kgc, diffusion));
            expect_rates_match_twin(kernel, visc, xsph, kgc, diffusion ? 0.1 : 0.0, diffusion == 2);
            if (::testing::Test::HasFatalFailure()) return;
          }
        }
      }
    }
  }
}

// A fluid particle behind a wall, inside one wall particle's footprint (more than half a spacing behind,
// less than 2h), stops the run; one just behind the wall's line (less than half a spacing) does not.
TEST(WcsphForces, AParticleBehindAWallIsReported) {
  const SphParams p = params("quadratic", "laminar_sps", false, false, 0.0, false);
  for (double behind : {0.4, 0.6}) {
    Scene sc = tank(p, 4);
    const std::size_t i = sc.s.push(Kind::kFluid, 0.052, -behind * kDx, kRho0 * kDx * kDx, kRho0);
    sc.factor.resize(sc.s.size());
    const std::uint32_t id = sc.s.id[i];
    std::unique_ptr<Stepper> solver = make_wcsph_solver(sc.s, p, wcsph_grid(-0.05, -0.05, 0.25, 0.25, p.h));
    if (behind < 0.5) {
      EXPECT_NO_THROW(solver->evaluate_rates());
    } else {
      try {
        solver->evaluate_rates();
        ADD_FAILURE() << "a particle " << behind << " spacings behind the bed was not reported";
      } catch (const NumericalFailure& e) {
        EXPECT_NE(std::string(e.what()).find(fmt::format("fluid particle {} went through a wall", id)),
                  std::string::npos)
            << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace wavesph
