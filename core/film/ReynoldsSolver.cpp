// Finite-volume Reynolds solver with mass-conserving cavitation (paper Eq. 2, 13; docs/model.md#film).
//
// Per solver cell P the balance of volume flow (net outflow + storage = 0) is
//   Q_e - Q_w + Q_n - Q_s + Q_edge + A * d(F h)/dt = 0,
//   Q_e = -(h_e^3 / 12 eta) (p_E - p_P) / dx * dz  +  U_m h_e F_upwind * dz      (Eq. 13)
// with the Couette term first-order upwind in F and the exact gap at the face.
// The time term is the product rule of backward Euler on F h:
//   d(F h)/dt ~ h (F - F_old) / dt + F dh/dt,
// where dh/dt comes from the bodies' velocities. It keeps the previous F per cell, is
// well defined for any dt (dt -> infinity is the stationary solve), and lets the film force
// depend on positions and velocities as a rotor's equation of motion expects.
//
// One unknown u per cell serves the pressure and the cavitated zone alike:
//   two-phase:        p = p_amb + u, F = F(p, T) of Eq. 11 (clamped to [0, 1]);
//   half-Sommerfeld:  p = p_amb + u, F = 1 (linear), sub-ambient p set to ambient afterwards;
//   Elrod (p-theta):  u >= 0: p = p_cav + u, theta = 1;  u < 0: p = p_cav, theta = 1 + u/P,
//                     a "universal variable" form of the Elrod-Adams complementarity.
// Internally pressures are gauge (relative to ambient), so that a high ambient pressure
// does not eat the digits of the pressure differences that drive the flow.
// Newton-Raphson on the cyclic band system (FilmGrid's folded numbering), warm-started from
// the last solution.
//
// Sensitivities (FilmSensitivities.h) by the adjoint of the converged residual R(u, k) = 0:
//   dOut/dk = dOut/dk|_u - lambda^t dR/dk|_u,   J^t lambda = dOut/du|_k,   J = dR/du,
// one transposed solve per output (four) instead of a film solve per input. dR/dk and
// dOut/dk are differentiated by hand: k enters only through the gap at the column centres
// and faces, its rate, and the surface speeds. J is the Newton Jacobian at the converged
// state, with its one-sided derivatives at the kinks (F(p) at the transition, the free-edge
// ramp); held cells are Dirichlet rows, so they contribute no dR/dk.
#include "core/film/ReynoldsSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/film/BandMatrix.h"
#include "core/film/BandedLU.h"
#include "core/film/FilmGrid.h"
#include "core/film/FilmPatches.h"
#include "core/film/ShortBearingSolution.h"
#include "core/film/SupplyMask.h"
#include "core/film/TwoPhaseModel.h"

namespace rotorsim {

struct ReynoldsSolver::Impl {
  FilmSpec spec;
  FilmGrid grid;
  SupplyMask supply;
  // Newton's Jacobian in two buffers used in turn: an iteration assembles into one and
  // factorises it, the next assembles into the other, so the factors of the last Newton step
  // survive the final residual check and serve the adjoint (sensitivities) without another
  // factorisation. factorsOf: the buffer holding this solve's last factors (-1: none);
  // assembledIn: the buffer holding the unfactorised Jacobian at the converged state.
  BandedLU lu[2];
  int factorsOf = -1, assembledIn = 0;
  FilmResult result;
  // Sensitivities: the converged Jacobian in double precision (the refinement's residual),
  // the adjoints per output (solver cells), and what the last solve was.
  BandMatrix exactJacobian;
  // The four adjoints, interleaved per band row (row r, output o at r * 4 + o).
  std::vector<double> adjoint, adjointRhs, adjointBlock, refineWork, refineStep;
  std::vector<double> explicitCentre;  // per column and output: dOut/dh_centre at fixed u
  FilmSensitivities sensitivity;
  FilmKinematics lastKinematics;
  double lastInvDt = 0.0;
  bool lastSolveCurrent = false;  // no history change since the last solve
  // The short-bearing closed form's fields of the last step are not filled yet: they are a
  // function of the geometry, lastKinematics and the oil and gap of that solve alone.
  bool shortFieldsPending = false;
  double pendingViscosity = 0.0, pendingClearance = 0.0;
  void fillPendingFields() {
    if (!shortFieldsPending) return;
    shortBearingFields(spec, pendingViscosity, pendingClearance, grid, lastKinematics, result);
    shortFieldsPending = false;
  }

  // Per column (the gap does not vary along z: no tilt).
  std::vector<double> hCentre, hFace, hDot;
  // Per solver cell.
  std::vector<double> u, p, F, dpdu, dFdu, Fold, residual, netOutflow, rhs;  // p: gauge [Pa]
  std::vector<double> uStart;  // a damped Newton step's start
  static constexpr int kLineSearchHalvings = 6;
  // BDF2 only: the accepted fractions F_n and F_{n-1} and the step that ended at F_n (0: no
  // F_{n-1} yet). A step writes its effective history into Fold, so that the storage term
  // keeps backward Euler's form: h (a0 F - a1 F_n + a2 F_{n-1}) / dt = h (F - Fold) a0 / dt.
  std::vector<double> Faccepted, Fprevious;
  double acceptedStep = 0.0, stepDt = 0.0;
  // Weight of the free-edge outflow per cell, and its derivative d(weight)/du.
  std::vector<double> edgeWeight, dEdgeWeight;
  std::vector<int> rowOf;  // band-matrix row of each solver cell (folded numbering)

