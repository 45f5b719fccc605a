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

#include "core/io/CsvTimeseries.h"

namespace rotorsim {
namespace {

TEST(TimeseriesCsv, MainChannelsMatchTheSample) {
  RunLayout l;
  l.dofNames = {"S2.x", "S2.y", "B1.x"};
  l.ringNames = {"B1.ring"};
  l.filmNames = {"B1.inner"};
  l.filmCellsCircumferential = {4};
  l.filmCellsAxial = {2};
  const auto path = std::filesystem::temp_directory_path() / "rotorsim_timeseries_test.csv";
  {
    TimeseriesCsvWriter w(path.string(), l, {"S2.y"});
    RunSample s = RunSample::sizedFor(l);
    s.time = 0.25;
    s.rotorSpeed = 466.35;
    s.dof = {1e-6, -2.5e-6, 3e-6};
    s.ringSpeed = {140.1};
    s.filmForceX = {1.5};
    s.filmForceY = {-0.5};
    s.minGap = {1.2e-6};
    s.maxPressure = {2.5e6};
    s.minFraction = {0.85};
    s.minPatchFraction = {0.9};
    s.maxPatchPressure = {1.5e6};
    s.contact = {1};
    s.clearance = {8.5e-6};
    s.viscosity = {0.0107};
    s.temperature = {353.15};
    w.append(s);
  }
  const auto t = readCsvFile(path.string());
  std::filesystem::remove(path);
  const std::vector<std::string> header = {"time_s", "rotor_speed_Hz", "S2.y", "B1.ring.speed_Hz",
                                           "B1.inner.force_x_N", "B1.inner.force_y_N",
                                           "B1.inner.h_min_m", "B1.inner.p_max_Pa",
                                           "B1.inner.F_min", "B1.inner.F_min_patch",
                                           "B1.inner.p_max_patch_Pa", "B1.inner.contact", "B1.inner.clearance_m",
                                           "B1.inner.viscosity_Pa_s", "B1.inner.temperature_K"};
  EXPECT_EQ(t.header, header);
  ASSERT_EQ(t.rows.size(), 1u);
  const std::vector<double> row = {0.25, 466.35, -2.5e-6, 140.1, 1.5, -0.5, 1.2e-6, 2.5e6, 0.85, 0.9, 1.5e6, 1.0,
                                   8.5e-6, 0.0107, 353.15};
  EXPECT_EQ(t.rows[0], row);
  EXPECT_THROW(TimeseriesCsvWriter("/tmp/x.csv", l, {"S9.x"}), InputError);
}

}  // namespace
}  // namespace rotorsim
