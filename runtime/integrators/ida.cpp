// IDA (SUNDIALS 6.4.1): variable-order BDF for residual-form models
// F(t, y, y') = 0. The start is made consistent with IDACalcIC
// (IDA_YA_YDP_INIT: the algebraic unknowns and all derivatives are computed
// from the differential unknowns, with the `ddt` start values as the guess
// for y'). Sync steps use IDA_NORMAL with the stop time at the boundary and
// keep the step size and order from one sync step to the next. Linear solver
// as for CVODE: dense with the model's Jacobian (or IDA's difference quotient),
// KLU for large sparse models.

#include <ida/ida.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>

#include "runtime/integrators/builtin_algorithms.h"
#include "runtime/integrators/solver_failure.h"
#include "runtime/integrators/sundials_support.h"

namespace cdpm::runtime {

namespace {

using namespace sundials_support;

constexpr int kIdaMaxOrder = 5;

CallbackRecord& RecordOf(void* record) { return *static_cast<CallbackRecord*>(record); }

const char* kSingularRemedy =
    "every algebraic unknown needs an equation whose derivative in it is nonzero at the solution: rewrite the "
    "equation (z^2 = 0 as z = 0), or start the unknown away from where that derivative vanishes";

std::string ModelRemedy(int model_status) {
  return ModelStatusRemedy(model_status, "set MaxTimeStep, or check the model where it divides, takes sqrt or log");
}

class Ida final : public IntegrationBase {
 public:
  const AlgorithmInfo& Info() const override { return IdaInfo(); }
  Status Initialize(ModelInstance& component, double t0, const Properties& properties,
                    const StepLimits& limits) override;
  Status Advance(double t_end, bool may_stop_early, AdvanceReport& report) override;

 private:
  struct MemoryDeleter {
    void operator()(void* memory) const { IDAFree(&memory); }
  };

  static int Residual(realtype t, N_Vector y, N_Vector yp, N_Vector res, void* record);
  static int DenseJacobian(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix jac, void* record,
                           N_Vector, N_Vector, N_Vector);
  static int SparseJacobian(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix jac, void* record,
                            N_Vector, N_Vector, N_Vector);

  void AttachLinearSolver(SetupCheck& check);
  Status ConsistentStart(double t0, double first_output);
  void CopyOut();
  Status SolverFailure(int flag, double t) const;
  // SingularMatrixReason for IDA's last linear solver call.
  std::string SingularReason() const;

  long max_num_steps_ = 0;
  double t_ = 0;
  CallbackRecord record_;
  // Declared so that IDA's memory is freed first and the context last.
  Context context_;
  Vector y_, yp_, id_;
  Matrix matrix_;
  LinearSolver linear_solver_;
  std::unique_ptr<void, MemoryDeleter> memory_;
};

int Ida::Residual(realtype t, N_Vector y, N_Vector yp, N_Vector res, void* record) {
  CallbackRecord& callback = RecordOf(record);
  const int status = callback.component->Residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                                                  N_VGetArrayPointer(res));
  return RecordModelStatus(callback, status, t);
}

int Ida::DenseJacobian(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix jac, void* record,
                       N_Vector, N_Vector, N_Vector) {
  CallbackRecord& callback = RecordOf(record);
  const int status = callback.component->DaeJacobian(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), cj,
                                                     SUNDenseMatrix_Data(jac));
  return RecordModelStatus(callback, status, t);
}

int Ida::SparseJacobian(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix jac, void* record,
                        N_Vector, N_Vector, N_Vector) {
  CallbackRecord& callback = RecordOf(record);
  CopyPattern(callback.component->model().jacobian_pattern, jac);
  const int status = callback.component->DaeSparseJacobian(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), cj,
                                                           SUNSparseMatrix_Data(jac));
  return RecordModelStatus(callback, status, t);
}

void Ida::AttachLinearSolver(SetupCheck& check) {
  const CompiledModel& model = record_.component->model();
  const auto n = static_cast<sunindextype>(model.unknown_count);
  const bool sparse = UsesSparseLinearSolver(model);
  if (sparse) {
    matrix_.reset(SUNSparseMatrix(n, n, static_cast<sunindextype>(model.jacobian_pattern.nonzeros()), CSC_MAT,
                                  context_.get()));
  } else {
    matrix_.reset(SUNDenseMatrix(n, n, context_.get()));
  }
  check.NotNull(matrix_.get(), sparse ? "SUNSparseMatrix" : "SUNDenseMatrix");
  if (!check.ok()) return;
  linear_solver_.reset(sparse ? SUNLinSol_KLU(y_.get(), matrix_.get(), context_.get())
                              : SUNLinSol_Dense(y_.get(), matrix_.get(), context_.get()));
  check.NotNull(linear_solver_.get(), sparse ? "SUNLinSol_KLU" : "SUNLinSol_Dense");
  if (!check.ok()) return;
  check(IDASetLinearSolver(memory_.get(), linear_solver_.get(), matrix_.get()), "IDASetLinearSolver");
  if (sparse) {
    check(IDASetJacFn(memory_.get(), SparseJacobian), "IDASetJacFn");
  } else if (model.dae_jacobian != nullptr) {
    check(IDASetJacFn(memory_.get(), DenseJacobian), "IDASetJacFn");
  }
}