  double uMean = 0.0;        // U_m [m/s]
  double uMeanRelativeHalf = 0.0;  // (u_outer - u_inner) / 2 [m/s], for the shear
  double eccentricity = 0.0;       // |e| [m]
  double pTransition = 0.0;  // two-phase p_tr at the film temperature [Pa]
  double elrodScale = 1.0;   // P of theta = 1 + u/P [Pa]
  double flowScale = 1.0;    // residual scale [m^3/s]
  double conductanceRef = 1.0;      // c^3/(12 eta) dz/dx, the Dirichlet rows' scale
  double supplyPressureSpan = 0.0;  // largest |p_supply - p_amb| of the spec [Pa]
  double squeezeMagnitude = 0.0;

  explicit Impl(const FilmSpec& s) : spec(s) {
    validate();
    grid = makeFilmGrid(spec);
    const int n = grid.solverCells();
    for (auto* v : {&hCentre, &hFace, &hDot}) v->assign(grid.columns, 0.0);
    for (auto* v : {&u, &p, &F, &dpdu, &dFdu, &Fold, &residual, &netOutflow, &rhs, &uStart}) v->assign(n, 0.0);
    if (spec.timeScheme == FilmTimeScheme::Bdf2) {
      Faccepted.assign(n, 1.0);
      Fprevious.assign(n, 1.0);
    }
    rowOf.resize(n);
    for (int i = 0; i < grid.columns; ++i)
      for (int j = 0; j < grid.solvedAxial; ++j) rowOf[grid.cell(i, j)] = grid.row(i, j);
    edgeWeight.assign(n, 1.0);
    dEdgeWeight.assign(n, 0.0);
    for (BandedLU& b : lu) b.resize(n, grid.halfBandwidth(), grid.halfBandwidth());
    exactJacobian.resize(n, grid.halfBandwidth(), grid.halfBandwidth());
    adjoint.assign(static_cast<std::size_t>(kFilmOutputCount) * n, 0.0);
    for (auto* v : {&adjointRhs, &adjointBlock, &refineWork, &refineStep})
      v->assign(static_cast<std::size_t>(kFilmOutputCount) * n, 0.0);
    explicitCentre.assign(static_cast<std::size_t>(kFilmOutputCount) * grid.columns, 0.0);
    markGrooves(spec, grid, supply);
    const int full = spec.cellsCircumferential * spec.cellsAxial;
    result.cellsCircumferential = spec.cellsCircumferential;
    result.cellsAxial = spec.cellsAxial;
    result.pressure.assign(full, spec.ambientPressure);
    result.fraction.assign(full, 1.0);
    result.gap.assign(full, spec.clearance);
    result.supplyCell.assign(full, 0);
    setConditionConstants();
    for (const CircumferentialGroove& g : spec.supply.circumferentialGrooves)
      supplyPressureSpan = std::max(supplyPressureSpan, std::abs(g.pressure - spec.ambientPressure));
    for (const AxialGroove& g : spec.supply.axialGrooves)
      supplyPressureSpan = std::max(supplyPressureSpan, std::abs(g.pressure - spec.ambientPressure));
    for (const SupplyHoles& h : spec.supply.holes)
      supplyPressureSpan = std::max(supplyPressureSpan, std::abs(h.pressure - spec.ambientPressure));
    resetToFlooded();
  }

  // Constants that follow the oil and the clearance.
  void setConditionConstants() {
    pTransition = transitionPressure(spec.twoPhase, spec.temperature);
    conductanceRef = spec.clearance * spec.clearance * spec.clearance / (12.0 * spec.viscosity) * grid.dz / grid.dx;
  }

  void validate() const {
    auto need = [](bool ok, const char* what) {
      if (!ok) throw std::invalid_argument(std::string("film spec: ") + what);
    };
    need(spec.radius > 0 && std::isfinite(spec.radius), "radius must be > 0");
    need(spec.length > 0 && std::isfinite(spec.length), "length must be > 0");
    need(spec.clearance > 0 && std::isfinite(spec.clearance), "clearance must be > 0");
    need(spec.viscosity > 0 && std::isfinite(spec.viscosity), "viscosity must be > 0");
    need(spec.temperature > 0, "temperature must be > 0 K");
    need(spec.ambientPressure >= 0, "ambient pressure must be >= 0 (absolute)");
    need(spec.cellsCircumferential >= 8, "at least 8 cells around the circumference");
    need(spec.cellsAxial >= 2, "at least 2 cells along the length");
  }

  void resetToFlooded() {
    const CavitationModel m = spec.model;
    const double start = (m == CavitationModel::Elrod)
                             ? std::max(0.0, spec.ambientPressure - spec.cavitationPressure)
                             : std::max(0.0, pTransition - spec.ambientPressure);
    std::fill(u.begin(), u.end(), start);
    std::fill(Fold.begin(), Fold.end(), 1.0);
    restartHistory();
  }

  // BDF2: the history is Fold alone again (after a stationary solve or a reset).
  void restartHistory() {
    if (spec.timeScheme != FilmTimeScheme::Bdf2) return;
    std::copy(Fold.begin(), Fold.end(), Faccepted.begin());
    acceptedStep = 0.0;
  }

  // The 1/dt of a step of length dt, with Fold set to the step's effective history.
  // Variable-step BDF2 (Hairer, Norsett & Wanner I, Sect. III.5), w = dt / dt_n:
  //   dF/dt ~ ((1 + 2w)/(1 + w) F - (1 + w) F_n + w^2/(1 + w) F_{n-1}) / dt,
  // zero-stable for w < 1 + sqrt(2); beyond that (a step grown more than 2.4x) and without
  // F_{n-1}, backward Euler.
  double beginStep(double dt) {
    stepDt = dt;
    if (spec.timeScheme != FilmTimeScheme::Bdf2) return 1.0 / dt;
    const double w = acceptedStep > 0.0 ? dt / acceptedStep : 0.0;
    const int n = grid.solverCells();
    if (!(w > 0.0) || w >= 2.4) {
      std::copy(Faccepted.begin(), Faccepted.end(), Fold.begin());
      return 1.0 / dt;
    }
    const double a0 = (1.0 + 2.0 * w) / (1.0 + w), a1 = 1.0 + w, a2 = w * w / (1.0 + w);
    for (int c = 0; c < n; ++c) Fold[c] = (a1 * Faccepted[c] - a2 * Fprevious[c]) / a0;
    return a0 / dt;
  }

