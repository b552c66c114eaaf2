"""The event examples (examples/events) against their closed forms.

Bouncing ball (h0 = 1, e = 0.8, g = 9.81): t1 = sqrt(2 h0/g), t(k+1) = t(k) +
2 e^k v1/g with v1 = g t1, and between bounces a parabola, so the first five
bounce times and the height at t = 3 are known exactly; with the floor's
rest rule it terminates at the first landing slower than v_rest. Relay with
hysteresis on x' = -x + u: switches at ln 2 + k ln 3. Thermostat: every half
cycle in the 19..21 band lasts tau ln(16/14); the setback at t = 12 is a time
event exactly at 12 that turns the heater off in the same instant if it was
on; then the room cools from T(12) to 15 and cycles in 15..17. Stick-slip:
each slip lasts (pi + 2 a)/w and each stick 2 X0/vb. Every algorithm is run
on the ball and the relay with --event-rows, whose duplicated times are the
events.
"""
import math

from cdpm_harness import Fatal, main

BALL = "examples/events/bouncing_ball.cdpm"
RELAY = "examples/events/relay_hysteresis.cdpm"
THERMOSTAT = "examples/events/thermostat.cdpm"
STICK_SLIP = "examples/events/stick_slip.cdpm"

G, E, H0 = 9.81, 0.8, 1.0
T1 = math.sqrt(2 * H0 / G)
V1 = G * T1


def bounce_times(count):
    times = [T1]
    for k in range(1, count):
        times.append(times[-1] + 2 * E**k * V1 / G)
    return times


def ball_height(t):
    """The closed-form height at t (before the Zeno time)."""
    if t < T1:
        return H0 - G * t * t / 2
    times = bounce_times(200)
    k = max(i for i, tk in enumerate(times) if tk <= t)
    up = E ** (k + 1) * V1
    s = t - times[k]
    return up * s - G * s * s / 2


def event_rows(table, column):
    """(time, value before, value after) of every event: a pair of rows at one time."""
    times, values = table.times, table.column(column)
    return [(times[i], values[i - 1], values[i]) for i in range(1, len(times)) if times[i] == times[i - 1]]


# (label, arguments, allowed error of an event time for the ball and for the
# relay). The adaptive algorithms run at rtol 1e-10: the issue asks for 1e-8
# against the closed form. Heun and RungeKutta4 integrate the ball's parabola
# exactly, so their error there is the locator's; on the relay's exponentials
# the located time carries the method's global error, O(TimeStep^p) with p =
# 1, 2, 4 for Euler, Heun and RungeKutta4 (TimeStep 1e-3).
TIGHT = ("--rtol", "1e-10", "--atol", "1e-12")
ALGORITHMS = [
    ("CvodeBDF", ("--solver", "CvodeBDF", *TIGHT), 1e-8, 1e-8),
    ("CvodeAdams", ("--solver", "CvodeAdams", *TIGHT), 1e-8, 1e-8),
    ("IDA", ("--solver-type", "DAE", "--solver", "IDA", *TIGHT), 1e-8, 1e-8),
    ("DormandPrince", ("--solver", "DormandPrince", *TIGHT), 1e-8, 1e-8),
    ("BulirschStoer", ("--solver", "BulirschStoer", *TIGHT), 1e-8, 1e-8),
    ("Rosenbrock4", ("--solver", "Rosenbrock4", *TIGHT), 1e-8, 1e-8),
    ("CashKarp", ("--solver", "CashKarp", *TIGHT), 1e-8, 1e-8),
    ("Fehlberg78", ("--solver", "Fehlberg78", *TIGHT), 1e-8, 1e-8),
    ("RungeKutta4", ("--solver", "RungeKutta4", "--step", "1e-3"), 1e-8, 1e-8),
    ("Heun", ("--solver", "Heun", "--step", "1e-3"), 1e-8, 1e-5),
    ("Euler", ("--solver", "Euler", "--step", "1e-3"), 3e-2, 1e-2),
]


def check_ball(test, label, args, tolerance):
    table = test.run(BALL, "--stop", "3", "--output-step", "0.01", "--event-rows", *args)
    bounces = [(t, before, after) for t, before, after in event_rows(table, "ball.bounces") if after != before]
    expected = bounce_times(5)
    test.expect(f"{label}: at least five bounces", len(bounces) >= 5, f"{len(bounces)} bounces")
    for k, (t, before, after) in enumerate(bounces[:5]):
        test.expect_close(f"{label}: bounce {k + 1} time", t, expected[k], atol=tolerance)
        test.expect(f"{label}: bounce {k + 1} counts", after == before + 1 == k + 1, f"{before} -> {after}")
    test.expect_close(f"{label}: h(3)", table.at("ball.h", 3.0), ball_height(3.0), atol=tolerance * 10)
    speeds = [(t, before, after) for t, before, after in event_rows(table, "ball.v") if after != before]
    test.expect(f"{label}: the speed changes at the bounces only", len(speeds) == len(bounces),
                f"{len(speeds)} speed changes, {len(bounces)} bounces")
    for t, before, after in speeds[:5]:
        test.expect_close(f"{label}: rebound speed at t = {t:.6f}", after, -E * before, rtol=1e-12)


def check_relay(test, label, args, tolerance):
    table = test.run(RELAY, "--stop", "10", "--output-step", "0.01", "--event-rows", *args)
    switches = [(t, after) for t, before, after in event_rows(table, "loop.u") if after != before]
    expected = [math.log(2) + k * math.log(3) for k in range(9)]
    test.expect(f"{label}: nine relay switches in 10 s", len(switches) == 9, f"{len(switches)} switches")
    for k, (t, u) in enumerate(switches[:9]):
        test.expect_close(f"{label}: switch {k + 1} time", t, expected[k], atol=tolerance)
        test.expect(f"{label}: switch {k + 1} direction", u == (-1 if k % 2 == 0 else 1), f"u = {u}")


