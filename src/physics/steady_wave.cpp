#include "physics/steady_wave.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "physics/linear_waves.hpp"

namespace wavesph {
namespace {

constexpr double kPi = std::numbers::pi;

// The unknowns in one vector: k, η_0..η_N, B_1..B_N, U, c, Q, R.
struct Layout {
  int n;
  int size() const { return 2 * n + 6; }
  int eta(int m) const { return 1 + m; }
  int b(int j) const { return n + 1 + j; }  // j = 1..N
  int u() const { return 2 * n + 2; }
  int c() const { return 2 * n + 3; }
  int q() const { return 2 * n + 4; }
  int r() const { return 2 * n + 5; }
};

// sinh(jkz)/cosh(jkd) and cosh(jkz)/cosh(jkd) without overflow (z and d are both O(1/k) or more).
struct Modes {
  double sh, ch;
  Modes(double jk, double z, double d) {
    const double ez = std::exp(jk * (z - d)), em = std::exp(-jk * (z + d)), den = 1.0 + std::exp(-2.0 * jk * d);
    sh = (ez - em) / den;
    ch = (ez + em) / den;
  }
};

using Vec = std::vector<double>;

// ψ + Q and the Bernoulli residual ½(u² + w²) + gη − R at (x, η) for the unknowns x.
struct SurfaceResidual {
  double stream, bernoulli;
};
SurfaceResidual surface_residual(const Layout& l, const Vec& x, double xs, double eta, double d, double g) {
  const double k = x[0];
  double psi = -x[l.u()] * eta, u = -x[l.u()], w = 0;
  for (int j = 1; j <= l.n; ++j) {
    const double jk = j * k, bj = x[l.b(j)];
    const Modes m(jk, eta, d);
    const double cj = std::cos(jk * xs), sj = std::sin(jk * xs);
    psi += bj * m.sh * cj;
    u += bj * jk * m.ch * cj;
    w += bj * jk * m.sh * sj;
  }
  return {psi + x[l.q()], 0.5 * (u * u + w * w) + g * eta - x[l.r()]};
}

double max_abs(const Vec& v) {
  double m = 0;
  for (const double e : v) m = std::max(m, std::abs(e));
  return m;
}
double sum_squares(const Vec& v) {
  double s = 0;
  for (const double e : v) s += e * e;
  return s;
}

// Solves a x = b by Gaussian elimination with partial pivoting (a: n × n, row-major; both overwritten).
// Not Eigen's PartialPivLU or QR: with dynamic sizes under -march=native (AVX-512) GCC 12 reports its
// vectorised kernels as -Wmaybe-uninitialized, an error in this build; n is 2N + 6 = 54 here.
Vec solve(std::vector<double>& a, Vec b) {
  const std::size_t n = b.size();
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < n; ++r) {
      if (std::abs(a[r * n + c]) > std::abs(a[p * n + c])) p = r;
    }
    if (p != c) {
      for (std::size_t k = 0; k < n; ++k) std::swap(a[c * n + k], a[p * n + k]);
      std::swap(b[c], b[p]);
    }
    for (std::size_t r = c + 1; r < n; ++r) {
      const double f = a[r * n + c] / a[c * n + c];
      for (std::size_t k = c; k < n; ++k) a[r * n + k] -= f * a[c * n + k];
      b[r] -= f * b[c];
    }
  }
  for (std::size_t c = n; c-- > 0;) {
    for (std::size_t k = c + 1; k < n; ++k) b[c] -= a[c * n + k] * b[k];
    b[c] /= a[c * n + c];
  }
  return b;
}

struct Problem {
  Layout l;
  double period, depth, g;
  MeanCurrent current;
  double c0;  // linear theory's celerity: the equations' scales are c0·d (ψ), g·d (Bernoulli), d, 2π, c0 [m/s]

