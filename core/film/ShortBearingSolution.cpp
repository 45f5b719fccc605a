#include "core/film/ShortBearingSolution.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/film/FilmPatches.h"

namespace rotorsim {

namespace {

// The kinematics as the closed form sees them: the inner body's eccentricity and velocity
// relative to the outer body, and the mean surface speed U_m.
struct RelativeMotion {
  double ex, ey, vx, vy, Um;
};
RelativeMotion relativeMotion(const FilmKinematics& k, double R) {
  return {k.innerPosition.x - k.outerPosition.x, k.innerPosition.y - k.outerPosition.y,
          k.innerVelocity.x - k.outerVelocity.x, k.innerVelocity.y - k.outerVelocity.y,
          0.5 * R * (k.innerSpin + k.outerSpin)};
}

// Column i's gap h, its slope dh/dx and the source G = U_m dh/dx + dh/dt of the short-bearing
// equation (the header's d/dz(h^3/(12 eta) dp/dz) = G).
struct ColumnSource {
  double h, dhdx, G;
};
ColumnSource columnSource(const FilmGrid& g, const RelativeMotion& m, double R, double c, int i) {
  const double cs = g.cosCentre[i], sn = g.sinCentre[i];
  ColumnSource s;
  s.h = c - m.ex * cs - m.ey * sn;
  s.dhdx = (m.ex * sn - m.ey * cs) / R;
  s.G = m.Um * s.dhdx + (-m.vx * cs - m.vy * sn);
  return s;
}

}  // namespace

void solveShortBearing(const FilmSpec& spec, const FilmGrid& grid, const FilmKinematics& k,
                       FilmResult& result) {
  shortBearingLoads(spec, grid, k, result);
  shortBearingFields(spec, spec.viscosity, spec.clearance, grid, k, result);
}

void shortBearingLoads(const FilmSpec& spec, const FilmGrid& g, const FilmKinematics& k, FilmResult& r) {
  const double R = spec.radius, L = spec.length, eta = spec.viscosity, c = spec.clearance;
  const RelativeMotion m = relativeMotion(k, R);
  const double du = R * (k.outerSpin - k.innerSpin);
  const double pa = spec.ambientPressure;
  const int N = g.columns, nz = spec.cellsAxial;
  double fx = 0, fy = 0, tIn = 0, tOut = 0, side = 0, storage = 0, pMax = pa;
  // Patch means of p (core/film/FilmPatches.h) without the field: within a column the
  // pressure is coefficient * (z^2 - L^2/4) at every cell or 0 at every cell, so a patch's
  // mean is the coefficient times the mean of (z_j^2 - L^2/4) over its axial cells; the
  // largest is that of the central patches.
  double central = 0.0;
  for (int q = 0; q < kPatchesAxial; ++q) {
    const int first = firstCellOfPatch(q, kPatchesAxial, nz), end = firstCellOfPatch(q + 1, kPatchesAxial, nz);
    double sum = 0.0;
    for (int j = first; j < end; ++j) {
      const double z = -0.5 * L + (j + 0.5) * L / nz;
      sum += z * z - 0.25 * L * L;
    }
    if (end > first) central = std::min(central, sum / (end - first));
  }
  double patchSum[kPatchesCircumferential] = {};
  int patchCount[kPatchesCircumferential] = {}, patch = 0;
  // Column integral of p - p_amb over z, for the pressure-gradient part of the shear.
  auto columnLoad = [&](int i, double& G, double& h) {
    const ColumnSource col = columnSource(g, m, R, c, i);
    h = col.h;
    G = col.G;
    return G < 0.0 ? -eta * G * L * L * L / (h * h * h) : 0.0;  // integral of (z^2 - L^2/4) = -L^3/6
  };
  // Each column's load once, rolled along (west, this, east): the central difference below
  // needs the neighbours', and the load is the same function of the column either way.
  struct Column {
    double load, G, h;
  };
  auto column = [&](int i) {
    Column c;
    c.load = columnLoad(i, c.G, c.h);
    return c;
  };
  const Column first = column(0);
  Column west = column(N - 1), here = first;
  for (int i = 0; i < N; ++i) {
    const Column east = i + 1 == N ? first : column(i + 1);
    const double load = here.load, G = here.G, h = here.h;
    const double loadW = west.load, loadE = east.load;
    west = here;
    here = east;
    fx -= load * g.cosCentre[i] * g.dx;
    fy -= load * g.sinCentre[i] * g.dx;
    const double dLoad = (loadE - loadW) / (2.0 * g.dx);  // integral over z of dp/dx
    tIn += (eta * du / h * L - 0.5 * h * dLoad) * g.dx;
    tOut += (-eta * du / h * L - 0.5 * h * dLoad) * g.dx;
    if (G < 0.0) {
      side += -G * L * g.dx;  // -h^3/(12 eta) dp/dz at both edges
      pMax = std::max(pMax, pa - 6.0 * eta * G / (h * h * h) * 0.25 * L * L);
    }
    storage += (-m.vx * g.cosCentre[i] - m.vy * g.sinCentre[i]) * L * g.dx;
    // The column's load is -eta G L^3 / h^3 where G < 0 (else 0): its coefficient
    // 6 eta G / h^3 times the central patch's factor is load * (-6 central / L^3), applied to
    // the patch's sum below.
    while (i >= firstCellOfPatch(patch + 1, kPatchesCircumferential, N)) ++patch;
    patchSum[patch] += load;
    ++patchCount[patch];
  }
  double patchMax = 0.0;
  for (int p = 0; p < kPatchesCircumferential; ++p)
    if (patchCount[p] > 0) patchMax = std::max(patchMax, patchSum[p] / patchCount[p]);
  r.maxPatchPressure = pa + patchMax * (-6.0 * central / (L * L * L));
  r.minPatchFraction = 1.0;
  r.forceOnInner = {fx, fy};
  r.forceOnOuter = {-fx, -fy};
  r.torqueOnInner = R * tIn;
  r.torqueOnOuter = (R + c) * tOut;
  r.sideFlow = side;
  r.supplyFlow = r.grooveFlow = r.holeFlow = 0.0;
  r.storageRate = storage;
  r.minGap = c - std::hypot(m.ex, m.ey);
  r.maxPressure = pMax;
  r.minFraction = 1.0;
  r.newtonIterations = 0;
  r.converged = true;
  r.residualNorm = 0.0;
}

void shortBearingFields(const FilmSpec& spec, double viscosity, double clearance, const FilmGrid& g,
                        const FilmKinematics& k, FilmResult& r) {
  const double R = spec.radius, L = spec.length, eta = viscosity, c = clearance;
  const RelativeMotion m = relativeMotion(k, R);
  const double pa = spec.ambientPressure;
  const int N = g.columns, nz = spec.cellsAxial;
  for (int i = 0; i < N; ++i) {
    const ColumnSource col = columnSource(g, m, R, c, i);
    const double h = col.h, G = col.G;
    // The column's fields through plain pointers: the byte stores of supplyCell may alias
    // anything, and through the vectors every store would reload every array's address.
    const double coefficient = 6.0 * eta * G / (h * h * h);
    double* pressure = r.pressure.data() + static_cast<std::size_t>(i) * nz;
    for (int j = 0; j < nz; ++j) {
      const double z = -0.5 * L + (j + 0.5) * L / nz;
      pressure[j] = pa + std::max(coefficient * (z * z - 0.25 * L * L), 0.0);
    }
    std::fill_n(r.gap.data() + static_cast<std::size_t>(i) * nz, nz, h);
  }
  // Full film everywhere, nothing held (the closed form has no supply).
  std::fill(r.fraction.begin(), r.fraction.end(), 1.0);
  std::fill(r.supplyCell.begin(), r.supplyCell.end(), 0);
}

}  // namespace rotorsim

