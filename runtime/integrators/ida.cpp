// IDA (SUNDIALS 6.4.1): variable-order BDF for residual-form models
// F(t, y, y') = 0. The start is made consistent with IDACalcIC
// (IDA_YA_YDP_INIT: the algebraic unknowns and all derivatives are computed
// from the differential unknowns, with the `ddt` start values as the guess
// for y'); Restart does the same after IDAReInit. Sync steps use IDA_NORMAL
// with the stop time at the boundary and keep the step size and order from one
// sync step to the next. Linear solver
// as for CVODE: dense with the model's Jacobian (or IDA's difference quotient),
// KLU for large sparse models. State crossings: IDARootInit with their
// functions, only for a model that has them (sundials_crossings.h).

#include <ida/ida.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "runtime/integrators/builtin_algorithms.h"
#include "cdpm/check.h"
#include "runtime/integrators/solver_failure.h"
#include "runtime/integrators/sundials_crossings.h"
#include "runtime/integrators/sundials_support.h"

namespace cdpm::runtime {

namespace {

using namespace sundials_support;

constexpr int kIdaMaxOrder = 5;

CallbackRecord& RecordOf(void* record) { return *static_cast<CallbackRecord*>(record); }

const char* kSingularRemedy =
    "every algebraic unknown needs an equation whose derivative in it is nonzero at the solution: rewrite the "
    "equation (z^2 = 0 as z = 0), or start the unknown away from where that derivative vanishes";

const char* kStartRemedy =
    "give start values that satisfy the algebraic equations, and ddt values as guesses for the derivatives";

// Algebraic equations named when IDACalcIC fails: those furthest from 0 at the start.
constexpr std::size_t kResidualsNamed = 3;

constexpr PropertySetters kIdaSetters{"IDA", IDASStolerances, IDASetMaxNumSteps, IDASetMaxOrd, IDASetMaxStep,
                                      IDASetMinStep};

constexpr StepCalls kIdaStepCalls{IDAGetReturnFlagName, IDASetStopTime, "IDASetStopTime", IDAGetNumSteps, "IDAGetNumSteps",
                                  IDA_TSTOP_RETURN};

constexpr RootModes kIdaRootModes{IDA_NORMAL, IDA_ONE_STEP, IDA_ROOT_RETURN, IDA_TSTOP_RETURN};

constexpr const char* kWatchRemedy = "set MaxTimeStep, or check the model where it divides, takes sqrt or log";

constexpr MethodRemedies kIdaRemedies{
    "increase MaxNumSteps", "lower MinTimeStep, set MaxTimeStep or loosen the tolerances",
    "check that the algebraic equations have a solution near the current state; set MaxTimeStep"};

SolveFailure SolveFailureOf(int flag) {
  switch (flag) {
    case IDA_TOO_MUCH_WORK:
      return SolveFailure::kTooMuchWork;
    case IDA_TOO_MUCH_ACC:
      return SolveFailure::kTooMuchAccuracy;
    case IDA_ERR_FAIL:
      return SolveFailure::kErrorTest;
    case IDA_CONV_FAIL:
      return SolveFailure::kConvergence;
    case IDA_LSETUP_FAIL:
      return SolveFailure::kLinearSetup;
    case IDA_LSOLVE_FAIL:
      return SolveFailure::kLinearSolve;
    case IDA_MEM_FAIL:
      return SolveFailure::kOutOfMemory;
    case IDA_RES_FAIL:
    case IDA_REP_RES_ERR:
    case IDA_FIRST_RES_FAIL:
      return SolveFailure::kModelCallback;
    default:
      return SolveFailure::kOther;
  }
}

// IDASetId's vector: 1 for a differential unknown, 0 for an algebraic one; 1 where the model gives none.
std::vector<double> DifferentialIds(const ModelInstance& component) {
  const std::vector<double>& ids = component.model().differential_ids;
  std::vector<double> id(component.size(), 1.0);
  std::copy_n(ids.begin(), std::min(ids.size(), id.size()), id.begin());
  return id;
}

class Ida final : public IntegrationBase {
 public:
  const AlgorithmInfo& Info() const override { return IdaInfo(); }
  Status Initialize(ModelInstance& component, double t0, const Properties& properties,
                    const StepLimits& limits) override;
  Status Advance(double t_end, bool may_stop_early, AdvanceReport& report) override;
  double NextStepSize() const override;
  Status Restart(double t) override;
  // The memories of the crossings may have changed with the inputs, and a
  // held input that jumped is a discontinuity (see Advance).
  void InputsChanged() override {
    armed_ = false;
    inputs_changed_ = true;
  }

