#include "core/runup/RecordedState.h"

#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "core/InputError.h"

namespace rotorsim {

RecordedState stateFromRecord(const RunUpSimulation& sim, const RunTimeseries& series, std::size_t k) {
  const RunUpSystem& system = sim.system();
  const Eigen::MatrixXd& T = sim.reduced().transform;
  const int n = static_cast<int>(T.rows()), r = static_cast<int>(T.cols()), rings = system.bearingCount();
  const std::size_t columns = static_cast<std::size_t>(n + 2 * rings);
  if (k >= series.samples) throw InputError(fmt::format("recorded state: sample {} of {}", k, series.samples));
  if (series.dof.size() != series.samples * columns || series.dofVelocity.size() != series.dof.size() ||
      series.ringSpeed.size() != series.samples * static_cast<std::size_t>(rings))
    throw InputError(fmt::format("recorded state: the run has {} dof columns and {} rings (with their velocities); "
                                 "this rotor has {} shaft dofs and {} rings",
                                 series.samples ? series.dof.size() / series.samples : 0,
                                 series.samples ? series.ringSpeed.size() / series.samples : 0, n, rings));
  RecordedState out;
  out.time = series.time[k];
  out.y.assign(system.dimension(), 0.0);
  const Eigen::Map<const Eigen::VectorXd> q(series.dof.data() + k * columns, n);
  const Eigen::Map<const Eigen::VectorXd> v(series.dofVelocity.data() + k * columns, n);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(T);
  const Eigen::VectorXd eta = qr.solve(q), etaDot = qr.solve(v);
  const double scale = q.norm();
  out.shaftResidual = scale > 0.0 ? (T * eta - q).norm() / scale : 0.0;
  if (!(out.shaftResidual <= 1e-8))
    throw InputError(fmt::format("recorded state: the shaft's recorded dofs are not a state of this rotor (|T eta - "
                                 "q| / |q| = {:.2e}, above 1e-8): the run was made with other shaft data",
                                 out.shaftResidual));
  for (int i = 0; i < r; ++i) {
    out.y[i] = eta[i];
    out.y[r + i] = etaDot[i];
  }
  for (int b = 0; b < rings; ++b) {
    const int o = system.ringOffset(b);
    const double* row = series.dof.data() + k * columns + n + 2 * b;
    const double* rowV = series.dofVelocity.data() + k * columns + n + 2 * b;
    out.y[o] = row[0];
    out.y[o + 1] = row[1];
    out.y[o + 2] = rowV[0];
    out.y[o + 3] = rowV[1];
    const auto spin = [&](std::size_t j) { return 2 * std::numbers::pi * series.ringSpeed[j * rings + b]; };
    out.y[o + 4] = spin(k);
    double angle = 0.0;
    for (std::size_t j = 1; j <= k; ++j) angle += 0.5 * (spin(j - 1) + spin(j)) * (series.time[j] - series.time[j - 1]);
    out.y[o + 5] = angle;
  }
  return out;
}

}  // namespace rotorsim
