#pragma once
// SUNDIALS CVODE (Hindmarsh et al., ACM TOMS 31 (2005) 363-396) behind the TimeIntegrator
// interface: variable-order (1-5) variable-step BDF, Newton iteration with a dense direct
// linear solver and CVODE's own difference-quotient Jacobian. Run in CV_ONE_STEP mode so
// that OdeSystem::onAccepted is called after every internal step CVODE accepts, with a stop
// time at each output time. Built only with ROTORSIM_WITH_SUNDIALS (the build must link
// sundials_cvode, sundials_nvecserial, sundials_sunmatrixdense, sundials_sunlinsoldense).
#ifdef ROTORSIM_WITH_SUNDIALS
#include <vector>

#include "core/dynamics/TimeIntegrator.h"

namespace rotorsim {

class CvodeIntegrator final : public TimeIntegrator {
 public:
  CvodeIntegrator(OdeSystem& system, const IntegratorOptions& options);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void initialize(double t0, std::span<const double> y0) override;
  void advanceTo(double tOut) override;
  double time() const override { return t_; }
  std::span<const double> state() const override { return state_; }
  const IntegratorStatistics& statistics() const override;

  // The right-hand side as CVODE calls it: 0 ok, 1 recoverable failure (shorter step).
  int evaluateRhs(double t, const double* y, double* ydot);

 private:
  void release();

  OdeSystem& system_;
  IntegratorOptions options_;
  mutable IntegratorStatistics stats_;
  int n_ = 0;
  double t_ = 0.0;
  std::vector<double> state_;
  long rhsCalls_ = 0, rhsFailures_ = 0;
  void* context_ = nullptr;  // SUNContext
  void* memory_ = nullptr;   // CVODE memory
  void* y_ = nullptr;        // N_Vector
  void* atol_ = nullptr;     // N_Vector
  void* matrix_ = nullptr;   // SUNMatrix
  void* solver_ = nullptr;   // SUNLinearSolver
};

}  // namespace rotorsim
#endif
