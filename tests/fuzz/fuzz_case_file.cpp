// A case file as `wavesph check FILE` reads it: parsed, validated, resolved, and its scene built when small.
// Named as if it stood in cases/, so that `base = "…"` reaches the shipped cases.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "fuzz_scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    wavesph::fuzz::exercise(wavesph::parse_case(text, WAVESPH_SOURCE_DIR "/cases/breakwater/fuzz.toml"));
  } catch (const wavesph::InputError&) {
  }
  return 0;
}
