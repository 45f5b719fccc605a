#include "core/oil/OilProperties.h"

#include <cmath>
#include <stdexcept>

namespace rotorsim {
namespace {
constexpr double kWaltherOffset = 0.7;  // mm^2/s, ASTM D341
double loglog(double nu_m2s) { return std::log10(std::log10(nu_m2s * 1e6 + kWaltherOffset)); }
}  // namespace

WaltherConstants waltherFit(double T1, double nu1, double T2, double nu2) {
  if (!(T1 > 0 && T2 > 0 && T1 != T2 && nu1 > 0 && nu2 > 0))
    throw std::invalid_argument("waltherFit: need T1 != T2 > 0 and viscosities > 0");
  WaltherConstants w;
  w.B = (loglog(nu1) - loglog(nu2)) / (std::log10(T2) - std::log10(T1));
  w.A = loglog(nu1) + w.B * std::log10(T1);
  return w;
}

WaltherConstants waltherFit(const OilSpec& oil) {
  return waltherFit(313.15, oil.kinematicViscosity40, 373.15, oil.kinematicViscosity100);
}

double kinematicViscosity(const WaltherConstants& w, double T) {
  const double z = std::pow(10.0, std::pow(10.0, w.A - w.B * std::log10(T)));
  return (z - kWaltherOffset) * 1e-6;
}

double oilDensity(const OilSpec& oil, double T) {
  return oil.density15 * (1.0 - oil.densityCoefficient * (T - 288.15));
}

}  // namespace rotorsim
