// The build id (git revision, a hash of uncommitted changes, build type: src/build_id.cmake), stored in
// logs and checkpoints: a checkpoint is resumed only by the build that wrote it.
#pragma once

#include <string>

namespace wavesph {

std::string build_id();

}  // namespace wavesph
