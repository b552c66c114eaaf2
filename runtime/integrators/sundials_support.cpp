#include "runtime/integrators/sundials_support.h"

#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cstdlib>

#include "runtime/integrators/solver_failure.h"

namespace cdpm::runtime::sundials_support {

namespace {

std::string ModelRemedy(int model_status, const ModelInstance& component) {
  return ModelStatusRemedy(model_status, component,
                           "set MaxTimeStep, or check the model where it divides, takes sqrt or log");
}

}  // namespace

int RecordModelStatus(CallbackRecord& record, int status, double t) {
  if (status == kModelOk) return 0;
  record.model_status = status;
  record.model_time = t;
  record.model_reason = ModelStatusReason(status, *record.component);
  record.model_remedy = ModelRemedy(status, *record.component);
  return status == kModelNonFinite ? 1 : -1;
}

void StoreErrorMessage(int, const char*, const char*, char* message, void* record) {
  static_cast<CallbackRecord*>(record)->solver_message = message != nullptr ? message : "";
}

void CopyPattern(const SparsityPattern& pattern, SUNMatrix matrix) {
  std::copy(pattern.column_starts.begin(), pattern.column_starts.end(), SUNSparseMatrix_IndexPointers(matrix));
  std::copy(pattern.row_indices.begin(), pattern.row_indices.end(), SUNSparseMatrix_IndexValues(matrix));
}

std::string SingularMatrixReason(long last_linear_flag, SUNLinearSolver solver, const ModelInstance& component) {
  if (last_linear_flag != SUNLS_LUFACT_FAIL && last_linear_flag != SUNLS_PACKAGE_FAIL_REC) return "";
  std::string reason = "singular iteration matrix";
  // The dense LU's own last flag is the 1-based column of the zero pivot.
  const sunindextype column = last_linear_flag == SUNLS_LUFACT_FAIL ? SUNLinSolLastFlag(solver) - 1 : -1;
  if (column < 0 || static_cast<std::size_t>(column) >= component.size()) return reason;
  reason += " (no pivot in the column of y[" + std::to_string(column) + "]";
  const std::vector<std::string>& names = component.model().unknown_names;
  if (static_cast<std::size_t>(column) < names.size()) reason += " (" + names[static_cast<std::size_t>(column)] + ")";
  return reason + ")";
}

std::string FlagName(char* (*name_of)(long int), int flag) {
  char* name = name_of(flag);  // SUNDIALS allocates the name with malloc
  if (name == nullptr) return "flag " + std::to_string(flag);
  std::string text = name;
  std::free(name);
  return text;
}

int EffectiveMaxOrder(const Properties& properties, int method_maximum) {
  if (properties.max_order <= 0 || properties.max_order > method_maximum) return method_maximum;
  return properties.max_order;
}

void SetupCheck::operator()(int flag, const char* call) {
  if (flag >= 0 || !status_.ok()) return;
  const std::string name = FlagName(name_of_, flag);
  // CV_MEM_FAIL, IDA_MEM_FAIL and the linear solver interfaces' *LS_MEM_FAIL.
  if (name.find("MEM_FAIL") != std::string::npos) {
    status_ = OutOfMemory(*info_, t0_, std::string(call) + ": " + name);
  } else {
    status_ = Failure(*info_, t0_, std::string(call) + " failed (" + name + ")", "");
  }
}

void SetupCheck::NotNull(const void* result, const char* call) {
  if (result == nullptr && status_.ok()) status_ = OutOfMemory(*info_, t0_, std::string(call) + " returned null");
}

Context CreateContext(SetupCheck& check) {
  SUNContext context = nullptr;
  check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
  return Context(check.ok() ? context : nullptr);
}

Vector CreateVector(const std::vector<double>& values, SUNContext context, SetupCheck& check) {
  Vector vector(N_VNew_Serial(static_cast<sunindextype>(values.size()), context));
  check.NotNull(vector.get(), "N_VNew_Serial");
  if (vector) std::copy(values.begin(), values.end(), N_VGetArrayPointer(vector.get()));
  return vector;
}

LinearSystem CreateLinearSystem(const CompiledModel& model, N_Vector y, SUNContext context, SetupCheck& check) {
  LinearSystem system;
  system.sparse = UsesSparseLinearSolver(model);
  const auto n = static_cast<sunindextype>(model.unknown_count);
  if (system.sparse) {
    const auto nonzeros = static_cast<sunindextype>(model.jacobian_pattern.nonzeros());
    system.matrix.reset(SUNSparseMatrix(n, n, nonzeros, CSC_MAT, context));
  } else {
    system.matrix.reset(SUNDenseMatrix(n, n, context));
  }
  check.NotNull(system.matrix.get(), system.sparse ? "SUNSparseMatrix" : "SUNDenseMatrix");
  if (!check.ok()) return system;
  system.solver.reset(system.sparse ? SUNLinSol_KLU(y, system.matrix.get(), context)
                                    : SUNLinSol_Dense(y, system.matrix.get(), context));
  check.NotNull(system.solver.get(), system.sparse ? "SUNLinSol_KLU" : "SUNLinSol_Dense");
  return system;
}

void ApplyProperties(const PropertySetters& set, void* memory, const Properties& properties, int method_max_order,
                     double max_step, SetupCheck& check) {
  const std::string prefix = set.prefix;
  check(set.tolerances(memory, properties.relative_tolerance, properties.absolute_tolerance),
        (prefix + "SStolerances").c_str());
  check(set.max_num_steps(memory, properties.max_num_steps), (prefix + "SetMaxNumSteps").c_str());
  check(set.max_order(memory, EffectiveMaxOrder(properties, method_max_order)), (prefix + "SetMaxOrd").c_str());
  check(set.max_step(memory, max_step), (prefix + "SetMaxStep").c_str());
  if (properties.min_time_step > 0) {
    check(set.min_step(memory, properties.min_time_step), (prefix + "SetMinStep").c_str());
  }
}

Status SolveFailureStatus(const AlgorithmInfo& info, double t, SolveFailure kind, const std::string& flag_name,
                          const CallbackRecord& record, long max_num_steps, const MethodRemedies& remedies) {
  const bool model_failed = record.model_status != kModelOk;
  // A model failure the solver kept retrying with smaller steps (a NaN is
  // recoverable) caused the error, the convergence failure or the work limit.
  if (model_failed && (kind == SolveFailure::kErrorTest || kind == SolveFailure::kConvergence ||
                       kind == SolveFailure::kModelCallback || kind == SolveFailure::kTooMuchWork)) {
    return Failure(info, t, record.model_reason, record.model_remedy);
  }
  switch (kind) {
    case SolveFailure::kTooMuchWork:
      return Failure(info, t, "too much work (MaxNumSteps = " + std::to_string(max_num_steps) + " reached)",
                     remedies.too_much_work);
    case SolveFailure::kTooMuchAccuracy:
      return Failure(info, t, "too much accuracy requested", "loosen RelativeTolerance or AbsoluteTolerance");
    case SolveFailure::kErrorTest:
      return Failure(info, t, "error test failures", remedies.error_test);
    case SolveFailure::kConvergence:
      return Failure(info, t, "convergence test failures", remedies.convergence);
    case SolveFailure::kLinearSetup:
      if (model_failed) return Failure(info, t, "the Jacobian failed: " + record.model_reason, "");
      // Not a singular matrix: CVODE retries that with a smaller step, and IDA's caller names it first.
      return Failure(info, t, "the linear solver setup failed unrecoverably", "");
    case SolveFailure::kLinearSolve:
      return Failure(info, t, "the linear solve failed", "set MaxTimeStep");
    case SolveFailure::kOutOfMemory:
      return OutOfMemory(info, t, "while stepping");
    case SolveFailure::kModelCallback:
    case SolveFailure::kOther:
      break;
  }
  std::string reason = flag_name;
  if (!record.solver_message.empty()) reason += ": " + record.solver_message;
  return Failure(info, t, reason, "");
}

namespace {

// A MinTimeStep above the `max_step` in use is refused before any SUNDIALS call.
Status CheckStepBounds(const AlgorithmInfo& info, double t0, const Properties& properties, double max_step) {
  if (properties.min_time_step > max_step) {
    return Failure(info, t0, "MinTimeStep is larger than MaxTimeStep", "lower MinTimeStep");
  }
  return Status::Ok();
}

}  // namespace

Status StartRun(const AlgorithmInfo& info, ModelInstance& component, double t0, const Properties& properties,
                double max_step, SolverRun& run) {
  if (Status bounds = CheckStepBounds(info, t0, properties, max_step); !bounds.ok()) return bounds;
  run.record = CallbackRecord{};
  run.record.component = &component;
  run.t = t0;
  run.max_num_steps = properties.max_num_steps;
  run.stateless = component.size() == 0;
  return Status::Ok();
}

std::optional<Status> AdvanceWithoutSolver(const AlgorithmInfo& info, SolverRun& run, bool initialized, double t_end,
                                           AdvanceReport& report) {
  report.internal_steps = 0;
  if (run.stateless) {
    run.t = std::max(run.t, t_end);
    report.time_reached = run.t;
    return Status::Ok();
  }
  report.time_reached = run.t;
  if (!initialized) return Failure(info, run.t, "Advance was called without a successful Initialize", "");
  if (!(t_end > run.t)) return Status::Ok();
  return std::nullopt;
}

}  // namespace cdpm::runtime::sundials_support
