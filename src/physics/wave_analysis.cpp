#include "physics/wave_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wavesph {

std::vector<Wave> zero_upcrossing_waves(std::span<const double> t, std::span<const double> eta, double t_from,
                                        double t_to) {
  if (t.size() != eta.size()) throw std::invalid_argument("zero_upcrossing_waves: t and eta differ in length");
  std::vector<std::size_t> idx;
  double mean = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= t_from && t[i] <= t_to && std::isfinite(eta[i])) {
      idx.push_back(i);
      mean += eta[i];
    }
  }
  std::vector<Wave> waves;
  if (idx.size() < 3) return waves;
  mean /= static_cast<double>(idx.size());
  double t_up = -1;  // last up-crossing
  double hi = -1e300, lo = 1e300;
  for (std::size_t k = 1; k < idx.size(); ++k) {
    const std::size_t i0 = idx[k - 1], i1 = idx[k];
    const double a = eta[i0] - mean, b = eta[i1] - mean;
    if (a < 0 && b >= 0) {
      const double tc = t[i0] + (t[i1] - t[i0]) * (-a) / (b - a);
      if (t_up >= 0) waves.push_back({t_up, tc, hi - lo, hi, lo});
      t_up = tc;
      hi = -1e300;
      lo = 1e300;
    }
    hi = std::max(hi, b);
    lo = std::min(lo, b);
  }
  return waves;
}

Harmonic fit_harmonic(std::span<const double> t, std::span<const double> eta, double omega, double t_from,
                      double t_to) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!(t[i] >= t_from && t[i] <= t_to && std::isfinite(eta[i]))) continue;
    const Eigen::Vector3d row(1.0, std::cos(omega * t[i]), std::sin(omega * t[i]));
    ata += row * row.transpose();
    atb += row * eta[i];
    sum += eta[i];
    sum2 += eta[i] * eta[i];
    ++n;
  }
  const Eigen::Vector3d x = ata.ldlt().solve(atb);
  Harmonic h;
  h.samples = n;
  if (n > 0) {
    const double mean = sum / static_cast<double>(n);
    h.variance = std::max(0.0, sum2 / static_cast<double>(n) - mean * mean);
  }
  h.mean = x[0];
  h.amplitude = std::hypot(x[1], x[2]);
  h.phase = std::atan2(x[2], x[1]);
  return h;
}

std::optional<IncidentReflected> separate_incident_reflected(std::span<const double> x,
                                                             std::span<const std::complex<double>> z, double k) {
  if (x.size() != z.size()) throw std::invalid_argument("separate_incident_reflected: x and z differ in length");
  if (!(k > 0)) throw std::invalid_argument("separate_incident_reflected: k must be > 0");
  using C = std::complex<double>;
  const double n = static_cast<double>(x.size());
  C p = 0, q = 0, s = 0;
  for (std::size_t g = 0; g < x.size(); ++g) {
    const C e = std::polar(1.0, k * x[g]);
    p += z[g] * e;
    q += z[g] / e;
    s += e * e;
  }
  const double det = n * n - std::norm(s);
  const double min_ratio = std::pow(std::sin(0.1 * std::numbers::pi), 2);
  if (x.size() < 2 || !(det > min_ratio * n * n)) return std::nullopt;
  const C a_i = (n * p - s * q) / det;
  const C a_r = (n * q - std::conj(s) * p) / det;
  IncidentReflected r;
  r.incident = 2.0 * std::abs(a_i);
  r.reflected = 2.0 * std::abs(a_r);
  r.coefficient = std::abs(a_r) / std::abs(a_i);
  return r;
}

}  // namespace wavesph
