#include "core/rotor/UnbalanceResponse.h"

#include <cmath>

namespace rotorsim {

Eigen::VectorXcd unbalanceForceAmplitude(const RotorModel& model, const LinearRotorSystem& sys) {
  using cd = std::complex<double>;
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(sys.dofCount);
  const double w2 = sys.speed * sys.speed;
  for (const auto& u : model.unbalances) {
    const cd a = u.amount * w2 * std::polar(1.0, u.phase);
    if (u.dofX >= 0) f(u.dofX) += a;
    if (u.dofY >= 0) f(u.dofY) += cd(0.0, -1.0) * a;
  }
  return f;
}

Eigen::VectorXcd unbalanceResponse(const RotorModel& model, const LinearRotorSystem& sys) {
  using cd = std::complex<double>;
  const double w = sys.speed;
  const Eigen::MatrixXcd Z = (sys.stiffness - w * w * sys.mass).cast<cd>() + cd(0.0, w) * sys.damping.cast<cd>();
  return Z.partialPivLu().solve(unbalanceForceAmplitude(model, sys));
}

OrbitAmplitude orbitAmplitude(const Eigen::VectorXcd& response, int dofX, int dofY) {
  using cd = std::complex<double>;
  const cd x = dofX >= 0 ? response(dofX) : cd(0.0), y = dofY >= 0 ? response(dofY) : cd(0.0);
  OrbitAmplitude o;
  o.amplitudeX = std::abs(x);
  o.phaseX = std::arg(x);
  o.amplitudeY = std::abs(y);
  o.phaseY = std::arg(y);
  // x + i y = e^{i W t} (x^ + i y^)/2 + e^{-i W t} conj(x^ - i y^)/2: forward and backward
  // circles of radii |x^ + i y^|/2 and |x^ - i y^|/2.
  const cd i(0.0, 1.0);
  o.forwardRadius = 0.5 * std::abs(x + i * y);
  o.backwardRadius = 0.5 * std::abs(x - i * y);
  return o;
}

}  // namespace rotorsim