  void accept() {
    if (spec.timeScheme == FilmTimeScheme::Bdf2) {
      std::copy(Faccepted.begin(), Faccepted.end(), Fprevious.begin());
      std::copy(F.begin(), F.end(), Faccepted.begin());
      acceptedStep = stepDt;
    }
    std::copy(F.begin(), F.end(), Fold.begin());
  }

  // --- kinematics -> gap, speeds, scales --------------------------------------------
  void setKinematics(const FilmKinematics& k) {
    const double ex = k.innerPosition.x - k.outerPosition.x;
    const double ey = k.innerPosition.y - k.outerPosition.y;
    const double vx = k.innerVelocity.x - k.outerVelocity.x;
    const double vy = k.innerVelocity.y - k.outerVelocity.y;
    const double c = spec.clearance;
    for (int i = 0; i < grid.columns; ++i) {
      hCentre[i] = c - ex * grid.cosCentre[i] - ey * grid.sinCentre[i];  // docs/model.md#film
      hFace[i] = c - ex * grid.cosFace[i] - ey * grid.sinFace[i];
      hDot[i] = -vx * grid.cosCentre[i] - vy * grid.sinCentre[i];
    }
    uMean = 0.5 * spec.radius * (k.innerSpin + k.outerSpin);
    squeezeMagnitude = std::hypot(vx, vy);
    flowScale = std::max({std::abs(uMean) * c * grid.dz, squeezeMagnitude * grid.cellArea,
                          conductanceRef * std::max(supplyPressureSpan, 1.0)});
    elrodScale = std::max(12.0 * spec.viscosity * std::abs(uMean) * grid.dx / (c * c), 1.0e3);
    // The short-bearing closed form has no supply (p_amb at both free edges, nowhere held), so
    // re-marking the turning holes would only cost time: 60 % of a lumped short-bearing run-up.
    if (spec.model == CavitationModel::ShortBearing) return;
    markHoles(spec, grid, k, supply);
    for (int cidx = 0; cidx < grid.solverCells(); ++cidx)
      if (fullyHeld(cidx)) u[cidx] = heldUnknown(supply.pressure[cidx]);
  }

  bool fullyHeld(int c) const { return supply.kind[c] != SupplyKind::None; }

  double heldUnknown(double pressure) const {
    return spec.model == CavitationModel::Elrod ? pressure - spec.cavitationPressure
                                                : pressure - spec.ambientPressure;
  }

  // --- the cavitation model: unknown -> (p, F) ----------------------------------------
  void mapCells() {
    const int n = grid.solverCells();
    switch (spec.model) {
      case CavitationModel::TwoPhase:
        for (int c = 0; c < n; ++c) {
          const LubricantFractionValue v =
              lubricantFraction(spec.twoPhase, spec.ambientPressure + u[c], spec.temperature);
          p[c] = u[c];
          dpdu[c] = 1.0;
          F[c] = v.fraction;
          dFdu[c] = v.derivative;
          // Free edge (paper, end of Sect. 3): p = p_amb where the edge cell is in the
          // pressure zone, dp/dz = 0 where it is cavitated. Switched abruptly, the edge
          // flow would jump by g (p_tr - p_amb) at the transition and Newton would cycle;
          // the weight ramps it in over the last 0.1 % of F below 1 instead.
          constexpr double band = 1e-3;
          const double w = (v.fraction - (1.0 - band)) / band;
          edgeWeight[c] = std::clamp(w, 0.0, 1.0);
          dEdgeWeight[c] = (w > 0.0 && w < 1.0) ? v.derivative / band : 0.0;
        }
        break;
      case CavitationModel::HalfSommerfeld:
        for (int c = 0; c < n; ++c) {
          p[c] = u[c];
          dpdu[c] = 1.0;
          F[c] = 1.0;
          dFdu[c] = 0.0;
        }
        break;
      case CavitationModel::Elrod: {
        const double cav = spec.cavitationPressure - spec.ambientPressure;  // gauge
        for (int c = 0; c < n; ++c) {
          if (u[c] >= 0.0) {
            p[c] = cav + u[c];
            dpdu[c] = 1.0;
            F[c] = 1.0;
            dFdu[c] = 0.0;
          } else {
            p[c] = cav;
            dpdu[c] = 0.0;
            F[c] = std::max(0.0, 1.0 + u[c] / elrodScale);
            dFdu[c] = 1.0 / elrodScale;  // kept at theta = 0 too, so the row never vanishes
          }
        }
        break;
      }
      case CavitationModel::ShortBearing:
        break;
    }
  }

  // --- residual and Jacobian ----------------------------------------------------------
  // Assembles R (net outflow + storage per cell, Dirichlet rows for held cells) and, when
  // withJacobian, dR/du into the band matrix. Returns max |R| / flowScale over all cells.
  double assemble(double invDt, bool withJacobian) {
    return withJacobian ? assembleInto(invDt, &lu[assembledIn]) : assembleInto<BandedLU>(invDt, nullptr);
  }

