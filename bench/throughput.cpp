// Throughput harness: runs shipped cases for a fixed number of steps on each thread count and prints
// particle-steps per second (particles × steps / wall time of the time loop), all from one build in one
// run. Usage: wavesph_throughput [--steps N] [--threads 1,2] [--set key=value …] [case …]   (cases by name, default
// dam_break still_tank flume, or paths under cases/ without .toml, e.g. breakwater/case08; each
// --set key=value applies to every case).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/run.hpp"

int main(int argc, char** argv) {
  using namespace wavesph;
  std::uint64_t steps = 2000;
  std::vector<int> threads{1, 2};
  std::vector<std::string> cases;
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--steps" && i + 1 < argc) {
      steps = std::stoull(argv[++i]);
    } else if (a == "--threads" && i + 1 < argc) {
      threads.clear();
      std::stringstream ss(argv[++i]);
      for (std::string t; std::getline(ss, t, ',');) threads.push_back(std::stoi(t));
    } else if (a == "--set" && i + 1 < argc) {
      sets.emplace_back(argv[++i]);
    } else {
      cases.push_back(a);
    }
  }
  if (cases.empty()) cases = {"dam_break", "still_tank", "flume"};
  const auto out = std::filesystem::temp_directory_path() / "wavesph_throughput";
  std::printf("%-12s %9s %8s %8s %10s %16s\n", "case", "particles", "threads", "steps", "wall [s]",
              "particle-steps/s");
  for (const std::string& name : cases) {
    const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/" + name + ".toml", sets);
    for (int t : threads) {
      RunOptions opt;
      opt.out_dir = (out / (name + "_" + std::to_string(t))).string();
      opt.threads = t;
      opt.max_steps = steps;
      opt.overwrite = true;
      opt.console = nullptr;
      const RunSummary s = run_case(c, opt);
      std::printf("%-12s %9zu %8d %8llu %10.2f %16.3e\n", name.c_str(), s.n_fluid + s.n_wall, s.threads,
                  static_cast<unsigned long long>(s.clock.step), s.wall_seconds, s.particle_steps_per_second);
    }
  }
  std::filesystem::remove_all(out);
  return 0;
}
