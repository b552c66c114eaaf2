"""The systems examples (examples/systems) against closed forms and each other.

sample_hold.cdpm: the plant x' = -a x + u (a = 1) and the controller
u = -k x (k = 2) in two applications. Coupled continuously, x(t) = e^{-3t};
split, the command is held over each system period P = 1/fs, so at every
synchronisation instant the run is the recursion x_{n+1} = e^{-aP} x_n +
(1 - e^{-aP})/a u_n (to 1e-12: RungeKutta4 at TimeStep 1e-3 integrates a held
command to about 1e-13), and the error against e^{-3t} is first order in P
(halving P halves it). The command u_n is the one the controller published
at t_n (Jacobi: every value published at an instant is computed before any
is read), computed from the x it held over (t_{n-1}, t_n]: u_n = -k x_{n-1};
at t = 0 the values cross twice, so u_0 = -k x_0. Threads and MPI ranks must not change
a byte of the results; a failing application ends the run with exit 3 and
names itself, its component and its algorithm.
"""
import math
import os
import shutil
import subprocess
import tempfile

from cdpm_harness import Fatal, Table, main

SAMPLE_HOLD = "examples/systems/sample_hold.cdpm"
STIFF_SPLIT = "examples/systems/stiff_plant_split.cdpm"
STIFF_WHOLE = "examples/systems/stiff_plant_whole.cdpm"
PENDULUM_SPLIT = "examples/rotary_pendulum/pendulum_system.cdpm"
PENDULUM_BALANCE = "examples/rotary_pendulum/pendulum_balance.cdpm"
A, K, X0 = 1.0, 2.0, 1.0

# x' = x^2 from 1 blows up at t = 1: CvodeBDF fails there, inside a system.
FAILING_SYSTEM = """
model BlowUp { input u = 0; state x = 1; equations { x.ddt = x*x + 0*u; } }
model Echo { input v = 0; output w; equations { w = v; } }
application Plant { TimeStep = 0.001; fs = 100; integrator CvodeBDF { } component blow : BlowUp { } }
application Watch { TimeStep = 0.01; fs = 100; component echo : Echo { } }
system Failing {
  fs = 100;
  StopTime = 2;
  application plant : Plant;
  application watch : Watch;
  connect plant.blow.x -> watch.echo.v;
  connect watch.echo.w -> plant.blow.u;
}
"""


def recursion(fs, stop):
    """x at every instant n/fs up to stop by the exact sample-and-hold recursion."""
    period = 1.0 / fs
    decay = math.exp(-A * period)
    xs = [X0]
    for n in range(round(stop * fs)):
        u = -K * xs[max(n - 1, 0)]
        xs.append(decay * xs[n] + (1 - decay) / A * u)
    return xs


def run_bytes(test, relative, *args):
    """`cdpm run ... -o FILE`: the exit code, standard error and the file's bytes."""
    with tempfile.TemporaryDirectory() as directory:
        output = os.path.join(directory, "results.csv")
        result = test.invoke("run", test.path(relative), *args, "-o", output)
        data = open(output, "rb").read() if os.path.exists(output) else b""
        return result.returncode, result.stderr, data


def check_sample_hold(test):
    errors = []
    for fs in (50, 100, 200):
        table = test.run(SAMPLE_HOLD, "--fs", str(fs), "--stop", "1")
        test.expect_grid(table, 1.0, 1.0 / fs)
        xs = table.column("plant.plant.x")
        expected = recursion(fs, 1.0)
        test.expect(f"fs {fs}: a row at every instant", len(xs) == len(expected), f"{len(xs)} vs {len(expected)}")
        worst = max((abs(x - e) for x, e in zip(xs, expected)), default=math.inf)
        test.expect(f"fs {fs}: the sample-and-hold recursion to 1e-12", worst <= 1e-12, f"worst {worst:.3g}")
        us = table.column("ctrl.feedback.u")
        test.expect_close(f"fs {fs}: u = -k x at t = 0", us[0], -K * X0, atol=1e-15)
        errors.append(abs(table.final("plant.plant.x") - X0 * math.exp(-(A + K) * 1.0)))
    for (fs, coarse), fine in zip(((50, errors[0]), (100, errors[1])), errors[1:]):
        ratio = coarse / fine if fine > 0 else math.inf
        test.expect(f"error ratio fs {fs} / fs {2 * fs} is about 2 (first order)", 1.8 <= ratio <= 2.2,
                    f"{ratio:.4f} (errors {errors})")


def check_threads(test):
    default = run_bytes(test, SAMPLE_HOLD)
    one = run_bytes(test, SAMPLE_HOLD, "--threads", "1")
    test.expect("default run", default[0] == 0, default[1])
    test.expect("--threads 1 run", one[0] == 0, one[1])
    test.expect("--threads 1 and the default write the same bytes", default[2] == one[2] and default[2])
    for relative in (STIFF_SPLIT, PENDULUM_SPLIT):
        many = run_bytes(test, relative, "--stop", "0.5")
        single = run_bytes(test, relative, "--stop", "0.5", "--threads", "1")
        test.expect(f"{relative}: threads do not change a byte", many[0] == 0 and many[2] == single[2],
                    many[1] + single[1])


