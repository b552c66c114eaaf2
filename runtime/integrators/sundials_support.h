#pragma once

// What CVODE and IDA share: owning handles for SUNDIALS objects, their
// creation with every return code checked, the choice of linear solver, the
// properties both have, the callbacks' record of model failures, and return
// codes turned into reasons.

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_types.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/integrators/crossing_watch.h"
#include "runtime/integrators/integration_base.h"
#include "runtime/integrators/linear_algebra_memory.h"

namespace cdpm::runtime::sundials_support {

struct ContextDeleter {
  void operator()(SUNContext context) const { SUNContext_Free(&context); }
};
struct VectorDeleter {
  void operator()(N_Vector vector) const { N_VDestroy(vector); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix matrix) const { SUNMatDestroy(matrix); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver solver) const { SUNLinSolFree(solver); }
};
using Context = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;

// The dense solver serves most models; KLU the large sparse ones
// (UsesSparseLinearSolver, in linear_algebra_memory.h).

// What a callback saw; the solvers return only a code, so the reason is kept here.
struct CallbackRecord {
  ModelInstance* component = nullptr;
  CrossingWatch* watch = nullptr;  // the root functions' values, for a model with state crossings
  int model_status = kModelOk;  // the last failing model status, kept until read
  double model_time = 0;
  std::string model_reason;
  std::string model_remedy;
  std::string solver_message;   // the solver's last error message
};

// What a SUNDIALS algorithm keeps of a run besides its solver objects.
struct SolverRun {
  CallbackRecord record;  // its address is the solvers' user data, so it stays put
  double t = 0;
  long max_num_steps = 0;
  bool stateless = false;  // no unknowns: SUNDIALS has no zero-length systems, so time alone moves on
};

// Initialize's part that calls no solver: refuses a MinTimeStep above
// `max_step` (before any SUNDIALS call), then starts `run` over for `component` at t0.
Status StartRun(const AlgorithmInfo& info, ModelInstance& component, double t0, const Properties& properties,
                double max_step, SolverRun& run);

// Records a failing model status; returns the SUNDIALS callback code:
// 1 (recoverable: retry with a smaller step) for NaN or infinity, -1 otherwise.
int RecordModelStatus(CallbackRecord& record, int status, double t);

// A SUNDIALS error handler that stores the message instead of printing it.
void StoreErrorMessage(int error_code, const char* module, const char* function, char* message, void* record);

// Copies the model's sparsity pattern into a CSC SUNSparseMatrix.
void CopyPattern(const SparsityPattern& pattern, SUNMatrix matrix);

// When the last linear solver call was a setup that found the iteration
// matrix singular (`last_linear_flag` from CVodeGetLastLinFlag or
// IDAGetLastLinFlag): "singular iteration matrix", naming the unknown whose
// column has no pivot when the dense LU says which. Empty otherwise.
std::string SingularMatrixReason(long last_linear_flag, SUNLinearSolver solver, const ModelInstance& component);

// A solver's flag name, such as "CV_CONV_FAILURE"; `name_of` is CVodeGetReturnFlagName or IDA's.
std::string FlagName(char* (*name_of)(long int), int flag);

// The MaxOrder to set: 0 or above the method's maximum means the maximum.
int EffectiveMaxOrder(const Properties& properties, int method_maximum);

// The first setup call to fail, turned into a failure.
class SetupCheck {
 public:
  SetupCheck(const AlgorithmInfo& info, double t0, char* (*name_of)(long int))
      : info_(&info), t0_(t0), name_of_(name_of) {}
  // Notes a failing return code (non-zero) of `call`.
  void operator()(int flag, const char* call);
  // Notes a null result of a constructor `call`.
  void NotNull(const void* result, const char* call);
  Status status() const { return status_; }
  bool ok() const { return status_.ok(); }

