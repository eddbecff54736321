// The wall types a scene may mix, one per [[geometry.wall]]: each wall particle carries the index of its
// type in the set (Particles::wall_type), and the force evaluation's wall term dispatches on it. A new wall
// type is one type with `kName`, `from(SphParams)`, `add_pair` and, if it sets its particles up before the
// pair loop, `prepare`; and one entry in `Walls`.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <tuple>
#include <utility>

#include "core/cell_index.hpp"
#include "core/pair_loop.hpp"
#include "core/particles.hpp"
#include "physics/dummy_wall.hpp"
#include "physics/eos.hpp"
#include "physics/pair_record.hpp"
#include "physics/repulsive_wall.hpp"
#include "physics/sph_params.hpp"

namespace wavesph {

// Whether wall type W sets its particles up before the pair loop.
template <class W, class Kernel>
concept HasPrepare = requires(const W w, Particles& s, const CellIndex& c, const Kernel& k, const TaitEos& e) {
  w.prepare(s, c, k, e, 0.0, std::uint8_t{0});
};

template <class... W>
class WallSet {
 public:
  static constexpr std::array<std::string_view, sizeof...(W)> kNames = {W::kName...};

  static WallSet from(const SphParams& p) {
    WallSet set;
    set.types_ = {W::from(p)...};
    return set;
  }

  // Before the pair loop: each type that has a `prepare` sets up its particles (present: a bit per type,
  // set if the scene has particles of that type; types absent from the scene cost nothing).
  template <class Kernel>
  void prepare(Particles& s, const CellIndex& cells, const Kernel& kernel, const TaitEos& eos, double piston_ax,
               unsigned present) const {
    prepare_each(s, cells, kernel, eos, piston_ax, present, std::index_sequence_for<W...>{});
  }

  // Wall particle q.j on fluid particle a, by the term of its own type.
  template <class Kernel>
  void add_pair(const FluidSelf& a, const Pair& q, const Particles& s, const Kernel& kernel, bool track_caisson,
                PairSums& sums) const {
    add_each(a, q, s, kernel, track_caisson, sums, s.wall_type[q.j], std::index_sequence_for<W...>{});
  }

 private:
  template <class Kernel, std::size_t... I>
  void prepare_each(Particles& s, const CellIndex& cells, const Kernel& kernel, const TaitEos& eos, double piston_ax,
                    unsigned present, std::index_sequence<I...>) const {
    auto one = [&](const auto& w, std::size_t i) {
      if constexpr (HasPrepare<std::decay_t<decltype(w)>, Kernel>) {
        if (present & (1u << i)) w.prepare(s, cells, kernel, eos, piston_ax, static_cast<std::uint8_t>(i));
      }
    };
    (one(std::get<I>(types_), I), ...);
  }
  template <class Kernel, std::size_t... I>
  void add_each(const FluidSelf& a, const Pair& q, const Particles& s, const Kernel& kernel, bool track_caisson,
                PairSums& sums, std::uint8_t type, std::index_sequence<I...>) const {
    (void)((type == I && (std::get<I>(types_).add_pair(a, q, s, kernel, track_caisson, sums), true)) || ...);
  }

  std::tuple<W...> types_;
};

// The wall types of a case, in the order of their index (RepulsiveWall, index 0, is the default and the
// reference scheme of DESIGN.md §2).
using Walls = WallSet<RepulsiveWall, DummyFreeSlipWall, DummyNoSlipWall>;
inline constexpr auto kWallTypeNames = Walls::kNames;
inline constexpr std::uint8_t kRepulsiveWallType = 0;

// The bit of each wall type that particles of the store carry (WallSet::prepare's `present`).
inline unsigned wall_types_present(const Particles& s) {
  unsigned bits = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != Kind::kFluid) bits |= 1u << s.wall_type[i];
  }
  return bits;
}

}  // namespace wavesph