Status Ida::Initialize(ModelInstance& component, double t0, const Properties& properties, const StepLimits& limits) {
  const CompiledModel& model = component.model();
  if (!model.dae || model.dae_residual == nullptr) {
    return Failure(Info(), t0, "the model is an ODE without a residual form", "use an ODE algorithm");
  }
  const double max_step = EffectiveMaxStep(properties, limits);
  if (properties.min_time_step > max_step) {
    return Failure(Info(), t0, "MinTimeStep is larger than MaxTimeStep", "lower MinTimeStep");
  }
  memory_.reset();
  linear_solver_.reset();
  matrix_.reset();
  id_.reset();
  yp_.reset();
  y_.reset();
  context_.reset();
  record_ = CallbackRecord{};
  record_.component = &component;
  t_ = t0;
  max_num_steps_ = properties.max_num_steps;

  SetupCheck check(Info(), t0, IDAGetReturnFlagName);
  SUNContext context = nullptr;
  check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
  if (!check.ok()) return check.status();
  context_.reset(context);
  const auto n = static_cast<sunindextype>(component.size());
  y_.reset(N_VNew_Serial(n, context_.get()));
  yp_.reset(N_VNew_Serial(n, context_.get()));
  id_.reset(N_VNew_Serial(n, context_.get()));
  check.NotNull(y_.get(), "N_VNew_Serial");
  check.NotNull(yp_.get(), "N_VNew_Serial");
  check.NotNull(id_.get(), "N_VNew_Serial");
  if (!check.ok()) return check.status();
  std::copy(component.y.begin(), component.y.end(), N_VGetArrayPointer(y_.get()));
  std::copy(component.yp.begin(), component.yp.end(), N_VGetArrayPointer(yp_.get()));
  double* id = N_VGetArrayPointer(id_.get());
  for (std::size_t i = 0; i < component.size(); ++i) {
    id[i] = i < model.differential_ids.size() ? model.differential_ids[i] : 1.0;
  }
  memory_.reset(IDACreate(context_.get()));
  check.NotNull(memory_.get(), "IDACreate");
  if (!check.ok()) return check.status();

  void* ida = memory_.get();
  check(IDASetErrHandlerFn(ida, StoreErrorMessage, &record_), "IDASetErrHandlerFn");
  check(IDAInit(ida, Residual, t0, y_.get(), yp_.get()), "IDAInit");
  check(IDASetUserData(ida, &record_), "IDASetUserData");
  check(IDASStolerances(ida, properties.relative_tolerance, properties.absolute_tolerance), "IDASStolerances");
  check(IDASetId(ida, id_.get()), "IDASetId");
  if (check.ok()) AttachLinearSolver(check);
  check(IDASetMaxNumSteps(ida, properties.max_num_steps), "IDASetMaxNumSteps");
  check(IDASetMaxOrd(ida, EffectiveMaxOrder(properties, kIdaMaxOrder)), "IDASetMaxOrd");
  check(IDASetMaxStep(ida, max_step), "IDASetMaxStep");
  if (properties.min_time_step > 0) check(IDASetMinStep(ida, properties.min_time_step), "IDASetMinStep");
  if (!check.ok()) return check.status();
  return ConsistentStart(t0, t0 + limits.time_step);
}

Status Ida::ConsistentStart(double t0, double first_output) {
  record_.model_status = kModelOk;
  const int flag = IDACalcIC(memory_.get(), IDA_YA_YDP_INIT, first_output);
  if (flag < 0) {
    std::string detail = FlagName(IDAGetReturnFlagName, flag);
    // A singular matrix is recoverable for IDACalcIC, so it ends as IDA_NO_RECOVERY, and is named here.
    const std::string singular = record_.model_status == kModelOk ? SingularReason() : "";
    if (record_.model_status != kModelOk) detail += ", " + record_.model_reason;
    if (!singular.empty()) detail += ": " + singular;
    return Failure(Info(), t0, "inconsistent initial conditions (IDACalcIC failed: " + detail + ")",
                   singular.empty() ? "give start values that satisfy the algebraic equations, and ddt values as "
                                      "guesses for the derivatives"
                                    : kSingularRemedy);
  }
  SetupCheck check(Info(), t0, IDAGetReturnFlagName);
  check(IDAGetConsistentIC(memory_.get(), y_.get(), yp_.get()), "IDAGetConsistentIC");
  if (check.ok()) CopyOut();
  return check.status();
}

