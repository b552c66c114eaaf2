#pragma once

// Hand-written CompiledModels with events, laid out as generated code lays
// them out (docs/abi.md "Models with events"): each relation reads its memory
// from u and writes its crossing function (or a time event's threshold) to
// an output; each `when` condition and action value is an output.

#include <memory>

#include "runtime/model/compiled_model.h"

namespace cdpm::runtime::testing {

// h.ddt = v, v.ddt = -g (g = 9.81, e = 0.8 parameters, h(0) = 1, v(0) = 0);
// discrete bounces = 0; when h < 0 { reinit(v, -e*v); bounces = bounces + 1 }.
// Columns h, v, bounces.
std::shared_ptr<const CompiledModel> BouncingBall();

// x.ddt = -x + drive, x(0) = 0; discrete drive = 1;
// when x > 0.5 { drive = -1 }  when x < -0.5 { drive = 1 }. Columns x, drive.
std::shared_ptr<const CompiledModel> Relay();

// x.ddt = rate, x(0) = 0; parameter T = 0.25; discrete rate = 1;
// when time >= T { rate = 3 }. Columns x, rate.
std::shared_ptr<const CompiledModel> RateStep();

// x.ddt = 1; when x > 0.5 { terminate("x passed 0.5") }. Column x.
std::shared_ptr<const CompiledModel> Terminating();

// x.ddt = 1; discrete d = 0; when x > 0.5 && d == 0 { d = 1 }  when d == 1 { d = 0 }:
// each block's action fires the other at x = 0.5, without end. Columns x, d.
std::shared_ptr<const CompiledModel> Chattering();

// x.ddt = 1; discrete d = 0; when x > 0.5 { d = 1 }  when x > 0.5 { d = 2 }. Columns x, d.
std::shared_ptr<const CompiledModel> TwoAssignments();

// x.ddt = 1; discrete d = 0; when x > 0.5 { d = sqrt(-1) }: the action value
// is NaN all along. Columns x, d.
std::shared_ptr<const CompiledModel> NanAction();

}  // namespace cdpm::runtime::testing