  // The same into any band matrix (the float factors' storage, or the exact double copy).
  template <class Matrix>
  double assembleInto(double invDt, Matrix* J) {
    const FilmGrid& g = grid;
    const int N = g.columns, m = g.solvedAxial;
    const double twelveEta = 12.0 * spec.viscosity;
    const bool withJacobian = J != nullptr;
    std::fill(netOutflow.begin(), netOutflow.end(), 0.0);
    if (withJacobian) J->setZero();
    auto addJ = [&](int rowCell, int colCell, double v) {
      if (supply.kind[rowCell] != SupplyKind::None) return;
      J->at(rowOf[rowCell], rowOf[colCell]) += v;
    };
    const double Um = uMean;
    // Circumferential faces (periodic): Poiseuille + upwind Couette.
    for (int i = 0; i < N; ++i) {
      const int iE = (i + 1 == N) ? 0 : i + 1;
      const double he = hFace[i];
      const double gE = he * he * he / twelveEta * g.dz / g.dx;
      const double couette = Um * he * g.dz;
      for (int j = 0; j < m; ++j) {
        const int P = g.cell(i, j), E = g.cell(iE, j);
        const double Fup = Um >= 0.0 ? F[P] : F[E];
        // At a supply feature's edge the conductance uses the true centre-edge distance.
        const double gF = gE / supply.eastShare[P];
        const double Q = -gF * (p[E] - p[P]) + couette * Fup;
        netOutflow[P] += Q;
        netOutflow[E] -= Q;
        if (withJacobian) {
          const double dQdP = gF * dpdu[P] + (Um >= 0.0 ? couette * dFdu[P] : 0.0);
          const double dQdE = -gF * dpdu[E] + (Um < 0.0 ? couette * dFdu[E] : 0.0);
          addJ(P, P, dQdP);
          addJ(P, E, dQdE);
          addJ(E, P, -dQdP);
          addJ(E, E, -dQdE);
        }
      }
    }
    // Axial faces inside the column, the free edge(s) and the storage term.
    for (int i = 0; i < N; ++i) {
      const double h = hCentre[i];
      const double h3 = h * h * h / twelveEta;
      const double gN = h3 * g.dx / g.dz;
      const double gEdge = h3 * g.dx / (0.5 * g.dz);
      for (int j = 0; j + 1 < m; ++j) {
        const int P = g.cell(i, j), Nn = g.cell(i, j + 1);
        const double gF = gN / supply.northShare[P];
        const double Q = -gF * (p[Nn] - p[P]);
        netOutflow[P] += Q;
        netOutflow[Nn] -= Q;
        if (withJacobian) {
          addJ(P, P, gF * dpdu[P]);
          addJ(P, Nn, -gF * dpdu[Nn]);
          addJ(Nn, P, -gF * dpdu[P]);
          addJ(Nn, Nn, gF * dpdu[Nn]);
        }
      }
      const int edges = g.symmetric ? 1 : 2;
      for (int e = 0; e < edges; ++e) {
        const int P = g.cell(i, e == 0 ? 0 : m - 1);
        if (edgeWeight[P] == 0.0) continue;
        netOutflow[P] += gEdge * edgeWeight[P] * p[P];
        if (withJacobian) addJ(P, P, gEdge * (edgeWeight[P] * dpdu[P] + dEdgeWeight[P] * p[P]));
      }
      for (int j = 0; j < m; ++j) {
        const int P = g.cell(i, j);
        netOutflow[P] += g.cellArea * (h * (F[P] - Fold[P]) * invDt + F[P] * hDot[i]);
        if (withJacobian) addJ(P, P, g.cellArea * (h * invDt + hDot[i]) * dFdu[P]);
      }
    }
    double worst = 0.0;
    for (int c = 0; c < g.solverCells(); ++c) {
      if (supply.kind[c] != SupplyKind::None) {
        residual[c] = conductanceRef * (u[c] - heldUnknown(supply.pressure[c]));
        if (withJacobian) J->at(rowOf[c], rowOf[c]) = conductanceRef;
      } else {
        residual[c] = netOutflow[c];
      }
      worst = std::max(worst, std::abs(residual[c]));
    }
    return worst / flowScale;
  }

  // Keeps Newton out of the kinks of the cavitation models (docs/numerics.md, film solver notes).
  void safeguard(int c, double before) {
    double& x = u[c];
    if (!std::isfinite(x)) {
      x = before;
      return;
    }
    if (spec.model == CavitationModel::TwoPhase) {
      const double pa = spec.ambientPressure;
      const double top = pTransition - pa;
      // A cell crossing the transition from the full film is put just below it: beyond,
      // dF/dp differs (alpha_B/p_tr against 0) and the linear step overshoots.
      if (before >= top && x < top) x = std::max(x, top - 1e-3 * pTransition);
      if (x <= -pa) x = -pa + 0.1 * std::max(before + pa, 0.0);  // keep p >= 0 (absolute)
    } else if (spec.model == CavitationModel::Elrod) {
      if (x < -elrodScale) x = -elrodScale;  // theta >= 0
    }
  }

  // Newton on R(u) = 0. Damped (the stationary solves): a correction that does not lower
  // the residual is halved until it does (up to kLineSearchHalvings times, then taken as it
  // is). Cells that cross the F(p) kink back and forth made the undamped iteration cycle from
  // a cold start on fine grids (the run-up's cold start at 333 Hz, 315 K: no convergence at
  // 128x32, not even by the pseudo-transient fallback). A step's warm-started solve is not
  // damped: it converges in one or two corrections.
  bool newton(double invDt, double tolerance, int maxIterations, bool damped = false) {
    const int n = grid.solverCells();
    result.converged = false;
    factorsOf = -1;
    for (int it = 0; it <= maxIterations; ++it) {
      mapCells();
      const double norm = assemble(invDt, true);
      result.residualNorm = norm;
      result.newtonIterations = it;
      if (norm <= tolerance) {
        result.converged = true;
        return true;
      }
      if (it == maxIterations) break;
      BandedLU& jacobian = lu[assembledIn];
      if (!jacobian.factorize()) return false;
      factorsOf = assembledIn;
      assembledIn ^= 1;
      for (int c = 0; c < n; ++c) rhs[rowOf[c]] = -residual[c];
      jacobian.solve(rhs.data());
      if (damped) std::copy(u.begin(), u.end(), uStart.begin());
      double lambda = 1.0;
      for (int ls = 0;; ++ls) {
        for (int c = 0; c < n; ++c) {
          if (fullyHeld(c)) continue;
          const double before = damped ? uStart[c] : u[c];
          u[c] = before + lambda * rhs[rowOf[c]];
          safeguard(c, before);
        }
        if (!damped || ls == kLineSearchHalvings) break;
        // The trial's residual alone: the next iteration assembles it again with J, but
        // assembling J in every trial, rejected ones included, was slower (fine-grid start
        // 29.0-30.4 against 26.0-28.4 s CPU).
        mapCells();
        if (assemble(invDt, false) < norm) break;
        lambda *= 0.5;
      }
    }
    return false;
  }

