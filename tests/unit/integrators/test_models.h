#pragma once

// Hand-written compiled models for the integrator tests: the C functions a
// compiler would generate, written out by hand from the equations.

#include "runtime/model/compiled_model.h"

namespace cdpm::test {

// x' = -k x, x(0) = 1, p = {k}, k = 1 unless set.
runtime::CompiledModel DecayModel();
// x' = v, v' = -w^2 x, x(0) = 1, v(0) = 0, p = {w}, w = 1 unless set.
runtime::CompiledModel OscillatorModel();
// The stiff Test Set problems of test-problems.md, with their dense Jacobians.
runtime::CompiledModel RoberModel();
runtime::CompiledModel HiresModel();
runtime::CompiledModel VdpolModel();
// ROBER with y3 algebraic: 0 = y1 + y2 + y3 - 1.
runtime::CompiledModel RoberDaeModel();
// CDPSim's rotary inverted pendulum: y = (theta, phi, dtheta, dphi).
runtime::CompiledModel PendulumResidualModel();  // residual form, with the algebraic loop
runtime::CompiledModel PendulumExplicitModel();  // the loop solved by hand (2x2 linear solve)

// Failure cases: x' = -x until t = 0.5, then the model fails.
runtime::CompiledModel NanAfterHalfSecondModel();          // kModelNonFinite in y[0]
runtime::CompiledModel LoopFailsAfterHalfSecondModel();    // kModelLoopSolveFailed
// x' = 0 before t = 0.503 and 1e3 after: a jump no smooth method can hide.
runtime::CompiledModel JumpModel();
// x' = -1e6 (x - 1), x(0) = 0, with a Jacobian of the wrong sign: Newton diverges.
runtime::CompiledModel WrongJacobianModel();
// y1' = -y1 and 0 = y2^2 + 1, which has no real solution for y2.
runtime::CompiledModel UnsolvableAlgebraicModel();
// x' = x^2, x(0) = 1: x = 1 / (1 - t) blows up at t = 1.
runtime::CompiledModel BlowUpModel();
// No unknowns at all, only outputs, as a signal source has (ODE and residual form).
runtime::CompiledModel OutputsOnlyModel();
runtime::CompiledModel OutputsOnlyDaeModel();
// calm' = 0 and runaway' = 1e308 from calm = 0, runaway = 1e308: finite
// derivatives, exact steps, and a state that overflows before t = 0.8.
runtime::CompiledModel OverflowingSecondStateModel();
// x' = -x, x(0) = 1, whose 20th evaluation after initialisation (only) gives
// NaN: a step retried after it sees finite values again.
constexpr int kNanOnceEvaluation = 20;
runtime::CompiledModel NanOnceModel();
extern int nan_once_evaluations;  // evaluations since initialisation
// DAE failure cases; x is differential with x(0) = 1, z algebraic.
// x' + x = 0 and z^2 = 0 from z = 0, with the exact Jacobian: dF/dz = 2 z = 0
// makes the iteration matrix singular.
runtime::CompiledModel SingularAlgebraicModel();
// x' + x = f(t) and z = 0, f jumping from 0 to 10 at t = 0.5 (so that IDA
// shrinks its step and sets up its matrix again there), with a Jacobian whose
// z entry drops to 0 from t = 0.5: the iteration matrix is singular from then on.
runtime::CompiledModel SingularAfterHalfSecondModel();
// NanOnceModel in residual form x' + x = 0 (counting in nan_once_evaluations too).
runtime::CompiledModel DaeNanOnceModel();
// x' + x = 0 until t = 0.5, then a NaN residual (no algebraic unknown).
runtime::CompiledModel NanResidualAfterHalfSecondModel();
// x' = 0 before t = 0.503 and 1e3 after, in residual form x' - f(t) = 0, x(0) = 0.
runtime::CompiledModel DaeJumpModel();
// x' + 1e6 (x - 1) = 0, x(0) = 0, with a Jacobian of the wrong sign: Newton diverges.
runtime::CompiledModel DaeWrongJacobianModel();
// The heat equation u_t = u_xx on (0, 1), u = 0 at both ends, by central
// differences on n = kHeatPoints interior points: tridiagonal, with the
// sparse Jacobian only. Started on the first eigenmode sin(pi x_i), its exact
// solution is sin(pi x_i) exp(-lambda t), lambda = 4 (n + 1)^2 sin^2(pi / (2 (n + 1))).
constexpr std::size_t kHeatPoints = 200;
runtime::CompiledModel HeatEquationModel();
extern int heat_sparse_jacobian_calls;

}  // namespace cdpm::test
