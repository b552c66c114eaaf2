#include "runtime/integrators/cvode_algorithm.h"

#include <cvode/cvode.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <utility>

#include "cdpm/check.h"
#include "runtime/integrators/solver_failure.h"
#include "runtime/integrators/sundials_crossings.h"

namespace cdpm::runtime {

using namespace sundials_support;

namespace {

CallbackRecord& RecordOf(void* record) { return *static_cast<CallbackRecord*>(record); }

constexpr PropertySetters kCvodeSetters{"CVode", CVodeSStolerances, CVodeSetMaxNumSteps, CVodeSetMaxOrd,
                                        CVodeSetMaxStep, CVodeSetMinStep};

constexpr StepCalls kCvodeStepCalls{CVodeGetReturnFlagName, CVodeSetStopTime, "CVodeSetStopTime", CVodeGetNumSteps,
                                    "CVodeGetNumSteps", CV_TSTOP_RETURN};

constexpr RootModes kCvodeRootModes{CV_NORMAL, CV_ONE_STEP, CV_ROOT_RETURN, CV_TSTOP_RETURN};

constexpr const char* kWatchRemedy = "set MaxTimeStep, or check the model where it divides, takes sqrt or log";

constexpr MethodRemedies kAdamsRemedies{
    "increase MaxNumSteps, or try CvodeBDF or Rosenbrock4 for stiff problems",
    "lower MinTimeStep, set MaxTimeStep or loosen the tolerances; try CvodeBDF or Rosenbrock4 for stiff problems",
    "if the model has an algebraic loop use IDA; otherwise lower MinTimeStep or set MaxTimeStep"};
constexpr MethodRemedies kBdfRemedies{
    "increase MaxNumSteps", "lower MinTimeStep, set MaxTimeStep or loosen the tolerances",
    "if the model has an algebraic loop use IDA; otherwise lower MinTimeStep or set MaxTimeStep"};

SolveFailure SolveFailureOf(int flag) {
  switch (flag) {
    case CV_TOO_MUCH_WORK:
      return SolveFailure::kTooMuchWork;
    case CV_TOO_MUCH_ACC:
      return SolveFailure::kTooMuchAccuracy;
    case CV_ERR_FAILURE:
      return SolveFailure::kErrorTest;
    case CV_CONV_FAILURE:
      return SolveFailure::kConvergence;
    case CV_LSETUP_FAIL:
      return SolveFailure::kLinearSetup;
    case CV_LSOLVE_FAIL:
      return SolveFailure::kLinearSolve;
    case CV_MEM_FAIL:
      return SolveFailure::kOutOfMemory;
    case CV_RHSFUNC_FAIL:
    case CV_FIRST_RHSFUNC_ERR:
    case CV_REPTD_RHSFUNC_ERR:
    case CV_UNREC_RHSFUNC_ERR:
      return SolveFailure::kModelCallback;
    default:
      return SolveFailure::kOther;
  }
}

}  // namespace

void CvodeAlgorithm::MemoryDeleter::operator()(void* memory) const { CVodeFree(&memory); }

CvodeAlgorithm::CvodeAlgorithm(int method, const AlgorithmInfo& info, int method_max_order)
    : method_(method), info_(&info), method_max_order_(method_max_order) {}

int CvodeAlgorithm::Rhs(realtype t, N_Vector y, N_Vector ydot, void* record) {
  CallbackRecord& callback = RecordOf(record);
  const int status = callback.component->Rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return RecordModelStatus(callback, status, t);
}

int CvodeAlgorithm::Roots(realtype t, N_Vector y, realtype* g, void* record) {
  CallbackRecord& callback = RecordOf(record);
  return RecordModelStatus(callback, callback.watch->Functions(t, N_VGetArrayPointer(y), nullptr, g), t);
}

int CvodeAlgorithm::DenseJacobian(realtype t, N_Vector y, N_Vector, SUNMatrix jac, void* record, N_Vector, N_Vector,
                                  N_Vector) {
  CallbackRecord& callback = RecordOf(record);
  // SUNDIALS dense matrices are column-major like the model's Jacobian.
  const int status = callback.component->OdeJacobian(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(jac));
  return RecordModelStatus(callback, status, t);
}

int CvodeAlgorithm::SparseJacobian(realtype t, N_Vector y, N_Vector, SUNMatrix jac, void* record, N_Vector, N_Vector,
                                   N_Vector) {
  CallbackRecord& callback = RecordOf(record);
  CopyPattern(callback.component->model().jacobian_pattern, jac);
  const int status = callback.component->OdeSparseJacobian(t, N_VGetArrayPointer(y), SUNSparseMatrix_Data(jac));
  return RecordModelStatus(callback, status, t);
}

void CvodeAlgorithm::AttachLinearSolver(SetupCheck& check) {
  const CompiledModel& model = run_.record.component->model();
  linear_system_ = CreateLinearSystem(model, y_.get(), context_.get(), check);
  if (!check.ok()) return;
  check(CVodeSetLinearSolver(memory_.get(), linear_system_.solver.get(), linear_system_.matrix.get()),
        "CVodeSetLinearSolver");
  if (linear_system_.sparse) {
    check(CVodeSetJacFn(memory_.get(), SparseJacobian), "CVodeSetJacFn");
  } else if (model.ode_jacobian != nullptr) {
    check(CVodeSetJacFn(memory_.get(), DenseJacobian), "CVodeSetJacFn");
  }
}

Status CvodeAlgorithm::Initialize(ModelInstance& component, double t0, const Properties& properties,
                                  const StepLimits& limits) {
  if (component.model().dae || component.model().ode_rhs == nullptr) {
    return Failure(Info(), t0, "the model is a DAE, which needs a DAE algorithm", "use IDA");
  }
  const double max_step = EffectiveMaxStep(properties, limits);
  ReleaseSolver();
  watch_ = CrossingWatch();
  if (Status start = StartRun(Info(), component, t0, properties, max_step, run_); !start.ok() || run_.stateless) {
    return start;
  }

  SetupCheck check(Info(), t0, CVodeGetReturnFlagName);
  context_ = CreateContext(check);
  if (!check.ok()) return check.status();
  y_ = CreateVector(component.y, context_.get(), check);
  watch_ = CrossingWatch(component);
  armed_ = false;
  if (watch_.watching()) {
    run_.record.watch = &watch_;
    interpolated_ = CreateVector(component.y, context_.get(), check);
  }
  if (!check.ok()) return check.status();
  memory_.reset(CVodeCreate(method_, context_.get()));
  check.NotNull(memory_.get(), "CVodeCreate");
  if (!check.ok()) return check.status();

  void* cvode = memory_.get();
  check(CVodeSetErrHandlerFn(cvode, StoreErrorMessage, &run_.record), "CVodeSetErrHandlerFn");
  check(CVodeInit(cvode, Rhs, t0, y_.get()), "CVodeInit");
  check(CVodeSetUserData(cvode, &run_.record), "CVodeSetUserData");
  if (watch_.watching()) check(CVodeRootInit(cvode, static_cast<int>(watch_.size()), Roots), "CVodeRootInit");
  ApplyProperties(kCvodeSetters, cvode, properties, method_max_order_, max_step, check);
  if (check.ok()) AttachLinearSolver(check);
  if (method_ == CV_BDF) {
    check(CVodeSetStabLimDet(cvode, properties.stability_limit_detection ? SUNTRUE : SUNFALSE), "CVodeSetStabLimDet");
  }
  return check.status();
}

double CvodeAlgorithm::NextStepSize() const {
  realtype step = 0;
  return memory_ && CVodeGetCurrentStep(memory_.get(), &step) == CV_SUCCESS ? step : 0;
}

// Restarted afresh where a held input jumped (AdvanceAcrossInputJump).
Status CvodeAlgorithm::Advance(double t_end, bool may_stop_early, AdvanceReport& report) {
  return AdvanceAcrossInputJump(
      std::exchange(inputs_changed_, false), last_flag_, CV_ERR_FAILURE, CV_CONV_FAILURE, t_end, report,
      [&](AdvanceReport& attempt) { return AdvanceOnce(t_end, may_stop_early, attempt); },
      [&] { return Restart(run_.t); });
}

Status CvodeAlgorithm::AdvanceOnce(double t_end, bool may_stop_early, AdvanceReport& report) {
  last_flag_ = 0;
  void* cvode = memory_.get();
  report.crossing_found = false;
  report.crossed.clear();
  ModelInstance* component = run_.record.component;
  double* y = y_ ? N_VGetArrayPointer(y_.get()) : nullptr;
  if (watch_.watching() && cvode != nullptr && !armed_ && t_end > run_.t) {
    if (int status = watch_.Arm(run_.t, y, nullptr)) return ModelFailure(Info(), run_.t, status, *component, kWatchRemedy);
    armed_ = true;
  }
  CrossingOutcome outcome;
  auto step = [&](int mode, realtype& t_reached) { return CVode(cvode, t_end, y_.get(), &t_reached, mode); };
  auto interpolate = [&](double t, std::vector<double>& values, std::vector<double>&) {
    CDPM_CHECK(CVodeGetDky(cvode, t, 0, interpolated_.get()) == CV_SUCCESS, "a crossing is located inside the last step");
    const double* solution = N_VGetArrayPointer(interpolated_.get());
    std::copy(solution, solution + component->size(), values.begin());
    return static_cast<int>(kModelOk);
  };
  Status status = AdvanceRun(
      Info(), kCvodeStepCalls, cvode, run_, t_end, report,
      [&](realtype& t_reached) {
        if (!watch_.watching()) return step(may_stop_early ? CV_ONE_STEP : CV_NORMAL, t_reached);
        return SolveWatchingCrossings(watch_, kCvodeRootModes, may_stop_early, step, t_reached, y, nullptr,
                                      component->size(), interpolate, outcome);
      },
      [&] { std::copy(y, y + component->size(), component->y.begin()); },
      [&](int flag, double t) {
        if (flag == kWatchFailed) return ModelFailure(Info(), outcome.model_time, outcome.model_status, *component, kWatchRemedy);
        last_flag_ = flag;
        return SolverFailure(flag, t);
      });
  if (status.ok() && outcome.found) {
    report.crossing_found = true;
    report.crossed = std::move(outcome.located.crossed);
    armed_ = false;
  }
  return status;
}

Status CvodeAlgorithm::Restart(double t) {
  if (run_.stateless) {
    run_.t = t;
    return Status::Ok();
  }
  if (!memory_) return Failure(Info(), t, "Restart was called without a successful Initialize", "");
  const std::vector<double>& y = run_.record.component->y;
  std::copy(y.begin(), y.end(), N_VGetArrayPointer(y_.get()));
  SetupCheck check(Info(), t, CVodeGetReturnFlagName);
  check(CVodeReInit(memory_.get(), t, y_.get()), "CVodeReInit");
  if (check.ok()) run_.t = t;
  armed_ = false;
  return check.status();
}

void CvodeAlgorithm::ReleaseSolver() {
  memory_.reset();
  linear_system_.solver.reset();
  linear_system_.matrix.reset();
  interpolated_.reset();
  y_.reset();
  context_.reset();
}

Status CvodeAlgorithm::SolverFailure(int flag, double t) const {
  return SolveFailureStatus(Info(), t, SolveFailureOf(flag), FlagName(CVodeGetReturnFlagName, flag), run_.record,
                            run_.max_num_steps, method_ == CV_ADAMS ? kAdamsRemedies : kBdfRemedies);
}

}  // namespace cdpm::runtime
