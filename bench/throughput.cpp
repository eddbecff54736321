// Throughput harness: runs shipped cases for a fixed number of steps on each thread count and prints
// particle-steps per second (particles × steps / wall time of the time loop), all from one build in one
// run. Usage: wavesph_throughput [--steps N] [--threads 1,2] [--warmup T] [--set key=value …] [case …]
// (cases by name, default dam_break still_tank flume, or paths under cases/ without .toml, e.g.
// breakwater/case08; each --set key=value applies to every case). --warmup T first runs the case to T
// seconds of simulated time and measures the N steps after it, each thread count resumed from the same
// checkpoint: the initial lattice is not the state a run spends its time in (its regular neighbour
// pattern is cheaper, notes/performance.md).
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
  double warmup = 0;
  std::vector<int> threads{1, 2};
  std::vector<std::string> cases;
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::printf(
          "Usage: wavesph_throughput [--steps N] [--threads 1,2] [--warmup T] [--set key=value ...] [case ...]\n"
          "Runs each case for N steps (default 2000) on each thread count and prints particle-steps per second.\n"
          "Cases are names under cases/ without .toml (default: dam_break still_tank flume; e.g. breakwater/case08).\n"
          "--warmup T runs the case to T s of simulated time first and measures the N steps after it.\n");
      return 0;
    }
    if (a == "--steps" && i + 1 < argc) {
      steps = std::stoull(argv[++i]);
    } else if (a == "--threads" && i + 1 < argc) {
      threads.clear();
      std::stringstream ss(argv[++i]);
      for (std::string t; std::getline(ss, t, ',');) threads.push_back(std::stoi(t));
    } else if (a == "--warmup" && i + 1 < argc) {
      warmup = std::stod(argv[++i]);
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
    std::filesystem::path warm;
    std::uint64_t warm_steps = 0;
    if (warmup > 0) {
      RunOptions w;
      warm = out / (name + "_warm");
      w.out_dir = warm.string();
      w.end_time = warmup;
      w.overwrite = true;
      w.console = nullptr;
      warm_steps = run_case(c, w).clock.step;
    }
    for (int t : threads) {
      RunOptions opt;
      opt.out_dir = (out / (name + "_" + std::to_string(t))).string();
      opt.threads = t;
      opt.max_steps = steps;
      opt.overwrite = true;
      opt.console = nullptr;
      RunSummary s;
      if (warmup > 0) {
        std::filesystem::remove_all(opt.out_dir);
        std::filesystem::copy(warm, opt.out_dir, std::filesystem::copy_options::recursive);
        s = resume_run(opt);
      } else {
        s = run_case(c, opt);
      }
      std::printf("%-12s %9zu %8d %8llu %10.2f %16.3e\n", name.c_str(), s.n_fluid + s.n_wall, s.threads,
                  static_cast<unsigned long long>(s.clock.step - warm_steps), s.wall_seconds,
                  s.particle_steps_per_second);
    }
  }
  std::filesystem::remove_all(out);
  return 0;
}
