// Structural damping of the shaft: Rayleigh and modal, at rest, on a pinned-pinned shaft.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rotor/LinearRotorSystem.h"
#include "core/rotor/ModalAnalysis.h"
#include "core/rotor/RotorModel.h"

namespace rotorsim {
namespace {

RotorSpec dampedShaft(StructuralDampingKind kind) {
  RotorSpec s;
  ShaftSegmentSpec seg;
  seg.length = 0.5;
  seg.section.outerDiameter = 0.02;
  s.segments = {seg};
  BearingSpec a, b;
  a.position = 0.0;
  b.position = 0.5;
  s.bearings = {a, b};
  s.maxElementLength = 0.05;
  s.damping.kind = kind;
  s.damping.ratio = 0.02;
  return s;
}

TEST(StructuralDamping, RayleighRatioFollowsItsFormula) {
  // Proportional damping keeps the undamped modes; each has zeta = alpha/(2w) + beta w/2
  // (Chopra, "Dynamics of Structures", Sect. 11.4), equal to the target at the first two
  // distinct frequencies, which the builder picks when none are given.
  const RotorModel m = buildRotorModel(dampedShaft(StructuralDampingKind::Rayleigh));
  ASSERT_EQ(m.dampingFrequencies.size(), 2u);
  const auto modes = dampedModes(linearRotorSystem(m, 0.0), 8);
  ASSERT_GE(modes.size(), 8u);
  for (const auto& md : modes) {
    const double wn = std::abs(md.eigenvalue);  // undamped natural frequency
    EXPECT_NEAR(md.dampingRatio, m.rayleighAlpha / (2 * wn) + m.rayleighBeta * wn / 2, 1e-9);
  }
  EXPECT_NEAR(modes[0].dampingRatio, 0.02, 1e-9);  // modes 1-2: the first pair
  EXPECT_NEAR(modes[2].dampingRatio, 0.02, 1e-9);  // modes 3-4: the second
  EXPECT_NEAR(std::abs(modes[0].eigenvalue) / (2 * std::numbers::pi), m.dampingFrequencies[0], 1e-6 * m.dampingFrequencies[0]);
}

TEST(StructuralDamping, ModalRatioOnEveryMode) {
  // C = M (sum 2 zeta w_i phi_i phi_i^T) M gives phi_i^T C phi_j = 2 zeta w_i delta_ij: every
  // mode of the non-rotating rotor has exactly the target ratio (Chopra, Sect. 11.5).
  const RotorModel m = buildRotorModel(dampedShaft(StructuralDampingKind::Modal));
  const auto modes = dampedModes(linearRotorSystem(m, 0.0), 30);
  ASSERT_GE(modes.size(), 30u);
  for (const auto& md : modes) EXPECT_NEAR(md.dampingRatio, 0.02, 1e-8);
}

}  // namespace
}  // namespace rotorsim
