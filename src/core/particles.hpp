// Particle store: a structure of arrays with a single field list.
//
// Every field is declared once in `visit_fields`; resize, permute (the Morton sort), snapshots and
// checkpoints are all driven by that list, so adding a field is one line and no sort can forget one
// (the pattern of Cabana's permute-all; STYLE.md "Particle store").
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace wavesph {

// kPiston: wall particles of the wavemaker, moved by it (DESIGN.md §3); kCaisson: wall particles of the
// breakwater's caisson, whose reaction is the second estimate of the wave force (DESIGN.md §3). Every
// non-fluid kind is a wall.
enum class Kind : std::uint8_t { kFluid = 0, kWall = 1, kPiston = 2, kCaisson = 3 };

// Flags carried by each field in the list.
enum FieldFlag : unsigned {
  kState = 1u,    // part of the simulation state: moved by the sort, saved in checkpoints
  kOutput = 2u,   // written to particle snapshots
  kScratch = 4u,  // recomputed by every force evaluation, never saved; a sort moves them too, since the
                  // outputs after a step read them and the step may end with a sort
};

struct Particles {
  // Identity.
  std::vector<std::uint32_t> id;  // stable particle id [-]
  std::vector<Kind> kind;         // [-]
  // State.
  std::vector<double> x, z;    // position [m]
  std::vector<double> vx, vz;  // velocity [m/s]
  std::vector<double> rho;     // density [kg/m^3] (fluid only)
  std::vector<double> m;       // mass [kg]
  // Position at the last build of the neighbour lists, which holds until a particle has moved half the
  // cell skin from it (core/cell_index.hpp); NaN before the first build [m].
  std::vector<double> x_list, z_list;
  // Integrator history, the state at time level n: at the start of the step (predictor-corrector) or at
  // the previous step (Verlet: only vx_n, vz_n, rho_n are used). Not the reference density ρ0.
  std::vector<double> x_n, z_n;    // [m]
  std::vector<double> vx_n, vz_n;  // [m/s]
  std::vector<double> rho_n;       // [kg/m^3]
  // Sub-particle-scale stress of the last force evaluation (lagged one stage, DESIGN.md §2).
  std::vector<double> tau_xx, tau_xz, tau_zz;  // [Pa]
  // Wall geometry (wall particles only).
  std::vector<double> nx, nz;      // unit normal pointing into the fluid [-]
  std::vector<double> wall_db;     // wall particle spacing Δb [m]
  std::vector<double> wall_eps_z;  // depth factor ε(z) of the repulsive force [-]
  std::vector<double> wall_eps_p;  // 1: ε follows the fluid particle's pressure where that is larger, else 0 [-]
  // The index of the wall's type in physics/wall_set.hpp's `Walls` (0: repulsive, the default; a wall of
  // type 0 acts through its normal distance, so the neighbour lists hold it at any distance in the 3×3
  // cells, the others within one cell side like the fluid).
  std::vector<std::uint8_t> wall_type;
  std::vector<double> wall_offset;  // x offset of a paddle particle from the paddle's face (its inner layers) [m]
  // How far behind a dummy wall particle (along its normal) a fluid particle has gone through the wall: half
  // a spacing beyond the wall's last row [m] (dummy walls only; physics/dummy_wall.hpp).
  std::vector<double> wall_leak_depth;
  // Derived quantities and rates, recomputed in every force evaluation.
  std::vector<double> p;  // pressure [Pa]
  std::vector<double> c;  // sound speed [m/s]
  // Per-particle factors of the pair sums, so that a pair divides once (fluid only; 0 for walls).
  std::vector<double> p_rho2;                              // P/ρ² [m^5/(kg s^2)]
  std::vector<double> inv_rho2;                            // 1/ρ² [m^6/kg^2]
  std::vector<double> vol;                                 // m/ρ, the volume in 2-D [m^2]
  std::vector<double> ax, az;                              // acceleration [m/s^2]
  std::vector<double> drho;                                // density rate [kg/m^3/s]
  std::vector<double> ux, uz;                              // advection velocity dr/dt (XSPH-corrected when on) [m/s]
  std::vector<double> tau_new_xx, tau_new_xz, tau_new_zz;  // SPS stress being computed [Pa]
  std::vector<double> ax_caisson;  // x-acceleration from the caisson's wall particles (scenes with one) [m/s^2]

  std::size_t size() const { return id.size(); }
  // The bytes the store holds per particle: every field of the list and the permute buffers [B].
  static std::size_t bytes_per_particle();

  // The single field list. `visit(name, vector, flags)`.
  template <class Visit>
  void for_each_field(Visit&& visit) {
    visit_fields(*this, visit);
  }
  template <class Visit>
  void for_each_field(Visit&& visit) const {
    visit_fields(*this, visit);
  }

  void resize(std::size_t n);
  // Reorders every field: new[i] = old[perm[i]].
  void permute(std::span<const std::uint32_t> perm);
  // Appends one particle with every field zero but the ones given.
  std::size_t push(Kind k, double x_, double z_, double mass, double density);
  // Squared distance of particle i from its list position (NaN if it was never listed) [m^2].
  double list_distance2(std::size_t i) const {
    const double dx = x[i] - x_list[i], dz = z[i] - z_list[i];
    return dx * dx + dz * dz;
  }

 private:
  template <class Self, class Visit>
  static void visit_fields(Self& s, Visit& v) {
    v("id", s.id, kState | kOutput);
    v("kind", s.kind, kState | kOutput);
    v("x", s.x, kState | kOutput);
    v("z", s.z, kState | kOutput);
    v("vx", s.vx, kState | kOutput);
    v("vz", s.vz, kState | kOutput);
    v("rho", s.rho, kState | kOutput);
    v("m", s.m, kState | kOutput);
    v("x_list", s.x_list, kState);
    v("z_list", s.z_list, kState);
    v("x_n", s.x_n, kState);
    v("z_n", s.z_n, kState);
    v("vx_n", s.vx_n, kState);
    v("vz_n", s.vz_n, kState);
    v("rho_n", s.rho_n, kState);
    v("tau_xx", s.tau_xx, kState);
    v("tau_xz", s.tau_xz, kState);
    v("tau_zz", s.tau_zz, kState);
    v("nx", s.nx, kState);
    v("nz", s.nz, kState);
    v("wall_db", s.wall_db, kState);
    v("wall_eps_z", s.wall_eps_z, kState);
    v("wall_eps_p", s.wall_eps_p, kState);
    v("wall_type", s.wall_type, kState | kOutput);
    v("wall_offset", s.wall_offset, kState);
    v("wall_leak_depth", s.wall_leak_depth, kState);
    v("p", s.p, kScratch | kOutput);
    v("c", s.c, kScratch);
    v("p_rho2", s.p_rho2, kScratch);
    v("inv_rho2", s.inv_rho2, kScratch);
    v("vol", s.vol, kScratch);
    v("ax", s.ax, kScratch);
    v("az", s.az, kScratch);
    v("drho", s.drho, kScratch);
    v("ux", s.ux, kScratch);
    v("uz", s.uz, kScratch);
    v("tau_new_xx", s.tau_new_xx, kScratch);
    v("tau_new_xz", s.tau_new_xz, kScratch);
    v("tau_new_zz", s.tau_new_zz, kScratch);
    v("ax_caisson", s.ax_caisson, kScratch);
  }

  // Reusable buffers for permute (one per element type).
  std::vector<double> buf_d_;
  std::vector<std::uint32_t> buf_u32_;
  std::vector<Kind> buf_kind_;
  std::vector<std::uint8_t> buf_u8_;
};

}  // namespace wavesph
