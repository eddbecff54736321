// The steady nonlinear wave of height H, period T and depth d, by Fourier approximation of the stream
// function (Rienecker & Fenton 1981, J. Fluid Mech. 104, 119–137; Fenton 1988, Computers & Geosciences
// 14(3), 357–368, "The numerical solution of steady water wave problems"). In the frame that travels with
// the wave at its celerity c, x from a crest, z up from the bed,
//   ψ(x, z) = −U z + Σ_{j=1..N} B_j sinh(jkz)/cosh(jkd) cos(jkx)
// satisfies Laplace's equation and the bed condition exactly; at the N + 1 points x_m = mπ/(Nk) from the
// crest (m = 0) to the trough (m = N) the surface η_m is a streamline, ψ(x_m, η_m) = −Q, and keeps
// Bernoulli's constant, ½(u² + w²) + gη_m = R (u = ∂ψ/∂z, w = −∂ψ/∂x). Closing the system: the mean of η over
// a wavelength is d, η_0 − η_N = H, kcT = 2π, and no mean mass flux (cd = Q: a closed flume, whose piston
// returns to its mean position) or no Eulerian mean current (c = U). The 2N + 6 unknowns (k, η_0..N,
// B_1..N, U, c, Q, R) are found by Newton's method from linear theory, the height raised in steps.
//
// What it is for here: the separation of incident and reflected waves at the gauges (wave_analysis.hpp)
// measures the first harmonic, 2|a_I|, and a correct steep wave of crest-to-trough height H has a first
// harmonic smaller than H (0.93 H for case 8's wave, 0.85 H for case 4's). The first-harmonic share of the
// steady wave of height H is what a first-harmonic measure of a correct wave finds, and the steady wave
// whose first harmonic is 2|a_I| gives the incident wave's crest-to-trough height.
#pragma once

#include <optional>
#include <vector>

namespace wavesph {

enum class MeanCurrent { kNoMassFlux, kNoEulerianCurrent };

struct SteadyWave {
  double height = 0, period = 0, depth = 0;  // H, T, d [m, s, m]
  double k = 0, length = 0, celerity = 0;    // wave number [1/m], L = 2π/k [m], c [m/s]
  double crest = 0, trough = 0;              // η − d at the crest and the trough [m] (trough < 0)
  std::vector<double> harmonics;             // E_1..E_N of η = d + Σ E_j cos(jkx) [m]
  std::vector<double> b;                     // B_1..B_N of ψ [m²/s]
  double u = 0, q = 0, r = 0;                // U [m/s], Q [m²/s], R [m²/s²] of the wave's frame
  // 2E_1/H: the first harmonic's height over the crest-to-trough height [-].
  double first_harmonic_share() const { return 2.0 * harmonics.at(0) / height; }
};

inline constexpr int kSteadyWaveOrder = 24;  // Fourier terms N: case 8's 2E_1/H is the same to 1e-6 from N = 12

// The steady wave, or none where Newton's method does not converge to a surface that falls from crest to
// trough (a height at or beyond the breaking limit for this period and depth), or order < 2.
std::optional<SteadyWave> steady_wave(double height, double period, double depth, double g,
                                      int order = kSteadyWaveOrder, MeanCurrent current = MeanCurrent::kNoMassFlux);

// The crest-to-trough height of the steady wave whose first harmonic's height 2E_1 is `first_harmonic`
// [m] (by the secant method on H), or none where no steady wave has it.
std::optional<double> steady_wave_height_with_first_harmonic(double first_harmonic, double period, double depth,
                                                             double g);

// The Bernoulli and streamline residuals of w's surface between the collocation points, x = (m + ½)π/(Nk)
// (the accuracy of the truncated series where it was not imposed), the largest over the half wavelength,
// each relative to its scale (gd for Bernoulli, cd for the stream function) [-]. For the tests.
double steady_wave_residual_between_points(const SteadyWave& w, double g);

}  // namespace wavesph
