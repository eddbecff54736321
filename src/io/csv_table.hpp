// Reading a CSV file with a header row into columns of numbers: the series of a run directory
// (io/csv_series.hpp writes them) and reference data. Errors are InputErrors naming the file (and line).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace wavesph {

struct CsvTable {
  std::string path;
  std::vector<std::string> columns;                 // in file order
  std::map<std::string, std::vector<double>> data;  // column name → values, one per row
  std::vector<std::size_t> lines;                   // the file's line number of each row (from 1)

  bool has(const std::string& column) const { return data.count(column) != 0; }
  // The column; InputError "PATH: no column 'NAME'" when there is none.
  const std::vector<double>& operator[](const std::string& column) const;
  std::size_t rows() const { return data.empty() ? 0 : data.begin()->second.size(); }
};

// Blank lines and lines starting with '#' are skipped; an empty cell or "nan" reads as NaN. A last line
// with fewer cells than the header (a run still writing it) is dropped; any other row with the wrong
// number of cells, or a cell that is not a number, is an InputError "PATH:LINE: …".
CsvTable read_csv_table(const std::string& path);

}  // namespace wavesph
