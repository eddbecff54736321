// What `wavesph check CASE` prints: the case validated and what it implies before it is run — the
// particles, h, c0, the scheme, the expected time step and steps, a rough wall time on `threads` threads,
// the domain and cells, the caisson's face and control volumes, the wave and the stroke, the gauges and
// the pressure probes.
#pragma once

#include <string>

#include "io/case_file.hpp"

namespace wavesph {

// Builds the scene (InputError as build_scene) and returns the lines.
std::string check_report(const Case& c, int threads);

}  // namespace wavesph