  Vec residual(const Vec& x, double height) const {
    const int n = l.n;
    Vec res(static_cast<std::size_t>(l.size()));
    const double k = x[0];
    double mean = 0;
    for (int m = 0; m <= n; ++m) {
      const double eta = x[l.eta(m)];
      const SurfaceResidual s = surface_residual(l, x, m * kPi / (n * k), eta, depth, g);
      res[m] = s.stream / (c0 * depth);
      res[n + 1 + m] = s.bernoulli / (g * depth);
      mean += (m == 0 || m == n ? 0.5 : 1.0) * eta;
    }
    res[2 * n + 2] = (mean / n - depth) / depth;
    res[2 * n + 3] = (x[l.eta(0)] - x[l.eta(n)] - height) / depth;
    res[2 * n + 4] = (k * x[l.c()] * period - 2.0 * kPi) / (2.0 * kPi);
    res[2 * n + 5] =
        current == MeanCurrent::kNoMassFlux ? (x[l.c()] * depth - x[l.q()]) / (c0 * depth) : (x[l.c()] - x[l.u()]) / c0;
    return res;
  }

  // Newton's method, the Jacobian by central differences scaled to each unknown, the step halved while the
  // residual grows; converged when every equation holds to 1e-12 of its scale.
  bool newton(Vec& x, double height, const Vec& scale) const {
    constexpr double kTolerance = 1e-12;
    Vec r = residual(x, height);
    const std::size_t size = x.size();
    std::vector<double> jac(size * size);
    for (int it = 0; it < 50; ++it) {
      if (max_abs(r) < kTolerance) return true;
      for (std::size_t i = 0; i < size; ++i) {
        const double e = 1e-7 * scale[i];
        Vec xp = x, xm = x;
        xp[i] += e;
        xm[i] -= e;
        const Vec rp = residual(xp, height), rm = residual(xm, height);
        for (std::size_t row = 0; row < size; ++row) jac[row * size + i] = (rp[row] - rm[row]) / (2.0 * e);
      }
      for (double& e : r) e = -e;
      Vec step = solve(jac, r);
      const double before = sum_squares(r);
      Vec trial(size), r_trial;
      for (int halving = 0;; ++halving) {  // the step halved while the residual grows
        for (std::size_t i = 0; i < size; ++i) trial[i] = x[i] + step[i];
        r_trial = residual(trial, height);
        if (sum_squares(r_trial) < before || halving == 30) break;
        for (double& e : step) e *= 0.5;
      }
      x = trial;
      r = r_trial;
    }
    return max_abs(r) < kTolerance;
  }
};

}  // namespace

std::optional<SteadyWave> steady_wave(double height, double period, double depth, double g, int order,
                                      MeanCurrent current) {
  if (!(height > 0 && period > 0 && depth > 0 && order >= 2)) return std::nullopt;
  const int n = order;
  const double omega = 2.0 * kPi / period;
  const double k0 = wave_number(omega, depth, g), c0 = omega / k0;
  const Problem p{{order}, period, depth, g, current, c0};
  const Layout& l = p.l;
  // The height in steps, finer for steeper waves (Newton's basin shrinks towards the breaking limit):
  // the steepness against Miche's limit H/L = 0.142 tanh kd.
  const double steepness = height * k0 / (2.0 * kPi) / (0.142 * std::tanh(k0 * depth));
  const int steps = std::max(4, static_cast<int>(std::ceil(40.0 * steepness * steepness)));
  const auto size = static_cast<std::size_t>(l.size());
  Vec scale(size, depth);  // the surface
  scale[0] = k0;
  for (int j = 1; j <= n; ++j) scale[l.b(j)] = c0 * depth;
  scale[l.u()] = scale[l.c()] = c0;
  scale[l.q()] = c0 * depth;
  scale[l.r()] = c0 * c0;
  // Still water (H = 0), then linear theory at the first step's height; each later step starts from the
  // last two solutions extrapolated in H.
  Vec previous(size, 0.0);
  previous[0] = k0;
  for (int m = 0; m <= n; ++m) previous[l.eta(m)] = depth;
  previous[l.u()] = previous[l.c()] = c0;
  previous[l.q()] = c0 * depth;
  previous[l.r()] = 0.5 * c0 * c0 + g * depth;
  const double h0 = height / steps;
  Vec x = previous;
  for (int m = 0; m <= n; ++m) x[l.eta(m)] = depth + 0.5 * h0 * std::cos(m * kPi / n);
  x[l.b(1)] = 0.5 * h0 * c0 / std::tanh(k0 * depth);
  for (int s = 1; s <= steps; ++s) {
    Vec guess = x;
    if (s > 1) {
      for (std::size_t i = 0; i < size; ++i) guess[i] = 2.0 * x[i] - previous[i];
    }
    if (!p.newton(guess, height * s / steps, scale)) return std::nullopt;
    previous = x;
    x = guess;
  }
  // A wave: the surface above the bed and falling from crest to trough (Newton's method can also land on
  // spurious solutions near the breaking limit).
  for (int m = 0; m <= n; ++m) {
    if (!(x[l.eta(m)] > 0) || (m > 0 && !(x[l.eta(m)] <= x[l.eta(m - 1)]))) return std::nullopt;
  }
  SteadyWave w;
  w.height = height;
  w.period = period;
  w.depth = depth;
  w.k = x[0];
  w.length = 2.0 * kPi / w.k;
  w.celerity = x[l.c()];
  w.crest = x[l.eta(0)] - depth;
  w.trough = x[l.eta(n)] - depth;
  w.u = x[l.u()];
  w.q = x[l.q()];
  w.r = x[l.r()];
  // The cosine series of the sampled surface (the trapezoidal rule, exact for the N + 1 points).
  for (int j = 1; j <= n; ++j) {
    double e = 0;
    for (int m = 0; m <= n; ++m) e += (m == 0 || m == n ? 0.5 : 1.0) * x[l.eta(m)] * std::cos(j * m * kPi / n);
    w.harmonics.push_back((j == n ? 1.0 : 2.0) * e / n);
    w.b.push_back(x[l.b(j)]);
  }
  return w;
}

