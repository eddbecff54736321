// Helpers of the regression tests: shipped cases, fresh run directories, reading series and snapshots.
#pragma once

#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/csv_table.hpp"
#include "run/run.hpp"

namespace wavesph::testing {

// cases/<name>.toml with overrides.
Case shipped_case(const std::string& name, const std::vector<std::string>& sets = {});
// An empty directory for one test's run.
std::string fresh_dir(const std::string& name);
// Runs quietly into fresh_dir(name).
RunSummary run_quiet(const Case& c, const std::string& name, int threads, std::optional<std::uint64_t> max_steps = {});
// `wavesph resume DIR`, quietly.
RunSummary resume_quiet(const std::string& dir, int threads, std::optional<std::uint64_t> max_steps = {},
                        std::optional<double> end_time = {});

using Csv = CsvTable;
Csv read_csv(const std::string& path);  // read_csv_table, kept under its short name
std::string read_file(const std::string& path);
// Snapshot files of a run directory, in time order.
std::vector<std::string> snapshots(const std::string& dir);
// Every series file of run directory `a` (there are `n_series`), its last snapshot, its XDMF index and
// its max_force.h5 if it has one are the bytes of `b`'s (GoogleTest expectations).
void expect_same_outputs(const std::string& a, const std::string& b, std::size_t n_series);

}  // namespace wavesph::testing
