// Time integration of the journal benchmark (paper Sect. 2.4): one load cycle from the
// flooded start, per integrator, Jacobian reuse and grid. Counters: accepted steps and film
// solves per cycle. Run e.g.
//   build/bin/bench_dynamics --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "core/validation/JournalBenchmark.h"

namespace {

using namespace rotorsim;

void journalCycle(benchmark::State& state, IntegratorMethod method) {
  JournalBenchmarkSpec spec;
  spec.model = CavitationModel::Elrod;
  spec.cellsCircumferential = static_cast<int>(state.range(0));
  spec.cellsAxial = static_cast<int>(state.range(1));
  spec.cycles = 1;
  spec.method = method;
  spec.integrator = JournalBenchmarkSpec::defaultIntegratorOptions(1e-4);
  spec.integrator.jacobianReuse = static_cast<int>(state.range(2));
  JournalBenchmarkResult r;
  for (auto _ : state) {
    r = runJournalBenchmark(spec);
    benchmark::DoNotOptimize(r.samples.data());
  }
  state.counters["steps"] = static_cast<double>(r.statistics.steps);
  state.counters["film_solves"] = static_cast<double>(r.filmSolves);
  state.counters["rejected"] = static_cast<double>(r.statistics.rejectedSteps);
}

void BM_JournalCycleRos2(benchmark::State& state) { journalCycle(state, IntegratorMethod::Rosenbrock2); }
BENCHMARK(BM_JournalCycleRos2)
    ->Args({32, 8, 1})
    ->Args({32, 8, 5})
    ->Args({64, 8, 5})
    ->Args({128, 16, 5})
    ->Unit(benchmark::kMillisecond);

void BM_JournalCycleCvode(benchmark::State& state) {
  if (!integratorMethodAvailable(IntegratorMethod::CvodeBdf)) {
    state.SkipWithError("CVODE not in this build (ROTORSIM_WITH_SUNDIALS)");
    return;
  }
  journalCycle(state, IntegratorMethod::CvodeBdf);
}
BENCHMARK(BM_JournalCycleCvode)->Args({32, 8, 1})->Args({64, 8, 1})->Args({128, 16, 1})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
