#include "run_helpers.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace wavesph::testing {

Case shipped_case(const std::string& name, const std::vector<std::string>& sets) {
  return load_case(std::string(WAVESPH_SOURCE_DIR) + "/cases/" + name + ".toml", sets);
}

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::path(WAVESPH_TEST_OUTPUT) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

RunSummary run_quiet(const Case& c, const std::string& name, int threads, std::optional<std::uint64_t> max_steps) {
  RunOptions opt;
  opt.out_dir = fresh_dir(name);
  opt.threads = threads;
  opt.max_steps = max_steps;
  opt.console = nullptr;
  return run_case(c, opt);
}

RunSummary resume_quiet(const std::string& dir, int threads, std::optional<std::uint64_t> max_steps,
                        std::optional<double> end_time) {
  RunOptions opt;
  opt.out_dir = dir;
  opt.threads = threads;
  opt.max_steps = max_steps;
  opt.end_time = end_time;
  opt.console = nullptr;
  return resume_run(opt);
}

Csv read_csv(const std::string& path) { return read_csv_table(path); }

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> snapshots(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(fs::path(dir) / "snapshots")) {
    const std::string n = e.path().filename().string();
    if (n.rfind("snapshot_", 0) == 0 && e.path().extension() == ".h5") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_same_outputs(const std::string& a, const std::string& b, std::size_t n_series) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(a) / "series")) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(read_file(e.path().string()), read_file(b + "/series/" + name)) << name;
    ++n;
  }
  EXPECT_EQ(n, n_series);
  const auto sa = snapshots(a), sb = snapshots(b);
  ASSERT_EQ(sa.size(), sb.size());
  ASSERT_FALSE(sa.empty());
  EXPECT_EQ(read_file(sa.back()), read_file(sb.back()));
  EXPECT_EQ(read_file(a + "/snapshots/particles.xdmf"), read_file(b + "/snapshots/particles.xdmf"));
  const std::string max_force = "/snapshots/max_force.h5";
  ASSERT_EQ(fs::exists(a + max_force), fs::exists(b + max_force));
  if (fs::exists(a + max_force)) {
    EXPECT_EQ(read_file(a + max_force), read_file(b + max_force)) << "max_force.h5";
  }
}

}  // namespace wavesph::testing
