#ifdef ROTORSIM_WITH_SUNDIALS
#include "core/dynamics/CvodeIntegrator.h"

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>

namespace rotorsim {

namespace {
N_Vector vec(void* p) { return static_cast<N_Vector>(p); }
}  // namespace

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, const IntegratorOptions& options)
    : system_(system), options_(options) {
  n_ = system.dimension();
  if (n_ <= 0) throw std::invalid_argument("cvode: system dimension must be > 0");
  if (!options.absoluteTolerances.empty() && static_cast<int>(options.absoluteTolerances.size()) != n_)
    throw std::invalid_argument("cvode: absoluteTolerances needs one entry per component");
  state_.assign(n_, 0.0);
}

CvodeIntegrator::~CvodeIntegrator() { release(); }

void CvodeIntegrator::release() {
  if (memory_) CVodeFree(&memory_);
  if (solver_) SUNLinSolFree(static_cast<SUNLinearSolver>(solver_));
  if (matrix_) SUNMatDestroy(static_cast<SUNMatrix>(matrix_));
  if (y_) N_VDestroy(vec(y_));
  if (atol_) N_VDestroy(vec(atol_));
  if (context_) {
    SUNContext ctx = static_cast<SUNContext>(context_);
    SUNContext_Free(&ctx);
  }
  memory_ = solver_ = matrix_ = y_ = atol_ = context_ = nullptr;
}

int CvodeIntegrator::evaluateRhs(double t, const double* y, double* ydot) {
  ++rhsCalls_;
  const bool ok = system_.rhs(t, {y, static_cast<size_t>(n_)}, {ydot, static_cast<size_t>(n_)});
  if (!ok) ++rhsFailures_;
  return ok ? 0 : 1;  // > 0: recoverable, CVODE retries with a smaller step
}

namespace {
int cvodeRhs(sunrealtype t, N_Vector y, N_Vector ydot, void* self) {
  return static_cast<CvodeIntegrator*>(self)->evaluateRhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}
}  // namespace

void CvodeIntegrator::initialize(double t0, std::span<const double> y0) {
  if (static_cast<int>(y0.size()) != n_) throw std::invalid_argument("cvode: initial state has the wrong size");
  release();
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) throw IntegrationError("cvode: SUNContext_Create failed");
  context_ = ctx;
  y_ = N_VNew_Serial(n_, ctx);
  atol_ = N_VNew_Serial(n_, ctx);
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(vec(y_)));
  double* a = N_VGetArrayPointer(vec(atol_));
  for (int i = 0; i < n_; ++i)
    a[i] = options_.absoluteTolerances.empty() ? options_.absoluteTolerance : options_.absoluteTolerances[i];
  memory_ = CVodeCreate(CV_BDF, ctx);
  auto check = [](int flag, const char* what) {
    if (flag < 0) throw IntegrationError(fmt::format("cvode: {} failed (flag {})", what, flag));
  };
  check(CVodeInit(memory_, cvodeRhs, t0, vec(y_)), "CVodeInit");
  check(CVodeSetUserData(memory_, this), "CVodeSetUserData");
  check(CVodeSVtolerances(memory_, options_.relativeTolerance, vec(atol_)), "CVodeSVtolerances");
  matrix_ = SUNDenseMatrix(n_, n_, ctx);
  solver_ = SUNLinSol_Dense(vec(y_), static_cast<SUNMatrix>(matrix_), ctx);
  check(CVodeSetLinearSolver(memory_, static_cast<SUNLinearSolver>(solver_), static_cast<SUNMatrix>(matrix_)),
        "CVodeSetLinearSolver");
  if (options_.initialStep > 0) check(CVodeSetInitStep(memory_, options_.initialStep), "CVodeSetInitStep");
  if (options_.maxStep > 0) check(CVodeSetMaxStep(memory_, options_.maxStep), "CVodeSetMaxStep");
  if (options_.minStep > 0) check(CVodeSetMinStep(memory_, options_.minStep), "CVodeSetMinStep");
  check(CVodeSetMaxNumSteps(memory_, options_.maxSteps), "CVodeSetMaxNumSteps");
  check(CVodeSetMaxErrTestFails(memory_, 20), "CVodeSetMaxErrTestFails");
  check(CVodeSetMaxConvFails(memory_, 50), "CVodeSetMaxConvFails");
  t_ = t0;
  std::copy(y0.begin(), y0.end(), state_.begin());
  rhsCalls_ = rhsFailures_ = 0;
  stats_ = {};
}

void CvodeIntegrator::advanceTo(double tOut) {
  if (!(tOut > t_)) throw std::invalid_argument("cvode: output time must be after the current time");
  if (CVodeSetStopTime(memory_, tOut) < 0) throw IntegrationError("cvode: CVodeSetStopTime failed");
  while (t_ < tOut) {
    double tReached = t_;
    const int flag = CVode(memory_, tOut, vec(y_), &tReached, CV_ONE_STEP);
    if (flag < 0)
      throw IntegrationError(fmt::format("cvode: {} at t = {:.6g}", CVodeGetReturnFlagName(flag), t_));
    double h = 0.0;
    CVodeGetLastStep(memory_, &h);
    const double* y = N_VGetArrayPointer(vec(y_));
    std::copy(y, y + n_, state_.begin());
    // In CV_ONE_STEP mode the returned state is the end of the internal step CVODE just
    // accepted (no interpolation), so the film history advances with accepted steps.
    system_.onAccepted(tReached, state_, tReached - t_);
    t_ = (flag == CV_TSTOP_RETURN) ? tOut : tReached;
    ++stats_.steps;
    stats_.lastStep = h;
  }
}

const IntegratorStatistics& CvodeIntegrator::statistics() const {
  if (memory_) {
    long v = 0;
    CVodeGetNumErrTestFails(memory_, &v);
    long conv = 0;
    CVodeGetNumNonlinSolvConvFails(memory_, &conv);
    stats_.rejectedSteps = v + conv;
    long jac = 0;
    CVodeGetNumJacEvals(memory_, &jac);
    stats_.jacobianEvaluations = jac;
  }
  stats_.rhsEvaluations = rhsCalls_;
  stats_.failedRhs = rhsFailures_;
  return stats_;
}

}  // namespace rotorsim
#endif
