// The PNG plots of `wavesph analyze`, drawn from the files of its reports (io/run_report.hpp,
// io/sweep_report.hpp) by scripts/analyze_plots.py. The script is compiled in: src/CMakeLists.txt generates
// io/analyze_plots_script.hpp from it.
#pragma once

#include <string>
#include <vector>

namespace wavesph {

// Draws the PNG plots with scripts/analyze_plots.py (compiled in), run by $WAVESPH_PYTHON or
// /usr/bin/python3: into DIR/report/ for every run, and into `sweep_dir` unless it is empty. Never throws:
// returns "" or a one-line warning (no interpreter, or the script failed) for the caller to print.
std::string draw_plots(const std::vector<std::string>& run_dirs, const std::string& sweep_dir);

}  // namespace wavesph
