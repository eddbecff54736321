// A time series written as CSV with a header row, flushed after every row so that a crash loses nothing
// already computed. Write errors (disk full) throw OutputError naming the file and the cause.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace wavesph {

class CsvSeries {
 public:
  CsvSeries(std::string path, const std::vector<std::string>& columns);
  ~CsvSeries();
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(const CsvSeries&) = delete;

  // One row; the values in column order, printed with 17 significant digits (round-trip exact).
  void row(const std::vector<double>& values);
  const std::string& path() const { return path_; }

 private:
  void check(bool ok, const char* what);
  std::string path_;
  std::size_t n_columns_;
  std::FILE* f_ = nullptr;
};

}  // namespace wavesph
