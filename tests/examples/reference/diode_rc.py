#!/usr/bin/python3
"""Reference for examples/circuits/diode_rc.cdpm, the half-wave rectifier.

The diode current is found in every evaluation by bracketing the one root of
g(i) = i - Is (exp((V - vc - R i)/Vt) - 1), which is increasing in i, between
-Is (g < 0) and max(0, (V - vc)/R) (g >= 0), with scipy's brentq to 1e-15
relative; vc is integrated with solve_ivp (Radau, rtol 1e-10, atol 1e-12).
This is independent of cdpm's Newton: a bracketing solve of the scalar
equation instead of Newton on the two-member loop.

Run: /usr/bin/python3 diode_rc.py
"""
import math

from scipy.integrate import solve_ivp
from scipy.optimize import brentq

Vm, f, R, C, RL = 5.0, 50.0, 100.0, 100e-6, 1000.0
Is, Vt = 1e-12, 0.02585


def source(t):
    return Vm * math.cos(2 * math.pi * f * t)


def current(t, vc):
    V = source(t)
    g = lambda i: i - Is * (math.exp((V - vc - R * i) / Vt) - 1)
    return brentq(g, -Is, max(0.0, (V - vc) / R), xtol=1e-300, rtol=1e-15, maxiter=500)


def rate(t, s):
    return [(current(t, s[0]) - s[0] / RL) / C]


TIMES = [0.001, 0.005, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06]
solution = solve_ivp(rate, (0.0, 0.06), [0.0], method="Radau", rtol=1e-10, atol=1e-12, t_eval=TIMES)
for t, vc in zip(solution.t, solution.y[0]):
    i = current(t, vc)
    vd = source(t) - vc - R * i
    print(f"    {t!r}: ({vc!r}, {vd!r}, {i!r}),")
