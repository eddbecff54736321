// A checkpoint file as `wavesph resume` reads it. The input's first byte chooses how: odd, the rest is the
// file as it lies on disk (damage is refused by the whole-file checksum before HDF5 reads it); even, the rest
// is sealed first with a valid checksum (io/checkpoint.hpp seal_checkpoint_image), so that HDF5 and the
// reader's own checks of sizes, names and hashes see the mutated content.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string path = "/tmp/wavesph_fuzz_checkpoint_" + std::to_string(getpid()) + ".h5";
  std::vector<char> image(data + 1, data + size);
  if ((data[0] & 1) == 0) wavesph::seal_checkpoint_image(image);
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(image.data(), 1, image.size(), f);
    std::fclose(f);
  }
  try {
    wavesph::Checkpoint c = wavesph::Checkpoint::read(path);
    (void)c.particles().size();
  } catch (const wavesph::CheckpointError&) {
  }
  return 0;
}
