#include "io/csv_series.hpp"

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wavesph {

CsvSeries::CsvSeries(std::string path, const std::vector<std::string>& columns)
    : path_(std::move(path)), n_columns_(columns.size()) {
  f_ = std::fopen(path_.c_str(), "w");
  check(f_ != nullptr, "open");
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  header += '\n';
  check(std::fputs(header.c_str(), f_) >= 0 && std::fflush(f_) == 0, "write");
}

CsvSeries::~CsvSeries() {
  if (f_) std::fclose(f_);
}

void CsvSeries::check(bool ok, const char* what) {
  if (!ok) throw OutputError(fmt::format("cannot {} {}: {}", what, path_, std::strerror(errno)));
}

void CsvSeries::row(const std::vector<double>& values) {
  if (values.size() != n_columns_) {
    throw std::logic_error(fmt::format("{}: {} values for {} columns", path_, values.size(), n_columns_));
  }
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) line += fmt::format("{}{:.17g}", i ? "," : "", values[i]);
  line += '\n';
  check(std::fputs(line.c_str(), f_) >= 0 && std::fflush(f_) == 0, "write");
}

}  // namespace wavesph
