#include "core/oil/OperatingPoint.h"

namespace rotorsim {

BearingOperatingPoint operatingPointAt(const OilModel& oil, const TemperatureTable& table,
                                       const ClearanceSpec& spec, double rotorSpeedHz) {
  BearingOperatingPoint op;
  op.temperatures = temperaturesAt(table, rotorSpeedHz);
  const Clearances c = thermalClearances(spec, op.temperatures);
  auto film = [&oil](double T, double clearance) {
    return FilmConditions{T, oil.dynamicViscosity(T), oil.density(T), clearance};
  };
  op.inner = film(op.temperatures.innerFilm, c.inner);
  op.outer = film(op.temperatures.outerFilm, c.outer);
  return op;
}

}  // namespace rotorsim