def check_zeno(test):
    """Past its Zeno time, the ball stops by its rest rule; without it, with a clear error."""
    result = test.invoke("run", test.path(BALL), "--stop", "10", "--output-step", "0.01")
    test.expect("rest rule: the run ends normally", result.returncode == 0, result.stderr[-400:])
    test.expect("rest rule: terminate's reason is printed", "the ball has come to rest" in result.stderr,
                result.stderr[-400:])
    zeno_time = T1 * (1 + E) / (1 - E)
    rows = [line.split(",") for line in result.stdout.splitlines()[1:] if line and not line.startswith("#")]
    last = float(rows[-1][0]) if rows else math.nan
    test.expect("rest rule: the run ends before the Zeno time", 3.9 < last < zeno_time, f"last row at {last}")
    result = test.invoke("run", test.path(BALL), "--stop", "10", "--param", "ball.v_rest=0", "-o", "/dev/null")
    test.expect("no rest rule: the run stops with an error", result.returncode == 3,
                f"exit {result.returncode}: {result.stderr[-400:]}")
    test.expect("no rest rule: the error names the when and says what to do",
                "when" in result.stderr and "terminate" in result.stderr, result.stderr[-400:])


def check_thermostat(test):
    table = test.run(THERMOSTAT, "--event-rows", "--output-step", "0.01", "--rtol", "1e-11", "--atol", "1e-12")
    switches = [(t, after) for t, before, after in event_rows(table, "room.heater") if after != before]
    tau, half = 3.0, 3.0 * math.log(16 / 14)
    first = 3.0 * math.log(20 / 14)  # 15 C to 21 C with the heater on
    expected, t, on = [], first, False
    while t < 12:
        expected.append((t, 0 if not on else 1))
        t += half
        on = not on
    day = [s for s in switches if s[0] < 12 - 1e-9]
    test.expect("thermostat: switches before the setback", len(day) == len(expected),
                f"{len(day)} switches, expected {len(expected)}")
    for k, ((t, heater), (t_ref, h_ref)) in enumerate(zip(day, expected)):
        test.expect_close(f"thermostat: switch {k + 1} time", t, t_ref, atol=1e-7)
        test.expect(f"thermostat: switch {k + 1} sets heater {h_ref}", heater == h_ref, f"heater = {heater}")
    setpoints = [(t, after) for t, before, after in event_rows(table, "room.setpoint") if after != before]
    test.expect("thermostat: the setback is one event at exactly t = 12", setpoints == [(12.0, 16.0)], f"{setpoints}")
    temperature_at_12 = table.at("room.T", 12.0)
    heater_on_at_12 = len(expected) % 2 == 0
    if heater_on_at_12:
        test.expect("thermostat: the heater goes off at the setback", (12.0, 0.0) in switches, f"{switches[:20]}")
    night = [s for s in switches if s[0] > 12 + 1e-9]
    if night:
        cool = tau * math.log((temperature_at_12 - 5) / 10)
        test.expect_close("thermostat: first switch after the setback", night[0][0], 12 + cool, atol=1e-6)
        test.expect("thermostat: ... turns the heater on", night[0][1] == 1.0, f"{night[0]}")
    if len(night) >= 3:
        test.expect_close("thermostat: heating 15 -> 17", night[1][0] - night[0][0], tau * math.log(20 / 18), atol=1e-6)
        test.expect_close("thermostat: cooling 17 -> 15", night[2][0] - night[1][0], tau * math.log(12 / 10), atol=1e-6)


def check_stick_slip(test):
    m, k, vb, fs, fk = 1.0, 100.0, 0.1, 5.0, 3.0
    w, x0 = math.sqrt(k / m), (fs - fk) / k
    a = math.atan2(vb / w, x0)
    slip, stick = (math.pi + 2 * a) / w, 2 * x0 / vb
    first_breakaway = fs / k / vb
    table = test.run(STICK_SLIP, "--event-rows", "--output-step", "0.01")
    modes = [(t, after) for t, before, after in event_rows(table, "belt.stuck") if after != before]
    expected, t = [], first_breakaway
    while t < 5:
        expected.append((t, 0.0))
        if t + slip < 5:
            expected.append((t + slip, 1.0))
        t += slip + stick
    test.expect("stick-slip: mode changes", len(modes) == len(expected), f"{modes} vs {expected}")
    for i, ((t, mode), (t_ref, mode_ref)) in enumerate(zip(modes, expected)):
        test.expect_close(f"stick-slip: change {i + 1} time", t, t_ref, atol=1e-7)
        test.expect(f"stick-slip: change {i + 1} mode", mode == mode_ref, f"{mode}")
    xs = [(t, after) for t, before, after in event_rows(table, "belt.x")]
    sticks = [x for (t, x) in xs if any(abs(t - s) < 1e-12 and mode == 1.0 for s, mode in modes)]
    for x in sticks:
        test.expect_close("stick-slip: sticks at x = (2 Fk - Fs)/k", x, (2 * fk - fs) / k, atol=1e-7)


def body(test):
    models, _ = test.check(BALL)
    test.expect("ball: checked", "BouncingBall" in models, f"{sorted(models)}")
    for label, args, ball_tolerance, relay_tolerance in ALGORITHMS:
        try:
            check_ball(test, label, args, ball_tolerance)
            check_relay(test, label, args, relay_tolerance)
        except Fatal as error:
            test.expect(label, False, str(error))
    check_zeno(test)
    check_thermostat(test)
    check_stick_slip(test)


main("event examples against their closed forms", body)
