// Tait equation of state (Batchelor 1967; Monaghan 1994, eq. 4.4), DESIGN.md §2:
//   P = B[(ρ/ρ0)^γ − 1],  B = c0²ρ0/γ,  γ = 7,  c(ρ) = c0·(ρ/ρ0)^((γ−1)/2),
// and its inverse ρ(P) = ρ0·(1 + P/B)^(1/γ) for the hydrostatic initial state.
#pragma once

#include <cmath>

namespace wavesph {

class TaitEos {
 public:
  static constexpr double kGamma = 7.0;
  TaitEos(double rho0, double c0) : rho0_(rho0), c0_(c0), b_(c0 * c0 * rho0 / kGamma) {}
  double rho0() const { return rho0_; }
  double c0() const { return c0_; }
  double b() const { return b_; }
  double pressure(double rho) const {
    const double r = rho / rho0_;
    const double r2 = r * r;
    return b_ * (r2 * r2 * r2 * r - 1.0);
  }
  double sound_speed(double rho) const {
    const double r = rho / rho0_;
    return c0_ * r * r * r;  // (ρ/ρ0)^3 = (ρ/ρ0)^((γ−1)/2)
  }
  double density(double p) const { return rho0_ * std::pow(1.0 + p / b_, 1.0 / kGamma); }

 private:
  double rho0_, c0_, b_;
};

}  // namespace wavesph
