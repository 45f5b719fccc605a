#include "core/post/FftPlan.h"

#include <fftw3.h>

#include <mutex>
#include <new>
#include <stdexcept>

namespace rotorsim {
namespace {
// FFTW keeps its planner state (wisdom, twiddle caches) process-wide: this lock is the one
// piece of shared state here, and it mirrors FFTW's own.
std::mutex& plannerMutex() {
  static std::mutex m;
  return m;
}
}  // namespace

RealFftPlan::RealFftPlan(std::size_t n) : n_(n) {
  if (n < 2) throw std::invalid_argument("RealFftPlan: length must be >= 2");
  std::lock_guard lock(plannerMutex());
  in_ = fftw_alloc_real(n);
  out_ = reinterpret_cast<std::complex<double>*>(fftw_alloc_complex(n / 2 + 1));
  if (!in_ || !out_) throw std::bad_alloc();
  plan_ = fftw_plan_dft_r2c_1d(static_cast<int>(n), in_, reinterpret_cast<fftw_complex*>(out_),
                               FFTW_ESTIMATE);
  if (!plan_) throw std::runtime_error("FFTW: could not create an r2c plan");
}

RealFftPlan::~RealFftPlan() {
  std::lock_guard lock(plannerMutex());
  if (plan_) fftw_destroy_plan(static_cast<fftw_plan>(plan_));
  fftw_free(in_);
  fftw_free(out_);
}

void RealFftPlan::execute() { fftw_execute(static_cast<fftw_plan>(plan_)); }

ComplexFftPlan::ComplexFftPlan(std::size_t n) : n_(n) {
  if (n < 2) throw std::invalid_argument("ComplexFftPlan: length must be >= 2");
  std::lock_guard lock(plannerMutex());
  in_ = reinterpret_cast<std::complex<double>*>(fftw_alloc_complex(n));
  out_ = reinterpret_cast<std::complex<double>*>(fftw_alloc_complex(n));
  if (!in_ || !out_) throw std::bad_alloc();
  plan_ = fftw_plan_dft_1d(static_cast<int>(n), reinterpret_cast<fftw_complex*>(in_),
                           reinterpret_cast<fftw_complex*>(out_), FFTW_FORWARD, FFTW_ESTIMATE);
  if (!plan_) throw std::runtime_error("FFTW: could not create a c2c plan");
}

ComplexFftPlan::~ComplexFftPlan() {
  std::lock_guard lock(plannerMutex());
  if (plan_) fftw_destroy_plan(static_cast<fftw_plan>(plan_));
  fftw_free(in_);
  fftw_free(out_);
}

void ComplexFftPlan::execute() { fftw_execute(static_cast<fftw_plan>(plan_)); }

}  // namespace rotorsim
