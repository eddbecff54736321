// The report of one run that `wavesph analyze DIR` writes, from its analysis (analysis/run_analysis.hpp).
//
// Writes DIR/report/ (replacing an earlier report):
//   summary.md, summary.json       the statistics, the heights (or the levels of a run without a
//                                  wavemaker), the pressure probes' peaks, the overtopping, the pressure
//                                  profile at the largest F1, the formulas block, the rule used
//   with a caisson force series:
//   waves.csv                      one row per whole wave of the series (nan = absent): index, t_start,
//                                  t_end, counted (1 if t_start ≥ --from), F1, t_F1, F2, t_F2, F_max_raw,
//                                  F1_wall, F2_wall, overtopping
//   force.csv                      t, force_cv, force_cv_filtered[, force_wall, force_wall_filtered]: the
//                                  raw series (in time order) beside the filtered ones
//   pressure_F1.csv                z, then the filtered P_e at t_F1 of every counted wave (wave_<index>)
#pragma once

#include "analysis/run_analysis.hpp"

namespace wavesph {

// DIR/report/… (above), DIR = run.dir.
void write_run_report(const RunAnalysis& run);

}  // namespace wavesph
