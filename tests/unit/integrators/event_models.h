#pragma once

// Hand-written compiled models with state crossings for the integrators'
// event tests, as event lowering and codegen will produce them: each
// evaluation fills the crossing function g in `out` and reads the relation's
// memory from u (docs/abi.md "Models with events").

#include "runtime/model/compiled_model.h"

namespace cdpm::test {

// Every model comes in ODE form and, for IDA, in residual form y' - f = 0.
enum class Form { Ode, Residual };

constexpr double kGravity = 9.81;
// A falling ball h' = v, v' = -g from h = 1, v = 0; the crossing `h < 0`
// (g = -h, strict) with its memory in u[0] (0 at the start): t* = sqrt(2/g).
runtime::CompiledModel FallingBallModel(Form form);
// x' = -x from x = 1; the crossing `x < 0.5` (g = 0.5 - x, strict), memory
// u[0]: t* = ln 2, where x is not a polynomial in t.
runtime::CompiledModel DecayCrossingModel(Form form);
// x' = 1 from x = 0 with one crossing of g = x - c, c = p[0] (0.5 unless
// set), memory u[0], strict or not; x is exact for every method.
runtime::CompiledModel LinearCrossingModel(Form form, bool strict);
// x' = v, v' = -x from x = 0, v = 1 (x = sin t); the crossing `x > c`
// (g = x - c, strict), c = p[0], memory u[0]: true only on (asin c, pi - asin c).
runtime::CompiledModel SineCrossingModel(Form form);

}  // namespace cdpm::test
