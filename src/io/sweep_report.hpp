// The sweep report that `wavesph analyze DIR…` writes for several run directories, from their analyses
// (analysis/run_analysis.hpp); each run's own report is io/run_report.hpp's.
//
// Writes OUT/ (default: sweep_report/ beside the first DIR):
//   summary.md, summary.json, sweep.csv   one row per run, sorted by depth then wave height: the incident
//                                         wave's first-harmonic H_I / H and K_r (the runs whose waves are
//                                         not separated listed with the reason), the height at the
//                                         structure and the force statistics; tables of the force maxima
//                                         against depth (runs of one H) and against wave height (runs of
//                                         one d)
#pragma once

#include <string>
#include <vector>

#include "analysis/run_analysis.hpp"

namespace wavesph {

// InputError naming the first run a sweep cannot take: one without a caisson force series (a sweep
// compares the force maxima).
void check_sweep_runs(const std::vector<RunAnalysis>& runs);
// OUT/… (above) for several runs that check_sweep_runs accepts.
void write_sweep_report(const std::vector<RunAnalysis>& runs, const std::string& out_dir);
// The default sweep directory: sweep_report/ beside the first run directory.
std::string default_sweep_dir(const std::string& first_run_dir);

}  // namespace wavesph
