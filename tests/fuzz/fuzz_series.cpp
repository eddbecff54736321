// The series of a run directory as `wavesph analyze` reads them. The harness copies the run directory
// $WAVESPH_FUZZ_RUN (scripts/fuzz.sh makes one: a short breakwater run) and, for each input, replaces one
// of its series files (chosen by the input's first byte) by the rest of the input, then analyses the run.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "analysis/run_analysis.hpp"
#include "core/error.hpp"

namespace fs = std::filesystem;

namespace {
const std::vector<std::string> kSeries = {"caisson_force.csv", "gauges.csv", "diagnostics.csv", "paddle.csv",
                                          "caisson_pressure.csv"};

const fs::path& run_dir() {
  static const fs::path dir = [] {
    const char* from = std::getenv("WAVESPH_FUZZ_RUN");
    if (!from) {
      std::fprintf(stderr, "fuzz_series: set WAVESPH_FUZZ_RUN to a run directory (scripts/fuzz.sh does)\n");
      std::exit(2);
    }
    const fs::path to = fs::temp_directory_path() / ("wavesph_fuzz_run_" + std::to_string(getpid()));
    fs::remove_all(to);
    fs::create_directories(to / "series");
    fs::copy_file(fs::path(from) / "case.toml", to / "case.toml");
    for (const std::string& s : kSeries) {
      if (fs::exists(fs::path(from) / "series" / s)) fs::copy_file(fs::path(from) / "series" / s, to / "series" / s);
    }
    return to;
  }();
  return dir;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const fs::path file = run_dir() / "series" / kSeries[data[0] % kSeries.size()];
  const fs::path keep = fs::path(file).concat(".keep");
  const bool existed = fs::exists(file);
  if (existed) fs::rename(file, keep);
  {
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    wavesph::AnalyzeOptions opt;
    opt.t_from = 1.0;
    (void)wavesph::analyze_run(run_dir().string(), opt);
  } catch (const wavesph::InputError&) {
  }
  fs::remove(file);
  if (existed) fs::rename(keep, file);
  return 0;
}
