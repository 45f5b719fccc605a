#pragma once
// FFTW plans with their own aligned buffers, made once per analysis and executed per
// window (FFTW's advice: plan once, execute many times). FFTW's planner is not
// thread-safe (only fftw_execute is), so plan creation and destruction take one
// process-wide lock; executing needs none. FFTW_ESTIMATE: a plan costs microseconds and
// does not overwrite the buffers; the analyses here are far from FFT-bound.
#include <complex>
#include <cstddef>

namespace rotorsim {

// Real input of length n -> n/2 + 1 complex bins (fftw_plan_dft_r2c_1d).
class RealFftPlan {
 public:
  explicit RealFftPlan(std::size_t n);
  ~RealFftPlan();
  RealFftPlan(const RealFftPlan&) = delete;
  RealFftPlan& operator=(const RealFftPlan&) = delete;
  double* input() { return in_; }
  const std::complex<double>* output() const { return out_; }
  std::size_t size() const { return n_; }
  void execute();

 private:
  std::size_t n_;
  double* in_ = nullptr;
  std::complex<double>* out_ = nullptr;
  void* plan_ = nullptr;
};

// Complex forward transform, X_k = sum_n x_n exp(-2 pi i k n / N) (fftw_plan_dft_1d, FORWARD):
// a component exp(+i w t) lands at positive frequency.
class ComplexFftPlan {
 public:
  explicit ComplexFftPlan(std::size_t n);
  ~ComplexFftPlan();
  ComplexFftPlan(const ComplexFftPlan&) = delete;
  ComplexFftPlan& operator=(const ComplexFftPlan&) = delete;
  std::complex<double>* input() { return in_; }
  const std::complex<double>* output() const { return out_; }
  std::size_t size() const { return n_; }
  void execute();

 private:
  std::size_t n_;
  std::complex<double>* in_ = nullptr;
  std::complex<double>* out_ = nullptr;
  void* plan_ = nullptr;
};

}  // namespace rotorsim