void Ida::CopyOut() {
  ModelInstance& component = *record_.component;
  const double* y = N_VGetArrayPointer(y_.get());
  const double* yp = N_VGetArrayPointer(yp_.get());
  std::copy(y, y + component.size(), component.y.begin());
  std::copy(yp, yp + component.size(), component.yp.begin());
}

Status Ida::Advance(double t_end, bool may_stop_early, AdvanceReport& report) {
  report.internal_steps = 0;
  report.time_reached = t_;
  if (!memory_) return Failure(Info(), t_, "Advance was called without a successful Initialize", "");
  if (!(t_end > t_)) return Status::Ok();
  void* ida = memory_.get();
  SetupCheck check(Info(), t_, IDAGetReturnFlagName);
  long steps_before = 0;
  check(IDAGetNumSteps(ida, &steps_before), "IDAGetNumSteps");
  check(IDASetStopTime(ida, t_end), "IDASetStopTime");
  if (!check.ok()) return check.status();

  record_.model_status = kModelOk;
  realtype t_reached = t_;
  const int flag = IDASolve(ida, t_end, &t_reached, y_.get(), yp_.get(), may_stop_early ? IDA_ONE_STEP : IDA_NORMAL);
  long steps_after = steps_before;
  check(IDAGetNumSteps(ida, &steps_after), "IDAGetNumSteps");
  report.internal_steps = static_cast<std::size_t>(steps_after - steps_before);
  CopyOut();
  t_ = flag == IDA_TSTOP_RETURN ? t_end : t_reached;
  report.time_reached = t_;
  if (flag < 0) return SolverFailure(flag, t_reached);
  return check.status();
}

std::string Ida::SingularReason() const {
  long last_linear_flag = 0;
  if (IDAGetLastLinFlag(memory_.get(), &last_linear_flag) != IDA_SUCCESS) return "";
  return SingularMatrixReason(last_linear_flag, linear_solver_.get(), *record_.component);
}

Status Ida::SolverFailure(int flag, double t) const {
  const bool model_failed = record_.model_status != kModelOk;
  if (!model_failed && (flag == IDA_CONV_FAIL || flag == IDA_LSETUP_FAIL)) {
    if (std::string singular = SingularReason(); !singular.empty()) return Failure(Info(), t, singular, kSingularRemedy);
  }
  switch (flag) {
    case IDA_TOO_MUCH_WORK:
      return Failure(Info(), t, "too much work (MaxNumSteps = " + std::to_string(max_num_steps_) + " reached)",
                     "increase MaxNumSteps");
    case IDA_TOO_MUCH_ACC:
      return Failure(Info(), t, "too much accuracy requested", "loosen RelativeTolerance or AbsoluteTolerance");
    case IDA_ERR_FAIL:
      if (model_failed) return Failure(Info(), t, record_.model_reason, ModelRemedy(record_.model_status));
      return Failure(Info(), t, "error test failures", "lower MinTimeStep, set MaxTimeStep or loosen the tolerances");
    case IDA_CONV_FAIL:
      if (model_failed) return Failure(Info(), t, record_.model_reason, ModelRemedy(record_.model_status));
      return Failure(Info(), t, "convergence test failures",
                     "check that the algebraic equations have a solution near the current state; set MaxTimeStep");
    case IDA_LSETUP_FAIL:
      if (model_failed) return Failure(Info(), t, "the Jacobian failed: " + record_.model_reason, "");
      return Failure(Info(), t, "the linear solver setup failed unrecoverably", "");
    case IDA_LSOLVE_FAIL:
      return Failure(Info(), t, "the linear solve failed", "set MaxTimeStep");
    case IDA_RES_FAIL:
    case IDA_REP_RES_ERR:
    case IDA_FIRST_RES_FAIL:
      if (model_failed) return Failure(Info(), t, record_.model_reason, ModelRemedy(record_.model_status));
      break;
    default:
      break;
  }
  std::string reason = FlagName(IDAGetReturnFlagName, flag);
  if (!record_.solver_message.empty()) reason += ": " + record_.solver_message;
  return Failure(Info(), t, reason, "");
}

}  // namespace

std::unique_ptr<IntegrationBase> MakeIda() { return std::make_unique<Ida>(); }

}  // namespace cdpm::runtime
