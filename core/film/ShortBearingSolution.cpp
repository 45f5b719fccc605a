#include "core/film/ShortBearingSolution.h"

#include <algorithm>
#include <cmath>

namespace rotorsim {

void solveShortBearing(const FilmSpec& spec, const FilmGrid& g, const FilmKinematics& k,
                       FilmResult& r) {
  const double ex = k.innerPosition.x - k.outerPosition.x;
  const double ey = k.innerPosition.y - k.outerPosition.y;
  const double vx = k.innerVelocity.x - k.outerVelocity.x;
  const double vy = k.innerVelocity.y - k.outerVelocity.y;
  const double R = spec.radius, L = spec.length, eta = spec.viscosity, c = spec.clearance;
  const double Um = 0.5 * R * (k.innerSpin + k.outerSpin);
  const double du = R * (k.outerSpin - k.innerSpin);
  const double pa = spec.ambientPressure;
  const int N = g.columns, nz = spec.cellsAxial;
  double fx = 0, fy = 0, tIn = 0, tOut = 0, side = 0, storage = 0, pMax = pa;
  // Column integral of p - p_amb over z, for the pressure-gradient part of the shear.
  auto columnLoad = [&](int i, double& G, double& h) {
    const double cs = g.cosCentre[i], sn = g.sinCentre[i];
    h = c - ex * cs - ey * sn;
    const double dhdx = (ex * sn - ey * cs) / R;
    G = Um * dhdx + (-vx * cs - vy * sn);
    return G < 0.0 ? -eta * G * L * L * L / (h * h * h) : 0.0;  // integral of (z^2 - L^2/4) = -L^3/6
  };
  for (int i = 0; i < N; ++i) {
    double G, h;
    const double load = columnLoad(i, G, h);
    double Gw, hw, Ge, he;
    const double loadW = columnLoad((i + N - 1) % N, Gw, hw);
    const double loadE = columnLoad((i + 1) % N, Ge, he);
    fx -= load * g.cosCentre[i] * g.dx;
    fy -= load * g.sinCentre[i] * g.dx;
    const double dLoad = (loadE - loadW) / (2.0 * g.dx);  // integral over z of dp/dx
    tIn += (eta * du / h * L - 0.5 * h * dLoad) * g.dx;
    tOut += (-eta * du / h * L - 0.5 * h * dLoad) * g.dx;
    if (G < 0.0) {
      side += -G * L * g.dx;  // -h^3/(12 eta) dp/dz at both edges
      pMax = std::max(pMax, pa - 6.0 * eta * G / (h * h * h) * 0.25 * L * L);
    }
    storage += (-vx * g.cosCentre[i] - vy * g.sinCentre[i]) * L * g.dx;
    for (int j = 0; j < nz; ++j) {
      const double z = -0.5 * L + (j + 0.5) * L / nz;
      const double dp = 6.0 * eta * G / (h * h * h) * (z * z - 0.25 * L * L);
      const int idx = i * nz + j;
      r.pressure[idx] = pa + std::max(dp, 0.0);
      r.fraction[idx] = 1.0;
      r.gap[idx] = h;
      r.supplyCell[idx] = 0;
    }
  }
  r.forceOnInner = {fx, fy};
  r.forceOnOuter = {-fx, -fy};
  r.torqueOnInner = R * tIn;
  r.torqueOnOuter = (R + c) * tOut;
  r.sideFlow = side;
  r.supplyFlow = r.grooveFlow = r.holeFlow = 0.0;
  r.storageRate = storage;
  r.minGap = c - std::hypot(ex, ey);
  r.maxPressure = pMax;
  r.minFraction = 1.0;
  r.newtonIterations = 0;
  r.converged = true;
  r.residualNorm = 0.0;
}

}  // namespace rotorsim