 private:
  struct MemoryDeleter {
    void operator()(void* memory) const { IDAFree(&memory); }
  };

  static int Residual(realtype t, N_Vector y, N_Vector yp, N_Vector res, void* record);
  static int Roots(realtype t, N_Vector y, N_Vector yp, realtype* g, void* record);
  static int DenseJacobian(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix jac, void* record,
                           N_Vector, N_Vector, N_Vector);
  static int SparseJacobian(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix jac, void* record,
                            N_Vector, N_Vector, N_Vector);

  void AttachLinearSolver(SetupCheck& check);
  // Frees the SUNDIALS objects of an earlier Initialize, IDA's memory first.
  void ReleaseSolver();
  Status ConsistentStart(double t0, double first_output);
  std::string StartResiduals(double t0, std::string& remedy) const;
  void CopyOut();
  Status SolverFailure(int flag, double t) const;
  Status AdvanceOnce(double t_end, bool may_stop_early, AdvanceReport& report);
  // SingularMatrixReason for IDA's last linear solver call.
  std::string SingularReason() const;

  SolverRun run_;
  CrossingWatch watch_;
  bool armed_ = false;  // the watch's left end is the current time
  bool inputs_changed_ = false;  // since the last Advance
  int last_flag_ = 0;            // of the last IDASolve call that failed; 0: none
  double time_step_ = 0;  // IDACalcIC's first output time is one TimeStep ahead
  // Declared so that IDA's memory is freed first and the context last.
  Context context_;
  Vector y_, yp_, id_;
  Vector interpolated_y_, interpolated_yp_;  // IDAGetDky's results, with crossings only
  LinearSystem linear_system_;
  std::unique_ptr<void, MemoryDeleter> memory_;
};

int Ida::Residual(realtype t, N_Vector y, N_Vector yp, N_Vector res, void* record) {
  CallbackRecord& callback = RecordOf(record);
  const int status = callback.component->Residual(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp),
                                                  N_VGetArrayPointer(res));
  return RecordModelStatus(callback, status, t);
}

int Ida::Roots(realtype t, N_Vector y, N_Vector yp, realtype* g, void* record) {
  CallbackRecord& callback = RecordOf(record);
  return RecordModelStatus(callback, callback.watch->Functions(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), g),
                           t);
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
  const CompiledModel& model = run_.record.component->model();
  linear_system_ = CreateLinearSystem(model, y_.get(), context_.get(), check);
  if (!check.ok()) return;
  check(IDASetLinearSolver(memory_.get(), linear_system_.solver.get(), linear_system_.matrix.get()),
        "IDASetLinearSolver");
  if (linear_system_.sparse) {
    check(IDASetJacFn(memory_.get(), SparseJacobian), "IDASetJacFn");
  } else if (model.dae_jacobian != nullptr) {
    check(IDASetJacFn(memory_.get(), DenseJacobian), "IDASetJacFn");
  }
}

void Ida::ReleaseSolver() {
  memory_.reset();
  linear_system_.solver.reset();
  linear_system_.matrix.reset();
  interpolated_yp_.reset();
  interpolated_y_.reset();
  id_.reset();
  yp_.reset();
  y_.reset();
  context_.reset();
}

Status Ida::Initialize(ModelInstance& component, double t0, const Properties& properties, const StepLimits& limits) {
  const CompiledModel& model = component.model();
  if (!model.dae || model.dae_residual == nullptr) {
    return Failure(Info(), t0, "the model is an ODE without a residual form", "use an ODE algorithm");
  }
  const double max_step = EffectiveMaxStep(properties, limits);
  ReleaseSolver();
  watch_ = CrossingWatch();
  if (Status start = StartRun(Info(), component, t0, properties, max_step, run_); !start.ok() || run_.stateless) {
    return start;
  }

  SetupCheck check(Info(), t0, IDAGetReturnFlagName);
  context_ = CreateContext(check);
  if (!check.ok()) return check.status();
  y_ = CreateVector(component.y, context_.get(), check);
  yp_ = CreateVector(component.yp, context_.get(), check);
  id_ = CreateVector(DifferentialIds(component), context_.get(), check);
  watch_ = CrossingWatch(component);
  armed_ = false;
  if (watch_.watching()) {
    run_.record.watch = &watch_;
    interpolated_y_ = CreateVector(component.y, context_.get(), check);
    interpolated_yp_ = CreateVector(component.yp, context_.get(), check);
  }
  if (!check.ok()) return check.status();
  memory_.reset(IDACreate(context_.get()));
  check.NotNull(memory_.get(), "IDACreate");
  if (!check.ok()) return check.status();

  void* ida = memory_.get();
  check(IDASetErrHandlerFn(ida, StoreErrorMessage, &run_.record), "IDASetErrHandlerFn");
  check(IDAInit(ida, Residual, t0, y_.get(), yp_.get()), "IDAInit");
  check(IDASetUserData(ida, &run_.record), "IDASetUserData");
  check(IDASetId(ida, id_.get()), "IDASetId");
  if (watch_.watching()) check(IDARootInit(ida, static_cast<int>(watch_.size()), Roots), "IDARootInit");
  ApplyProperties(kIdaSetters, ida, properties, kIdaMaxOrder, max_step, check);
  if (check.ok()) AttachLinearSolver(check);
  if (!check.ok()) return check.status();
  time_step_ = limits.time_step;
  return ConsistentStart(t0, t0 + time_step_);
}

