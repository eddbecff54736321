#include "physics/caisson_force.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wavesph {

ControlVolumeIntegrator::ControlVolumeIntegrator(const CaissonFace& face, const TaitEos& eos) : face_(face), eos_(eos) {
  const double wet = face.z_top - face.z_bottom - face.wall_gap;
  if (!(wet > 0 && face.dy > 0 && face.l_int > 0 && face.d_int > 0)) {
    throw std::invalid_argument("caisson face: needs a crest above the berm and dy, l_int, d_int > 0");
  }
  const int n = std::max(1, static_cast<int>(std::lround(wet / face.dy)));
  dy_ = wet / n;
  z_.resize(static_cast<std::size_t>(n));
  for (int e = 0; e < n; ++e) z_[static_cast<std::size_t>(e)] = face.z_bottom + face.wall_gap + (e + 0.5) * dy_;
  sum_.resize(z_.size());
  count_.resize(z_.size());
}

double ControlVolumeIntegrator::evaluate(const Particles& s, std::vector<double>& pressure) const {
  std::fill(sum_.begin(), sum_.end(), 0.0);
  std::fill(count_.begin(), count_.end(), 0);
  const double x_hi = face_.x, x_lo = face_.x - face_.l_int;
  const double half = 0.5 * face_.d_int;
  const double z0 = z_.front();
  const std::ptrdiff_t n_el = static_cast<std::ptrdiff_t>(z_.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != Kind::kFluid || s.x[i] < x_lo || s.x[i] > x_hi) continue;
    // The elements whose volume [z_e − d_int/2, z_e + d_int/2) holds z.
    const double z = s.z[i];
    const auto e_lo = std::max<std::ptrdiff_t>(0, static_cast<std::ptrdiff_t>(std::ceil((z - half - z0) / dy_)));
    const auto e_hi =
        std::min<std::ptrdiff_t>(n_el - 1, static_cast<std::ptrdiff_t>(std::floor((z + half - z0) / dy_)));
    if (e_lo > e_hi) continue;
    const double p = eos_.pressure(s.rho[i]);
    for (std::ptrdiff_t e = e_lo; e <= e_hi; ++e) {
      const double ze = z_[static_cast<std::size_t>(e)];
      if (z < ze - half || z >= ze + half) continue;  // the floor/ceil above are only a bracket
      sum_[static_cast<std::size_t>(e)] += p;
      ++count_[static_cast<std::size_t>(e)];
    }
  }
  pressure.resize(z_.size());
  double force = 0;
  for (std::size_t e = 0; e < z_.size(); ++e) {
    pressure[e] = count_[e] > 0 ? sum_[e] / count_[e] : 0.0;
    force += pressure[e] * dy_;
  }
  return force;
}

double caisson_wall_reaction(const Particles& s) {
  double f = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == Kind::kFluid) f -= s.m[i] * s.ax_caisson[i];
  }
  return f;
}

}  // namespace wavesph