  // --- results ------------------------------------------------------------------------
  // Newton leaves p, F and netOutflow at its last iterate; only a failed pseudo-transient
  // fallback (last assembled with a finite step) needs them assembled again.
  void collectResults(double invDt, bool reassemble) {
    const FilmGrid& g = grid;
    const int N = g.columns, m = g.solvedAxial;
    if (reassemble) {
      mapCells();
      assemble(invDt, false);
    }
    const double pa = spec.ambientPressure;
    const bool halfSommerfeld = spec.model == CavitationModel::HalfSommerfeld;
    const double mirror = g.symmetric ? 2.0 : 1.0;
    const double eta = spec.viscosity;
    double fx = 0, fy = 0, torqueIn = 0, torqueOut = 0, side = 0, groove = 0, hole = 0, storage = 0;
    double pMax = -std::numeric_limits<double>::infinity(), fMin = 1.0;
    const double du = 2.0 * uMeanRelativeHalf;  // u_outer - u_inner
    auto reported = [&](int c) { return pa + (halfSommerfeld ? std::max(p[c], 0.0) : p[c]); };
    for (int i = 0; i < N; ++i) {
      const int iE = (i + 1) % N, iW = (i + N - 1) % N;
      const double h = hCentre[i];
      const double h3 = h * h * h / (12.0 * eta);
      const double gEdge = h3 * g.dx / (0.5 * g.dz);
      for (int j = 0; j < m; ++j) {
        const int c = g.cell(i, j);
        const double pc = reported(c);
        const double dA = g.cellArea;
        fx -= (pc - pa) * g.cosCentre[i] * dA;
        fy -= (pc - pa) * g.sinCentre[i] * dA;
        // Shear on the two surfaces (docs/model.md#film): Couette part carried by the oil share F
        // of the cell, Poiseuille part by the pressure gradient.
        const double dpdx = (reported(g.cell(iE, j)) - reported(g.cell(iW, j))) / (2.0 * g.dx);
        const double shareF = halfSommerfeld ? 1.0 : F[c];
        const double couette = eta * du / h * shareF;
        torqueIn += (couette - 0.5 * h * dpdx) * dA;
        torqueOut += (-couette - 0.5 * h * dpdx) * dA;
        storage += g.cellArea * (h * (F[c] - Fold[c]) * invDt + F[c] * hDot[i]);
        if (supply.kind[c] == SupplyKind::Groove) groove += netOutflow[c];
        if (supply.kind[c] == SupplyKind::Hole) hole += netOutflow[c];
        pMax = std::max(pMax, pc);
        if (supply.kind[c] == SupplyKind::None) fMin = std::min(fMin, F[c]);
      }
      const int edges = g.symmetric ? 1 : 2;
      for (int e = 0; e < edges; ++e) {
        const int c = g.cell(i, e == 0 ? 0 : m - 1);
        side += gEdge * edgeWeight[c] * p[c];
      }
    }
    result.forceOnInner = {mirror * fx, mirror * fy};
    result.forceOnOuter = {-mirror * fx, -mirror * fy};
    result.torqueOnInner = mirror * spec.radius * torqueIn;
    result.torqueOnOuter = mirror * (spec.radius + spec.clearance) * torqueOut;
    result.sideFlow = mirror * side;
    result.grooveFlow = mirror * groove;
    result.holeFlow = mirror * hole;
    result.supplyFlow = result.grooveFlow + result.holeFlow;
    result.storageRate = mirror * storage;
    result.maxPressure = pMax;
    result.minFraction = fMin;
    double hMin = std::numeric_limits<double>::infinity();
    for (int i = 0; i < N; ++i) hMin = std::min({hMin, hCentre[i], hFace[i]});
    result.minGap = std::min(hMin, spec.clearance - eccentricity);
    for (int i = 0; i < N; ++i)
      for (int jf = 0; jf < g.cellsAxial; ++jf) {
        const int c = g.solverCellOfFull(i, jf);
        const int k = i * g.cellsAxial + jf;
        result.pressure[k] = reported(c);
        result.fraction[k] = F[c];
        result.gap[k] = hCentre[i];
        result.supplyCell[k] = supply.kind[c] != SupplyKind::None;
      }
    const PatchExtremes patches = patchExtremes(result);
    result.minPatchFraction = patches.minFraction;
    result.maxPatchPressure = patches.maxPressure;
  }

