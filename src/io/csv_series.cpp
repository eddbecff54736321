#include "io/csv_series.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wavesph {

CsvSeries::CsvSeries(std::string path, const std::vector<std::string>& columns, bool append)
    : path_(std::move(path)), n_columns_(columns.size()) {
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  header += '\n';
  if (append) {
    std::string first(header.size(), '\0');
    std::FILE* in = std::fopen(path_.c_str(), "r");
    check(in != nullptr, "open");
    const bool same = std::fread(first.data(), 1, first.size(), in) == first.size() && first == header;
    std::fclose(in);
    if (!same) throw OutputError(fmt::format("cannot continue {}: its header is not this run's", path_));
    f_ = std::fopen(path_.c_str(), "a");
    check(f_ != nullptr, "open");
    return;
  }
  f_ = std::fopen(path_.c_str(), "w");
  check(f_ != nullptr, "open");
  check(std::fputs(header.c_str(), f_) >= 0 && std::fflush(f_) == 0, "write");
}

std::uint64_t CsvSeries::size() {
  struct stat st;
  check(std::fflush(f_) == 0 && ::fstat(::fileno(f_), &st) == 0, "write");
  return static_cast<std::uint64_t>(st.st_size);
}

void CsvSeries::sync() { check(std::fflush(f_) == 0 && ::fsync(::fileno(f_)) == 0, "fsync"); }

void CsvSeries::truncate(std::uint64_t bytes) {
  const std::uint64_t now = size();
  if (now < bytes) {
    throw OutputError(
        fmt::format("cannot continue {}: it has {} bytes, fewer than the {} at the checkpoint", path_, now, bytes));
  }
  check(::ftruncate(::fileno(f_), static_cast<off_t>(bytes)) == 0, "truncate");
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
  write_line(line);
}

void CsvSeries::row(const std::vector<std::string>& cells) {
  if (cells.size() != n_columns_) {
    throw std::logic_error(fmt::format("{}: {} cells for {} columns", path_, cells.size(), n_columns_));
  }
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    if (cells[i].find_first_of(",\"\n") == std::string::npos) {
      line += cells[i];
      continue;
    }
    line += '"';  // RFC 4180: a cell with a comma, a quote or a line break is quoted, its quotes doubled
    for (char ch : cells[i]) line += ch == '"' ? std::string("\"\"") : std::string(1, ch == '\n' ? ' ' : ch);
    line += '"';
  }
  write_line(line);
}

void CsvSeries::write_line(std::string line) {
  line += '\n';
  check(std::fputs(line.c_str(), f_) >= 0 && std::fflush(f_) == 0, "write");
}

}  // namespace wavesph