Status Ida::Restart(double t) {
  if (run_.stateless) {
    run_.t = t;
    return Status::Ok();
  }
  if (!memory_) return Failure(Info(), t, "Restart was called without a successful Initialize", "");
  const ModelInstance& component = *run_.record.component;
  std::copy(component.y.begin(), component.y.end(), N_VGetArrayPointer(y_.get()));
  std::copy(component.yp.begin(), component.yp.end(), N_VGetArrayPointer(yp_.get()));
  SetupCheck check(Info(), t, IDAGetReturnFlagName);
  check(IDAReInit(memory_.get(), t, y_.get(), yp_.get()), "IDAReInit");
  if (!check.ok()) return check.status();
  run_.t = t;
  armed_ = false;
  return ConsistentStart(t, t + time_step_);
}

Status Ida::ConsistentStart(double t0, double first_output) {
  run_.record.model_status = kModelOk;
  const int flag = IDACalcIC(memory_.get(), IDA_YA_YDP_INIT, first_output);
  if (flag < 0) {
    std::string detail = FlagName(IDAGetReturnFlagName, flag);
    // A singular matrix is recoverable for IDACalcIC, so it ends as IDA_NO_RECOVERY, and is named here.
    const std::string singular = run_.record.model_status == kModelOk ? SingularReason() : "";
    if (run_.record.model_status != kModelOk) detail += ", " + run_.record.model_reason;
    if (!singular.empty()) detail += ": " + singular;
    std::string remedy = singular.empty() ? kStartRemedy : kSingularRemedy;
    const std::string residuals = singular.empty() ? StartResiduals(t0, remedy) : "";
    return Failure(Info(), t0, "inconsistent initial conditions (IDACalcIC failed: " + detail + ")" + residuals,
                   remedy);
  }
  SetupCheck check(Info(), t0, IDAGetReturnFlagName);
  check(IDAGetConsistentIC(memory_.get(), y_.get(), yp_.get()), "IDAGetConsistentIC");
  if (check.ok()) CopyOut();
  return check.status();
}

// The algebraic equations with the largest residuals at the start (IDACalcIC's
// first iterate), "; the largest residuals of the algebraic equations at the
// start: 'vd' -20 (equation at m.cdpm:12:5), ...", and a remedy naming the
// start guesses to give; "" when none is off (or they cannot be evaluated).
std::string Ida::StartResiduals(double t0, std::string& remedy) const {
  ModelInstance& component = *run_.record.component;
  const CompiledModel& model = component.model();
  std::vector<double> residuals(component.size(), 0.0);
  if (component.Residual(t0, component.y.data(), component.yp.data(), residuals.data()) != kModelOk) return "";
  std::vector<std::size_t> off;
  for (std::size_t i = 0; i < residuals.size(); ++i)
    if (i < model.differential_ids.size() && model.differential_ids[i] == 0.0 && residuals[i] != 0.0) off.push_back(i);
  if (off.empty()) return "";
  std::stable_sort(off.begin(), off.end(),
                   [&](std::size_t a, std::size_t b) { return std::fabs(residuals[a]) > std::fabs(residuals[b]); });
  off.resize(std::min(off.size(), kResidualsNamed));
  std::string text = "; the largest residuals of the algebraic equations at the start:";
  std::string names, hints;
  for (std::size_t i : off) {
    const std::string& name = model.unknown_names.at(i);
    char value[32];
    std::snprintf(value, sizeof value, "%.6g", residuals[i]);
    text += (names.empty() ? " '" : ", '") + name + "' " + value;
    if (i < model.unknown_equations.size() && !model.unknown_equations[i].empty())
      text += " (equation at " + model.unknown_equations[i] + ")";
    names += (names.empty() ? "'" : ", '") + name + "'";
    if (i < model.unknown_guesses.size() && !model.unknown_guesses[i].empty())
      hints += (hints.empty() ? "" : ", ") + model.unknown_guesses[i];
  }
  remedy = "give start values that satisfy the algebraic equations, first to " + names +
           (hints.empty() ? "" : " (" + hints + ")") +
           ", whose equations are furthest from 0 (IDA's initialisation starts from them), and ddt values as guesses "
           "for the derivatives";
  return text;
}

