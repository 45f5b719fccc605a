// Natural frequencies of a uniform pinned-pinned shaft from the Timoshenko elements against
// the exact Timoshenko frequency equation, and the element's convergence rate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rotor/LinearRotorSystem.h"
#include "core/rotor/ModalAnalysis.h"
#include "core/rotor/RotorModel.h"

namespace rotorsim {
namespace {

constexpr double pi = std::numbers::pi;

RotorSpec pinnedShaft(double L, double D, double d, int elements) {
  RotorSpec s;
  ShaftSegmentSpec seg;
  seg.length = L;
  seg.section.outerDiameter = D;
  seg.section.boreDiameter = d;
  s.segments = {seg};
  BearingSpec a, b;
  a.position = 0.0;
  b.position = L;
  s.bearings = {a, b};
  s.maxElementLength = L / elements;
  s.damping.kind = StructuralDampingKind::None;
  return s;
}

// Exact Timoshenko frequency of mode n of a simply supported beam: with w = sin(n pi z/L)
// e^{i w t} the Timoshenko equations give the quadratic in w^2
//   (rho^2 I/(kappa G)) w^4 - (rho A + rho I (1 + E/(kappa G)) k^2) w^2 + E I k^4 = 0,
// k = n pi/L; the smaller root is the bending branch. S.M. Han, H. Benaroya & T. Wei,
// "Dynamics of transversely vibrating beams using four engineering theories", J. Sound Vib.
// 225 (1999) 935, Eq. (63) for the hinged-hinged Timoshenko beam.
double timoshenkoExactHz(const ShaftSection& s, double L, int n) {
  const double E = s.material.youngsModulus, rho = s.material.density;
  const double kG = s.shearCoefficient() * s.material.shearModulus();
  const double A = s.area(), I = s.areaMoment(), k = n * pi / L;
  const double a = rho * rho * I / kG;
  const double b = rho * A + rho * I * (1.0 + E / kG) * k * k;
  const double c = E * I * k * k * k * k;
  const double w2 = (b - std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
  return std::sqrt(w2) / (2.0 * pi);
}

// Euler-Bernoulli: f_n = n^2 pi / (2 L^2) sqrt(EI/(rho A)) (e.g. Friswell et al. 2010, Sect. 5.3).
double eulerBernoulliHz(const ShaftSection& s, double L, int n) {
  return n * n * pi / (2.0 * L * L) *
         std::sqrt(s.material.youngsModulus * s.areaMoment() / (s.material.density * s.area()));
}

// The FE frequencies at rest come in x/y pairs; return the n-th distinct one.
double feModeHz(const RotorSpec& spec, int n) {
  const RotorModel m = buildRotorModel(spec);
  const auto modes = dampedModes(linearRotorSystem(m, 0.0));
  return modes.at(2 * (n - 1)).frequencyHz;
}

TEST(ShaftSection, CowperShearCoefficient) {
  // Cowper (1966), Table 1: solid circle 6(1+nu)/(7+6nu); thin-walled tube 2(1+nu)/(4+3nu).
  ShaftSection s;
  s.outerDiameter = 0.01;
  EXPECT_NEAR(s.shearCoefficient(), 6.0 * 1.3 / (7.0 + 1.8), 1e-12);
  s.boreDiameter = 0.01 * (1.0 - 1e-7);
  EXPECT_NEAR(s.shearCoefficient(), 2.0 * 1.3 / (4.0 + 0.9), 1e-6);
}

TEST(TimoshenkoShaft, SlenderPinnedPinnedMatchesEulerBernoulli) {
  // L/D = 100: shear and rotary inertia lower f_n by ~(n pi r/L)^2 (1 + E/(kappa G))/2,
  // r = D/4: 1.2e-4 for n = 1, 1.1e-3 for n = 3.
  const RotorSpec spec = pinnedShaft(1.0, 0.01, 0.0, 40);
  const ShaftSection& s = spec.segments[0].section;
  for (int n = 1; n <= 3; ++n) {
    const double fe = feModeHz(spec, n);
    EXPECT_NEAR(fe / timoshenkoExactHz(s, 1.0, n), 1.0, 1e-5) << "mode " << n;
    EXPECT_NEAR(fe / eulerBernoulliHz(s, 1.0, n), 1.0, 2e-3) << "mode " << n;
  }
}

TEST(TimoshenkoShaft, StubbyPinnedPinnedShowsShear) {
  // L/D = 3, solid and hollow: the Timoshenko frequency sits well below Euler-Bernoulli and
  // the elements converge to the Timoshenko equation, not to Euler-Bernoulli. With the
  // interdependent interpolation the shear strain is constant per element, so where shear
  // matters the frequency error falls as h^2 (see the convergence test); Richardson
  // extrapolation of 16 and 32 elements with that rate removes the leading term.
  for (double bore : {0.0, 0.03}) {
    const RotorSpec s16 = pinnedShaft(0.15, 0.05, bore, 16), s32 = pinnedShaft(0.15, 0.05, bore, 32);
    const ShaftSection& s = s16.segments[0].section;
    for (int n = 1; n <= 3; ++n) {
      const double f16 = feModeHz(s16, n), f32 = feModeHz(s32, n);
      const double ft = timoshenkoExactHz(s, 0.15, n), fb = eulerBernoulliHz(s, 0.15, n);
      EXPECT_GE(f32, ft * (1.0 - 1e-9)) << "Rayleigh-Ritz upper bound, mode " << n;
      EXPECT_NEAR(f32 / ft, 1.0, 5e-3) << "mode " << n << " bore " << bore;
      EXPECT_NEAR((4.0 * f32 - f16) / 3.0 / ft, 1.0, 5e-5) << "mode " << n << " bore " << bore;
      EXPECT_LT(ft / fb, 0.95) << "mode " << n;  // the shear correction must show
    }
  }
}

double convergenceRate(double L, double D, int mode, int n0) {
  const ShaftSection s = pinnedShaft(L, D, 0.0, 1).segments[0].section;
  const double exact = timoshenkoExactHz(s, L, mode);
  const double e1 = feModeHz(pinnedShaft(L, D, 0.0, n0), mode) / exact - 1.0;
  const double e2 = feModeHz(pinnedShaft(L, D, 0.0, 2 * n0), mode) / exact - 1.0;
  EXPECT_GT(e2, 1e-9);  // still above round-off, so the rate means something
  return std::log2(e1 / e2);
}

TEST(TimoshenkoShaft, FrequencyConvergenceRate) {
  // Rayleigh-Ritz eigenvalue error is the square of the energy-norm error (Strang & Fix,
  // "An Analysis of the Finite Element Method", 1973, Sect. 6.3). Bending-dominated (slender):
  // quadratic rotation field, energy error O(h^2), frequency error O(h^4). Shear-dominated
  // (stubby): the element's shear strain is constant, energy error O(h), frequency O(h^2).
  EXPECT_NEAR(convergenceRate(1.0, 0.01, 2, 4), 4.0, 0.25);
  EXPECT_NEAR(convergenceRate(0.1, 0.05, 1, 16), 2.0, 0.25);
}

}  // namespace
}  // namespace rotorsim
