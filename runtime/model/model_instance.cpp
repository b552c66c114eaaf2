#include "runtime/model/model_instance.h"

#include <cmath>

namespace cdpm::runtime {

ModelInstance::ModelInstance(const CompiledModel& model)
    : p(model.parameter_storage, 0.0),
      u(model.input_count, 0.0),
      y(model.unknown_count, 0.0),
      yp(model.unknown_count, 0.0),
      out(model.output_count, 0.0),
      model_(&model),
      scratch_(model.unknown_count, 0.0),
      work_(model.work_size, 0.0) {
  if (model.when_clauses.empty()) return;
  action_values_.assign(model.output_count, 0);
  for (const WhenClause& clause : model.when_clauses) {
    for (const WhenAction& action : clause.actions) action_values_[action.value_output] = 1;
  }
}

namespace {

// The index of the first non-finite value, or `count` when all are finite.
std::size_t FirstNonFinite(const double* values, std::size_t count) {
  std::size_t i = 0;
  while (i < count && std::isfinite(values[i])) ++i;
  return i;
}

}  // namespace

int ModelInstance::TakeLoopReport(int status) {
  if (status == kModelOk) return status;
  loop_failure_.reset();
  if ((status != kModelLoopSolveFailed && status != kModelSingularLoop) || model_->newton_loops.empty()) return status;
  double* report = work_.data() + model_->loop_report_offset;
  const double number = report[0];
  report[0] = 0;  // read once: a later failure of another kind must not find it
  if (!(number >= 1 && number <= static_cast<double>(model_->newton_loops.size()))) return status;
  LoopFailure failure;
  failure.loop = static_cast<std::size_t>(number) - 1;
  failure.iterations = static_cast<std::size_t>(report[1]);
  failure.stalled = report[2] != 0;
  const std::size_t n = model_->newton_loops[failure.loop].members.size();
  const double* values = report + kLoopReportHeader;
  failure.values.assign(values, values + n);
  failure.residuals.assign(values + n, values + 2 * n);
  loop_failure_ = std::move(failure);
  return status;
}

int ModelInstance::CheckFinite(int status, const double* values, const double* y_now, const double* yp_now) {
  if (status != kModelOk) return TakeLoopReport(status);
  std::size_t index = FirstNonFinite(values, size());
  const bool in_output = index == size();
  if (in_output) {
    index = FirstNonFinite(out.data(), out.size());
    while (index < out.size() && !action_values_.empty() && action_values_[index] != 0) {
      index += 1 + FirstNonFinite(out.data() + index + 1, out.size() - index - 1);
    }
  }
  if (in_output && index == out.size()) return kModelOk;
  nonfinite_index_ = index;
  nonfinite_in_output_ = in_output;
  const double value = in_output ? out[index] : values[index];
  nonfinite_is_domain_error_ = std::isnan(value) && FirstNonFinite(y_now, size()) == size() &&
                               (yp_now == nullptr || FirstNonFinite(yp_now, size()) == size());
  return kModelNonFinite;
}

int ModelInstance::Initialize(const unsigned char* preset) {
  return model_->initialize(p.data(), y.data(), yp.data(), u.data(), preset, work_.data());
}

int ModelInstance::Rhs(double t, const double* y_now, double* ydot) {
  ++counts_.rhs;
  const int status = model_->ode_rhs(t, y_now, p.data(), u.data(), ydot, out.data(), work_.data());
  return CheckFinite(status, ydot, y_now, nullptr);
}

int ModelInstance::Residual(double t, const double* y_now, const double* yp_now, double* res) {
  ++counts_.rhs;
  const int status = model_->dae_residual(t, y_now, yp_now, p.data(), u.data(), res, out.data(), work_.data());
  return CheckFinite(status, res, y_now, yp_now);
}

int ModelInstance::OdeJacobian(double t, const double* y_now, double* jac) {
  ++counts_.jacobian;
  return TakeLoopReport(model_->ode_jacobian(t, y_now, p.data(), u.data(), jac, work_.data()));
}

int ModelInstance::DaeJacobian(double t, const double* y_now, const double* yp_now, double cj, double* jac) {
  ++counts_.jacobian;
  return TakeLoopReport(model_->dae_jacobian(t, y_now, yp_now, p.data(), u.data(), cj, jac, work_.data()));
}

int ModelInstance::OdeSparseJacobian(double t, const double* y_now, double* values) {
  ++counts_.jacobian;
  return TakeLoopReport(model_->ode_sparse_jacobian(t, y_now, p.data(), u.data(), values, work_.data()));
}

int ModelInstance::DaeSparseJacobian(double t, const double* y_now, const double* yp_now, double cj,
                                     double* values) {
  ++counts_.jacobian;
  return TakeLoopReport(model_->dae_sparse_jacobian(t, y_now, yp_now, p.data(), u.data(), cj, values, work_.data()));
}

int ModelInstance::UpdateOutputs(double t) {
  if (model_->dae)
    return TakeLoopReport(
        model_->dae_residual(t, y.data(), yp.data(), p.data(), u.data(), scratch_.data(), out.data(), work_.data()));
  return TakeLoopReport(model_->ode_rhs(t, y.data(), p.data(), u.data(), scratch_.data(), out.data(), work_.data()));
}

}  // namespace cdpm::runtime
