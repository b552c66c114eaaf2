#pragma once

// What CVODE and IDA share: owning handles for SUNDIALS objects, the choice
// of linear solver, the callbacks' record of model failures, and return codes
// turned into reasons.

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <memory>
#include <string>

#include "runtime/integrators/integration_base.h"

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

// The dense solver serves most models. KLU is chosen when the model is large
// and sparse: it has a sparse Jacobian and pattern, n >= 100 unknowns, and at
// most 10% of the Jacobian's entries are structurally nonzero.
constexpr std::size_t kSparseMinUnknowns = 100;
constexpr double kSparseMaxDensity = 0.10;
bool UsesSparseLinearSolver(const CompiledModel& model);

// What a callback saw; the solvers return only a code, so the reason is kept here.
struct CallbackRecord {
  ModelInstance* component = nullptr;
  int model_status = kModelOk;  // the last failing model status, kept until read
  double model_time = 0;
  std::string model_reason;
  std::string solver_message;   // the solver's last error message
};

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

}  // namespace cdpm::runtime::sundials_support
