// Breakwater design formulas (physics/breakwater_formulas.hpp): the worked case 8, the structure of
// Goda's and Takahashi's formulas (their limits), the force against a direct integral of the pressure
// profile, and every cell of the PROVERBS map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string_view>

#include "physics/breakwater_formulas.hpp"

#include "breakwater_case8.hpp"

namespace wavesph {
namespace {

constexpr double g = 9.81;
constexpr double rho = 1000;

TEST(BreakwaterFormulas, WorkedCase8) {
  // H = 0.12 m, T = 1.3 s, design height 1.8·H. Tolerances: half a unit in the last digit of the hand-worked example.
  const BreakwaterAssessment a = assess_breakwater(case8_section(), 0.12, 1.3, 1.8, BermWidth::kEquivalent, rho, g);
  EXPECT_NEAR(a.wave.H_D, 0.216, 1e-15);
  EXPECT_NEAR(a.wave.wave.length, 2.0232, 5e-5);
  EXPECT_NEAR(a.goda.alpha1, 0.7480, 5e-5);
  EXPECT_NEAR(a.goda.alpha2, 0.4107, 5e-5);
  EXPECT_NEAR(a.goda.alpha3, 0.8407, 5e-5);
  EXPECT_NEAR(a.goda.eta_star, 0.324, 5e-4);
  const TakahashiCoefficient& c = a.takahashi.coefficient;
  EXPECT_NEAR(c.alpha_I, 1.1592, 5e-5);
  const GodaPressure& t = a.takahashi.pressure;
  EXPECT_DOUBLE_EQ(t.alpha_star, c.alpha_I);  // impulsive: α_I > α2
  EXPECT_NEAR(t.p1, 4041, 0.5);
  EXPECT_NEAR(t.p3, 3398, 0.5);
  EXPECT_NEAR(t.p4, 1048, 0.5);
  EXPECT_NEAR(t.F, 1150, 0.5);
  // Goda's own pressures share α1, α3 and η* and differ only through α2.
  EXPECT_DOUBLE_EQ(a.goda.alpha_star, a.goda.alpha2);
  EXPECT_NEAR(a.goda.p1 / t.p1, (a.goda.alpha1 + a.goda.alpha2) / (t.alpha1 + t.alpha_star), 1e-14);
  // PROVERBS with the incident height H = 0.12 m: a low mound under large waves.
  EXPECT_NEAR(a.proverbs.hb_star, 0.181 / 0.326, 1e-15);
  EXPECT_NEAR(a.proverbs.Hs_star, 0.12 / 0.326, 1e-15);
  EXPECT_NEAR(a.proverbs.B_eq, 0.2 + 0.5 * (4.14 - 3.62), 1e-15);
  EXPECT_EQ(a.proverbs.regime, Regime::kSlightlyBreaking);
  EXPECT_EQ(a.proverbs.label, "slightly breaking / impact");
}

TEST(BreakwaterFormulas, ForceIsTheIntegralOfThePressureProfile) {
  // p(z) linear from p3 at z = −h′ to p1 at the still-water level, then to 0 at η* (cut at the crest).
  for (double H_D : {0.05, 0.216, 0.3}) {  // η* below, above and well above h_c = 0.24 m
    const BreakwaterSection s = case8_section();
    const DesignWave w = design_wave(s, H_D, 1.3, 1.0, g);
    for (const GodaPressure& p : {goda(s, w, rho, g), goda_takahashi(s, w, rho, g).pressure}) {
      const int n = 200000;
      double F = 0;
      const double z_lo = -s.h_prime, z_hi = std::min(p.eta_star, s.h_c), dz = (z_hi - z_lo) / n;
      for (int i = 0; i < n; ++i) {
        const double z = z_lo + (i + 0.5) * dz;
        F += (z < 0 ? p.p1 + (p.p1 - p.p3) * z / s.h_prime : p.p1 * (1.0 - z / p.eta_star)) * dz;
      }
      EXPECT_NEAR(p.F, F, 1e-9 * F) << "H_D = " << H_D;
      EXPECT_NEAR(p.p4, p.p1 * std::max(0.0, 1.0 - s.h_c / p.eta_star), 1e-12 * p.p1);
    }
  }
}

TEST(BreakwaterFormulas, ImpulsiveCoefficientVanishesForAWideBerm) {
  BreakwaterSection s = case8_section();
  const DesignWave w0 = design_wave(s, 0.216, 1.3, 1.0, g);
  double previous = takahashi_coefficient(s, w0).alpha_I;
  for (double B_over_L : {0.3, 0.5, 1.0, 3.0, 10.0, 1000.0}) {
    s.B_M = B_over_L * w0.wave.length;
    const DesignWave w = design_wave(s, 0.216, 1.3, 1.0, g);
    const double alpha_I = takahashi_coefficient(s, w).alpha_I;
    EXPECT_LT(std::abs(alpha_I), previous) << "B_M/L = " << B_over_L;
    previous = std::abs(alpha_I);
    if (B_over_L >= 1.0) {
      EXPECT_LT(std::abs(alpha_I), 1e-5) << "B_M/L = " << B_over_L;
      // Takahashi falls back on Goda.
      EXPECT_DOUBLE_EQ(goda_takahashi(s, w, rho, g).pressure.p1, goda(s, w, rho, g).p1);
    }
  }
}

TEST(BreakwaterFormulas, Alpha2IsCappedAtTwoDOverH) {
  const BreakwaterSection s{.h = 1.0, .d = 0.2, .h_prime = 0.3, .h_c = 0.5, .B_M = 0.5};
  const DesignWave w = design_wave(s, 0.5, 3.0, 1.0, g);
  const double uncapped = (s.h - s.d) / (3.0 * s.h) * (0.5 / s.d) * (0.5 / s.d);
  ASSERT_GT(uncapped, 2.0 * s.d / 0.5);
  EXPECT_DOUBLE_EQ(goda(s, w, rho, g).alpha2, 2.0 * s.d / 0.5);
  // Below the cap, the first form.
  const DesignWave small = design_wave(s, 0.1, 3.0, 1.0, g);
  EXPECT_DOUBLE_EQ(goda(s, small, rho, g).alpha2, (s.h - s.d) / (3.0 * s.h) * 0.25);
}

TEST(BreakwaterFormulas, NoCrestPressureWhenTheWaveStaysBelowTheCrest) {
  BreakwaterSection s = case8_section();
  for (double H_D : {0.1, 0.16}) {  // η* = 0.15 m < h_c; η* = h_c = 0.24 m
    const DesignWave w = design_wave(s, H_D, 1.3, 1.0, g);
    for (const GodaPressure& p : {goda(s, w, rho, g), goda_takahashi(s, w, rho, g).pressure}) {
      EXPECT_LE(p.eta_star, s.h_c);
      EXPECT_EQ(p.p4, 0.0);
      EXPECT_DOUBLE_EQ(p.h_c_star, p.eta_star);
    }
  }
}

TEST(BreakwaterFormulas, ImpulsiveHeightFactorIsTwoAboveTwiceTheBermDepth) {
  const BreakwaterSection s = case8_section();
  for (double H_D : {0.3, 0.35, 0.6}) {  // > 2d = 0.29 m
    EXPECT_EQ(takahashi_coefficient(s, design_wave(s, H_D, 1.3, 1.0, g)).alpha_I0, 2.0);
  }
  EXPECT_DOUBLE_EQ(takahashi_coefficient(s, design_wave(s, 0.29, 1.3, 1.0, g)).alpha_I0, 2.0);  // H = 2d
  EXPECT_DOUBLE_EQ(takahashi_coefficient(s, design_wave(s, 0.1, 1.3, 1.0, g)).alpha_I0, 0.1 / 0.145);
}

TEST(BreakwaterFormulas, RefusesUnphysicalInput) {
  BreakwaterSection s = case8_section();
  EXPECT_THROW(design_wave(s, 0.12, 1.3, 0.0, g), std::invalid_argument);
  EXPECT_THROW(design_wave(s, 0.12, 1.3, -1.8, g), std::invalid_argument);
  s.d = 0.4;  // deeper than h
  EXPECT_THROW(design_wave(s, 0.12, 1.3, 1.0, g), std::invalid_argument);
  const BreakwaterSection ok = case8_section();
  DesignWave w = design_wave(ok, 0.12, 1.3, 1.0, g);
  w.wave = linear_wave(0.12, 1.3, 0.5, g);  // L at another depth than h
  EXPECT_THROW(goda(ok, w, rho, g), std::invalid_argument);
}

// ---- PROVERBS ----

TEST(Proverbs, RegimeNames) {
  EXPECT_EQ(regime_name(Regime::kQuasiStanding), "quasi-standing");
  EXPECT_EQ(regime_name(Regime::kSlightlyBreaking), "slightly-breaking");
  EXPECT_EQ(regime_name(Regime::kImpact), "impact");
  EXPECT_EQ(regime_name(Regime::kBroken), "broken");
}

struct MapRow {
  double hb_star, Hs_star, B_star;
  Regime regime;
  std::string_view label;
};

// One row per cell of the map (DESIGN.md appendix), in the map's order.
constexpr MapRow kRows[] = {
    {0.10, 0.20, 0.3, Regime::kQuasiStanding, "quasi-standing"},                 // vertical, small waves
    {0.10, 0.50, 0.3, Regime::kImpact, "impact"},                                // vertical, large waves
    {0.45, 0.30, 0.3, Regime::kQuasiStanding, "quasi-standing"},                 // low mound, small waves
    {0.45, 0.40, 0.3, Regime::kSlightlyBreaking, "slightly breaking / impact"},  // low mound, large waves
    {0.75, 0.20, 0.3, Regime::kQuasiStanding, "quasi-standing"},                 // high mound, small waves
    {0.75, 0.40, 0.05, Regime::kImpact, "impact (B* below the map's narrow berm, 0.08)"},
    {0.75, 0.40, 0.10, Regime::kImpact, "impact"},                      // narrow berm
    {0.75, 0.40, 0.20, Regime::kImpact, "impact / slightly breaking"},  // moderate berm
    {0.75, 0.40, 0.50, Regime::kBroken, "broken"},                      // wide berm
    {0.75, 0.70, 0.20, Regime::kBroken, "broken"},                      // high mound, large waves
    {0.95, 0.40, 0.20, Regime::kBroken, "broken"},                      // rubble mound
};

TEST(Proverbs, EveryCellOfTheMap) {
  std::set<std::size_t> cells;
  for (const MapRow& row : kRows) {
    // h_s = L = 1 and the crest berm width: the groups are the inputs.
    const ProverbsResult r = proverbs_regime({.h_s = 1.0,
                                              .h_b = row.hb_star,
                                              .H_si = row.Hs_star,
                                              .L = 1.0,
                                              .B = row.B_star,
                                              .cot_alpha = 3.0,
                                              .berm_width = BermWidth::kCrest});
    EXPECT_EQ(r.regime, row.regime) << row.hb_star << ", " << row.Hs_star << ", " << row.B_star;
    EXPECT_EQ(r.label, row.label) << row.hb_star << ", " << row.Hs_star << ", " << row.B_star;
    EXPECT_DOUBLE_EQ(r.B_star, row.B_star);
    cells.insert(r.cell);
  }
  EXPECT_EQ(cells.size(), kProverbsMap.size()) << "a cell of the map has no test row";
}

TEST(Proverbs, ThresholdsBelongToTheBandAbove) {
  const auto at = [](double hb, double Hs, double B) {
    return proverbs_regime({.h_s = 1, .h_b = hb, .H_si = Hs, .L = 1, .B = B, .berm_width = BermWidth::kCrest}).regime;
  };
  EXPECT_EQ(at(0.3, 0.4, 0.2), Regime::kSlightlyBreaking);  // h_b* = 0.3: low mound
  EXPECT_EQ(at(0.6, 0.3, 0.2), Regime::kImpact);            // h_b* = 0.6: high mound
  EXPECT_EQ(at(0.9, 0.1, 0.2), Regime::kBroken);            // h_b* = 0.9: rubble mound
  EXPECT_EQ(at(0.1, 0.35, 0.2), Regime::kImpact);           // H_s* = 0.35: large waves
  EXPECT_EQ(at(0.7, 0.25, 0.2), Regime::kImpact);           // H_s* = 0.25: moderate waves
  EXPECT_EQ(at(0.7, 0.6, 0.2), Regime::kBroken);            // H_s* = 0.6: large waves
  EXPECT_EQ(at(0.7, 0.4, 0.4), Regime::kBroken);            // B* = 0.4: wide berm
}

TEST(Proverbs, TheMapTilesThePlane) {
  // Slow twin of the first-match search: every point lies in exactly one cell.
  for (double hb = 0; hb <= 1.5; hb += 0.0125) {
    for (double Hs = 0.005; Hs <= 1.5; Hs += 0.0125) {
      for (double B = 0; B <= 1.0; B += 0.01) {
        int n = 0;
        for (const ProverbsCell& c : kProverbsMap) {
          n += hb >= c.hb_lo && hb < c.hb_hi && Hs >= c.Hs_lo && Hs < c.Hs_hi && B >= c.B_lo && B < c.B_hi;
        }
        ASSERT_EQ(n, 1) << hb << ", " << Hs << ", " << B;
      }
    }
  }
}

TEST(Proverbs, EquivalentOrCrestBermWidth) {
  // A high mound under moderate waves: B = 0.1 L at the crest is a narrow berm; at mid-mound height,
  // B + ½ h_b cot α = 0.1 + ½·0.7·3 = 1.15 (in units of L) is a wide one.
  ProverbsInput in{.h_s = 1, .h_b = 0.7, .H_si = 0.4, .L = 1, .B = 0.1, .cot_alpha = 3};
  in.berm_width = BermWidth::kCrest;
  EXPECT_EQ(proverbs_regime(in).regime, Regime::kImpact);
  in.berm_width = BermWidth::kEquivalent;
  const ProverbsResult r = proverbs_regime(in);
  EXPECT_DOUBLE_EQ(r.B_eq, 0.1 + 0.5 * 0.7 * 3);
  EXPECT_EQ(r.regime, Regime::kBroken);
}

}  // namespace
}  // namespace wavesph
