// Generic CSV table reading and writing (core/io/CsvTable, CsvWriter).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/InputError.h"
#include "core/io/CsvTable.h"
#include "core/io/CsvWriter.h"

namespace rotorsim {
namespace {

TEST(CsvTable, ParsesCommentsBlankLinesAndLineNumbers) {
  const auto t = parseCsv("# c\n\na, b\n1, 2.5\n\n-3e-6,4\n", "x.csv");
  ASSERT_EQ(t.header.size(), 2u);
  EXPECT_EQ(t.header[1], "b");
  EXPECT_EQ(t.headerLine, 3);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.rows[1][0], -3e-6);
  EXPECT_EQ(t.rowLine[1], 6);
  EXPECT_EQ(csvColumn(t, "b"), 1);
  EXPECT_THROW(csvColumn(t, "c"), InputError);
}

TEST(CsvTable, RejectsNonFiniteAndDuplicates) {
  EXPECT_THROW(parseCsv("a\nnan\n", "x.csv"), InputError);
  EXPECT_THROW(parseCsv("a\n1e999\n", "x.csv"), InputError);
  EXPECT_THROW(parseCsv("a,a\n1,2\n", "x.csv"), InputError);
  EXPECT_THROW(parseCsv("a,b\n1,\n", "x.csv"), InputError);
}

TEST(CsvWriter, RoundTripsDoublesExactly) {
  // %.17g is enough digits to round-trip any IEEE double (IEEE 754-2008, §5.12.2).
  const auto path = std::filesystem::temp_directory_path() / "rotorsim_csvwriter_test.csv";
  const std::vector<double> row = {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23};
  {
    CsvWriter w(path.string(), {"a", "b", "c", "d"});
    w.writeRow(row);
    w.writeRow(row);
  }
  const auto t = readCsvFile(path.string());
  ASSERT_EQ(t.rows.size(), 2u);
  for (std::size_t i = 0; i < row.size(); ++i) EXPECT_EQ(t.rows[1][i], row[i]);
  std::filesystem::remove(path);
  EXPECT_THROW(CsvWriter("/nonexistent/dir/x.csv", {"a"}), InputError);
}

}  // namespace
}  // namespace rotorsim
