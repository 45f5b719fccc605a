// Frequency-domain unbalance response of a finite-element rotor: a disk at mid-span of a
// pinned-pinned, nearly massless Timoshenko shaft. By symmetry the disk translates without
// tilting, so it is a Jeffcott rotor with k = 1/(L^3/(48EI) + L/(4 kGA)) (unit-load method,
// bending + shear): R = u W^2 / (k - m W^2), forward circular (Jeffcott 1919; Friswell et al.
// 2010, Sect. 3.5), whatever the gyroscopic moments (the disk does not tilt).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rotor/LinearRotorSystem.h"
#include "core/rotor/RotorModel.h"
#include "core/rotor/UnbalanceResponse.h"

namespace rotorsim {
namespace {

TEST(UnbalanceResponse, MidSpanDiskOnTimoshenkoShaft) {
  constexpr double pi = std::numbers::pi;
  const double L = 0.4, D = 0.015, m = 2.0, u = 2e-5;
  RotorSpec spec;
  ShaftSegmentSpec seg;
  seg.length = L;
  seg.section.outerDiameter = D;
  seg.section.material.density = 7.85;  // 0.55 g of shaft against the 2 kg disk
  spec.segments = {seg};
  BearingSpec b1, b2;
  b1.position = 0.0;
  b2.position = L;
  spec.bearings = {b1, b2};
  DiskSpec disk;
  disk.position = L / 2;
  disk.mass = m;
  disk.polarInertia = 0.03;
  disk.diametralInertia = 0.02;
  spec.disks = {disk};
  spec.unbalances = {{L / 2, u, 0.4}};
  spec.maxElementLength = L / 6;
  spec.damping.kind = StructuralDampingKind::None;
  const RotorModel model = buildRotorModel(spec);
  const ShaftSection& s = seg.section;
  const double EI = s.material.youngsModulus * s.areaMoment();
  const double kGA = s.shearCoefficient() * s.material.shearModulus() * s.area();
  const double k = 1.0 / (L * L * L / (48 * EI) + L / (4 * kGA));
  const int node = findNode(model, L / 2);
  ASSERT_GE(node, 0);
  const auto& dofs = model.nodeDofs[node];
  for (double f : {20.0, 60.0, 120.0, 300.0}) {
    const double W = 2 * pi * f;
    const Eigen::VectorXcd q = unbalanceResponse(model, linearRotorSystem(model, W));
    const double R = u * W * W / (k - m * W * W);
    const OrbitAmplitude o = orbitAmplitude(q, dofs[DofX], dofs[DofY]);
    EXPECT_NEAR(o.forwardRadius / std::abs(R), 1.0, 1e-3) << f;  // shaft mass: ~3e-4
    EXPECT_LT(o.backwardRadius, 1e-9 * std::abs(R));
    // In phase with the unbalance below the critical speed, opposite above it.
    EXPECT_NEAR(std::remainder(o.phaseX - 0.4 - (R > 0 ? 0.0 : pi), 2 * pi), 0.0, 1e-6) << f;
    EXPECT_LT(std::abs(q(dofs[DofThetaX])) + std::abs(q(dofs[DofThetaY])), 1e-9 * std::abs(R) / L);
  }
}

}  // namespace
}  // namespace rotorsim