namespace rotorsim {

// The derivatives are taken with respect to q = (e_x, e_y, v_x, v_y, U_m, slide), the
// combinations through which the kinematics enter, and chained to FilmKinematics at the end.
void shortBearingSensitivities(const FilmSpec& spec, const FilmGrid& g, const FilmKinematics& k,
                               FilmSensitivities& out) {
  constexpr int kQ = 6;
  const double R = spec.radius, L = spec.length, eta = spec.viscosity, c = spec.clearance;
  const RelativeMotion m = relativeMotion(k, R);
  const double Um = m.Um;
  const double slide = R * (k.outerSpin - k.innerSpin);
  const int N = g.columns;
  const double L3 = L * L * L;
  // Column load (integral of p - p_amb over z) and its derivatives; the gap and its.
  auto columnLoad = [&](int i, double* dLoad, double& h, double* dh) {
    const double cs = g.cosCentre[i], sn = g.sinCentre[i];
    const ColumnSource col = columnSource(g, m, R, c, i);
    h = col.h;
    const double dhdx = col.dhdx, G = col.G;
    const double dG[kQ] = {Um * sn / R, -Um * cs / R, -cs, -sn, dhdx, 0.0};
    const double dhq[kQ] = {-cs, -sn, 0.0, 0.0, 0.0, 0.0};
    const double h3 = h * h * h;
    for (int q = 0; q < kQ; ++q) {
      dh[q] = dhq[q];
      dLoad[q] = G < 0.0 ? -eta * L3 * (dG[q] / h3 - 3.0 * G * dhq[q] / (h3 * h)) : 0.0;
    }
    return G < 0.0 ? -eta * G * L3 / h3 : 0.0;
  };
  double fx[kQ] = {}, fy[kQ] = {}, tIn[kQ] = {}, tOut[kQ] = {};
  const double dSlide[kQ] = {0, 0, 0, 0, 0, 1.0};
  // Each column's load and derivatives once, rolled along (west, this, east), as in
  // solveShortBearing.
  struct Column {
    double load, h, d[kQ], dh[kQ];
  };
  auto column = [&](int i) {
    Column c;
    c.load = columnLoad(i, c.d, c.h, c.dh);
    return c;
  };
  const Column first = column(0);
  Column west = column(N - 1), here = first;
  for (int i = 0; i < N; ++i) {
    const Column east = i + 1 == N ? first : column(i + 1);
    const double* d = here.d;
    const double* dh = here.dh;
    const double* dW = west.d;
    const double* dE = east.d;
    const double h = here.h, loadW = west.load, loadE = east.load;
    const double dLoadDx = (loadE - loadW) / (2.0 * g.dx);
    for (int q = 0; q < kQ; ++q) {
      fx[q] -= d[q] * g.cosCentre[i] * g.dx;
      fy[q] -= d[q] * g.sinCentre[i] * g.dx;
      const double couette = eta * L * (dSlide[q] / h - slide * dh[q] / (h * h));
      const double pressure = -0.5 * dh[q] * dLoadDx - 0.5 * h * (dE[q] - dW[q]) / (2.0 * g.dx);
      tIn[q] += (couette + pressure) * g.dx;
      tOut[q] += (-couette + pressure) * g.dx;
    }
    west = here;
    here = east;
  }
  const double* rows[kFilmOutputCount] = {fx, fy, tIn, tOut};
  const double factor[kFilmOutputCount] = {1.0, 1.0, R, R + c};
  for (int o = 0; o < kFilmOutputCount; ++o) {
    const double* q = rows[o];
    double* row = out.d[o];
    const double f = factor[o];
    row[static_cast<int>(FilmInput::InnerX)] = f * q[0];
    row[static_cast<int>(FilmInput::InnerY)] = f * q[1];
    row[static_cast<int>(FilmInput::OuterX)] = -f * q[0];
    row[static_cast<int>(FilmInput::OuterY)] = -f * q[1];
    row[static_cast<int>(FilmInput::InnerVelocityX)] = f * q[2];
    row[static_cast<int>(FilmInput::InnerVelocityY)] = f * q[3];
    row[static_cast<int>(FilmInput::OuterVelocityX)] = -f * q[2];
    row[static_cast<int>(FilmInput::OuterVelocityY)] = -f * q[3];
    row[static_cast<int>(FilmInput::InnerSpin)] = f * (0.5 * R * q[4] - R * q[5]);
    row[static_cast<int>(FilmInput::OuterSpin)] = f * (0.5 * R * q[4] + R * q[5]);
  }
  out.refinementIterations = 0;
  out.valid = true;
}

}  // namespace rotorsim