 private:
  const AlgorithmInfo* info_;
  double t0_;
  char* (*name_of_)(long int);
  Status status_ = Status::Ok();
};

// Creating the objects both solvers own: a failing call leaves a null handle
// and is noted in `check`.
Context CreateContext(SetupCheck& check);
// A serial vector holding `values`.
Vector CreateVector(const std::vector<double>& values, SUNContext context, SetupCheck& check);

// The matrix and the linear solver UsesSparseLinearSolver chooses: dense, or
// KLU on a CSC matrix with room for the pattern. The solver is freed first.
struct LinearSystem {
  Matrix matrix;
  LinearSolver solver;
  bool sparse = false;
};
LinearSystem CreateLinearSystem(const CompiledModel& model, N_Vector y, SUNContext context, SetupCheck& check);

// CVODE's or IDA's function for each property both solvers have; `prefix`
// ("CVode", "IDA") completes their names in failure messages.
struct PropertySetters {
  const char* prefix;
  int (*tolerances)(void*, realtype, realtype);
  int (*max_num_steps)(void*, long);
  int (*max_order)(void*, int);
  int (*max_step)(void*, realtype);
  int (*min_step)(void*, realtype);
};
// Sets the tolerances, MaxNumSteps, MaxOrder, `max_step` and MinTimeStep (when set).
void ApplyProperties(const PropertySetters& set, void* memory, const Properties& properties, int method_max_order,
                     double max_step, SetupCheck& check);

// Why a CVode or IDASolve call failed, in the terms both solvers share.
enum class SolveFailure {
  kTooMuchWork,
  kTooMuchAccuracy,
  kErrorTest,
  kConvergence,
  kLinearSetup,
  kLinearSolve,
  kModelCallback,  // the right-hand side or residual function failed
  kOutOfMemory,
  kOther,
};

// The remedies that depend on the method.
struct MethodRemedies {
  const char* too_much_work;
  const char* error_test;
  const char* convergence;
};

// A failed solve as a failure: the reason and remedy for `kind` (the model's
// own reason when its callbacks failed and caused it), or else `flag_name`
// with the solver's last message.
Status SolveFailureStatus(const AlgorithmInfo& info, double t, SolveFailure kind, const std::string& flag_name,
                          const CallbackRecord& record, long max_num_steps, const MethodRemedies& remedies);

// The part of Advance that calls no solver. A component without unknowns
// moves its time on, a call before a successful Initialize fails, and a call
// for a time already reached does nothing; each returns its status.
// Otherwise nothing is returned and the solver must step.
std::optional<Status> AdvanceWithoutSolver(const AlgorithmInfo& info, SolverRun& run, bool initialized, double t_end,
                                           AdvanceReport& report);

// CVODE's or IDA's calls that Advance makes, which differ by name only.
struct StepCalls {
  char* (*flag_name)(long int);
  int (*set_stop_time)(void*, realtype);
  const char* set_stop_time_name;
  int (*get_num_steps)(void*, long int*);
  const char* get_num_steps_name;
  int stop_time_return;  // CV_TSTOP_RETURN or IDA_TSTOP_RETURN
};

// One sync step to `t_end` on the solver at `memory`: sets the stop time,
// calls `solve(t_reached)`, which returns the solver's flag, counts the
// internal steps it took, calls `copy_out()` and moves `run.t` on. A negative
// flag is turned into a status by `failure(flag, t_reached)`.
template <typename SolveFn, typename CopyOutFn, typename FailureFn>
Status AdvanceRun(const AlgorithmInfo& info, const StepCalls& calls, void* memory, SolverRun& run, double t_end,
                  AdvanceReport& report, SolveFn solve, CopyOutFn copy_out, FailureFn failure) {
  if (auto done = AdvanceWithoutSolver(info, run, memory != nullptr, t_end, report)) return *done;
  SetupCheck check(info, run.t, calls.flag_name);
  check(calls.set_stop_time(memory, t_end), calls.set_stop_time_name);
  if (!check.ok()) return check.status();

  run.record.model_status = kModelOk;
  long int steps_before = 0;
  check(calls.get_num_steps(memory, &steps_before), calls.get_num_steps_name);
  realtype t_reached = run.t;
  const int flag = solve(t_reached);
  long int steps_after = steps_before;
  check(calls.get_num_steps(memory, &steps_after), calls.get_num_steps_name);
  report.internal_steps = static_cast<std::size_t>(steps_after - steps_before);
  copy_out();
  run.t = flag == calls.stop_time_return ? t_end : t_reached;
  report.time_reached = run.t;
  if (flag < 0) return failure(flag, t_reached);
  return check.status();
}

// A held input that jumped is a discontinuity the method's history does not
// know: its error or convergence test then fails however far the step is cut,
// whereas started afresh at the last point reached, as SUNDIALS advises at a
// discontinuity, the step goes on. `advance(report)` is one Advance, which
// leaves the flag of the solver call that failed in `failed_flag`;
// `restart()` starts the solver afresh at the time reached.
template <typename AdvanceFn, typename RestartFn>
Status AdvanceAcrossInputJump(bool inputs_changed, const int& failed_flag, int error_test_flag, int convergence_flag,
                              double t_end, AdvanceReport& report, AdvanceFn advance, RestartFn restart) {
  Status status = advance(report);
  const bool history_failed = failed_flag == error_test_flag || failed_flag == convergence_flag;
  if (status.ok() || !inputs_changed || !history_failed || !(report.time_reached < t_end)) return status;
  if (Status restarted = restart(); !restarted.ok()) return restarted;
  AdvanceReport retry;
  status = advance(retry);
  retry.internal_steps += report.internal_steps;
  retry.rejected_steps += report.rejected_steps + 1;
  report = std::move(retry);
  return status;
}

}  // namespace cdpm::runtime::sundials_support
