// Design formulas for the composite breakwater (DESIGN.md §4 and Appendix): Goda's wave pressure on the
// upright section, Takahashi's impulsive pressure coefficient, and the PROVERBS parameter map.
//
// Goda (1974; 2000, "Random Seas and Design of Maritime Structures", ch. 4; Coastal Engineering Manual
// VI-5-139ff), for normal incidence (β = 0) and the modification factors λ1 = λ2 = 1:
//   η*  = 0.75(1 + cos β)λ1 H_D = 1.5 H_D                    elevation to which the pressure acts
//   α1  = 0.6 + ½[(4πh/L)/sinh(4πh/L)]²
//   α2  = min{ (h_b − d)/(3h_b)·(H_D/d)², 2d/H_D }
//   α3  = 1 − (h′/h)[1 − 1/cosh(2πh/L)]
//   p1  = ½(1 + cos β)(λ1 α1 + λ2 α2 cos²β) ρ g H_D          at the still-water level
//   p3  = α3 p1                                              at the base of the caisson
//   p4  = p1(1 − h_c/η*) if η* > h_c, else 0                  at the crest
//   F   = ½(p1 + p3)h′ + ½(p1 + p4)h_c*,  h_c* = min(η*, h_c)  horizontal force per metre
// h_b is the depth at 5 H_1/3 seaward of the wall. This flume's bottom is flat up to the mound's toe, so
// h_b = h (the depth in front of the mound). H_D is an explicit input: H for regular waves, 1.8·H_1/3 by
// the random-wave design convention (Goda 2000).
//
// Goda–Takahashi (Takahashi, Tanimoto & Shimosako 1994, "A proposal of impulsive pressure coefficient for
// the design of composite breakwaters", Proc. Hydro-Port '94, Yokosuka; CEM VI-5-139ff): Goda's pressures
// with α* = max(α2, α_I) in place of α2, where
//   α_I  = α_I0 α_I1
//   α_I0 = H_D/d if H_D ≤ 2d, else 2
//   α_I1 = cos δ2 / cosh δ1 if δ2 ≤ 0, else 1/(cosh δ1 · cosh^½ δ2)
//   δ1   = 20 δ11 if δ11 ≤ 0, else 15 δ11;   δ2 = 4.9 δ22 if δ22 ≤ 0, else 3 δ22
//   δ11  = 0.93(B_M/L − 0.12) + 0.36(0.4 − d/h)
//   δ22  = −0.36(B_M/L − 0.12) + 0.93(0.4 − d/h)
// (0.4 − d/h is the paper's (h − d)/h − 0.6.) α_I uses the design height H_D, as α2 does. For very wide
// berms cos δ2 may turn negative, and α_I with it; α* = max(α2, α_I) then falls back on Goda.
//
// PROVERBS parameter map (Kortenhaus & Oumeraci 1998, "Classification of wave loading on monolithic
// coastal structures", Proc. 26th ICCE; Oumeraci et al. 2001, "Probabilistic Design Tools for Vertical
// Breakwaters", Balkema): from h_s (depth at the mound's toe), h_b (mound height), H_si (incident height at
// the toe), L (wavelength at h_s) and B_eq (berm width), the groups
//   h_b* = h_b/h_s,  H_s* = H_si/h_s,  B* = B_eq/L,
// select the loading regime; the thresholds are kProverbsMap below.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string_view>

#include "physics/linear_waves.hpp"

