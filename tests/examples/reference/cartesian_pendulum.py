"""Reference for examples/robotics/cartesian_pendulum.cdpm: the same pendulum
written as one ODE in the angle from the downward vertical,
theta'' = -(g/L) sin(theta), theta(0) = pi/2 (x = L, y = 0), theta'(0) = 0,
solved by SciPy's DOP853 at rtol = atol = 1e-13. Prints theta and the
positions x = L sin(theta), y = -L cos(theta) at t = 1, 2, ..., 10.

Run: /usr/bin/python3 cartesian_pendulum.py
"""
import math

from scipy.integrate import solve_ivp

G, L = 9.81, 1.0


def rhs(_, state):
    theta, omega = state
    return [omega, -G / L * math.sin(theta)]


times = [float(k) for k in range(1, 11)]
solution = solve_ivp(rhs, (0.0, 10.0), [math.pi / 2, 0.0], method="DOP853", rtol=1e-13, atol=1e-13,
                     t_eval=times)
for t, theta in zip(solution.t, solution.y[0]):
    print(f"{t:.0f}: ({theta!r}, {L * math.sin(theta)!r}, {-L * math.cos(theta)!r}),")
