// The per-particle quantities every force evaluation starts from (DESIGN.md §2): pressure and sound speed
// from the equation of state, and the factors of the pair sums, so that a pair divides once. It depends on
// no policy, so it is compiled once.
#pragma once

#include "core/particles.hpp"
#include "physics/eos.hpp"

namespace wavesph {

// p, c, P/ρ², 1/ρ² and m/ρ of every fluid particle; a wall particle gets zeros and c = c0.
void update_pressure(Particles& s, const TaitEos& eos);

}  // namespace wavesph
