// The state rebuilt from a recorded sample (core/runup/RecordedState.h), against the state the
// integrator itself holds at that instant:
// - the shaft's reduced coordinates and velocities, the rings' centres, velocities and spins
//   to rounding (q = T eta is recorded and T has full column rank);
// - the ring angle, which is not recorded (the trapezoidal integral of the recorded spins),
//   within a thousandth of a film cell: what places the supply holes on the grid;
// - columns of another rotor are bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/InputError.h"
#include "core/config/RotorConfig.h"
#include "core/runup/RecordedState.h"
#include "core/runup/RunUpSimulation.h"

namespace rotorsim {
namespace {

TEST(RecordedState, RebuildsTheIntegratorsStateFromASample) {
  const RotorConfig cfg = defaultRotorConfig();
  RunUpSimulation sim(buildModel(cfg), cfg.runUp, runUpProfileFor(cfg), defaultTemperatureTable());
  sim.start();
  RunSample s = RunSample::sizedFor(sim.layout());
  RunTimeseries series;
  sim.fillSample(s);
  appendSample(series, s);
  const double dt = 1.0 / cfg.runUp.sampleRate;
  for (int k = 1; k <= 120; ++k) {
    sim.advanceTo(k * dt);
    sim.fillSample(s);
    appendSample(series, s);
  }
  const std::vector<double> truth = sim.state();
  const RecordedState r = stateFromRecord(sim, series, series.samples - 1);
  ASSERT_EQ(r.y.size(), truth.size());
  EXPECT_DOUBLE_EQ(r.time, sim.time());
  EXPECT_LT(r.shaftResidual, 1e-13);

  const int n = sim.reduced().size();
  auto blockScale = [&](int from, int to) {
    double m = 0.0;
    for (int i = from; i < to; ++i) m = std::max(m, std::abs(truth[i]));
    return m;
  };
  const double eta = blockScale(0, n), etaDot = blockScale(n, 2 * n);
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(r.y[i], truth[i], 1e-12 * eta) << "eta " << i;
    EXPECT_NEAR(r.y[n + i], truth[n + i], 1e-12 * etaDot) << "eta' " << i;
  }
  const int rings = sim.system().bearingCount();
  ASSERT_EQ(rings, 2);
  for (int b = 0; b < rings; ++b) {
    const int o = sim.system().ringOffset(b);
    for (int c = 0; c < 5; ++c) EXPECT_NEAR(r.y[o + c], truth[o + c], 1e-14 * std::abs(truth[o + c]) + 1e-300) << "ring " << b << " component " << c;
    // The angle only places the supply holes on the films' grids: within a thousandth of
    // the inner film's cell the films see the same holes. (Measured: 5e-6 rad after 120
    // samples, not the trapezoid's second-order error: the spin's first microseconds from the
    // torque balance are faster than a sample interval.)
    const double cell = 2 * M_PI / cfg.runUp.innerCellsCircumferential;
    EXPECT_LT(std::abs(r.y[o + 5] - truth[o + 5]), 1e-3 * cell) << "ring " << b << " angle " << truth[o + 5] << " rad";
    EXPECT_GT(truth[o + 5], 0.1) << "the ring has turned";
  }

  RunTimeseries other = series;
  other.dof.resize(other.dof.size() - other.samples);  // one column fewer per row
  EXPECT_THROW(stateFromRecord(sim, other, 0), InputError);
}

}  // namespace
}  // namespace rotorsim
