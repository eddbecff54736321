// What the case harnesses do with a case that parsed: the scene is built when it is small (a larger one
// only costs time: its size is refused or allowed by the estimate, which the harness exercises), and the
// resolved case, read back, resolves to the same text.
#pragma once

#include <cstdlib>
#include <string>

#include "io/case_file.hpp"
#include "io/geometry.hpp"

namespace wavesph::fuzz {

// Scenes up to this many particles are built (a few milliseconds each).
inline constexpr double kMaxSceneParticles = 2e4;

inline void exercise(const Case& c) {
  const std::string text = resolved_toml(c);
  const Case again = parse_case(text, c.file);
  if (resolved_toml(again) != text) std::abort();  // the resolved case is not a fixed point
  if (particle_estimate(c) <= kMaxSceneParticles) (void)build_scene(c);
}

}  // namespace wavesph::fuzz
