#include "io/csv_table.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wavesph {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = line.find(',', from);
    cells.push_back(line.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos) return cells;
    from = comma + 1;
  }
}

// The number in `cell` (surrounding blanks allowed); NaN for an empty cell; false if it is not one.
bool parse_number(const std::string& cell, double& v) {
  const std::size_t a = cell.find_first_not_of(" \t\r");
  if (a == std::string::npos) {
    v = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const char* begin = cell.c_str() + a;
  char* end = nullptr;
  v = std::strtod(begin, &end);
  if (end == begin) return false;
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  return *end == '\0';
}

}  // namespace

const std::vector<double>& CsvTable::operator[](const std::string& column) const {
  const auto it = data.find(column);
  if (it == data.end()) throw InputError(fmt::format("{}: no column '{}'", path, column));
  return it->second;
}

CsvTable read_csv_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the file", path));
  CsvTable csv;
  csv.path = path;
  std::vector<std::vector<double>*> cols;
  std::string line, short_line;
  std::size_t line_no = 0, short_line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = split(line);
    if (cols.empty()) {
      for (const std::string& c : cells) {
        if (csv.data.count(c)) throw InputError(fmt::format("{}:{}: column '{}' appears twice", path, line_no, c));
        csv.columns.push_back(c);
        cols.push_back(&csv.data[c]);
      }
      continue;
    }
    if (short_line_no) {
      throw InputError(
          fmt::format("{}:{}: {} cells for {} columns", path, short_line_no, split(short_line).size(), cols.size()));
    }
    if (cells.size() < cols.size()) {  // an error unless it is the last line
      short_line = line;
      short_line_no = line_no;
      continue;
    }
    if (cells.size() > cols.size()) {
      throw InputError(fmt::format("{}:{}: {} cells for {} columns", path, line_no, cells.size(), cols.size()));
    }
    for (std::size_t k = 0; k < cells.size(); ++k) {
      double v = 0;
      if (!parse_number(cells[k], v)) {
        throw InputError(
            fmt::format("{}:{}: column '{}': '{}' is not a number", path, line_no, csv.columns[k], cells[k]));
      }
      cols[k]->push_back(v);
    }
    csv.lines.push_back(line_no);
  }
  if (cols.empty()) throw InputError(fmt::format("{}: no header row", path));
  return csv;
}

}  // namespace wavesph
