#!/usr/bin/python3
"""Accuracy and cost of event location on every algorithm, as docs/solvers.md
reports them: the bouncing ball of examples/events (h0 = 1, e = 0.8) with the
largest error of its first five bounce times and of h(3) against the closed
form, and the relay with hysteresis with the largest error of its nine
switching times in 10 s against ln 2 + k ln 3; the adaptive algorithms at
rtol 1e-10 (and 1e-6), the fixed-step ones at TimeStep 1e-3 (and 1e-2, to show
the order of the located time).

Run from the repository root: /usr/bin/python3 bench/event_accuracy.py build/compiler/driver/cdpm
"""
import csv
import math
import os
import re
import subprocess
import sys
import tempfile
import time

cdpm = sys.argv[1]
G, E = 9.81, 0.8
T1 = math.sqrt(2 / G)
BOUNCES = [T1]
for k in range(1, 5):
    BOUNCES.append(BOUNCES[-1] + 2 * E**k * G * T1 / G)
SWITCHES = [math.log(2) + k * math.log(3) for k in range(9)]


def height(t):
    times = BOUNCES + [BOUNCES[-1] + 2 * E**5 * G * T1 / G]
    k = max(i for i, tk in enumerate(times) if tk <= t)
    s = t - times[k]
    return E ** (k + 1) * G * T1 * s - G * s * s / 2


def run(path, *args):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "r.csv")
        start = time.perf_counter()
        p = subprocess.run([cdpm, "run", path, "--event-rows", "--stats", *args, "-o", out],
                           capture_output=True, text=True)
        wall = time.perf_counter() - start
        if p.returncode != 0:
            return None, None, p.stderr.strip().splitlines()[-1:], wall
        rows = [r for r in csv.reader(l for l in open(out) if not l.startswith("#"))]
        stats = [l.strip() for l in p.stderr.splitlines() if "steps" in l]
        return rows[0], [[float(v) for v in r] for r in rows[1:]], stats, wall


def events(names, rows, column):
    i = names.index(column)
    return [(rows[k][0], rows[k][i]) for k in range(1, len(rows))
            if rows[k][0] == rows[k - 1][0] and rows[k][i] != rows[k - 1][i]]


ADAPTIVE = ["CvodeBDF", "CvodeAdams", "IDA", "DormandPrince", "BulirschStoer", "Rosenbrock4", "CashKarp", "Fehlberg78"]
FIXED = ["RungeKutta4", "Heun", "Euler"]
print("| algorithm | setting | ball: max bounce-time error (5) | ball: h(3) error | relay: max switch-time error (9) | ball steps | wall (ball + relay) |")
print("|---|---|---|---|---|---|---|")
for name in ADAPTIVE + FIXED:
    settings = [("rtol 1e-10", ("--rtol", "1e-10", "--atol", "1e-12")), ("rtol 1e-6", ("--rtol", "1e-6", "--atol", "1e-8"))] \
        if name in ADAPTIVE else [("step 1e-3", ("--step", "1e-3")), ("step 1e-2", ("--step", "1e-2"))]
    for label, setting in settings:
        solver = ("--solver-type", "DAE", "--solver", name) if name == "IDA" else ("--solver", name)
        names, rows, stats, wall_ball = run("examples/events/bouncing_ball.cdpm", "--stop", "3", "--output-step", "0.01", *solver, *setting)
        if names is None:
            print(f"| {name} | {label} | failed: {stats} | | | | |")
            continue
        bounces = events(names, rows, "ball.bounces")[:5]
        bounce_error = max(abs(t - r) for (t, _), r in zip(bounces, BOUNCES)) if len(bounces) == 5 else math.inf
        i = names.index("ball.h")
        h3 = [r[i] for r in rows if abs(r[0] - 3) < 1e-12][0]
        names_r, rows_r, _, wall_relay = run("examples/events/relay_hysteresis.cdpm", "--stop", "10", "--output-step", "0.01", *solver, *setting)
        if names_r is None:
            relay_error = math.inf
        else:
            switches = events(names_r, rows_r, "loop.u")
            relay_error = max(abs(t - r) for (t, _), r in zip(switches, SWITCHES)) if len(switches) == 9 else math.inf
        found = re.search(r"steps (\d+)", stats[0]) if stats else None
        steps = found.group(1) if found else "?"
        print(f"| {name} | {label} | {bounce_error:.2g} | {abs(h3 - height(3)):.2g} | {relay_error:.2g} | {steps} | {wall_ball + wall_relay:.3f} s |")
