#include "physics/breakwater_formulas.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "physics/kernels.hpp"  // kPi

namespace wavesph {
namespace {

void check_section(const BreakwaterSection& s) {
  if (!(s.h > 0)) throw std::invalid_argument("breakwater: h must be > 0 [m]");
  if (!(s.d > 0 && s.d <= s.h)) throw std::invalid_argument("breakwater: d must be in (0, h] [m]");
  if (!(s.h_prime > 0 && s.h_prime <= s.h)) throw std::invalid_argument("breakwater: h′ must be in (0, h] [m]");
  if (!(s.h_c >= 0)) throw std::invalid_argument("breakwater: h_c must be ≥ 0 [m]");
  if (!(s.B_M >= 0)) throw std::invalid_argument("breakwater: B_M must be ≥ 0 [m]");
}

void check_wave(const BreakwaterSection& s, const DesignWave& w) {
  if (!(w.H_D > 0)) throw std::invalid_argument("breakwater: the design height H_D must be > 0 [m]");
  if (!(w.wave.length > 0)) throw std::invalid_argument("breakwater: the wavelength must be > 0 [m]");
  if (!(std::abs(w.wave.depth - s.h) <= 1e-12 * s.h))
    throw std::invalid_argument("breakwater: the wave must be taken at the section's depth h");
}

// Goda's pressures, with α* = α2 (Goda) or, given Takahashi's α_I, α* = max(α2, α_I).
GodaPressure goda_with(const BreakwaterSection& s, const DesignWave& w, double rho, double g,
                       std::optional<double> alpha_I) {
  check_section(s);
  check_wave(s, w);
  const double h = s.h, d = s.d, H_D = w.H_D, L = w.wave.length;
  const double h_b = h;  // depth 5 H_1/3 seaward of the wall: the flume's bottom is flat (header)
  GodaPressure p;
  p.eta_star = 1.5 * H_D;
  const double x = 4.0 * kPi * h / L;
  const double x_over_sinh = x < 700.0 ? x / std::sinh(x) : 0.0;  // deep water: sinh overflows
  p.alpha1 = 0.6 + 0.5 * x_over_sinh * x_over_sinh;
  p.alpha2 = std::min((h_b - d) / (3.0 * h_b) * (H_D / d) * (H_D / d), 2.0 * d / H_D);
  p.alpha3 = 1.0 - s.h_prime / h * (1.0 - 1.0 / std::cosh(2.0 * kPi * h / L));
  p.alpha_star = alpha_I ? std::max(p.alpha2, *alpha_I) : p.alpha2;
  p.p1 = (p.alpha1 + p.alpha_star) * rho * g * H_D;
  p.p3 = p.alpha3 * p.p1;
  p.p4 = p.eta_star > s.h_c ? p.p1 * (1.0 - s.h_c / p.eta_star) : 0.0;
  p.h_c_star = std::min(p.eta_star, s.h_c);
  p.F = 0.5 * (p.p1 + p.p3) * s.h_prime + 0.5 * (p.p1 + p.p4) * p.h_c_star;
  return p;
}

bool in_band(double v, double lo, double hi) { return v >= lo && v < hi; }

}  // namespace

DesignWave design_wave(const BreakwaterSection& s, double height, double period, double factor, double g) {
  check_section(s);
  if (!(factor > 0)) throw std::invalid_argument("breakwater: the design-height factor must be > 0");
  DesignWave w;
  w.wave = linear_wave(height, period, s.h, g);
  w.H_D = factor * height;
  return w;
}

GodaPressure goda(const BreakwaterSection& s, const DesignWave& w, double rho, double g) {
  return goda_with(s, w, rho, g, std::nullopt);
}

TakahashiCoefficient takahashi_coefficient(const BreakwaterSection& s, const DesignWave& w) {
  check_section(s);
  check_wave(s, w);
  const double berm = s.B_M / w.wave.length - 0.12;
  const double depth = 0.4 - s.d / s.h;  // (h − d)/h − 0.6
  TakahashiCoefficient c;
  c.delta11 = 0.93 * berm + 0.36 * depth;
  c.delta22 = -0.36 * berm + 0.93 * depth;
  c.delta1 = c.delta11 <= 0 ? 20.0 * c.delta11 : 15.0 * c.delta11;
  c.delta2 = c.delta22 <= 0 ? 4.9 * c.delta22 : 3.0 * c.delta22;
  c.alpha_I0 = w.H_D <= 2.0 * s.d ? w.H_D / s.d : 2.0;
  // cosh overflows to +inf for |δ| > ~710, which takes α_I1 to 0 as it should.
  c.alpha_I1 = c.delta2 <= 0 ? std::cos(c.delta2) / std::cosh(c.delta1)
                             : 1.0 / (std::cosh(c.delta1) * std::sqrt(std::cosh(c.delta2)));
  c.alpha_I = c.alpha_I0 * c.alpha_I1;
  return c;
}

GodaTakahashi goda_takahashi(const BreakwaterSection& s, const DesignWave& w, double rho, double g) {
  GodaTakahashi r;
  r.coefficient = takahashi_coefficient(s, w);
  r.pressure = goda_with(s, w, rho, g, r.coefficient.alpha_I);
  return r;
}

std::string_view regime_name(Regime r) {
  switch (r) {
    case Regime::kQuasiStanding: return "quasi-standing";
    case Regime::kSlightlyBreaking: return "slightly-breaking";
    case Regime::kImpact: return "impact";
    case Regime::kBroken: return "broken";
  }
  return "?";
}

std::string_view berm_width_name(BermWidth b) { return b == BermWidth::kEquivalent ? "equivalent" : "crest"; }

ProverbsResult proverbs_regime(const ProverbsInput& in) {
  if (!(in.h_s > 0)) throw std::invalid_argument("PROVERBS: h_s must be > 0 [m]");
  if (!(in.h_b >= 0)) throw std::invalid_argument("PROVERBS: h_b must be ≥ 0 [m]");
  if (!(in.H_si > 0)) throw std::invalid_argument("PROVERBS: H_si must be > 0 [m]");
  if (!(in.L > 0)) throw std::invalid_argument("PROVERBS: L must be > 0 [m]");
  if (!(in.B >= 0 && in.cot_alpha >= 0)) throw std::invalid_argument("PROVERBS: B and cot α must be ≥ 0");
  ProverbsResult r;
  r.B_eq = in.berm_width == BermWidth::kEquivalent ? in.B + 0.5 * in.h_b * in.cot_alpha : in.B;
  r.hb_star = in.h_b / in.h_s;
  r.Hs_star = in.H_si / in.h_s;
  r.B_star = r.B_eq / in.L;
  for (std::size_t i = 0; i < kProverbsMap.size(); ++i) {
    const ProverbsCell& c = kProverbsMap[i];
    if (in_band(r.hb_star, c.hb_lo, c.hb_hi) && in_band(r.Hs_star, c.Hs_lo, c.Hs_hi) &&
        in_band(r.B_star, c.B_lo, c.B_hi)) {
      r.regime = c.regime;
      r.structure = c.structure;
      r.label = c.label;
      r.cell = i;
      return r;
    }
  }
  throw std::logic_error("PROVERBS: the map leaves a gap");  // the map's cells tile the plane (tested)
}

BreakwaterAssessment assess_breakwater(const BreakwaterSection& s, double height, double period, double factor,
                                       BermWidth berm_width, double rho, double g) {
  BreakwaterAssessment a;
  a.wave = design_wave(s, height, period, factor, g);
  a.goda = goda(s, a.wave, rho, g);
  a.takahashi = goda_takahashi(s, a.wave, rho, g);
  a.proverbs = proverbs_regime({.h_s = s.h,
                                .h_b = s.mound_height,
                                .H_si = height,
                                .L = a.wave.wave.length,
                                .B = s.B_M,
                                .cot_alpha = s.cot_slope,
                                .berm_width = berm_width});
  return a;
}

}  // namespace wavesph
