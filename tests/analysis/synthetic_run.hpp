// Synthetic run directories whose answers are known, for the tests of `wavesph analyze` (its analysis and its
// reports): a resolved flume case, a caisson force with an impact (F1) and a fall-back (F2) in every wave of
// known, varying heights, a pressure profile that integrates to it, gauges in a partially standing wave of
// known incident and reflected heights, and a cumulative overtopping with a known volume per wave; with a
// resumed run's repeated rows and a half-written last line.
#pragma once

#include <string>

namespace wavesph::testing {

inline constexpr double kT = 1.3, kDt = 0.01, kEnd = 30.0;
inline constexpr double kBase = 150;              // force between the waves [N/m]
inline constexpr double kZ0 = 0.181, kDy = 0.02;  // the berm and the element height [m]
inline constexpr int kElements = 19;

// The impact of wave k (0.30 s into its period) and its fall-back (0.75 s).
double f1_amplitude(int k);
double f2_amplitude(int k);
double overtopping_of(int k);  // [m²/m]
// The caisson force at t [N/m], the impacts and fall-backs scaled by `scale`.
double force(double t, double scale);

// The gauges see η = a_I cos(ωt − kx) + a_R cos(ωt + kx + θ): at x, a wave of height
// 2|a_I e^{−ikx} + a_R e^{i(kx+θ)}|.
inline constexpr double kIncident = 0.05, kReflected = 0.02, kTheta = 0.4;  // [m], [m], [rad]
double gauge_eta(double t, double x, double k);
double gauge_height(double x, double k);

double element_z(int j);
// The dynamic part of the pressure is shaped like a hat around z = 0.3 m and integrates to F − kBase.
double shape(int j);
double shape_sum();

// A fresh directory `name` with an empty series/ under WAVESPH_TEST_OUTPUT/analyze.
std::string test_dir(const std::string& name);
// A run directory of the flume case (coarse: its scene builds in no time) at depth `depth` and target
// height `height`, with force amplitudes scaled by `scale`.
std::string synthetic_run(const std::string& name, double depth = 0.326, double height = 0.10, double scale = 1,
                          const std::string& case_file = "flume.toml");
// The whole file.
std::string slurp(const std::string& path);

}  // namespace wavesph::testing