void Ida::CopyOut() {
  ModelInstance& component = *run_.record.component;
  const double* y = N_VGetArrayPointer(y_.get());
  const double* yp = N_VGetArrayPointer(yp_.get());
  std::copy(y, y + component.size(), component.y.begin());
  std::copy(yp, yp + component.size(), component.yp.begin());
}

double Ida::NextStepSize() const {
  realtype step = 0;
  return memory_ && IDAGetCurrentStep(memory_.get(), &step) == IDA_SUCCESS ? step : 0;
}

// Restarted afresh where a held input jumped (AdvanceAcrossInputJump).
Status Ida::Advance(double t_end, bool may_stop_early, AdvanceReport& report) {
  return AdvanceAcrossInputJump(
      std::exchange(inputs_changed_, false), last_flag_, IDA_ERR_FAIL, IDA_CONV_FAIL, t_end, report,
      [&](AdvanceReport& attempt) { return AdvanceOnce(t_end, may_stop_early, attempt); },
      [&] { return Restart(run_.t); });
}

Status Ida::AdvanceOnce(double t_end, bool may_stop_early, AdvanceReport& report) {
  last_flag_ = 0;
  void* ida = memory_.get();
  report.crossing_found = false;
  report.crossed.clear();
  ModelInstance* component = run_.record.component;
  double* y = y_ ? N_VGetArrayPointer(y_.get()) : nullptr;
  double* yp = yp_ ? N_VGetArrayPointer(yp_.get()) : nullptr;
  if (watch_.watching() && ida != nullptr && !armed_ && t_end > run_.t) {
    if (int status = watch_.Arm(run_.t, y, yp)) return ModelFailure(Info(), run_.t, status, *component, kWatchRemedy);
    armed_ = true;
  }
  CrossingOutcome outcome;
  auto step = [&](int mode, realtype& t_reached) {
    return IDASolve(ida, t_end, &t_reached, y_.get(), yp_.get(), mode);
  };
  auto interpolate = [&](double t, std::vector<double>& values, std::vector<double>& derivatives) {
    CDPM_CHECK(IDAGetDky(ida, t, 0, interpolated_y_.get()) == IDA_SUCCESS, "a crossing is located inside the last step");
    CDPM_CHECK(IDAGetDky(ida, t, 1, interpolated_yp_.get()) == IDA_SUCCESS, "a crossing is located inside the last step");
    const double* solution = N_VGetArrayPointer(interpolated_y_.get());
    const double* derivative = N_VGetArrayPointer(interpolated_yp_.get());
    std::copy(solution, solution + component->size(), values.begin());
    std::copy(derivative, derivative + component->size(), derivatives.begin());
    return static_cast<int>(kModelOk);
  };
  Status status = AdvanceRun(
      Info(), kIdaStepCalls, ida, run_, t_end, report,
      [&](realtype& t_reached) {
        if (!watch_.watching()) return step(may_stop_early ? IDA_ONE_STEP : IDA_NORMAL, t_reached);
        return SolveWatchingCrossings(watch_, kIdaRootModes, may_stop_early, step, t_reached, y, yp, component->size(),
                                      interpolate, outcome);
      },
      [&] { CopyOut(); },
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

std::string Ida::SingularReason() const {
  long last_linear_flag = 0;
  if (IDAGetLastLinFlag(memory_.get(), &last_linear_flag) != IDA_SUCCESS) return "";
  return SingularMatrixReason(last_linear_flag, linear_system_.solver.get(), *run_.record.component);
}

Status Ida::SolverFailure(int flag, double t) const {
  if (run_.record.model_status == kModelOk && (flag == IDA_CONV_FAIL || flag == IDA_LSETUP_FAIL)) {
    if (std::string singular = SingularReason(); !singular.empty()) return Failure(Info(), t, singular, kSingularRemedy);
  }
  return SolveFailureStatus(Info(), t, SolveFailureOf(flag), FlagName(IDAGetReturnFlagName, flag), run_.record,
                            run_.max_num_steps, kIdaRemedies);
}

}  // namespace

std::unique_ptr<IntegrationBase> MakeIda() { return std::make_unique<Ida>(); }

}  // namespace cdpm::runtime