namespace wavesph {

// The composite breakwater's cross-section as Goda's and Takahashi's formulas see it.
struct BreakwaterSection {
  double h = 0;             // depth in front of the mound (at its toe) [m]
  double d = 0;             // depth above the berm (the armour) [m]
  double h_prime = 0;       // depth of the caisson base below the still-water level h′ [m]
  double h_c = 0;           // freeboard of the caisson crest above the still-water level [m]
  double B_M = 0;           // berm width in front of the caisson [m]
  double mound_height = 0;  // height of the mound above the bottom h_b (PROVERBS) [m]
  double cot_slope = 0;     // seaward slope of the mound cot α [-]
};

// The wave the formulas are evaluated for: linear theory at depth h (L, T) and the design height H_D.
struct DesignWave {
  LinearWave wave;  // at the depth h in front of the mound; wave.height is the incident height H
  double H_D = 0;   // design wave height [m]
};

// The wave of height H and period T at the section's depth h, with H_D = factor·H (factor > 0).
DesignWave design_wave(const BreakwaterSection& s, double height, double period, double factor, double g);

struct GodaPressure {
  double eta_star = 0;    // η* [m]
  double alpha1 = 0;      // [-]
  double alpha2 = 0;      // [-]
  double alpha3 = 0;      // [-]
  double alpha_star = 0;  // the coefficient used in p1: α2 (Goda) or max(α2, α_I) (Takahashi) [-]
  double p1 = 0;          // at the still-water level [Pa]
  double p3 = 0;          // at the caisson base [Pa]
  double p4 = 0;          // at the crest [Pa]
  double h_c_star = 0;    // min(η*, h_c) [m]
  double F = 0;           // horizontal force per metre of breakwater [N/m]
};

struct TakahashiCoefficient {
  double delta11 = 0, delta22 = 0;  // [-]
  double delta1 = 0, delta2 = 0;    // [-]
  double alpha_I0 = 0;              // [-]
  double alpha_I1 = 0;              // [-]
  double alpha_I = 0;               // impulsive pressure coefficient α_I0 α_I1 [-]
};

// Goda's pressures and force; rho [kg/m³], g = |g| [m/s²].
GodaPressure goda(const BreakwaterSection& s, const DesignWave& w, double rho, double g);

// Takahashi's impulsive pressure coefficient α_I.
TakahashiCoefficient takahashi_coefficient(const BreakwaterSection& s, const DesignWave& w);

struct GodaTakahashi {
  TakahashiCoefficient coefficient;
  GodaPressure pressure;  // with α* = max(α2, α_I)
};
GodaTakahashi goda_takahashi(const BreakwaterSection& s, const DesignWave& w, double rho, double g);

// ---- PROVERBS parameter map ----

enum class Regime { kQuasiStanding, kSlightlyBreaking, kImpact, kBroken };

// "quasi-standing", "slightly-breaking", "impact", "broken".
std::string_view regime_name(Regime r);

// B_eq: the berm width at mid-mound height B + ½ h_b cot α (Kortenhaus & Oumeraci 1998), or the crest
// berm width B (as some reproductions of the map use it).
enum class BermWidth { kEquivalent, kCrest };
std::string_view berm_width_name(BermWidth b);  // "equivalent", "crest"

// One cell of the map: the bands [lo, hi) of the three groups, and what the map says there.
struct ProverbsCell {
  double hb_lo, hb_hi;         // h_b* band [-]
  double Hs_lo, Hs_hi;         // H_s* band [-]
  double B_lo, B_hi;           // B* band [-]
  Regime regime;               // the regime reported
  std::string_view structure;  // the map's structure class
  std::string_view label;      // the map's words for the loading
};

// The map's thresholds as commonly reproduced from the figure of Kortenhaus & Oumeraci (1998) (also in
// Oumeraci et al. 2001), as DESIGN.md's appendix gives them; the original figure was not at hand to check
// them against. A band includes its lower bound: a value on a threshold belongs to the band above it.
// Two choices the map leaves open, made here:
//  - where the map names two loadings ("slightly breaking / impact", "impact / slightly breaking"), the
//    regime reported is the first one named; the label keeps both;
//  - a high mound under moderate waves with B* < 0.08 lies below the map's narrowest berm class
//    (0.08 ≤ B* < 0.12, impact); it is reported as impact, the nearest class, and its label says so.
inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();
inline constexpr std::array<ProverbsCell, 11> kProverbsMap{{
    {-kUnbounded, 0.3, -kUnbounded, 0.35, -kUnbounded, kUnbounded, Regime::kQuasiStanding, "vertical breakwater",
     "quasi-standing"},
    {-kUnbounded, 0.3, 0.35, kUnbounded, -kUnbounded, kUnbounded, Regime::kImpact, "vertical breakwater", "impact"},
    {0.3, 0.6, -kUnbounded, 0.35, -kUnbounded, kUnbounded, Regime::kQuasiStanding, "low mound breakwater",
     "quasi-standing"},
    {0.3, 0.6, 0.35, kUnbounded, -kUnbounded, kUnbounded, Regime::kSlightlyBreaking, "low mound breakwater",
     "slightly breaking / impact"},
    {0.6, 0.9, -kUnbounded, 0.25, -kUnbounded, kUnbounded, Regime::kQuasiStanding, "high mound breakwater",
     "quasi-standing"},
    {0.6, 0.9, 0.25, 0.6, -kUnbounded, 0.08, Regime::kImpact, "high mound breakwater",
     "impact (B* below the map's narrow berm, 0.08)"},
    {0.6, 0.9, 0.25, 0.6, 0.08, 0.12, Regime::kImpact, "high mound breakwater", "impact"},
    {0.6, 0.9, 0.25, 0.6, 0.12, 0.4, Regime::kImpact, "high mound breakwater", "impact / slightly breaking"},
    {0.6, 0.9, 0.25, 0.6, 0.4, kUnbounded, Regime::kBroken, "high mound breakwater", "broken"},
    {0.6, 0.9, 0.6, kUnbounded, -kUnbounded, kUnbounded, Regime::kBroken, "high mound breakwater", "broken"},
    {0.9, kUnbounded, -kUnbounded, kUnbounded, -kUnbounded, kUnbounded, Regime::kBroken, "rubble mound breakwater",
     "broken"},
}};

struct ProverbsInput {
  double h_s = 0;        // depth at the toe of the mound [m]
  double h_b = 0;        // mound height [m]
  double H_si = 0;       // incident wave height at the toe [m]
  double L = 0;          // wavelength at h_s [m]
  double B = 0;          // crest berm width [m]
  double cot_alpha = 0;  // seaward mound slope cot α [-]
  BermWidth berm_width = BermWidth::kEquivalent;
};

struct ProverbsResult {
  Regime regime = Regime::kQuasiStanding;
  std::string_view structure, label;            // from the map's cell
  std::size_t cell = 0;                         // index into kProverbsMap
  double hb_star = 0, Hs_star = 0, B_star = 0;  // the groups [-]
  double B_eq = 0;                              // the berm width used in B* [m]
};

ProverbsResult proverbs_regime(const ProverbsInput& in);

// ---- Everything the formulas say about one section and one wave ----

struct BreakwaterAssessment {
  DesignWave wave;
  GodaPressure goda;
  GodaTakahashi takahashi;
  ProverbsResult proverbs;  // with the incident height H (not H_D) and L at h
};

// For a regular wave of height H and period T: H_D = factor·H, L at the section's depth h.
BreakwaterAssessment assess_breakwater(const BreakwaterSection& s, double height, double period, double factor,
                                       BermWidth berm_width, double rho, double g);

}  // namespace wavesph
