#include "runtime/integrators/cvode_algorithm.h"

#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>

#include "runtime/integrators/solver_failure.h"

namespace cdpm::runtime {

using namespace sundials_support;

namespace {

CallbackRecord& RecordOf(void* record) { return *static_cast<CallbackRecord*>(record); }

bool IsRhsFailure(int flag) {
  return flag == CV_RHSFUNC_FAIL || flag == CV_FIRST_RHSFUNC_ERR || flag == CV_REPTD_RHSFUNC_ERR ||
         flag == CV_UNREC_RHSFUNC_ERR;
}

std::string ModelRemedy(int model_status) {
  return ModelStatusRemedy(model_status, "set MaxTimeStep, or check the model where it divides, takes sqrt or log");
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
  const CompiledModel& model = record_.component->model();
  const auto n = static_cast<sunindextype>(model.unknown_count);
  if (UsesSparseLinearSolver(model)) {
    const auto nonzeros = static_cast<sunindextype>(model.jacobian_pattern.nonzeros());
    matrix_.reset(SUNSparseMatrix(n, n, nonzeros, CSC_MAT, context_.get()));
    check.NotNull(matrix_.get(), "SUNSparseMatrix");
    if (!check.ok()) return;
    linear_solver_.reset(SUNLinSol_KLU(y_.get(), matrix_.get(), context_.get()));
    check.NotNull(linear_solver_.get(), "SUNLinSol_KLU");
    if (!check.ok()) return;
    check(CVodeSetLinearSolver(memory_.get(), linear_solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(memory_.get(), SparseJacobian), "CVodeSetJacFn");
    return;
  }
  matrix_.reset(SUNDenseMatrix(n, n, context_.get()));
  check.NotNull(matrix_.get(), "SUNDenseMatrix");
  if (!check.ok()) return;
  linear_solver_.reset(SUNLinSol_Dense(y_.get(), matrix_.get(), context_.get()));
  check.NotNull(linear_solver_.get(), "SUNLinSol_Dense");
  if (!check.ok()) return;
  check(CVodeSetLinearSolver(memory_.get(), linear_solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
  if (model.ode_jacobian != nullptr) check(CVodeSetJacFn(memory_.get(), DenseJacobian), "CVodeSetJacFn");
}

Status CvodeAlgorithm::Initialize(ModelInstance& component, double t0, const Properties& properties,
                                  const StepLimits& limits) {
  if (component.model().dae || component.model().ode_rhs == nullptr) {
    return Failure(Info(), t0, "the model is a DAE, which needs a DAE algorithm", "use IDA");
  }
  const double max_step = EffectiveMaxStep(properties, limits);
  if (properties.min_time_step > max_step) {
    return Failure(Info(), t0, "MinTimeStep is larger than MaxTimeStep", "lower MinTimeStep");
  }
  memory_.reset();
  linear_solver_.reset();
  matrix_.reset();
  y_.reset();
  context_.reset();
  record_ = CallbackRecord{};
  record_.component = &component;
  t_ = t0;
  max_num_steps_ = properties.max_num_steps;

  SetupCheck check(Info(), t0, CVodeGetReturnFlagName);
  SUNContext context = nullptr;
  check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
  if (!check.ok()) return check.status();
  context_.reset(context);
  y_.reset(N_VNew_Serial(static_cast<sunindextype>(component.size()), context_.get()));
  check.NotNull(y_.get(), "N_VNew_Serial");
  if (!check.ok()) return check.status();
  std::copy(component.y.begin(), component.y.end(), N_VGetArrayPointer(y_.get()));
  memory_.reset(CVodeCreate(method_, context_.get()));
  check.NotNull(memory_.get(), "CVodeCreate");
  if (!check.ok()) return check.status();

  void* cvode = memory_.get();
  check(CVodeSetErrHandlerFn(cvode, StoreErrorMessage, &record_), "CVodeSetErrHandlerFn");
  check(CVodeInit(cvode, Rhs, t0, y_.get()), "CVodeInit");
  check(CVodeSetUserData(cvode, &record_), "CVodeSetUserData");
  check(CVodeSStolerances(cvode, properties.relative_tolerance, properties.absolute_tolerance), "CVodeSStolerances");
  if (check.ok()) AttachLinearSolver(check);
  check(CVodeSetMaxNumSteps(cvode, properties.max_num_steps), "CVodeSetMaxNumSteps");
  check(CVodeSetMaxOrd(cvode, EffectiveMaxOrder(properties, method_max_order_)), "CVodeSetMaxOrd");
  check(CVodeSetMaxStep(cvode, max_step), "CVodeSetMaxStep");
  if (properties.min_time_step > 0) check(CVodeSetMinStep(cvode, properties.min_time_step), "CVodeSetMinStep");
  if (method_ == CV_BDF) {
    check(CVodeSetStabLimDet(cvode, properties.stability_limit_detection ? SUNTRUE : SUNFALSE), "CVodeSetStabLimDet");
  }
  return check.status();
}

Status CvodeAlgorithm::Advance(double t_end, bool may_stop_early, AdvanceReport& report) {
  report.internal_steps = 0;
  report.time_reached = t_;
  if (!memory_) return Failure(Info(), t_, "Advance was called without a successful Initialize", "");
  if (!(t_end > t_)) return Status::Ok();
  void* cvode = memory_.get();
  SetupCheck check(Info(), t_, CVodeGetReturnFlagName);
  long steps_before = 0;
  check(CVodeGetNumSteps(cvode, &steps_before), "CVodeGetNumSteps");
  check(CVodeSetStopTime(cvode, t_end), "CVodeSetStopTime");
  if (!check.ok()) return check.status();

  record_.model_status = kModelOk;
  realtype t_reached = t_;
  const int flag = CVode(cvode, t_end, y_.get(), &t_reached, may_stop_early ? CV_ONE_STEP : CV_NORMAL);
  long steps_after = steps_before;
  check(CVodeGetNumSteps(cvode, &steps_after), "CVodeGetNumSteps");
  report.internal_steps = static_cast<std::size_t>(steps_after - steps_before);
  const double* solution = N_VGetArrayPointer(y_.get());
  std::copy(solution, solution + record_.component->size(), record_.component->y.begin());
  t_ = flag == CV_TSTOP_RETURN ? t_end : t_reached;
  report.time_reached = t_;
  if (flag < 0) return SolverFailure(flag, t_reached);
  return check.status();
}

Status CvodeAlgorithm::SolverFailure(int flag, double t) const {
  const bool model_failed = record_.model_status != kModelOk;
  const bool adams = method_ == CV_ADAMS;
  switch (flag) {
    case CV_TOO_MUCH_WORK:
      return Failure(Info(), t, "too much work (MaxNumSteps = " + std::to_string(max_num_steps_) + " reached)",
                     adams ? "increase MaxNumSteps, or try CvodeBDF or Rosenbrock4 for stiff problems"
                           : "increase MaxNumSteps");
    case CV_TOO_MUCH_ACC:
      return Failure(Info(), t, "too much accuracy requested", "loosen RelativeTolerance or AbsoluteTolerance");
    case CV_ERR_FAILURE:
      if (model_failed) return Failure(Info(), t, record_.model_reason, ModelRemedy(record_.model_status));
      return Failure(Info(), t, "error test failures",
                     adams ? "lower MinTimeStep, set MaxTimeStep or loosen the tolerances; try CvodeBDF or Rosenbrock4 "
                             "for stiff problems"
                           : "lower MinTimeStep, set MaxTimeStep or loosen the tolerances");
    case CV_CONV_FAILURE:
      if (model_failed) return Failure(Info(), t, record_.model_reason, ModelRemedy(record_.model_status));
      return Failure(Info(), t, "convergence test failures",
                     "if the model has an algebraic loop use IDA; otherwise lower MinTimeStep or set MaxTimeStep");
    case CV_LSETUP_FAIL:
      if (model_failed) return Failure(Info(), t, "the Jacobian failed: " + record_.model_reason, "");
      // A singular matrix is recoverable for CVODE (a retry with a smaller step), so this is another failure.
      return Failure(Info(), t, "the linear solver setup failed unrecoverably", "");
    case CV_LSOLVE_FAIL:
      return Failure(Info(), t, "the linear solve failed", "set MaxTimeStep");
    default:
      break;
  }
  if (IsRhsFailure(flag) && model_failed) {
    return Failure(Info(), t, record_.model_reason, ModelRemedy(record_.model_status));
  }
  std::string reason = FlagName(CVodeGetReturnFlagName, flag);
  if (!record_.solver_message.empty()) reason += ": " + record_.solver_message;
  return Failure(Info(), t, reason, "");
}

}  // namespace cdpm::runtime
