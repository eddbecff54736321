// `--set` overrides on a shipped case (each line of the input is one "section.key=value"), as
// `wavesph check CASE --set …` applies them.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fuzz_scene.hpp"

namespace {
const char* const kCase = WAVESPH_SOURCE_DIR "/cases/breakwater/case08.toml";

const std::string& case_text() {
  static const std::string text = [] {
    std::ifstream in(kCase);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }();
  return text;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> sets;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(in, line);) sets.push_back(line);
  try {
    wavesph::fuzz::exercise(wavesph::parse_case(case_text(), kCase, sets));
  } catch (const wavesph::InputError&) {
  }
  return 0;
}
