#pragma once
// A synthetic run-up written through RunFileWriter with known content, for the tests of
// the analysis, the figures from a run and the study report. Everything is a closed form:
//
//   ramp      f(t) = f0 + r t, 333 -> 3000 Hz in `duration` s (paper Sect. 3), fs = 10 kHz
//   1X        at every plane: the Jeffcott unbalance response 1 um * r^2/sqrt((1-r^2)^2+(2 zeta r)^2)
//             with f_n = 1120 Hz, zeta = 0.05: peak at f_n/sqrt(1 - 2 zeta^2) = 1122.8 Hz
//   branch 1  a whip locked at 250 Hz, 3 um, forward, between whip1From and whip1To
//   branch 2  a 0.42X whirl, 4 um, forward, between whip2From and whip2To
//   branch 3  bearing planes only: a 0.30X whirl, 2 um, from 2500 Hz to the top speed
//   S1, S3    half the S2 signal; bearing planes B1, B2: shaft = ring + relative motion
//   ring      e_R = 0.2 c_a(t) (cos, sin)(1X phase) + the branches (1-3, moving both bodies)
//   journal   e_S - e_R = eps_S c_i(t) (cos, sin)(1X phase), eps_S = 0.3, and 0.7 inside
//             branch 2: eps_S is exactly that when Eq. 17 uses the operating clearance;
//             eps_FRB = 0.2 exactly where no branch is active (below whip1From)
//   clearance c_i(t) = 8.5 um (1 - 0.02 t/T), c_a(t) = 30 um (1 - 0.01 t/T) (thermal drift)
//   temperatures  films 40 + 0.03 (f - 333) and 37 + 0.01 (f - 333) degC, ring, shaft,
//             housing 38.5, 40, 36 degC + 0.02, 0.025, 0.004 (f - 333) (linear in speed)
//   rings     ring speed 0.3 f; films B<k>.inner / B<k>.outer with the paper's Table 3 geometry
//   F_min     inner 1 - 0.15 g, outer 1 - 0.08 g, g = exp(-((f - 2415)/30)^2) (Fig. 13's numbers)
//   h_min     c (1 - eps) of the film
//   fields    16 x 4 cells every fieldInterval s: short-bearing (Ocvirk) pressure shape,
//             F dipping towards the edges in the diverging half to the sample's F_min, h
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/io/RunFile.h"

