// A time series written as CSV with a header row, flushed after every row so that a crash loses nothing
// already computed. Write errors (disk full) throw OutputError naming the file and the cause.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace wavesph {

class CsvSeries {
 public:
  // A new file with the header row; `append`: an existing file continued (a resumed run), its header
  // checked.
  CsvSeries(std::string path, const std::vector<std::string>& columns, bool append = false);
  ~CsvSeries();
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(const CsvSeries&) = delete;

  // One row; the values in column order, printed with 17 significant digits (round-trip exact).
  void row(const std::vector<double>& values);
  // One row of text cells (quoted where they hold a comma or a quote; a line break becomes a space).
  void row(const std::vector<std::string>& cells);
  const std::string& path() const { return path_; }
  // Bytes in the file [B].
  std::uint64_t size();
  // On the disk (fsync): what a checkpoint counts on is there after a crash of the machine too.
  void sync();
  // Cuts the file back to `bytes` (a resumed run drops the rows written after its checkpoint); throws
  // OutputError when it is shorter.
  void truncate(std::uint64_t bytes);

 private:
  void check(bool ok, const char* what);
  void write_line(std::string line);
  std::string path_;
  std::size_t n_columns_;
  std::FILE* f_ = nullptr;
};

}  // namespace wavesph
