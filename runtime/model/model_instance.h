#pragma once

// One component's model at run time: its compiled code, parameters, held
// inputs, current unknowns and the work memory its generated code keeps
// (docs/abi.md). Integrators evaluate the model through this, so evaluations
// are counted and failures are turned into statuses. Instances share nothing
// mutable: two of them may run on two threads at once.

#include <cstddef>
#include <optional>
#include <vector>

#include "runtime/model/compiled_model.h"

namespace cdpm::runtime {

struct EvaluationCounts {
  std::size_t rhs = 0;       // EvaluateDiffEquations or EvaluateAlgebraicEquations calls
  std::size_t jacobian = 0;  // Jacobian evaluations
};

// A Newton loop of the evaluation that failed (CompiledModel::newton_loops).
struct LoopFailure {
  std::size_t loop = 0;
  std::size_t iterations = 0;
  bool stalled = false;           // the line search found no decrease of the residuals
  std::vector<double> values;     // each member at the last accepted iterate
  std::vector<double> residuals;  // its equation's residual there, member - rhs
};

class ModelInstance {
 public:
  explicit ModelInstance(const CompiledModel& model);

  const CompiledModel& model() const { return *model_; }
  std::size_t size() const { return model_->unknown_count; }

  std::vector<double> p, u, y, yp, out;

  // Fills the parameters, unknowns and inputs whose `preset` flag is 0 with
  // their start values (the model's InitializeFn; `preset` may be null).
  int Initialize(const unsigned char* preset);
  // Each returns a ModelStatus; a non-finite derivative, residual or output
  // (Rhs and Residual compute the outputs too; a `when` action's value is not
  // checked) is kModelNonFinite, with its index in nonfinite_index().
  int Rhs(double t, const double* y, double* ydot);
  int Residual(double t, const double* y, const double* yp, double* res);
  int OdeJacobian(double t, const double* y, double* jac);  // dense, column-major
  int DaeJacobian(double t, const double* y, const double* yp, double cj, double* jac);
  // Sparse Jacobians: the nonzeros in the order of model().jacobian_pattern.
  int OdeSparseJacobian(double t, const double* y, double* values);
  int DaeSparseJacobian(double t, const double* y, const double* yp, double cj, double* values);
  // Fills `out` from the current y (and yp). It runs the evaluation, so it
  // moves the Newton start guesses as Rhs does.
  int UpdateOutputs(double t);

  const EvaluationCounts& counts() const { return counts_; }
  // Where the last kModelNonFinite was found: an unknown's derivative or
  // residual, or with nonfinite_in_output() an output.
  std::size_t nonfinite_index() const { return nonfinite_index_; }
  bool nonfinite_in_output() const { return nonfinite_in_output_; }
  // That value was a NaN computed from finite unknowns: a function got an
  // argument outside its domain (sqrt or log of a negative number, 0/0), which
  // a smaller step does not cure.
  bool nonfinite_is_domain_error() const { return nonfinite_is_domain_error_; }
  // The loop whose Newton failed in the last call that returned
  // kModelLoopSolveFailed or kModelSingularLoop, read from the report the
  // generated code leaves in the work memory; empty after other failures.
  const std::optional<LoopFailure>& loop_failure() const { return loop_failure_; }

 private:
  int CheckFinite(int status, const double* values, const double* y_now, const double* yp_now);
  // Reads and clears the work memory's loop report after a failing call; returns `status`.
  int TakeLoopReport(int status);

  const CompiledModel* model_;
  EvaluationCounts counts_;
  std::size_t nonfinite_index_ = 0;
  bool nonfinite_in_output_ = false;
  bool nonfinite_is_domain_error_ = false;
  std::optional<LoopFailure> loop_failure_;
  // 1 for each output that is a `when` action's value (WhenAction::value_output): computed from the values
  // before an event, it may be undefined between events, so only the event that uses it checks it. Empty
  // for a model without `when` blocks.
  std::vector<unsigned char> action_values_;
  std::vector<double> scratch_;
  std::vector<double> work_;  // model().work_size doubles, zero-filled: Newton guesses and large buffers
};

}  // namespace cdpm::runtime
