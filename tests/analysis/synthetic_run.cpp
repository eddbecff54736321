#include "synthetic_run.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "io/case_file.hpp"
#include "io/csv_series.hpp"
#include "physics/linear_waves.hpp"

namespace fs = std::filesystem;

namespace wavesph::testing {

namespace {

double gaussian(double t, double t0, double w) { return std::exp(-((t - t0) / w) * ((t - t0) / w)); }

}  // namespace

double f1_amplitude(int k) { return 800 + 100 * (k % 3); }
double f2_amplitude(int k) { return 400 + 50 * (k % 2); }
double overtopping_of(int k) { return 1e-4 * (1 + k % 2); }

double force(double t, double scale) {
  double f = kBase;
  for (int k = 0; k * kT < kEnd + kT; ++k) {
    f += scale *
         (f1_amplitude(k) * gaussian(t, k * kT + 0.30, 0.05) + f2_amplitude(k) * gaussian(t, k * kT + 0.75, 0.12));
  }
  return f;
}

double gauge_eta(double t, double x, double k) {
  const double w = 2 * std::numbers::pi / kT;
  return kIncident * std::cos(w * t - k * x) + kReflected * std::cos(w * t + k * x + kTheta);
}
double gauge_height(double x, double k) {
  return 2 * std::abs(kIncident * std::polar(1.0, -k * x) + kReflected * std::polar(1.0, k * x + kTheta));
}

double element_z(int j) { return kZ0 + (j + 0.5) * kDy; }
double shape(int j) { return std::max(0.05, 1 - std::abs(element_z(j) - 0.3) / 0.2); }
double shape_sum() {
  double s = 0;
  for (int j = 0; j < kElements; ++j) s += shape(j) * kDy;
  return s;
}

std::string test_dir(const std::string& name) {
  const fs::path d = fs::path(WAVESPH_TEST_OUTPUT) / "analyze" / name;
  fs::remove_all(d);
  fs::create_directories(d / "series");
  return d.string();
}

std::string synthetic_run(const std::string& name, double depth, double height, double scale,
                          const std::string& case_file) {
  const std::string dir = test_dir(name);
  const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/" + case_file,
                           {"resolution.dx=0.05", fmt::format("geometry.fluid[0].level={}", depth),
                            fmt::format("wavemaker.height={}", height), fmt::format("case.name={}", name)});
  std::ofstream(dir + "/case.toml") << resolved_toml(c);
  const double rho_g = 1000 * 9.81, k = linear_wave(height, kT, depth, 9.81).k;
  {
    CsvSeries f(dir + "/series/caisson_force.csv", {"t", "force_cv", "force_wall"});
    std::vector<std::string> cols{"t"};
    for (int j = 0; j < kElements; ++j) cols.push_back(fmt::format("p@{:.5f}", element_z(j)));
    CsvSeries p(dir + "/series/caisson_pressure.csv", cols);
    std::vector<std::string> gauge_cols{"t"};
    for (const GaugeSpec& gauge : c.gauges) gauge_cols.push_back(gauge.name);
    CsvSeries g(dir + "/series/gauges.csv", gauge_cols);
    CsvSeries d(dir + "/series/diagnostics.csv", {"t", "step", "overtopping"});
    const auto row = [&](double t) {
      const double fc = force(t, scale);
      f.row({t, fc, 0.9 * fc});
      std::vector<double> pr{t};
      for (int j = 0; j < kElements; ++j) {
        pr.push_back(rho_g * std::max(0.0, depth - element_z(j)) + (fc - kBase) * shape(j) / shape_sum());
      }
      p.row(pr);
      std::vector<double> eta{t};
      for (const GaugeSpec& gauge : c.gauges) eta.push_back(gauge_eta(t, gauge.x, k));
      g.row(eta);
      double v = 0;  // each wave's volume goes over the crest around 0.8 s into its period
      for (int k = 0; k * kT < kEnd + kT; ++k) {
        v += overtopping_of(k) * 0.5 * (1 + std::tanh((t - k * kT - 0.8) / 0.03));
      }
      d.row({t, t / 1e-4, v});
    };
    for (int i = 0; i * kDt <= 20.5 + 1e-9; ++i) row(i * kDt);
    for (int i = 2000; i * kDt <= kEnd + 1e-9; ++i) row(i * kDt);  // resumed from t = 20 s: 0.5 s written again
  }
  std::ofstream(dir + "/series/caisson_force.csv", std::ios::app) << "30.01,1";  // being written
  return dir;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace wavesph::testing
