#include "bench/solvers/direct_cvode.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>

namespace cdpm::bench {

namespace {

struct UserData {
  const runtime::CompiledModel* model;
  std::vector<double> p, u, out, work;
};

int Rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
  UserData& user = *static_cast<UserData*>(data);
  const int status = user.model->ode_rhs(t, N_VGetArrayPointer(y), user.p.data(), user.u.data(),
                                         N_VGetArrayPointer(ydot), user.out.data(), user.work.data());
  return status == 0 ? 0 : -1;
}

int Jacobian(realtype t, N_Vector y, N_Vector, SUNMatrix jac, void* data, N_Vector, N_Vector, N_Vector) {
  UserData& user = *static_cast<UserData*>(data);
  const int status = user.model->ode_jacobian(t, N_VGetArrayPointer(y), user.p.data(), user.u.data(),
                                              SUNDenseMatrix_Data(jac), user.work.data());
  return status == 0 ? 0 : -1;
}

void IgnoreErrors(int, const char*, const char*, char*, void*) {}

}  // namespace

DirectResult SolveWithCvodeDirectly(const runtime::CompiledModel& model, const DirectSettings& settings) {
  DirectResult result;
  const auto n = static_cast<sunindextype>(model.unknown_count);
  UserData user{&model, std::vector<double>(model.parameter_storage), std::vector<double>(model.input_count),
                std::vector<double>(model.output_count), std::vector<double>(model.work_size)};
  std::vector<double> y0(model.unknown_count), yp0(model.unknown_count);
  std::vector<unsigned char> preset(model.parameter_count + model.unknown_count + model.input_count, 0);
  model.initialize(user.p.data(), y0.data(), yp0.data(), user.u.data(), preset.data(), user.work.data());

  SUNContext context = nullptr;
  if (SUNContext_Create(nullptr, &context) != 0) return result;
  N_Vector y = N_VNew_Serial(n, context);
  SUNMatrix matrix = SUNDenseMatrix(n, n, context);
  SUNLinearSolver solver = y != nullptr && matrix != nullptr ? SUNLinSol_Dense(y, matrix, context) : nullptr;
  void* cvode = CVodeCreate(CV_BDF, context);
  bool ok = y != nullptr && matrix != nullptr && solver != nullptr && cvode != nullptr;
  if (ok) {
    std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(y));
    ok = CVodeSetErrHandlerFn(cvode, IgnoreErrors, nullptr) == CV_SUCCESS &&
         CVodeInit(cvode, Rhs, 0.0, y) == CV_SUCCESS && CVodeSetUserData(cvode, &user) == CV_SUCCESS &&
         CVodeSStolerances(cvode, settings.relative_tolerance, settings.absolute_tolerance) == CV_SUCCESS &&
         CVodeSetLinearSolver(cvode, solver, matrix) == CV_SUCCESS && CVodeSetJacFn(cvode, Jacobian) == CV_SUCCESS &&
         CVodeSetMaxNumSteps(cvode, settings.max_num_steps) == CV_SUCCESS &&
         CVodeSetMaxOrd(cvode, 5) == CV_SUCCESS && CVodeSetMaxStep(cvode, settings.time_step) == CV_SUCCESS &&
         CVodeSetStabLimDet(cvode, SUNFALSE) == CV_SUCCESS;
  }
  double t = 0;
  for (long step = 1; ok && t < settings.stop_time; ++step) {
    const double t_end = std::min(settings.stop_time, static_cast<double>(step) * settings.time_step);
    ok = CVodeSetStopTime(cvode, t_end) == CV_SUCCESS && CVode(cvode, t_end, y, &t, CV_NORMAL) >= 0;
  }
  if (ok) ok = CVodeGetNumSteps(cvode, &result.steps) == CV_SUCCESS;
  if (ok) result.y.assign(N_VGetArrayPointer(y), N_VGetArrayPointer(y) + n);
  result.ok = ok;
  CVodeFree(&cvode);
  SUNLinSolFree(solver);
  SUNMatDestroy(matrix);
  N_VDestroy(y);
  SUNContext_Free(&context);
  return result;
}

}  // namespace cdpm::bench
