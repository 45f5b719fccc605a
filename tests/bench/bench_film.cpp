// Film solver speed: one warm transient step of a journal on a whirl orbit (the periodic
// state is reached before timing starts) and a cold stationary solve, for grids 32x8,
// 64x16, 128x32 and each model. The paper's inner film (Table 3) at eps = 0.6, dt = 2 µs.
// And what a rotor Jacobian's film block costs at that step: the adjoint sensitivities
// (BM_Sensitivities) against nine finite-difference columns, nine more film steps from the
// same history with one input moved each (BM_FiniteDifferenceColumns).
//   build/bin/bench_film --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <numbers>

#include "core/film/BandedLU.h"
#include "core/film/ReynoldsSolver.h"

namespace {
using namespace rotorsim;

FilmSpec innerFilm(CavitationModel model, int nphi, int nz) {
  FilmSpec s;
  s.radius = 3.75e-3;
  s.length = 5e-3;
  s.clearance = 8.5e-6;
  s.viscosity = 0.0107;
  s.temperature = 353.15;
  s.model = model;
  s.cellsCircumferential = nphi;
  s.cellsAxial = nz;
  SupplyHoles h;
  h.count = 6;
  h.diameter = 1.5e-3;
  h.pressure = s.ambientPressure + 2e5;
  s.supply.holes.push_back(h);
  return s;
}

struct Whirl {
  double eps = 0.6, c = 8.5e-6, omega = 2 * std::numbers::pi * 700;
  FilmKinematics at(double t) const {
    FilmKinematics k;
    k.innerPosition = {eps * c * std::cos(omega * t), eps * c * std::sin(omega * t)};
    k.innerVelocity = {-eps * c * omega * std::sin(omega * t), eps * c * omega * std::cos(omega * t)};
    k.innerSpin = 2 * std::numbers::pi * 1500;
    k.outerSpin = 2 * std::numbers::pi * 450;
    k.outerAngle = k.outerSpin * t;
    return k;
  }
};

void BM_WarmStep(benchmark::State& state, CavitationModel model) {
  ReynoldsSolver solver(innerFilm(model, state.range(0), state.range(1)));
  const Whirl w;
  const double dt = 2e-6;
  double t = 0.0;
  solver.solveStationary(w.at(0.0));
  // Two whirl periods first: without that the film is still draining or filling.
  for (; t < 2.0 / 700.0; t += dt) {
    solver.step(w.at(t), dt);
    solver.acceptStep();
  }
  long iterations = 0, steps = 0;
  for (auto _ : state) {
    t += dt;
    const FilmResult& r = solver.step(w.at(t), dt);
    solver.acceptStep();
    iterations += r.newtonIterations;
    ++steps;
    benchmark::DoNotOptimize(r.forceOnInner);
  }
  state.counters["newton_per_step"] = static_cast<double>(iterations) / steps;
}

// The whirl's periodic state, reached before timing starts.
double warmUp(ReynoldsSolver& solver, const Whirl& w, double dt) {
  double t = 0.0;
  solver.solveStationary(w.at(0.0));
  for (; t < 2.0 / 700.0; t += dt) {
    solver.step(w.at(t), dt);
    solver.acceptStep();
  }
  return t;
}

void BM_Sensitivities(benchmark::State& state, CavitationModel model) {
  ReynoldsSolver solver(innerFilm(model, state.range(0), state.range(1)));
  const Whirl w;
  const double dt = 2e-6;
  double t = warmUp(solver, w, dt);
  long refinements = 0, calls = 0;
  for (auto _ : state) {
    state.PauseTiming();
    t += dt;
    solver.acceptStep();
    solver.step(w.at(t), dt);
    state.ResumeTiming();
    const FilmSensitivities& s = solver.sensitivities();
    refinements += s.refinementIterations;
    ++calls;
    benchmark::DoNotOptimize(s.d[0][0]);
  }
  state.counters["refinements_per_call"] = static_cast<double>(refinements) / calls;
}

void BM_FiniteDifferenceColumns(benchmark::State& state, CavitationModel model) {
  ReynoldsSolver solver(innerFilm(model, state.range(0), state.range(1)));
  const Whirl w;
  const double dt = 2e-6, c = w.c;
  double t = warmUp(solver, w, dt);
  long iterations = 0, solves = 0;
  for (auto _ : state) {
    state.PauseTiming();
    t += dt;
    solver.acceptStep();
    const FilmKinematics base = w.at(t);
    solver.step(base, dt);
    state.ResumeTiming();
    // The run-up's nine columns: journal x, y, x', y', ring x, y, x', y', ring spin.
    for (int col = 0; col < 9; ++col) {
      FilmKinematics k = base;
      const double dv = 1e-3 * c * k.innerSpin;
      switch (col) {
        case 0: k.innerPosition.x += 1e-3 * c; break;
        case 1: k.innerPosition.y += 1e-3 * c; break;
        case 2: k.innerVelocity.x += dv; break;
        case 3: k.innerVelocity.y += dv; break;
        case 4: k.outerPosition.x += 1e-3 * c; break;
        case 5: k.outerPosition.y += 1e-3 * c; break;
        case 6: k.outerVelocity.x += dv; break;
        case 7: k.outerVelocity.y += dv; break;
        default: k.outerSpin *= 1.001; break;
      }
      const FilmResult& r = solver.step(k, dt);
      iterations += r.newtonIterations;
      ++solves;
      benchmark::DoNotOptimize(r.forceOnInner);
    }
  }
  state.counters["newton_per_solve"] = static_cast<double>(iterations) / solves;
}

void BM_ColdStationary(benchmark::State& state, CavitationModel model) {
  const Whirl w;
  long iterations = 0, solves = 0;
  ReynoldsSolver solver(innerFilm(model, state.range(0), state.range(1)));
  for (auto _ : state) {
    solver.resetToFlooded();
    const FilmResult& r = solver.solveStationary(w.at(0.0));
    iterations += r.newtonIterations;
    ++solves;
    benchmark::DoNotOptimize(r.forceOnInner);
  }
  state.counters["newton_per_solve"] = static_cast<double>(iterations) / solves;
}

// The band kernels alone, at the size of a film grid N_phi x N_z solved on half its width
// (N_phi N_z / 2 unknowns, N_z sub- and super-diagonals in the folded numbering): a
// diagonally dominant matrix with every band entry set, factorised once, then one solve
// (BM_BandSolve, with its right-hand side reset) or one factorisation (BM_BandFactorize, of
// a fresh copy, the copy timed too) per iteration.
BandedLU bandMatrix(int nphi, int nz) {
  const int n = nphi * nz / 2, kl = nz;
  BandedLU lu;
  lu.resize(n, kl, kl);
  for (int r = 0; r < n; ++r)
    for (int c = std::max(0, r - kl); c <= std::min(n - 1, r + kl); ++c)
      lu.at(r, c) = r == c ? 4.0f * kl : -1.0f / (1 + std::abs(r - c) + (r * 7 + c * 3) % 5);
  return lu;
}

void BM_BandSolve(benchmark::State& state) {
  BandedLU lu = bandMatrix(state.range(0), state.range(1));
  lu.factorize();
  std::vector<double> b(lu.size());
  for (auto _ : state) {
    std::fill(b.begin(), b.end(), 1.0);  // a fresh right-hand side (repeated solves would reach denormals)
    lu.solve(b.data());
    benchmark::DoNotOptimize(b.data());
  }
}

void BM_BandFactorize(benchmark::State& state) {
  const BandedLU original = bandMatrix(state.range(0), state.range(1));
  BandedLU lu = original;
  for (auto _ : state) {
    lu = original;  // the copy is timed too (PauseTiming costs more than it)
    benchmark::DoNotOptimize(lu.factorize());
  }
}

#define FILM_GRIDS ->Args({32, 8})->Args({64, 16})->Args({128, 24})->Args({128, 32})->Unit(benchmark::kMicrosecond)
BENCHMARK(BM_BandSolve) FILM_GRIDS;
BENCHMARK(BM_BandFactorize) FILM_GRIDS;
BENCHMARK_CAPTURE(BM_WarmStep, two_phase, CavitationModel::TwoPhase) FILM_GRIDS;
BENCHMARK_CAPTURE(BM_WarmStep, elrod, CavitationModel::Elrod) FILM_GRIDS;
BENCHMARK_CAPTURE(BM_WarmStep, half_sommerfeld, CavitationModel::HalfSommerfeld) FILM_GRIDS;
BENCHMARK_CAPTURE(BM_WarmStep, short_bearing, CavitationModel::ShortBearing) FILM_GRIDS;
BENCHMARK_CAPTURE(BM_Sensitivities, two_phase, CavitationModel::TwoPhase) FILM_GRIDS;
BENCHMARK_CAPTURE(BM_Sensitivities, elrod, CavitationModel::Elrod) FILM_GRIDS;
BENCHMARK_CAPTURE(BM_Sensitivities, half_sommerfeld, CavitationModel::HalfSommerfeld) FILM_GRIDS;
BENCHMARK_CAPTURE(BM_FiniteDifferenceColumns, two_phase, CavitationModel::TwoPhase) FILM_GRIDS;
BENCHMARK_CAPTURE(BM_ColdStationary, two_phase, CavitationModel::TwoPhase) FILM_GRIDS;
BENCHMARK_CAPTURE(BM_ColdStationary, elrod, CavitationModel::Elrod) FILM_GRIDS;
BENCHMARK_CAPTURE(BM_ColdStationary, half_sommerfeld, CavitationModel::HalfSommerfeld) FILM_GRIDS;
BENCHMARK_CAPTURE(BM_ColdStationary, short_bearing, CavitationModel::ShortBearing) FILM_GRIDS;

}  // namespace

BENCHMARK_MAIN();
