// First-order (Airy) wave theory and piston wavemaker theory, DESIGN.md §3.
//   dispersion    ω² = g k tanh(k d)                                   (Dean & Dalrymple 1991, eq. 3.23)
//   celerity      C = ω/k,  group velocity C_g = n C,  n = ½(1 + 2kd/sinh 2kd)   (ibid., eq. 4.42)
//   piston        H/S = 2(cosh 2kd − 1)/(sinh 2kd + 2kd)               (Biesel 1951; ibid., eq. 6.21)
#pragma once

namespace wavesph {

// Wave number k [1/m] of a wave of angular frequency omega [rad/s] in depth d [m] under gravity g: the
// root of ω² = g k tanh(k d), by Newton's method from Fenton & McKee's (1990) explicit approximation,
// to machine precision (|Δk| ≤ 4 ulp) for any kd.
double wave_number(double omega, double depth, double g);

// Biesel's transfer function H/S of a piston wavemaker at relative depth kd [-].
double piston_height_to_stroke(double kd);

struct LinearWave {
  double height = 0;          // H [m]
  double period = 0;          // T [s]
  double depth = 0;           // d [m]
  double omega = 0;           // ω = 2π/T [rad/s]
  double k = 0;               // wave number [1/m]
  double length = 0;          // L = 2π/k [m]
  double celerity = 0;        // C = ω/k [m/s]
  double group_velocity = 0;  // C_g [m/s]
  double kd = 0;              // relative depth [-]
  double stroke = 0;          // piston stroke S (full excursion) for the height H [m]
};

LinearWave linear_wave(double height, double period, double depth, double g);

}  // namespace wavesph