namespace rotorsim::testing {

struct SyntheticRunSpec {
  std::string model = "half-sommerfeld";
  double whip1From = 658, whip1To = 1038;  // paper Table 5, Half-Sommerfeld
  double whip2From = 1329, whip2To = 2368;
  double duration = 5.0;      // [s]
  double sampleRate = 10000;  // [Hz]
  double fieldInterval = 0.05;  // [s]
};

inline double jeffcottAmplitude(double f, double fn = 1120.0, double zeta = 0.05) {
  const double r = f / fn;
  return r * r / std::sqrt((1 - r * r) * (1 - r * r) + (2 * zeta * r) * (2 * zeta * r));
}

inline RunLayout syntheticRunLayout(const SyntheticRunSpec& spec) {
  RunLayout l;
  l.dofNames = {"S1.x", "S1.y", "S2.x", "S2.y", "S3.x", "S3.y",
                "B1.shaft.x", "B1.shaft.y", "B1.ring.x", "B1.ring.y",
                "B2.shaft.x", "B2.shaft.y", "B2.ring.x", "B2.ring.y", "n07.theta_x"};
  l.ringNames = {"B1", "B2"};
  l.filmNames = {"B1.inner", "B1.outer", "B2.inner", "B2.outer"};
  l.filmCellsCircumferential = {16, 16, 16, 16};
  l.filmCellsAxial = {4, 4, 4, 4};
  l.sampleRate = spec.sampleRate;
  l.fieldInterval = spec.fieldInterval;
  for (const char* b : {"B1", "B2"}) {
    const std::string s = b;
    // Paper Table 3: journal 7.5 mm, inner film 5 mm long, c_i = 8.5 um; ring outer
    // diameter 12.93 mm, outer film 8 mm, c_a = 30 um.
    l.filmGeometry.push_back({s, 3.75e-3, 5e-3, 8.5e-6, s + ".shaft.x", s + ".shaft.y", s + ".ring.x", s + ".ring.y"});
    l.filmGeometry.push_back({s, 6.465e-3, 8e-3, 30e-6, s + ".ring.x", s + ".ring.y", "", ""});
  }
  return l;
}

// Writes the run to `path`; returns its layout.
inline RunLayout writeSyntheticRun(const std::string& path, const SyntheticRunSpec& spec = {}) {
  constexpr double pi = std::numbers::pi;
  const RunLayout layout = syntheticRunLayout(spec);
  RunMeta meta;
  meta.programVersion = "synthetic";
  meta.model = spec.model;
  meta.configToml = "# synthetic run-up (tests/support/SyntheticRunFile.h)\n";
  RunFileWriter w(path, layout, meta, 2048);
  RunSample s = RunSample::sizedFor(layout);
  const double f0 = 333.0, f1 = 3000.0, rate = (f1 - f0) / spec.duration, fs = spec.sampleRate;
  const long n = std::lround(spec.duration * fs) + 1;
  const int nPhi = 16, nZ = 4;
  std::vector<double> p(nPhi * nZ), F(nPhi * nZ), h(nPhi * nZ);
  long nextField = 0;
  for (long k = 0; k < n; ++k) {
    const double t = k / fs, f = f0 + rate * t;
    const double phase = 2 * pi * (f0 * t + 0.5 * rate * t * t);  // integral of 2 pi f
    const double a1 = 1e-6 * jeffcottAmplitude(f);
    double bx = 0, by = 0;  // sub-synchronous branches at S2
    if (f >= spec.whip1From && f <= spec.whip1To)
      bx += 3e-6 * std::cos(2 * pi * 250.0 * t), by += 3e-6 * std::sin(2 * pi * 250.0 * t);
    const bool inWhip2 = f >= spec.whip2From && f <= spec.whip2To;
    if (inWhip2) bx += 4e-6 * std::cos(0.42 * phase), by += 4e-6 * std::sin(0.42 * phase);
    double tx = 0, ty = 0;  // third branch, bearing planes only
    if (f >= 2500.0) tx = 2e-6 * std::cos(0.30 * phase), ty = 2e-6 * std::sin(0.30 * phase);
    const double sx = a1 * std::cos(phase) + bx, sy = a1 * std::sin(phase) + by;
    const double ci = 8.5e-6 * (1 - 0.02 * t / spec.duration), ca = 30e-6 * (1 - 0.01 * t / spec.duration);
    const double epsS = inWhip2 ? 0.7 : 0.3, epsR = 0.2;
    const double rx = epsR * ca * std::cos(phase), ry = epsR * ca * std::sin(phase);
    // Bearing plane: the journal centre is the ring plus the relative orbit; the branches
    // ride on the ring (they move both bodies together here, so eps_S stays the planted one).
    const double jx = rx + bx + tx + epsS * ci * std::cos(phase), jy = ry + by + ty + epsS * ci * std::sin(phase);
    s.time = t;
    s.rotorSpeed = f;
    s.dof = {0.5 * sx, 0.5 * sy, sx, sy, 0.5 * sx, 0.5 * sy,
             jx, jy, rx + bx + tx, ry + by + ty, jx, jy, rx + bx + tx, ry + by + ty, 0.0};
    // Velocities of the planted circles (the orbits are drawn between samples with them);
    // the slow drift of amplitudes and clearances is left out, the branches' phase rates kept.
    const double om = 2 * pi * f, dci = -8.5e-6 * 0.02 / spec.duration, dca = -30e-6 * 0.01 / spec.duration;
    double bvx = 0, bvy = 0, tvx = 0, tvy = 0;
    if (f >= spec.whip1From && f <= spec.whip1To)
      bvx += -3e-6 * 2 * pi * 250.0 * std::sin(2 * pi * 250.0 * t), bvy += 3e-6 * 2 * pi * 250.0 * std::cos(2 * pi * 250.0 * t);
    if (inWhip2) bvx += -4e-6 * 0.42 * om * std::sin(0.42 * phase), bvy += 4e-6 * 0.42 * om * std::cos(0.42 * phase);
    if (f >= 2500.0) tvx = -2e-6 * 0.30 * om * std::sin(0.30 * phase), tvy = 2e-6 * 0.30 * om * std::cos(0.30 * phase);
    const double svx = -a1 * om * std::sin(phase) + bvx, svy = a1 * om * std::cos(phase) + bvy;
    const double rvx = epsR * (dca * std::cos(phase) - ca * om * std::sin(phase));
    const double rvy = epsR * (dca * std::sin(phase) + ca * om * std::cos(phase));
    const double jvx = rvx + bvx + tvx + epsS * (dci * std::cos(phase) - ci * om * std::sin(phase));
    const double jvy = rvy + bvy + tvy + epsS * (dci * std::sin(phase) + ci * om * std::cos(phase));
    s.dofVelocity = {0.5 * svx, 0.5 * svy, svx, svy, 0.5 * svx, 0.5 * svy,
                     jvx, jvy, rvx + bvx + tvx, rvy + bvy + tvy, jvx, jvy, rvx + bvx + tvx, rvy + bvy + tvy, 0.0};
    s.ringSpeed = {0.3 * f, 0.3 * f};
    const double df = f - 333.0;
    for (int b = 0; b < 2; ++b) {
      s.temperature[2 * b] = 313.15 + 0.03 * df;
      s.temperature[2 * b + 1] = 310.15 + 0.01 * df;
      s.ringTemperature[b] = 311.65 + 0.02 * df;
      s.shaftTemperature[b] = 313.15 + 0.025 * df;
      s.housingTemperature[b] = 309.15 + 0.004 * df;
    }
    const double g = std::exp(-std::pow((f - 2415.0) / 30.0, 2));
    const double fMin[4] = {1 - 0.15 * g, 1 - 0.08 * g, 1 - 0.15 * g, 1 - 0.08 * g};
    const double c[4] = {ci, ca, ci, ca}, eps[4] = {epsS, epsR, epsS, epsR};
    for (int film = 0; film < 4; ++film) {
      s.filmForceX[film] = 10.0 * eps[film];
      s.filmForceY[film] = -5.0;
      s.torqueInner[film] = 1e-4;
      s.torqueOuter[film] = -1e-4;
      s.minGap[film] = c[film] * (1 - eps[film]);
      s.maxPressure[film] = 1e6 * (1 + 10 * eps[film]);
      s.minFraction[film] = fMin[film];
      s.minPatchFraction[film] = 1 - 0.5 * (1 - fMin[film]);  // a patch mean dips half as deep
      s.maxPatchPressure[film] = 0.5 * s.maxPressure[film];
      s.contact[film] = 0;
      s.clearance[film] = c[film];
    }
    w.appendSample(s);
    if (k == nextField || k == n - 1) {
      nextField = std::lround((t + spec.fieldInterval) * fs);
      for (int film = 0; film < 4; ++film) {
        const double e = eps[film], L = layout.filmGeometry[film].length;
        for (int i = 0; i < nPhi; ++i) {
          const double phi = 2 * pi * (i + 0.5) / nPhi;
          for (int j = 0; j < nZ; ++j) {
            const double z = -L / 2 + L * (j + 0.5) / nZ, zeta = 2 * z / L;
            const double hc = c[film] * (1 + e * std::cos(phi));
            h[i * nZ + j] = hc;
            // Ocvirk's short-bearing shape (L^2/4 - z^2) e sin(phi)/(1 + e cos)^3, converging half.
            const double shape = std::max(0.0, e * std::sin(phi) / std::pow(1 + e * std::cos(phi), 3));
            p[i * nZ + j] = 0.101e6 + 4e6 * (1 - zeta * zeta) * shape;
            const double diverging = std::max(0.0, -std::sin(phi));
            F[i * nZ + j] = 1 - (1 - fMin[film]) * diverging * zeta * zeta / ((1 - 1.0 / nZ) * (1 - 1.0 / nZ));
          }
        }
        w.appendFields(film, t, p, F, h);
      }
    }
  }
  w.finish("complete", (n - 1) / fs);
  return layout;
}

}  // namespace rotorsim::testing