  const FilmResult& solve(const FilmKinematics& k, double invDt, bool stationary) {
    lastKinematics = k;
    lastInvDt = invDt;
    lastSolveCurrent = true;
    setKinematics(k);
    uMeanRelativeHalf = 0.5 * spec.radius * (k.outerSpin - k.innerSpin);
    eccentricity = std::hypot(k.innerPosition.x - k.outerPosition.x,
                              k.innerPosition.y - k.outerPosition.y);
    if (spec.model == CavitationModel::ShortBearing) {
      // A step's fields wait until result() is asked for them (the integrator's stages
      // read only the loads); a stationary solve is whole at once.
      shortBearingLoads(spec, grid, k, result);
      shortFieldsPending = true;
      pendingViscosity = spec.viscosity;
      pendingClearance = spec.clearance;
      if (stationary) fillPendingFields();
      return result;
    }
    // For very short steps the storage term h (F - F_old)/dt dwarfs the flows and its round-
    // off sets the attainable residual: measure the residual against that floor too (it
    // asks F to meet F_old to ~1e-15; it only matters for dt below ~1e-9 dx/U_m).
    flowScale = std::max(flowScale, 1e-9 * grid.cellArea * spec.clearance * invDt);
    const double tol = stationary ? spec.newtonTolerance : spec.stepTolerance;
    bool ok = newton(invDt, tol, spec.newtonMaxIterations, stationary);
    bool fellBack = false;
    if (!ok && stationary) {
      ok = pseudoTransient(k, tol);
      fellBack = !ok;
    }
    collectResults(invDt, fellBack);
    result.converged = ok;
    return result;
  }


  // --- sensitivities ------------------------------------------------------------------
  // J^t X = B for the four outputs at once, interleaved in the band numbering. The factors
  // are single precision and may be those of Newton's last step rather than of J itself
  // (one iterate earlier); refinement against the double-precision J at the converged state
  // gives the rest, as long as the factors are close to J (the same argument as Newton's).
  // Returns the number of refinement sweeps, or -1 if they did not converge.
  int solveAdjoints(const BandedLU& factors, const double* b, double* x, int maxSweeps) {
    const std::size_t size = static_cast<std::size_t>(grid.solverCells()) * BandedLU::kBlock;
    std::copy(b, b + size, x);
    factors.solveTransposedBlock(x);
    for (int it = 1; it <= maxSweeps; ++it) {
      exactJacobian.multiplyTransposedBlock<BandedLU::kBlock>(x, refineWork.data());
      for (std::size_t r = 0; r < size; ++r) refineStep[r] = b[r] - refineWork[r];
      factors.solveTransposedBlock(refineStep.data());
      // Converged when every output's correction is below the spec's fraction of its adjoint.
      double xMax[BandedLU::kBlock] = {}, dMax[BandedLU::kBlock] = {};
      for (std::size_t r = 0; r < size; ++r) {
        x[r] += refineStep[r];
        const int q = static_cast<int>(r % BandedLU::kBlock);
        xMax[q] = std::max(xMax[q], std::abs(x[r]));
        dMax[q] = std::max(dMax[q], std::abs(refineStep[r]));
      }
      bool done = true;
      for (int q = 0; q < BandedLU::kBlock; ++q) {
        if (!std::isfinite(dMax[q])) return -1;
        done = done && !(dMax[q] > spec.adjointTolerance * xMax[q]);
      }
      if (done) return it;
    }
    return -1;
  }