std::optional<double> steady_wave_height_with_first_harmonic(double first_harmonic, double period, double depth,
                                                             double g) {
  if (!(first_harmonic > 0)) return std::nullopt;
  // The secant on f(H) = 2E_1(H) − target, from H = target (the share is below 1) and the share's guess.
  const auto f = [&](double h) -> std::optional<double> {
    const std::optional<SteadyWave> w = steady_wave(h, period, depth, g);
    if (!w) return std::nullopt;
    return 2.0 * w->harmonics[0] - first_harmonic;
  };
  double h0 = first_harmonic;
  std::optional<double> f0 = f(h0);
  if (!f0) return std::nullopt;
  double h1 = first_harmonic * first_harmonic / (first_harmonic + *f0);  // target / share(target)
  // Converged when the first harmonic is matched to 1e-10 or the height moves by less than 1e-12 of itself
  // (the solutions hold their equations to 1e-12).
  for (int it = 0; it < 30; ++it) {
    const std::optional<double> f1 = f(h1);
    if (!f1) return std::nullopt;
    if (std::abs(*f1) < 1e-10 * first_harmonic || std::abs(h1 - h0) < 1e-12 * h1) return h1;
    const double h2 = h1 - *f1 * (h1 - h0) / (*f1 - *f0);
    h0 = h1;
    f0 = f1;
    h1 = h2;
  }
  return std::nullopt;
}

double steady_wave_residual_between_points(const SteadyWave& w, double g) {
  const int n = static_cast<int>(w.harmonics.size());
  const Layout l{n};
  Vec x(static_cast<std::size_t>(l.size()), 0.0);
  x[0] = w.k;
  for (int j = 1; j <= n; ++j) x[l.b(j)] = w.b[j - 1];
  x[l.u()] = w.u;
  x[l.c()] = w.celerity;
  x[l.q()] = w.q;
  x[l.r()] = w.r;
  double worst = 0;
  for (int m = 0; m < n; ++m) {
    const double xs = (m + 0.5) * kPi / (n * w.k);
    double eta = w.depth;
    for (int j = 1; j <= n; ++j) eta += w.harmonics[j - 1] * std::cos(j * w.k * xs);
    const SurfaceResidual s = surface_residual(l, x, xs, eta, w.depth, g);
    worst = std::max({worst, std::abs(s.stream) / (w.celerity * w.depth), std::abs(s.bernoulli) / (g * w.depth)});
  }
  return worst;
}

}  // namespace wavesph
