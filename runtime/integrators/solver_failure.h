#pragma once

// Turning a model status or a solver's complaint into the typed failure every
// algorithm returns: the algorithm, the time reached, the reason, a remedy.

#include <string>

#include "runtime/integrators/integration_base.h"

namespace cdpm::runtime {

// "the model produced NaN or infinity in y[3] (x)", "... in the output 'y'",
// "algebraic loop solve did not converge", ...; for a failed Newton loop
// (component.loop_failure()) its members, where their equations are, and
// their values and residuals at the last iterate.
std::string ModelStatusReason(int status, const ModelInstance& component);

// The remedy for a failing model status: start guesses for the members of a
// failed Newton loop with the largest residuals, and DAE form, for a failed or
// singular algebraic-loop solve; for NaN or infinity, guarding a function's argument
// when the NaN came from finite values (a domain error, which no step size
// avoids), else `nonfinite_remedy` (the algorithm's own).
std::string ModelStatusRemedy(int status, const ModelInstance& component, std::string nonfinite_remedy);

Status Failure(const AlgorithmInfo& info, double time, std::string reason, std::string remedy);
// An allocation failed while `what` ("stepping", "SUNDenseMatrix"): "out of
// memory (while stepping)", FailureKind::OutOfMemory.
Status OutOfMemory(const AlgorithmInfo& info, double time, const std::string& what);
// A failure with ModelStatusReason and ModelStatusRemedy.
Status ModelFailure(const AlgorithmInfo& info, double time, int status, const ModelInstance& component,
                    std::string nonfinite_remedy);

// A step whose result overflowed although the model's values were finite:
// "the solution became NaN or infinite in y[i] (x)", naming the first such unknown of `y`.
Status NonFiniteSolution(const AlgorithmInfo& info, double time, const std::vector<double>& y,
                         const ModelInstance& component, std::string remedy);

// The MaxTimeStep an algorithm uses: the property, or the SimulatorManager's maximum for 0.
double EffectiveMaxStep(const Properties& properties, const StepLimits& limits);

}  // namespace cdpm::runtime
