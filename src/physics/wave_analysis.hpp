// Analysis of free-surface time series: zero-up-crossing waves, the phase of the wave frequency, and the
// separation of incident and reflected regular waves.
#pragma once

#include <complex>
#include <optional>
#include <span>
#include <vector>

namespace wavesph {

struct Wave {
  double t_start = 0, t_end = 0;  // the up-crossings that bound it [s]
  double height = 0;              // crest − trough [m]
  double crest = 0, trough = 0;   // relative to the mean level of the window [m]
};

// The waves between consecutive zero up-crossings of η − mean(η) within [t_from, t_to] (the crossing
// instants interpolated linearly; the mean is over the samples of the window). Only whole waves.
std::vector<Wave> zero_upcrossing_waves(std::span<const double> t, std::span<const double> eta, double t_from,
                                        double t_to);

// Least-squares fit of η ≈ c + a cos ωt + b sin ωt over the finite samples of [t_from, t_to]: amplitude
// √(a² + b²) and phase φ with η ≈ c + A cos(ωt − φ); and the variance of those samples, of which the
// harmonic carries A²/2.
struct Harmonic {
  double amplitude = 0, phase = 0, mean = 0;
  double variance = 0;  // [m²]
  std::size_t samples = 0;
  // Z = A e^{−iφ}, so that η ≈ c + Re[Z e^{iωt}] (the input of separate_incident_reflected).
  std::complex<double> complex_amplitude() const { return std::polar(amplitude, -phase); }
};
Harmonic fit_harmonic(std::span<const double> t, std::span<const double> eta, double omega, double t_from, double t_to);

// Incident and reflected regular waves from the first harmonic at several gauges on a level bed: with the
// complex amplitude Z_g = A_g e^{−iφ_g} at x_g (η_g ≈ Re[Z_g e^{iωt}], fit_harmonic), the model
//   Z(x) = a_I e^{−ikx} + a_R e^{+ikx}        (a_I travels towards +x, a_R towards −x)
// fitted by least squares over the gauges (Mansard & Funke 1980, Proc. 17th ICCE, 154–172; with two gauges
// it is the exact two-gauge solution of Goda & Suzuki 1976, Proc. 15th ICCE, 828–845). The normal
// equations are [n S; S* n][a_I; a_R] = [Σ Z e^{ikx}; Σ Z e^{−ikx}] with S = Σ e^{2ikx}. They are singular
// when every spacing is a multiple of half a wavelength. Goda & Suzuki keep the spacing Δx within
// 0.05 L < Δx < 0.45 L; modulo L/2 that is sin²(kΔx) > sin²(0.1π), and for two gauges
// (n² − |S|²)/n² = sin²(kΔx), so the fit is refused (nullopt) when (n² − |S|²)/n² ≤ sin²(0.1π) (for more
// gauges a measure of the conditioning, not Mansard & Funke's own spacing rule). The incident wave travels
// towards +x: k > 0.
struct IncidentReflected {
  double incident = 0, reflected = 0;  // wave heights 2|a_I|, 2|a_R| [m]
  double coefficient = 0;              // K_r = |a_R|/|a_I| [-]
};
std::optional<IncidentReflected> separate_incident_reflected(std::span<const double> x,
                                                             std::span<const std::complex<double>> z, double k);

}  // namespace wavesph
