#include "io/report_text.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "core/error.hpp"

namespace fs = std::filesystem;

namespace wavesph {

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw OutputError(fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
}

void make_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(fmt::format("cannot create {}: {}", dir.string(), ec.message()));
}

std::string num(double v, int decimals) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : "—"; }
std::string sig(double v, int digits) { return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : "—"; }

void stats_json(JsonWriter& j, std::string_view key, const PeakStats& s) {
  j.begin_object(key).field("count", s.count).field("mean", s.mean).field("std", s.std).field("max", s.max);
  j.field("min", s.min).end_object();
}

void formulas_json(JsonWriter& j, const std::optional<FormulaComparison>& f) {
  if (!f) {
    j.null_field("formulas");
    return;
  }
  j.begin_object("formulas").field("regime_target", f->regime_target).field("regime_measured", f->regime_measured);
  j.field("h_b_star", f->h_b_star).field("H_s_star", f->H_s_star).field("B_star", f->B_star);
  j.field("design_height", f->design_height).field("goda_F", f->goda_F).field("takahashi_F", f->takahashi_F);
  j.field("takahashi_alpha_I", f->takahashi_alpha_I).field("measured_height", f->measured_height);
  j.field("goda_F_measured", f->goda_F_measured).field("takahashi_F_measured", f->takahashi_F_measured);
  j.field("takahashi_alpha_I_measured", f->takahashi_alpha_I_measured).end_object();
}

}  // namespace wavesph
