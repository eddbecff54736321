#include "io/build_id.hpp"

#include "build_id_value.hpp"  // generated: WAVESPH_BUILD_ID (src/build_id.cmake)

namespace wavesph {

std::string build_id() { return WAVESPH_BUILD_ID; }

}  // namespace wavesph
