// What the terms of the force evaluation read and write for one fluid particle a and one neighbour b
// (wcsph_forces.hpp assembles them; viscosity.hpp and repulsive_wall.hpp add their own). Notation of
// DESIGN.md §2: r_ab = r_a − r_b, v_ab = v_a − v_b, ∇_a W_ab = F_ab r_ab.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/pair_loop.hpp"
#include "core/particles.hpp"

namespace wavesph {

// Fluid particle a, read once before its pairs.
struct FluidSelf {
  std::size_t i;
  double x, z;    // [m]
  double vx, vz;  // [m/s]
  double rho;     // [kg/m³]
  double c;       // sound speed [m/s]
  double p;       // pressure [Pa]
  double p_rho2;  // P/ρ² [m^5/(kg s^2)]
  double m;       // mass [kg]
  double vol;     // m/ρ [m²]

  static FluidSelf of(const Particles& s, std::size_t i) {
    return {i, s.x[i], s.z[i], s.vx[i], s.vz[i], s.rho[i], s.c[i], s.p[i], s.p_rho2[i], s.m[i], s.vol[i]};
  }
};

// A fluid pair (a, b) within 2h, set up once for all its terms.
struct FluidPair {
  std::uint32_t j;  // b
  double dx, dz;    // r_ab [m]
  double r2;        // |r_ab|² [m²]
  double r;         // |r_ab| [m]
  double f;         // F_ab = (dW/dr)/r [1/m^4]
  double dvx, dvz;  // v_ab [m/s]
  double vdotr;     // v_ab·r_ab [m²/s]
  double m_j;       // m_b [kg]
  double rho_j;     // ρ_b [kg/m³]
  double inv_rr;    // 1/((ρ_a + ρ_b)(|r_ab|² + η²)): the pair's one division [m³/kg/m²]

  // The pair (a, q.j) set up from the store: b's velocity, mass and density as they are there (a dummy wall
  // particle's are its own velocity and its extrapolated density). eta2 = η² [m²].
  template <class Kernel>
  static FluidPair of(const FluidSelf& a, const Pair& q, const Particles& s, const Kernel& kernel, double eta2) {
    const std::uint32_t j = q.j;
    FluidPair p;
    p.j = j;
    p.dx = q.dx;
    p.dz = q.dz;
    p.r2 = q.r2;
    p.dvx = a.vx - s.vx[j];
    p.dvz = a.vz - s.vz[j];
    p.r = std::sqrt(q.r2);
    p.f = kernel.f(p.r);  // ∇_a W_ab = f·r_ab
    p.m_j = s.m[j];
    p.rho_j = s.rho[j];
    p.vdotr = p.dvx * q.dx + p.dvz * q.dz;
    p.inv_rr = 1.0 / ((a.rho + p.rho_j) * (q.r2 + eta2));  // the pair's one division
    return p;
  }
  // |μ_ab| = |h v_ab·r_ab/(|r_ab|² + η²)|, for the time step [m/s].
  double mu(double h, double rho_a) const { return std::abs(h * vdotr * (rho_a + rho_j) * inv_rr); }
};

// Fluid particle a seen from wall particle j of a pair q (r_aj = q.dx, q.dz) in the wall's frame: the distance
// ψ along the wall's normal n (into the fluid) and ξ along t = (n_z, −n_x), and the wall's spacing Δb.
struct WallFrame {
  double nx, nz;  // n [-]
  double psi;     // ψ = r_aj·n [m]
  double xi;      // ξ = r_aj·t [m]
  double db;      // Δb [m]

  static WallFrame of(const Pair& q, const Particles& s) {
    const double nx = s.nx[q.j], nz = s.nz[q.j];
    return {nx, nz, q.dx * nx + q.dz * nz, q.dx * nz - q.dz * nx, s.wall_db[q.j]};
  }
  // a is behind the wall, inside the footprint of the wall particle (more than half a spacing behind it,
  // less than two_h, within half a spacing along it): it has leaked through.
  bool behind(double two_h) const { return psi < -0.5 * db && psi > -two_h && std::abs(xi) < 0.5 * db; }
  // a is more than `depth` behind the wall particle, by less than a spacing more, within half a spacing along
  // it (the layers of a dummy wall: depth reaches half a spacing beyond the last row).
  bool behind_by(double depth) const { return psi < -depth && psi > -depth - db && std::abs(xi) < 0.5 * db; }
  // a has crossed the wall particle's row: behind it by less than `spacing`, within its footprint |ξ| < Δb
  // (the dummy walls' guard).
  bool crossed(double spacing) const { return psi < 0.0 && psi > -spacing && std::abs(xi) < db; }
};

// Particle a's sums over its pairs.
struct PairSums {
  double ax = 0, az = 0;    // acceleration [m/s²]
  double drho = 0;          // density rate [kg/m³/s]
  double mu_max = 0;        // max |h v_ab·r_ab/(|r_ab|² + η²)| over a's pairs taken from a [m/s], for the time step
  double uxs = 0, uzs = 0;  // XSPH sums Σ_b m_b v_ba W_ab/ρ̄_ab [m/s]
  double ax_caisson = 0;    // the part of ax that the caisson's wall particles exert [m/s²]
  bool leak = false;        // a is behind a wall
  bool fluid = false;       // a has a fluid neighbour within 2h (in the struct's padding: no larger)

  // A wall particle's acceleration (fx, fz) of a; of_caisson: the wall particle is the caisson's and its
  // share is recorded (ax_caisson).
  void add_wall(double fx, double fz, bool of_caisson) {
    ax += fx;
    az += fz;
    if (of_caisson) ax_caisson += fx;
  }

  // Adds the sums of another part of a's pairs.
  void add(const PairSums& o) {
    ax += o.ax;
    az += o.az;
    drho += o.drho;
    mu_max = mu_max > o.mu_max ? mu_max : o.mu_max;
    uxs += o.uxs;
    uzs += o.uzs;
    ax_caisson += o.ax_caisson;
    leak = leak || o.leak;
    fluid = fluid || o.fluid;
  }
};
static_assert(sizeof(PairSums) == 8 * sizeof(double), "the two flags fit in the padding after the seven sums");

// Both particles of a fluid pair (a, b) as the targets of its terms, when the pair is taken once: a's sums
// (kept while a's neighbours are walked) and b's (in the evaluation's store), each with the model's own
// sums of the viscosity. A term computes what the two share once and adds it to both, weighted by the
// other particle's mass or volume: a term odd in r_ab (a force) enters b's sums with the opposite sign.
// The accelerations of the terms are summed first, into g, so that each particle's receives one sum a pair.
template <class ViscositySums>
struct PairTargets {
  PairSums& a;
  ViscositySums& va;
  PairSums& b;
  ViscositySums& vb;
  // The pair's acceleration of a per unit mass of b, g (odd in the pair: b's per unit mass of a is −g),
  // summed over the terms and added to a (m_b·g) and to b (−m_a·g) once [m/s² per unit of mass].
  double gx = 0, gz = 0;
};

}  // namespace wavesph
