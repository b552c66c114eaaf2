#pragma once

// CVODE (SUNDIALS 6.4.1) behind IntegrationBase, for the Adams and the BDF
// formulas. Each sync step is one CVode call in CV_NORMAL mode with the stop
// time at the boundary, so internal steps never cross a boundary where inputs
// change and no interpolation is needed; the step size and order carry over
// from one sync step to the next (reinitialised only by Restart).
//
// Linear solver: dense with the model's Jacobian (CVODE's difference quotient
// when it has none), or KLU when sundials_support::UsesSparseLinearSolver says
// the model is large and sparse.
//
// State crossings: CVodeRootInit with their functions, only for a model that
// has them (sundials_crossings.h).

#include <sundials/sundials_types.h>

#include "runtime/integrators/sundials_support.h"

namespace cdpm::runtime {

class CvodeAlgorithm final : public IntegrationBase {
 public:
  // `method` is CV_ADAMS or CV_BDF.
  CvodeAlgorithm(int method, const AlgorithmInfo& info, int method_max_order);

  const AlgorithmInfo& Info() const override { return *info_; }
  Status Initialize(ModelInstance& component, double t0, const Properties& properties,
                    const StepLimits& limits) override;
  Status Advance(double t_end, bool may_stop_early, AdvanceReport& report) override;
  double NextStepSize() const override;
  // CVodeReInit from the component's y.
  Status Restart(double t) override;
  // The memories of the crossings may have changed with the inputs, and a
  // held input that jumped is a discontinuity (see Advance).
  void InputsChanged() override {
    armed_ = false;
    inputs_changed_ = true;
  }

 private:
  struct MemoryDeleter {
    void operator()(void* memory) const;
  };

  static int Rhs(realtype t, N_Vector y, N_Vector ydot, void* record);
  static int DenseJacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* record, N_Vector, N_Vector,
                           N_Vector);
  static int SparseJacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* record, N_Vector, N_Vector,
                            N_Vector);
  static int Roots(realtype t, N_Vector y, realtype* g, void* record);

  void AttachLinearSolver(sundials_support::SetupCheck& check);
  // Frees the SUNDIALS objects of an earlier Initialize, CVODE's memory first.
  void ReleaseSolver();
  Status SolverFailure(int flag, double t) const;
  Status AdvanceOnce(double t_end, bool may_stop_early, AdvanceReport& report);

  int method_;
  const AlgorithmInfo* info_;
  int method_max_order_;
  sundials_support::SolverRun run_;
  CrossingWatch watch_;
  bool armed_ = false;  // the watch's left end is the current time
  bool inputs_changed_ = false;  // since the last Advance
  int last_flag_ = 0;            // of the last CVode call that failed; 0: none
  // Declared so that CVODE's memory is freed first and the context last.
  sundials_support::Context context_;
  sundials_support::Vector y_;
  sundials_support::Vector interpolated_;  // CVodeGetDky's result, with crossings only
  sundials_support::LinearSystem linear_system_;
  std::unique_ptr<void, MemoryDeleter> memory_;
};

}  // namespace cdpm::runtime
