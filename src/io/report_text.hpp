// What the reports of `wavesph analyze` (io/run_report.hpp, io/sweep_report.hpp) share: writing their files,
// the numbers of their Markdown tables, and the JSON blocks of the statistics and of the formulas.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "analysis/run_analysis.hpp"
#include "io/json_writer.hpp"
#include "physics/force_analysis.hpp"

namespace wavesph {

// `text` as the file `path`, replacing it; OutputError (one line) when it cannot be written.
void write_text(const std::filesystem::path& path, const std::string& text);
// `dir` and its parents; OutputError (one line) when it cannot be created.
void make_dir(const std::filesystem::path& dir);

// A number for the tables: fixed decimals, "—" when absent.
std::string num(double v, int decimals);
// The same with significant digits.
std::string sig(double v, int digits = 4);

// The statistics as the object `key`: count, mean, std, max, min.
void stats_json(JsonWriter& j, std::string_view key, const PeakStats& s);
// The formulas block (breakwater_formulas()) as the object "formulas", null without one.
void formulas_json(JsonWriter& j, const std::optional<FormulaComparison>& f);

}  // namespace wavesph
