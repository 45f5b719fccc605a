// Temperature table over rotor speed: CSV parsing, interpolation, errors with file:line.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/InputError.h"
#include "core/oil/TemperatureTable.h"

namespace rotorsim {
namespace {

const std::string kHeader = "rotor_speed_Hz,inner_film_C,outer_film_C,shaft_C,ring_C,housing_C\n";

std::string errorOf(const std::string& text) {
  try {
    parseTemperatureTable(text, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TemperatureTable, LinearInterpolationAndKelvin) {
  // Halfway between 1000 Hz (60 degC) and 2000 Hz (100 degC) lies 80 degC = 353.15 K;
  // a quarter of the way, 70 degC.
  const auto t = parseTemperatureTable(
      "# comment\n" + kHeader + "1000,60,50,55,52,40\n2000,100,70,90,80,45\n", "t.csv");
  const auto mid = temperaturesAt(t, 1500.0);
  EXPECT_NEAR(mid.innerFilm, 353.15, 1e-12);
  EXPECT_NEAR(mid.outerFilm, 333.15, 1e-12);
  EXPECT_NEAR(mid.shaft, 345.65, 1e-12);
  EXPECT_NEAR(mid.ring, 339.15, 1e-12);
  EXPECT_NEAR(mid.housing, 315.65, 1e-12);
  EXPECT_NEAR(temperaturesAt(t, 1250.0).innerFilm, 343.15, 1e-12);
  // The end points are inside the table.
  EXPECT_NEAR(temperaturesAt(t, 1000.0).innerFilm, 333.15, 1e-12);
  EXPECT_NEAR(temperaturesAt(t, 2000.0).innerFilm, 373.15, 1e-12);
}

TEST(TemperatureTable, SpeedOutsideTableNamesFileAndRange) {
  const auto t = parseTemperatureTable(kHeader + "1000,60,50,55,52,40\n2000,100,70,90,80,45\n",
                                       "t.csv");
  try {
    temperaturesAt(t, 2500.0);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t.csv"), std::string::npos) << m;
    EXPECT_NE(m.find("[1000, 2000]"), std::string::npos) << m;
  }
  EXPECT_THROW(temperaturesAt(t, 999.0), InputError);
  EXPECT_THROW(requireCoverage(t, 333.0, 1500.0), InputError);
  EXPECT_NO_THROW(requireCoverage(t, 1000.0, 2000.0));
}

TEST(TemperatureTable, BadTablesAreInputErrorsWithFileAndLine) {
  // Missing column (header on line 1).
  EXPECT_NE(errorOf("rotor_speed_Hz,inner_film_C,outer_film_C,shaft_C,ring_C\n1,2,3,4,5\n")
                .find("t.csv:1: missing column 'housing_C'"),
            std::string::npos);
  // Non-monotone speed on line 3.
  EXPECT_NE(errorOf(kHeader + "1000,60,50,55,52,40\n900,100,70,90,80,45\n").find("t.csv:3:"),
            std::string::npos);
  // Repeated speed is not strictly increasing either.
  EXPECT_NE(errorOf(kHeader + "1000,60,50,55,52,40\n1000,100,70,90,80,45\n").find("t.csv:3:"),
            std::string::npos);
  // Non-numeric value on line 2, the message names the column.
  EXPECT_NE(errorOf(kHeader + "1000,hot,50,55,52,40\n").find("t.csv:2: column 'inner_film_C'"),
            std::string::npos);
  // Missing field.
  EXPECT_NE(errorOf(kHeader + "1000,60,50,55,52\n").find("t.csv:2:"), std::string::npos);
  // Empty file and header only.
  EXPECT_NE(errorOf("").find("t.csv"), std::string::npos);
  EXPECT_NE(errorOf("# only a comment\n" + kHeader).find("t.csv:2: no data rows"),
            std::string::npos);
  // Unreadable file.
  EXPECT_THROW(readTemperatureTable("/nonexistent/dir/t.csv"), InputError);
}

TEST(TemperatureTable, DefaultAssetCoversRunUpAndFollowsItsStatedReasoning) {
  // assets/temperatures_default.csv must cover the paper's run-up (333..3000 Hz, Sect. 3),
  // start at the supply temperature T_in = 310 K at standstill, and keep the ordering its
  // header argues: inner film hottest, then shaft, ring, outer film, housing; rising with speed.
  const auto path =
      std::filesystem::path(__FILE__).parent_path() / "../../../assets/temperatures_default.csv";
  const auto t = readTemperatureTable(path.string());
  EXPECT_NO_THROW(requireCoverage(t, 333.0, 3000.0));
  EXPECT_NEAR(temperaturesAt(t, 0.0).innerFilm, 310.0, 1e-9);
  for (std::size_t k = 1; k < t.rows.size(); ++k) {
    const auto& r = t.rows[k];
    EXPECT_GT(r.innerFilm, r.shaft);
    EXPECT_GT(r.shaft, r.ring);
    EXPECT_GT(r.ring, r.outerFilm);
    EXPECT_GT(r.outerFilm, r.housing);
    EXPECT_GT(r.innerFilm, t.rows[k - 1].innerFilm);
  }
}

}  // namespace
}  // namespace rotorsim
