#include "runtime/integrators/sundials_support.h"

#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cstdlib>

#include "runtime/integrators/solver_failure.h"

namespace cdpm::runtime::sundials_support {

bool UsesSparseLinearSolver(const CompiledModel& model) {
  const bool has_sparse_jacobian = model.dae ? model.dae_sparse_jacobian != nullptr
                                             : model.ode_sparse_jacobian != nullptr;
  const std::size_t n = model.unknown_count;
  if (!has_sparse_jacobian || n < kSparseMinUnknowns) return false;
  if (model.jacobian_pattern.column_starts.size() != n + 1) return false;
  const double density = static_cast<double>(model.jacobian_pattern.nonzeros()) / (static_cast<double>(n) * n);
  return density <= kSparseMaxDensity;
}

int RecordModelStatus(CallbackRecord& record, int status, double t) {
  if (status == kModelOk) return 0;
  record.model_status = status;
  record.model_time = t;
  record.model_reason = ModelStatusReason(status, *record.component);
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
  if (flag < 0 && status_.ok()) {
    status_ = Failure(*info_, t0_, std::string(call) + " failed (" + FlagName(name_of_, flag) + ")", "");
  }
}

void SetupCheck::NotNull(const void* result, const char* call) {
  if (result == nullptr && status_.ok()) {
    status_ = Failure(*info_, t0_, std::string(call) + " failed (out of memory)", "");
  }
}

}  // namespace cdpm::runtime::sundials_support