  const FilmSensitivities& computeSensitivities() {
    sensitivity = {};
    if (!lastSolveCurrent || !result.converged) return sensitivity;
    const FilmKinematics& k = lastKinematics;
    if (spec.model == CavitationModel::ShortBearing) {
      shortBearingSensitivities(spec, grid, k, sensitivity);
      return sensitivity;
    }
    const FilmGrid& g = grid;
    const int N = g.columns, m = g.solvedAxial, n = g.solverCells();
    const double invDt = lastInvDt;
    mapCells();  // at the converged u: p, F and their one-sided derivatives as Newton had them
    assembleInto(invDt, &exactJacobian);

    // dOut/du at fixed kinematics (adjointRhs, per output, in the band numbering) and the
    // torques' explicit dependence on the gap and on the sliding speed u_outer - u_inner.
    const bool halfSommerfeld = spec.model == CavitationModel::HalfSommerfeld;
    const double mirror = g.symmetric ? 2.0 : 1.0;
    const double eta = spec.viscosity, R = spec.radius, Ro = spec.radius + spec.clearance;
    const double dA = g.cellArea, slide = 2.0 * uMeanRelativeHalf;
    const double scale[kFilmOutputCount] = {-mirror, -mirror, mirror * R, mirror * Ro};
    double* lam[kFilmOutputCount];
    for (int o = 0; o < kFilmOutputCount; ++o) lam[o] = adjoint.data() + static_cast<std::size_t>(o) * n;
    auto reported = [&](int c) { return halfSommerfeld ? std::max(p[c], 0.0) : p[c]; };
    auto reportedSlope = [&](int c) { return (halfSommerfeld && p[c] <= 0.0) ? 0.0 : dpdu[c]; };
    double slideSlope[2] = {0.0, 0.0};  // d(torque sums)/d(slide) at fixed u
    for (int i = 0; i < N; ++i) {
      const int iE = (i + 1) % N, iW = (i + N - 1) % N;
      const double h = hCentre[i], hE = hCentre[iE], hW = hCentre[iW];
      double dIn = 0.0, dOut = 0.0;
      for (int j = 0; j < m; ++j) {
        const int c = g.cell(i, j);
        const double shareF = halfSommerfeld ? 1.0 : F[c];
        const double dShareF = halfSommerfeld ? 0.0 : dFdu[c];
        const double dpdx = (reported(g.cell(iE, j)) - reported(g.cell(iW, j))) / (2.0 * g.dx);
        const double rs = reportedSlope(c);
        const double gradPart = rs * dA / (4.0 * g.dx) * (hE - hW);  // from the neighbours' dp/dx
        lam[0][c] = g.cosCentre[i] * dA * rs;
        lam[1][c] = g.sinCentre[i] * dA * rs;
        lam[2][c] = eta * slide / h * dA * dShareF + gradPart;
        lam[3][c] = -eta * slide / h * dA * dShareF + gradPart;
        dIn += (-eta * slide / (h * h) * shareF - 0.5 * dpdx) * dA;
        dOut += (eta * slide / (h * h) * shareF - 0.5 * dpdx) * dA;
        slideSlope[0] += eta / h * shareF * dA;
        slideSlope[1] -= eta / h * shareF * dA;
      }
      explicitCentre[0 * N + i] = 0.0;
      explicitCentre[1 * N + i] = 0.0;
      explicitCentre[2 * N + i] = scale[2] * dIn;
      explicitCentre[3 * N + i] = scale[3] * dOut;
    }
    // The adjoints, masked to the free cells: a held cell's row is u = u_supply, which no
    // input moves.
    static_assert(BandedLU::kBlock == kFilmOutputCount);
    constexpr int K = kFilmOutputCount;
    for (int o = 0; o < K; ++o)
      for (int c = 0; c < n; ++c) adjointRhs[static_cast<std::size_t>(rowOf[c]) * K + o] = scale[o] * lam[o][c];
    // Newton's last factors first (none if the warm start had already converged); if the
    // converged state has moved too far from them for the refinement to contract fast,
    // factorise J itself (the double-precision copy just assembled, rounded to float).
    int refinements = factorsOf >= 0 ? solveAdjoints(lu[factorsOf], adjointRhs.data(), adjointBlock.data(), 8) : -1;
    if (refinements < 0) {
      BandedLU& fresh = lu[assembledIn];
      if (!fresh.factorize(exactJacobian)) return sensitivity;
      factorsOf = assembledIn;
      assembledIn ^= 1;
      refinements = solveAdjoints(fresh, adjointRhs.data(), adjointBlock.data(), 30);
      if (refinements < 0) return sensitivity;
    }
    for (int o = 0; o < K; ++o)
      for (int c = 0; c < n; ++c)
        lam[o][c] = fullyHeld(c) ? 0.0 : adjointBlock[static_cast<std::size_t>(rowOf[c]) * K + o];

    // lambda^t dR/dk, gathered per column as lambda^t dR/dh (centre, face), lambda^t dR/dhdot
    // and lambda^t dR/dU_m, then chained to the inputs: h = c - e_x cos - e_y sin,
    // dh/dt = -v_x cos - v_y sin at the centres, U_m = R (w_inner + w_outer) / 2.
    const double twelveEta = 12.0 * eta;
    double dEx[kFilmOutputCount] = {}, dEy[kFilmOutputCount] = {}, dVx[kFilmOutputCount] = {},
           dVy[kFilmOutputCount] = {}, dUm[kFilmOutputCount] = {};
    const double Um = uMean;
    for (int i = 0; i < N; ++i) {
      const int iE = (i + 1 == N) ? 0 : i + 1;
      double aFace[kFilmOutputCount] = {}, aCentre[kFilmOutputCount] = {}, aRate[kFilmOutputCount] = {};
      // Circumferential faces: Q = -g (p_E - p_P) + U_m h_e dz F_up, g ~ h_e^3.
      const double he = hFace[i];
      const double gE = he * he * he / twelveEta * g.dz / g.dx;
      for (int j = 0; j < m; ++j) {
        const int P = g.cell(i, j), E = g.cell(iE, j);
        const double Fup = Um >= 0.0 ? F[P] : F[E];
        const double gF = gE / supply.eastShare[P];
        const double dQdh = -3.0 * gF / he * (p[E] - p[P]) + Um * g.dz * Fup;
        const double dQdUm = he * g.dz * Fup;
        for (int o = 0; o < kFilmOutputCount; ++o) {
          const double w = lam[o][P] - lam[o][E];
          aFace[o] += w * dQdh;
          dUm[o] += w * dQdUm;
        }
      }
      // Axial faces, free edges and storage: all with the centre gap.
      const double h = hCentre[i];
      const double h3 = h * h * h / twelveEta;
      const double gN = h3 * g.dx / g.dz;
      const double gEdge = h3 * g.dx / (0.5 * g.dz);
      for (int j = 0; j + 1 < m; ++j) {
        const int P = g.cell(i, j), Nn = g.cell(i, j + 1);
        const double dQdh = -3.0 * gN / supply.northShare[P] / h * (p[Nn] - p[P]);
        for (int o = 0; o < kFilmOutputCount; ++o) aCentre[o] += (lam[o][P] - lam[o][Nn]) * dQdh;
      }
      const int edges = g.symmetric ? 1 : 2;
      for (int e = 0; e < edges; ++e) {
        const int P = g.cell(i, e == 0 ? 0 : m - 1);
        const double dQdh = 3.0 * gEdge / h * edgeWeight[P] * p[P];
        for (int o = 0; o < kFilmOutputCount; ++o) aCentre[o] += lam[o][P] * dQdh;
      }
      for (int j = 0; j < m; ++j) {
        const int P = g.cell(i, j);
        const double dSdh = dA * (F[P] - Fold[P]) * invDt, dSdRate = dA * F[P];
        for (int o = 0; o < kFilmOutputCount; ++o) {
          aCentre[o] += lam[o][P] * dSdh;
          aRate[o] += lam[o][P] * dSdRate;
        }
      }
      for (int o = 0; o < kFilmOutputCount; ++o) {
        const double centre = explicitCentre[o * N + i] - aCentre[o];
        dEx[o] -= centre * g.cosCentre[i] - aFace[o] * g.cosFace[i];
        dEy[o] -= centre * g.sinCentre[i] - aFace[o] * g.sinFace[i];
        dVx[o] += aRate[o] * g.cosCentre[i];
        dVy[o] += aRate[o] * g.sinCentre[i];
      }
    }
    const double slideScale[kFilmOutputCount] = {0.0, 0.0, mirror * R * slideSlope[0], mirror * Ro * slideSlope[1]};
    for (int o = 0; o < kFilmOutputCount; ++o) {
      double* row = sensitivity.d[o];
      const double dUmTotal = -dUm[o];
      row[static_cast<int>(FilmInput::InnerX)] = dEx[o];
      row[static_cast<int>(FilmInput::InnerY)] = dEy[o];
      row[static_cast<int>(FilmInput::OuterX)] = -dEx[o];
      row[static_cast<int>(FilmInput::OuterY)] = -dEy[o];
      row[static_cast<int>(FilmInput::InnerVelocityX)] = dVx[o];
      row[static_cast<int>(FilmInput::InnerVelocityY)] = dVy[o];
      row[static_cast<int>(FilmInput::OuterVelocityX)] = -dVx[o];
      row[static_cast<int>(FilmInput::OuterVelocityY)] = -dVy[o];
      // U_m = R (w_i + w_o) / 2, slide = R (w_o - w_i).
      row[static_cast<int>(FilmInput::InnerSpin)] = 0.5 * R * dUmTotal - R * slideScale[o];
      row[static_cast<int>(FilmInput::OuterSpin)] = 0.5 * R * dUmTotal + R * slideScale[o];
    }
    sensitivity.refinementIterations = refinements;
    sensitivity.valid = true;
    return sensitivity;
  }

