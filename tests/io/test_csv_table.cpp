// Reading series back: comments, absent values, a half-written last line, and the errors on a bad file.
#include "io/csv_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace wavesph {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::filesystem::path d = std::filesystem::path(WAVESPH_TEST_OUTPUT) / "csv_table";
  std::filesystem::create_directories(d);
  const std::string path = (d / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    read_csv_table(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, ColumnsCommentsAbsentValuesAndAHalfWrittenLastLine) {
  const std::string path = write("good.csv", "# a comment\nt,F1,p@0.19100\n0,1.5,nan\n\n0.01, 2e3 ,\n0.02,7\n");
  const CsvTable t = read_csv_table(path);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"t", "F1", "p@0.19100"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t["F1"][1], 2000.0);
  EXPECT_TRUE(std::isnan(t["p@0.19100"][0]) && std::isnan(t["p@0.19100"][1]));
  EXPECT_TRUE(t.has("t") && !t.has("F2"));
  try {
    (void)t["F2"];
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": no column 'F2'");
  }
}

TEST(CsvTable, BadFilesAreNamedWithTheLine) {
  EXPECT_EQ(error_of(write("short.csv", "t,a\n0,1\n1\n2,3\n")),
            write("short.csv", "t,a\n0,1\n1\n2,3\n") + ":3: 1 cells for 2 columns");
  const std::string bad = write("bad.csv", "t,a\n0,1\n1,x2\n");
  EXPECT_EQ(error_of(bad), bad + ":3: column 'a': 'x2' is not a number");
  const std::string twice = write("twice.csv", "t,a,a\n");
  EXPECT_EQ(error_of(twice), twice + ":1: column 'a' appears twice");
  const std::string none = write("none.csv", "# nothing\n");
  EXPECT_EQ(error_of(none), none + ": no header row");
  EXPECT_EQ(error_of(none + ".missing"), none + ".missing: cannot open the file");
}

}  // namespace
}  // namespace wavesph
