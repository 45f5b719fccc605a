#include "core/runup/ContactLaw.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/InputError.h"

namespace rotorsim {

double lineContactStiffness(double youngsModulus, double poissonRatio, double length) {
  const double eStar = youngsModulus / (2.0 * (1.0 - poissonRatio * poissonRatio));
  return eStar * length;
}

namespace {
// G(v) alpha^2 = z - ln(1 + z), z = alpha v.
double gScaled(double z) { return z - std::log1p(z); }
}  // namespace

double restitutionSpeedRatio(double alpha, double impactSpeed) {
  const double z = alpha * impactSpeed;
  if (z <= 0.0) return 1.0;
  // Exit: find w = alpha |v_out| in (0, 1) with gScaled(-w) = gScaled(z); gScaled(-w) rises
  // from 0 to infinity on (0, 1). Bisection: robust, and only run when setting parameters.
  const double target = gScaled(z);
  double lo = 0.0, hi = 1.0;
  if (gScaled(-(1.0 - 1e-15)) < target) return 0.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gScaled(-mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi) / z;
}

double huntCrossleyDamping(double restitution, double impactSpeed) {
  if (!(restitution > 0.0 && restitution <= 1.0) || !(impactSpeed > 0.0))
    throw InputError(fmt::format(
        "contact: restitution = {} at impact speed {}: must be in (0, 1] and speed > 0 [m/s]",
        restitution, impactSpeed));
  if (restitution == 1.0) return 0.0;
  // restitutionSpeedRatio falls monotonically with alpha: bisection on alpha v in (0, zMax).
  double lo = 0.0, hi = 1.0;
  while (restitutionSpeedRatio(hi / impactSpeed, impactSpeed) > restitution) hi *= 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (restitutionSpeedRatio(mid / impactSpeed, impactSpeed) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi) / impactSpeed;
}

void ContactParameters::validate(const std::string& where) const {
  auto bad = [&](const char* key, double v, const char* range) {
    throw InputError(fmt::format("{}: contact.{} = {}: must be {}", where, key, v, range));
  };
  if (!(roughnessOverlap >= 0.0) || !std::isfinite(roughnessOverlap))
    bad("roughness_overlap", roughnessOverlap, ">= 0 [m]");
  if (!(stiffness > 0.0) || !std::isfinite(stiffness)) bad("stiffness", stiffness, "> 0 [N/m]");
  if (!(friction >= 0.0) || !std::isfinite(friction)) bad("friction", friction, ">= 0 [-]");
  if (!(damping >= 0.0) || !std::isfinite(damping)) bad("damping", damping, ">= 0 [s/m]");
  if (!(slipSpeed > 0.0) || !std::isfinite(slipSpeed)) bad("slip_speed", slipSpeed, "> 0 [m/s]");
}

ContactLoad contactLoad(const ContactParameters& p, const ContactInput& in) {
  ContactLoad out;
  const double em = in.eccentricity.norm();
  out.penetration = em - (in.clearance - p.roughnessOverlap);
  if (!(out.penetration > 0.0) || em == 0.0) return out;
  out.inContact = true;

  const Eigen::Vector2d n = in.eccentricity / em;
  const Eigen::Vector2d t(-n.y(), n.x());  // z x n
  const double delta = out.penetration;
  const double deltaRate = in.eccentricityRate.dot(n);
  out.normalForce = std::max(0.0, p.stiffness * delta * (1.0 + p.damping * deltaRate));

  // Surface speeds at P = C_inner + R_inner n along t: inner spins about its centre; the outer
  // body's point at P sits R_inner + |e| from its centre; plus the centres' relative motion.
  const double outerLever = in.innerRadius + em;
  out.slidingSpeed =
      in.eccentricityRate.dot(t) + in.innerSpin * in.innerRadius - in.outerSpin * outerLever;
  const double f = -p.friction * out.normalForce * std::tanh(out.slidingSpeed / p.slipSpeed);

  out.forceOnInner = -out.normalForce * n + f * t;
  out.torqueOnInner = in.innerRadius * f;  // (R_inner n x f t)_z
  out.torqueOnOuter = -outerLever * f;     // (outerLever n x (-f t))_z
  return out;
}

}  // namespace rotorsim
