#pragma once

// The Cartesian pendulum after index reduction with two state sets, written
// by hand as the compiler would generate it (CompiledModel::StateSet):
//
//   x.ddt = vx, y.ddt = vy, vx.ddt = -lam x / m, vy.ddt = -lam y / m - g,
//   0 = x^2 + y^2 - L^2                  (position: candidates x, y)
//   0 = x vx + y vy                      (velocity: candidates vx, vy)
//   0 = x ax + y ay + vx^2 + vy^2        (acceleration, which gives lam)
//
// with the states s1 = A1 (x, y) and s2 = A2 (vx, vy), A1 = u[0..1] and
// A2 = u[2..3]. Parameters p = (m, L, g) = (1, 1, 9.81); the start is
// horizontal, x = L, y = 0, at rest. The model's own A picks x and vx, which
// is singular there, so the runtime must choose. Outputs: G1 = (2x, 2y),
// G2 = (x, y), then the values x, y, vx, vy, ax, ay (kPendulumXOutput...).

#include <memory>

#include "runtime/model/compiled_model.h"

namespace cdpm::runtime::testing {

inline constexpr double kPendulumLength = 1;
inline constexpr double kPendulumGravity = 9.81;
inline constexpr std::uint32_t kPendulumXOutput = 4;  // x; y, vx, vy, ax, ay follow

// Residual form for IDA: y = (s1, s2, x, y, vx, vy, ax, ay, lam), s1 and s2 differential.
std::shared_ptr<const CompiledModel> PendulumStateSetsDae();
// ODE form: y = (s1, s2); the right-hand side solves the constraints in
// closed form (the dummy position from the position constraint on the side
// of its last value, the dummy velocity from the velocity constraint, lam
// from the acceleration constraint), keeping the last values as the guesses
// of the work memory as generated Newton code does. A dummy whose column of G
// is zero cannot be solved for: it keeps its guess and the call returns
// kModelSingularLoop.
std::shared_ptr<const CompiledModel> PendulumStateSetsOde();

// One state set whose Jacobian becomes singular for every choice at t = 1:
// candidates a, b, c, constraint rows g1, g2 with G = [[1, 1, 0], [1, 1, 1 - t]],
// values a = b = c = t, one state s with s' = 1. With `singular_at_start`
// the second row is 1 - t - 1 = -t, singular at t = 0.
std::shared_ptr<const CompiledModel> DegeneratingStateSet(bool singular_at_start);

// One state set turning with time: G = (cos t, sin t) for candidates a, b
// with values a = 10 + t and b = 20 + t, one state s with s' = 0, so that s
// holds the value of the candidate chosen at the last switch. The dummy
// switches where |tan t| passes 10 (from a to b) and 1/10 (from b to a).
std::shared_ptr<const CompiledModel> TurningStateSet();

}  // namespace cdpm::runtime::testing
