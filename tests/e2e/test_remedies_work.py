"""Every remedy printed for a refused or failed run is one that works: each
case runs the failing command, reads the fix from the message, applies it
and checks that the fixed command then succeeds (issue 14, item 14)."""
import os
import re
import tempfile

from e2e_support import Test

test = Test()
folder = tempfile.mkdtemp(prefix="cdpm-e2e-")


def write_model(name, text):
    path = os.path.join(folder, "cdpm-e2e-remedy-" + name + ".cdpm")
    with open(path, "w") as handle:
        handle.write(text)
    return path


DAE_TEXT = """model M {
  state x = 1;
  algebraic z = 0;
  equations {
    x.ddt = -z;
    z.residual = z - x;
  }
}
"""
DAE = write_model("dae", DAE_TEXT)
LOOP_TEXT = """model M {
  state x = 1;
  var a;
  var b;
  equations {
    a = 0.5*b + x;
    b = 0.2*a - x;
    x.ddt = -a;
  }
}
"""
LOOP = write_model("loop", LOOP_TEXT)
DECAY = write_model("decay", """model M {
  state x = 1;
  equations { x.ddt = -x; }
}
""")
# x reaches 0 at t = 0.6137 with x.ddt = -1 and goes on below it: sqrt's argument leaves its domain.
SQRT = """model M {
  state x = 1;
  equations { x.ddt = -1 - sqrt(x); }
}
"""
MIN_STEP_IN_FILE = """model M {
  state x = 1;
  equations { x.ddt = -x; }
}
application A {
  TimeStep = 0.001;
  integrator CvodeBDF { MinTimeStep = 0.01; }
  component m : M { }
}
"""
MIN_STEP = write_model("min_step", MIN_STEP_IN_FILE)


def replace_option(arguments, option, value):
    fixed = list(arguments)
    fixed[fixed.index(option) + 1] = value
    return fixed


def fixed_by_note(what, arguments, expected_code, pattern, apply):
    """Runs `arguments`, expecting `expected_code` and a message matching `pattern`; returns the fixed run."""
    run = test.run(*arguments)
    test.check_code(run, expected_code, what + ": the failing run")
    test.check(run.code < 128, what + ": no signal")
    match = re.search(pattern, run.stderr)
    if not test.check(match is not None, f"{what}: the remedy {pattern!r} in {run.stderr[-800:]!r}"):
        return
    fixed = test.run(*apply(match))
    test.check_code(fixed, 0, f"{what}: the fixed run {apply(match)}")


out = test.temporary_path(".csv")
base = ["run", "--stop", "0.1", "-o", out]

# A single model given an ODE algorithm under SolverType Auto takes the ODE
# route (issue 16): a DAE's algebraic and a loop are solved inside each evaluation.
for what, path in [("DAE", DAE), ("ODE with a loop", LOOP)]:
    run = test.run(*base, path, "--solver", "CvodeBDF")
    test.check_code(run, 0, f"{what} with --solver CvodeBDF")
    test.check("is solved as an ODE, as with --solver-type ODE" in run.stderr, f"{what}: the note: {run.stderr!r}")

# In an application, Auto keeps the DAE solver for them: SolverType ODE does work.
for what, text in [("DAE", DAE_TEXT), ("ODE with a loop", LOOP_TEXT)]:
    application = write_model("app_" + what.replace(" ", "_"), text + "application A {\n  component m : M { }\n}\n")
    arguments = base + [application, "--solver", "CvodeBDF"]
    fixed_by_note(f"application with a {what} and --solver CvodeBDF", arguments, 2, r"add (--solver-type) (ODE)",
                  lambda m: arguments + [m.group(1), m.group(2)])

# An ODE given a DAE algorithm: residual form works for every ODE.
arguments = base + [DECAY, "--solver", "IDA"]
fixed_by_note("ODE with --solver IDA", arguments, 2, r"add (--solver-type) (DAE)",
              lambda m: arguments + [m.group(1), m.group(2)])

# A NaN from sqrt of a negative state: the remedy guards the argument, and no step size is suggested.
for solver in ["RungeKutta4", "DormandPrince", "CvodeBDF"]:
    broken = write_model("sqrt_" + solver, SQRT)
    arguments = ["run", "--stop", "2", "-o", out, broken, "--solver", solver]
    run = test.run(*arguments)
    test.check_code(run, 3, f"{solver}: sqrt of a negative state fails")
    test.check(re.search(r"failed at t = 0\.61", run.stderr) is not None, f"{solver}: fails where x = 0: {run.stderr!r}")
    note = "".join(line for line in run.stderr.splitlines() if line.startswith("cdpm: note: "))
    test.check("TimeStep" not in note and "MaxNumSteps" not in note,
               f"{solver}: no step-size or step-count remedy for a domain error: {note!r}")
    match = re.search(r"(sqrt)\(max\(v, 0\)\)", note)
    if test.check(match is not None, f"{solver}: the note shows how to guard the argument: {note!r}"):
        with open(broken, "w") as handle:
            handle.write(SQRT.replace("sqrt(x)", "sqrt(max(x, 0))"))
        test.check_code(test.run(*arguments), 0, f"{solver}: the guarded model runs")

# MinTimeStep above TimeStep: from --set, a usage error before the run whose
# suggested value works; in the file, an error there whose remedy (lower
# MinTimeStep, or set a larger MaxTimeStep) works either way.
arguments = base + [DECAY, "--solver", "CvodeBDF", "--set", "MinTimeStep=0.01"]
fixed_by_note("MinTimeStep above TimeStep", arguments, 2, r"(--set) (MinTimeStep=[0-9.e-]+)",
              lambda m: arguments + [m.group(1), m.group(2)])
run = test.run(*base, MIN_STEP)
test.check_code(run, 1, "MinTimeStep above TimeStep in the file")
test.check("lower MinTimeStep, or set a larger MaxTimeStep" in run.stderr, f"the file's remedy: {run.stderr!r}")
for fixed_text in (MIN_STEP_IN_FILE.replace("MinTimeStep = 0.01;", "MinTimeStep = 0.001;"),
                   MIN_STEP_IN_FILE.replace("MinTimeStep = 0.01;", "MinTimeStep = 0.01; MaxTimeStep = 0.1;")):
    test.check_code(test.run(*base, write_model("min_step_fixed", fixed_text)), 0, f"fixed in the file: {fixed_text!r}")
test.finish()