  // Fallback of the stationary solve: march in pseudo-time with growing steps from the
  // flooded film, then Newton on the stationary equations from there.
  bool pseudoTransient(const FilmKinematics& k, double tol) {
    resetToFlooded();
    setKinematics(k);
    const double omega = std::max(std::abs(uMean) / spec.radius, 1.0);
    double dt = 0.05 / omega;
    int total = 0;
    for (int s = 0; s < 200; ++s) {
      if (!newton(1.0 / dt, 1e-6, 40, true)) {
        dt *= 0.25;
        continue;
      }
      total += result.newtonIterations;
      for (int c = 0; c < grid.solverCells(); ++c) Fold[c] = F[c];
      dt *= 1.5;
      if (s > 20 && newton(0.0, tol, 30, true)) {
        result.newtonIterations += total;
        return true;
      }
    }
    return false;
  }
};

ReynoldsSolver::ReynoldsSolver(const FilmSpec& spec) : impl_(std::make_unique<Impl>(spec)) {}
ReynoldsSolver::~ReynoldsSolver() = default;

const FilmResult& ReynoldsSolver::solveStationary(const FilmKinematics& k) {
  const FilmResult& r = impl_->solve(k, 0.0, true);
  std::copy(impl_->F.begin(), impl_->F.end(), impl_->Fold.begin());
  impl_->restartHistory();
  return r;
}

const FilmResult& ReynoldsSolver::step(const FilmKinematics& k, double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("film step: dt must be > 0");
  return impl_->solve(k, impl_->beginStep(dt), false);
}

void ReynoldsSolver::acceptStep() {
  impl_->accept();
  impl_->lastSolveCurrent = false;
}
void ReynoldsSolver::resetToFlooded() {
  impl_->resetToFlooded();
  impl_->lastSolveCurrent = false;
}

const FilmSensitivities& ReynoldsSolver::sensitivities() { return impl_->computeSensitivities(); }

void ReynoldsSolver::setOperatingConditions(double viscosity, double temperature, double clearance) {
  if (!(viscosity > 0.0) || !(temperature > 0.0) || !(clearance > 0.0) || !std::isfinite(viscosity + clearance))
    throw std::invalid_argument("film operating conditions: viscosity, temperature and clearance must be > 0");
  Impl& m = *impl_;
  m.spec.viscosity = viscosity;
  m.spec.temperature = temperature;
  m.spec.clearance = clearance;
  m.setConditionConstants();
  m.lastSolveCurrent = false;
}

void ReynoldsSolver::setHolePressure(double pressure) {
  if (!(pressure >= 0.0) || !std::isfinite(pressure)) throw std::invalid_argument("film hole pressure must be >= 0 (absolute)");
  Impl& m = *impl_;
  for (SupplyHoles& h : m.spec.supply.holes) h.pressure = pressure;
  m.lastSolveCurrent = false;
  m.supplyPressureSpan = std::max(m.supplyPressureSpan, std::abs(pressure - m.spec.ambientPressure));
}

// Backward Euler: F_n (= Fold after an accepted step) and u; BDF2 also F_{n-1} and the
// step that ended at F_n.
int ReynoldsSolver::stateSize() const {
  const int n = impl_->grid.solverCells();
  return impl_->spec.timeScheme == FilmTimeScheme::Bdf2 ? 3 * n + 1 : 2 * n;
}

void ReynoldsSolver::saveState(double* out) const {
  const Impl& m = *impl_;
  const size_t n = m.Fold.size();
  const bool bdf2 = m.spec.timeScheme == FilmTimeScheme::Bdf2;
  std::copy_n((bdf2 ? m.Faccepted : m.Fold).begin(), n, out);  // BDF2's Fold is a step's own
  std::copy(m.u.begin(), m.u.end(), out + n);
  if (bdf2) {
    std::copy(m.Fprevious.begin(), m.Fprevious.end(), out + 2 * n);
    out[3 * n] = m.acceptedStep;
  }
}

void ReynoldsSolver::restoreState(const double* in) {
  Impl& m = *impl_;
  const size_t n = m.Fold.size();
  std::copy(in, in + n, m.Fold.begin());
  std::copy(in + n, in + 2 * n, m.u.begin());
  if (m.spec.timeScheme == FilmTimeScheme::Bdf2) {
    std::copy(in, in + n, m.Faccepted.begin());
    std::copy(in + 2 * n, in + 3 * n, m.Fprevious.begin());
    m.acceptedStep = in[3 * n];
  }
  m.lastSolveCurrent = false;
}
const FilmResult& ReynoldsSolver::result() const {
  impl_->fillPendingFields();
  return impl_->result;
}
const FilmResult& ReynoldsSolver::loads() const { return impl_->result; }
const FilmSpec& ReynoldsSolver::spec() const { return impl_->spec; }

}  // namespace rotorsim
