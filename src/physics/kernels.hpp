// Smoothing kernels in 2-D, support 2h, q = r/h (DESIGN.md §2).
//
//   quadratic      (Johnson, Stryk & Beissel 1996, eq. 9):  W = 3/(2πh²)·(q²/4 − q + 1),       0 ≤ q ≤ 2
//   cubic spline   (Monaghan & Lattanzio 1985, eq. 21):     W = 10/(7πh²)·(1 − 1.5q² + 0.75q³), 0 ≤ q < 1
//                                                             = 10/(7πh²)·0.25(2 − q)³,          1 ≤ q < 2
//   Wendland C2    (Wendland 1995; Dehnen & Aly 2012 eq. 5): W = 7/(4πh²)·(1 − q/2)⁴(2q + 1),   0 ≤ q ≤ 2
//
// Each kernel gives W(r) and the factor F(r) = (dW/dr)/r, so that ∇_a W_ab = F(r_ab)·r_ab.
#pragma once

#include <string_view>

namespace wavesph {

inline constexpr double kPi = 3.14159265358979323846;

class QuadraticKernel {
 public:
  static constexpr std::string_view kName = "quadratic";
  explicit QuadraticKernel(double h) : h_(h), inv_h_(1.0 / h), alpha_(3.0 / (2.0 * kPi * h * h)) {}
  double h() const { return h_; }
  double w(double r) const {
    const double q = r * inv_h_;
    return q < 2.0 ? alpha_ * (0.25 * q * q - q + 1.0) : 0.0;
  }
  // (dW/dr)/r for 0 < r; dW/dr = α/h·(q/2 − 1).
  double f(double r) const {
    const double q = r * inv_h_;
    return q < 2.0 ? alpha_ * inv_h_ * (0.5 * q - 1.0) / r : 0.0;
  }

 private:
  double h_, inv_h_, alpha_;
};

class CubicSplineKernel {
 public:
  static constexpr std::string_view kName = "cubic_spline";
  explicit CubicSplineKernel(double h) : h_(h), inv_h_(1.0 / h), alpha_(10.0 / (7.0 * kPi * h * h)) {}
  double h() const { return h_; }
  double w(double r) const {
    const double q = r * inv_h_;
    if (q < 1.0) return alpha_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return alpha_ * 0.25 * t * t * t;
    }
    return 0.0;
  }
  double f(double r) const {
    const double q = r * inv_h_;
    if (q < 1.0) return alpha_ * inv_h_ * (-3.0 * q + 2.25 * q * q) / r;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -alpha_ * inv_h_ * 0.75 * t * t / r;
    }
    return 0.0;
  }

 private:
  double h_, inv_h_, alpha_;
};

class WendlandC2Kernel {
 public:
  static constexpr std::string_view kName = "wendland_c2";
  explicit WendlandC2Kernel(double h) : h_(h), inv_h_(1.0 / h), alpha_(7.0 / (4.0 * kPi * h * h)) {}
  double h() const { return h_; }
  double w(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return alpha_ * t * t * t * t * (2.0 * q + 1.0);
  }
  // dW/dq = −5q(1 − q/2)³·α, so (dW/dr)/r = −5α/h²·(1 − q/2)³ (regular at r = 0).
  double f(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * alpha_ * inv_h_ * inv_h_ * t * t * t;
  }

 private:
  double h_, inv_h_, alpha_;
};

}  // namespace wavesph
