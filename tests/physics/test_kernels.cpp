// Kernel properties, typed over the three kernels (SPlisHSPlasH Tests/Kernel/KernelTests.cpp).
#include "physics/kernels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace wavesph {
namespace {

template <class K>
class KernelTest : public ::testing::Test {};
using Kernels = ::testing::Types<QuadraticKernel, CubicSplineKernel, WendlandC2Kernel>;
TYPED_TEST_SUITE(KernelTest, Kernels);

constexpr double kDx = 0.01;
// h = c_h·√(dx² + dz²) with the default c_h = 0.92 (DESIGN.md §2).
const double kH = 0.92 * std::sqrt(2.0) * kDx;

// Σ_b W_ab V_b over a square lattice of spacing dx = h/h_over_dx around a point at offset (ox, oz)·dx
// from a lattice node; the largest deviation from 1 over a few offsets.
template <class K>
double lattice_error(double h_over_dx) {
  const double dx = kH / h_over_dx;
  const K k(kH);
  const int n = static_cast<int>(std::ceil(2 * h_over_dx)) + 2;
  double worst = 0;
  for (auto [ox, oz] : {std::pair{0.0, 0.0}, {0.3, 0.1}, {0.5, 0.5}, {0.5, 0.0}}) {
    double s = 0;
    for (int i = -n; i <= n; ++i) {
      for (int j = -n; j <= n; ++j) s += k.w(std::hypot((i - ox) * dx, (j - oz) * dx)) * dx * dx;
    }
    worst = std::max(worst, std::abs(s - 1.0));
  }
  return worst;
}

TYPED_TEST(KernelTest, PartitionOfUnityOnALattice) {
  // Σ W V = 1 within 1e-3 on a regular lattice is reached at h/dx = 10 by all three
  // kernels; it converges as h/dx grows. At the solver's h/dx = 1.30 the measured deviations are 5.0e-2
  // (quadratic: its slope at q = 0 makes a cusp that lattice sums resolve slowly), 1.1e-3 (cubic spline)
  // and 1.0e-2 (Wendland C2), printed here; only the convergence is asserted.
  const double e13 = lattice_error<TypeParam>(1.3), e3 = lattice_error<TypeParam>(3.0);
  const double e10 = lattice_error<TypeParam>(10.0);
  std::printf("%s: |sum W V - 1| = %.2e (h/dx 1.3), %.2e (3), %.2e (10)\n", std::string(TypeParam::kName).c_str(), e13,
              e3, e10);
  EXPECT_LT(e10, 1e-3);
  EXPECT_LT(e3, e13);
}

TYPED_TEST(KernelTest, IntegralIsOneAndGradientSumsToZero) {
  const TypeParam k(kH);
  // Radial quadrature of ∫ W 2πr dr (exact normalisation, independent of any lattice).
  double integral = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * 2.0 * kH / n;
    integral += k.w(r) * 2.0 * kPi * r * (2.0 * kH / n);
  }
  EXPECT_NEAR(integral, 1.0, 1e-9);
  // Σ ∇W V = 0 on the lattice around a lattice node (symmetry), to rounding.
  double gx = 0, gz = 0;
  for (int i = -10; i <= 10; ++i) {
    for (int j = -10; j <= 10; ++j) {
      if (i == 0 && j == 0) continue;
      const double rx = -i * kDx, rz = -j * kDx;  // r_ab = r_a − r_b with a at the origin
      const double f = k.f(std::hypot(rx, rz));
      gx += f * rx * kDx * kDx;
      gz += f * rz * kDx * kDx;
    }
  }
  EXPECT_NEAR(gx, 0.0, 1e-12);
  EXPECT_NEAR(gz, 0.0, 1e-12);
}

TYPED_TEST(KernelTest, CompactSupportAndPositive) {
  const TypeParam k(kH);
  // At q = 2 the kernel and its slope vanish (to rounding of r/h); beyond, exactly.
  EXPECT_LE(k.w(2.0 * kH), 1e-12 * k.w(0.0));
  EXPECT_LE(std::abs(k.f(2.0 * kH)) * kH * kH, 1e-6 * k.w(0.0));
  EXPECT_EQ(k.w(2.0001 * kH), 0.0);
  EXPECT_EQ(k.w(2.5 * kH), 0.0);
  EXPECT_EQ(k.f(2.0001 * kH), 0.0);
  EXPECT_EQ(k.f(3.0 * kH), 0.0);
  for (double q = 0.0; q < 2.0; q += 0.01) {
    EXPECT_GT(k.w(q * kH), 0.0) << q;
    if (q > 0) {
      EXPECT_LT(k.f(q * kH), 0.0) << q;  // W decreases outwards
    }
  }
  // W goes to zero continuously at the edge of the support.
  EXPECT_LT(k.w((2.0 - 1e-6) * kH), 1e-12 * k.w(0.0) + 1e-6 * k.w(0.0));
}

TYPED_TEST(KernelTest, GradientFactorIsTheDerivative) {
  const TypeParam k(kH);
  for (double q = 0.05; q < 1.99; q += 0.037) {
    const double r = q * kH, e = 1e-7 * kH;
    const double dwdr = (k.w(r + e) - k.w(r - e)) / (2 * e);
    EXPECT_NEAR(k.f(r) * r, dwdr, 1e-6 * std::abs(k.w(0.0) / kH)) << "q = " << q;
  }
}

}  // namespace
}  // namespace wavesph
