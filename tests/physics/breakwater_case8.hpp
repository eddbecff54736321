// The reference study's case 8 as the breakwater formulas see it (DESIGN.md §4; the worked check of the formulas).
#pragma once

#include "physics/breakwater_formulas.hpp"

namespace wavesph {

// Still-water depth 0.326 m in front of the mound, mound crest at z = 0.181 m (d = h′ = 0.326 − 0.181),
// caisson crest at z = 0.566 m (h_c = 0.566 − 0.326), berm 0.20 m, seaward slope from x = 3.62 m to 4.14 m.
// The hand-worked example's rounded decimals, so that thresholds like η* = h_c fall where the tests put them.
inline BreakwaterSection case8_section() {
  return {.h = 0.326,
          .d = 0.145,
          .h_prime = 0.145,
          .h_c = 0.240,
          .B_M = 0.2,
          .mound_height = 0.181,
          .cot_slope = (4.14 - 3.62) / 0.181};
}

}  // namespace wavesph