def check_split_results(test):
    with tempfile.TemporaryDirectory() as directory:
        output = os.path.join(directory, "lab.csv")
        result = test.invoke("run", test.path(SAMPLE_HOLD), "--split-results", "-o", output)
        test.expect("--split-results run", result.returncode == 0, result.stderr)
        test.expect("--split-results writes no combined file", not os.path.exists(output))
        plant_path, ctrl_path = (os.path.join(directory, f"lab.{name}.csv") for name in ("plant", "ctrl"))
        if not (os.path.exists(plant_path) and os.path.exists(ctrl_path)):
            raise Fatal(f"--split-results wrote {sorted(os.listdir(directory))}, not lab.plant.csv and lab.ctrl.csv")
        plant = Table(open(plant_path).read())
        ctrl = Table(open(ctrl_path).read())
    # Each at its own output step: the plant's 1/fs = 1 ms, the controller's 5 ms.
    test.expect_grid(plant, 2.0, 0.001)
    test.expect_grid(ctrl, 2.0, 0.005)
    expected = recursion(100, 2.0)
    xs = plant.column("plant.x")
    at_instants = [xs[round(n * 10)] for n in range(len(expected))] if len(xs) == 2001 else []
    worst = max((abs(x - e) for x, e in zip(at_instants, expected)), default=math.inf)
    test.expect("split plant file: the recursion at every instant", worst <= 1e-12, f"worst {worst:.3g}")


def check_stiff(test):
    split = test.run(STIFF_SPLIT, "--output-step", "0.01")
    whole = test.run(STIFF_WHOLE, "--output-step", "0.01")
    # The PI loop settles the speed at its setpoint either way.
    test.expect_close("split: speed at the setpoint", split.final("plant.motor.speed"), 100.0, atol=1.0)
    test.expect_close("whole: speed at the setpoint", whole.final("motor.speed"), 100.0, atol=1.0)


def check_pendulum(test):
    split = test.run(PENDULUM_SPLIT, "--output-step", "0.01")
    whole = test.run(PENDULUM_BALANCE)
    # Both exchange every 1 ms and balance the rod: upright and at rest at 5 s.
    for name in ("pend.pend.theta", "pend.pend.phi"):
        test.expect_close(f"split pendulum: {name} settles", split.final(name), 0.0, atol=1e-3)
    test.expect_close("split and whole: theta at 1 s", split.at("pend.pend.theta", 1.0),
                      whole.at("pend.theta", 1.0), atol=1e-3)


def check_failure(test):
    with tempfile.TemporaryDirectory() as directory:
        source = os.path.join(directory, "failing.cdpm")
        with open(source, "w") as stream:
            stream.write(FAILING_SYSTEM)
        output = os.path.join(directory, "results.csv")
        result = test.invoke("run", source, "-o", output)
        test.expect("failing application: exit 3", result.returncode == 3, f"{result.returncode}: {result.stderr}")
        test.expect("failing application: the message names it",
                    "cdpm: error: application 'plant', component 'blow': CvodeBDF failed at t = " in result.stderr,
                    result.stderr)
        text = open(output).read() if os.path.exists(output) else ""
        test.expect("failing application: the file is marked", text.splitlines()[-1:] and
                    text.splitlines()[-1].startswith("# run failed: "), text[-300:])


def check_mpi(test):
    """2 and 3 ranks give the threaded run's bytes; skipped only for a cdpm built without MPI."""
    if shutil.which("mpirun") is None:
        print("skipped: no mpirun (scripts/bootstrap.sh installs openmpi-bin)")
        return
    probe = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-n", "2"]
    # An application does not spread over ranks, with or without MPI built.
    result = subprocess.run([*probe, test.cdpm, "run", test.path(PENDULUM_BALANCE), "--stop", "0.01"],
                            capture_output=True, text=True, timeout=120)
    test.expect("mpirun with an application: exit 2", result.returncode == 2, f"{result.returncode}: {result.stderr}")
    test.expect("mpirun with an application: rank 0 alone says so",
                result.stderr.count("only a system spreads over ranks") == 1, result.stderr)
    with tempfile.TemporaryDirectory() as directory:
        threaded = os.path.join(directory, "threads.csv")
        test.invoke("run", test.path(SAMPLE_HOLD), "-o", threaded)
        for ranks in (2, 3):
            output = os.path.join(directory, f"ranks{ranks}.csv")
            command = [*probe[:-1], str(ranks), test.cdpm, "run", test.path(SAMPLE_HOLD), "-o", output]
            result = subprocess.run(command, capture_output=True, text=True, timeout=120)
            if "built without MPI" in result.stderr:
                print("skipped: this cdpm was built without MPI")
                return
            test.expect(f"{ranks} ranks: exit 0", result.returncode == 0, result.stderr)
            test.expect(f"{ranks} ranks: nothing on standard error", result.stderr == "", result.stderr)
            same = os.path.exists(output) and open(output, "rb").read() == open(threaded, "rb").read()
            test.expect(f"{ranks} ranks: the threaded run's bytes", same)
        source = os.path.join(directory, "failing.cdpm")
        with open(source, "w") as stream:
            stream.write(FAILING_SYSTEM)
        command = [*probe, test.cdpm, "run", source, "-o", os.path.join(directory, "failing.csv")]
        result = subprocess.run(command, capture_output=True, text=True, timeout=120)
        test.expect("MPI: a failing application exits 3", result.returncode == 3, result.stderr)
        test.expect("MPI: rank 0 names it", "application 'plant', component 'blow': CvodeBDF failed at t = "
                    in result.stderr, result.stderr)


def body(test):
    for check in (check_sample_hold, check_threads, check_split_results, check_stiff, check_pendulum, check_failure,
                  check_mpi):
        try:
            check(test)
        except Fatal as error:
            test.expect(check.__name__, False, str(error))


main("systems of applications against closed forms", body)
