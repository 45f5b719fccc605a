// A bearing's operating point at a rotor speed: table temperatures -> oil -> clearances.
#include <gtest/gtest.h>

#include "core/InputError.h"
#include "core/oil/OperatingPoint.h"

namespace rotorsim {
namespace {

TEST(OperatingPoint, ComposesTableOilAndExpansion) {
  // One row at 1000 Hz: inner film 40 degC and outer film 100 degC are the two D341 input
  // temperatures, so eta = nu * rho is known by hand: 60e-6 * 850 (1 - 6.4e-4 * 25) =
  // 0.050184 Pa s and 10.5e-6 * 850 (1 - 6.4e-4 * 85) = 8.43948e-3 Pa s. Solids: shaft
  // 100, ring 80, housing 50 degC -> c_i = 7.643365 um, c_a = 27.779925 um (the hand
  // calculation of ThermalClearanceTest).
  const auto table = parseTemperatureTable(
      "rotor_speed_Hz,inner_film_C,outer_film_C,shaft_C,ring_C,housing_C\n"
      "500,40,100,100,80,50\n1000,40,100,100,80,50\n", "t.csv");
  const BearingOperatingPoint op = operatingPointAt(OilModel{}, table, ClearanceSpec{}, 1000.0);
  EXPECT_NEAR(op.inner.dynamicViscosity, 0.050184, 1e-9);
  EXPECT_NEAR(op.outer.dynamicViscosity, 10.5e-6 * 850.0 * (1 - 6.4e-4 * 85), 1e-12);
  EXPECT_NEAR(op.outer.dynamicViscosity, 8.43948e-3, 1e-8);
  EXPECT_NEAR(op.inner.density, 836.4, 1e-9);
  EXPECT_NEAR(op.inner.clearance * 1e6, 7.643365, 1e-9);
  EXPECT_NEAR(op.outer.clearance * 1e6, 27.779925, 1e-9);
  EXPECT_DOUBLE_EQ(op.inner.temperature, 313.15);
  EXPECT_THROW(operatingPointAt(OilModel{}, table, ClearanceSpec{}, 1200.0), InputError);
}

}  // namespace
}  // namespace rotorsim
