// Throughput harness: runs shipped cases for a fixed number of steps on each thread count and prints what
// a user waits for: particle-steps per second (particles × steps / wall time of the time loop), the
// milliseconds of a step by phase, the parallel efficiency against the first thread count, and the wall
// time that the case's whole time.end would take at this rate — all from one build in one run.
// By default each case first runs to 0.5 s of simulated time and the steps after it are measured, each
// thread count resumed from the same checkpoint: the initial lattice is not the state a run spends its
// time in (its regular neighbour pattern is cheaper, notes/performance.md).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/openmp_wait.hpp"
#include "io/case_file.hpp"
#include "run/run.hpp"

namespace {

constexpr const char* kUsage =
    "Usage: wavesph_throughput [--steps N] [--threads 1,2] [--warmup T] [--set key=value ...] [case ...]\n"
    "Runs each case for N steps (default 400) on each thread count and prints particle-steps per second,\n"
    "the milliseconds of a step by phase, the parallel efficiency, the steps per sort (each sort rebuilds\n"
    "the neighbour lists) and the projected wall time of time.end.\n"
    "Cases are names under cases/ without .toml (default: dam_break still_tank flume; e.g. breakwater/case08).\n"
    "--warmup T runs the case to T s of simulated time first (default 0.5, at most half the case's time.end;\n"
    "0 measures from the initial lattice) and measures the N steps after it. --set applies to every case.\n";

// "1 h 23 min" or "42 s".
std::string duration(double s) {
  char b[64];
  if (s >= 3600) {
    std::snprintf(b, sizeof b, "%d h %02d min", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  } else if (s >= 60) {
    std::snprintf(b, sizeof b, "%d min %02d s", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  } else {
    std::snprintf(b, sizeof b, "%.0f s", s);
  }
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wavesph;
  set_openmp_wait_default(argv);  // measure what the program runs with
  std::uint64_t steps = 400;
  double warmup = 0.5;
  std::vector<int> threads{1, 2};
  std::vector<std::string> cases;
  std::vector<std::string> sets;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--help" || a == "-h") {
        std::printf("%s", kUsage);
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
      } else if (!a.empty() && a[0] == '-') {
        std::fprintf(stderr, "wavesph_throughput: unknown option %s\n%s", a.c_str(), kUsage);
        return 2;
      } else {
        cases.push_back(a);
      }
    }
  } catch (const std::exception&) {
    std::fprintf(stderr, "wavesph_throughput: a number was expected\n%s", kUsage);
    return 2;
  }
  if (steps == 0 || threads.empty() || warmup < 0) {
    std::fprintf(stderr, "wavesph_throughput: --steps, --threads and --warmup must be positive\n");
    return 2;
  }
  if (cases.empty()) cases = {"dam_break", "still_tank", "flume"};
  const auto out = std::filesystem::temp_directory_path() / "wavesph_throughput";
  std::printf("%-18s %9s %3s %6s %8s %11s | %-41s | %5s %6s %14s\n", "case", "particles", "thr", "steps", "wall [s]",
              "p-steps/s", "ms per step: sort lists filt pre pairs rest out", "eff", "steps/sort", "time.end takes");
  for (const std::string& name : cases) {
    const Case c = load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/" + name + ".toml", sets);
    std::filesystem::path warm;
    Clock warm_clock;
    if (warmup > 0) {
      RunOptions w;
      warm = out / (std::filesystem::path(name).filename().string() + "_warm");
      w.out_dir = warm.string();
      // A case shorter than the warm-up (the dam break ends at 0.2 s) warms up for half its time.end.
      w.end_time = std::min(warmup, 0.5 * c.t_end);
      if (*w.end_time < warmup) {
        std::fprintf(stderr, "wavesph_throughput: %s ends at %g s: warmed up to %g s, not %g s\n", name.c_str(),
                     c.t_end, *w.end_time, warmup);
      }
      w.overwrite = true;
      w.console = nullptr;
      warm_clock = run_case(c, w).clock;
    }
    double first_rate = 0;
    int first_threads = 0;
    for (int t : threads) {
      RunOptions opt;
      opt.out_dir = (out / (std::filesystem::path(name).filename().string() + "_" + std::to_string(t))).string();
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
      const double n_steps = static_cast<double>(s.clock.step - warm_clock.step);
      const PhaseTimes& p = s.phases;
      const double ms = 1e3 / n_steps;
      if (first_threads == 0) {
        first_rate = s.particle_steps_per_second;
        first_threads = s.threads;
      }
      const double eff = s.particle_steps_per_second / first_rate * first_threads / s.threads;
      const double simulated = s.clock.t - warm_clock.t;
      const double projected = simulated > 0 ? s.wall_seconds * c.t_end / simulated : 0;
      std::printf(
          "%-18s %9zu %3d %6.0f %8.2f %11.3e | %17.2f %5.2f %4.2f %4.2f %5.2f %4.2f %4.2f | %5.2f %10.1f %14s\n",
          name.c_str(), s.n_fluid + s.n_wall, s.threads, n_steps, s.wall_seconds, s.particle_steps_per_second,
          p.sort * ms, p.lists * ms, p.filter * ms, p.pre_passes * ms, p.pairs * ms, p.integration * ms, p.output * ms,
          eff, p.sorts > 0 ? n_steps / static_cast<double>(p.sorts) : 0.0, duration(projected).c_str());
      std::fflush(stdout);
    }
  }
  std::filesystem::remove_all(out);
  return 0;
}
