"""The command line of a system run (COMMON rules, docs/systems.md): the
default choice, --system against --app and --model, the options that belong
to each application, --param MEMBER.COMPONENT.NAME, --split-results names,
--threads. Every refusal is a usage error (exit 2) naming what to do."""
import os
import signal
import subprocess
import tempfile
import time

from e2e_support import Test, Results

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLE_HOLD = os.path.join(HERE, "..", "..", "examples", "systems", "sample_hold.cdpm")

TWO_SYSTEMS = """
model Lag { input u = 0; state y = 0; equations { y.ddt = u - y; } }
model Source { output v; equations { v = 1; } }
application Plant { TimeStep = 0.01; fs = 100; component lag : Lag { } }
application Drive { TimeStep = 0.01; fs = 100; component src : Source { } }
system First { fs = 10; StopTime = 1; application plant : Plant; application drive : Drive;
  connect drive.src.v -> plant.lag.u; }
system Second { fs = 50; StopTime = 1; application plant : Plant; application drive : Drive;
  connect drive.src.v -> plant.lag.u; }
"""

TERMINATING_MEMBER = """
model Lag { input u = 0; state y = 0; equations { y.ddt = u - y; when y > 0.5 { terminate("half way"); } } }
model Source { output v; equations { v = 1; } }
application Plant { TimeStep = 0.01; fs = 100; component lag : Lag { } }
application Drive { TimeStep = 0.01; fs = 100; component src : Source { } }
system Stops { fs = 10; StopTime = 1; application plant : Plant; application drive : Drive;
  connect drive.src.v -> plant.lag.u; }
"""

# AdaptiveTimeStep inside members: the start notes an application run gives, per member.
ADAPTIVE_MEMBERS = """
model Lag { input u = 0; state y = 0; output o = y; equations { y.ddt = u - y; } }
application A { TimeStep = 1e-3; fs = 100; AdaptiveTimeStep = true; integrator DormandPrince { }
  component l : Lag { } component m : Lag { } connect l.o -> m.u; }
application B { TimeStep = 1e-3; fs = 100; AdaptiveTimeStep = true; component l : Lag { } }
system S { fs = 100; StopTime = 0.1; application a : A; application b : B; connect a.m.o -> b.l.u; }
"""

test = Test()
directory = tempfile.mkdtemp(prefix="cdpm-e2e-systems-")
two = os.path.join(directory, "two.cdpm")
with open(two, "w") as stream:
    stream.write(TWO_SYSTEMS)


def usage(what, *arguments, says):
    run = test.run("run", *arguments)
    if test.check_code(run, 2, what):
        for text in says:
            test.check(text in run.stderr, f"{what}: {text!r} in {run.stderr!r}")
    return run


# The only system of the main file runs by default.
run = test.run("run", SAMPLE_HOLD, "--stop", "0.1")
if test.check_code(run, 0, "the only system runs by default"):
    results = Results(run.stdout)
    members = [name.split(".")[0] for name in results.names[1:]]
    test.check(results.names[0] == "time" and members == sorted(members, key=["plant", "ctrl"].index),
               f"combined columns prefixed by member, in declaration order: {results.names}")
    test.check({"plant.plant.x", "ctrl.feedback.u"} <= set(results.names), f"combined columns: {results.names}")
    test.check(len(results.rows) == 11, f"a row every 1/fs = 10 ms to 0.1 s: {len(results.rows)} rows")

usage("several systems", two, says=["several systems", "--system NAME", "'First'", "'Second'"])
run = test.run("run", two, "--system", "Second")
if test.check_code(run, 0, "--system Second"):
    test.check(len(Results(run.stdout).rows) == 51, "Second: rows every 1/50 s")
usage("an unknown system", two, "--system", "Secnd", says=["no system 'Secnd'", "did you mean 'Second'"])
usage("an application given to --system", two, "--system", "Plant", says=["'Plant' is an application", "--app Plant"])
usage("a model given to --system", two, "--system", "Lag", says=["'Lag' is a model", "--model Lag"])
usage("a system given to --app", two, "--app", "First", says=["'First' is a system", "--system First"])
usage("a system given to --model", two, "--model", "First", says=["'First' is a system", "--system First"])
# An application of a system file still runs on its own.
test.check_code(test.run("run", two, "--app", "Plant", "--stop", "0.1"), 0, "--app Plant in a system file")

usage("--step with a system", SAMPLE_HOLD, "--step", "1e-4", says=["--step", "TimeStep", "'Plant'", "'Controller'"])
usage("--adaptive with a system", SAMPLE_HOLD, "--adaptive", says=["--adaptive", "AdaptiveTimeStep"])
usage("--event-rows with a system", SAMPLE_HOLD, "--event-rows", says=["--event-rows", "system"])
adaptive = os.path.join(directory, "adaptive.cdpm")
with open(adaptive, "w") as stream:
    stream.write(ADAPTIVE_MEMBERS)
run = test.run("run", adaptive)
if test.check_code(run, 0, "members with AdaptiveTimeStep"):
    test.check("note: application 'a': AdaptiveTimeStep: routed signals are exchanged at the end of each stretched "
               "sync step" in run.stderr and "set AdaptiveTimeStep = false in application 'A'" in run.stderr,
               f"member a's note on its stretched exchange: {run.stderr!r}")
    test.check("note: application 'b': AdaptiveTimeStep has no effect: component 'l' uses RungeKutta4" in run.stderr,
               f"member b's note that a fixed-step algorithm does not stretch: {run.stderr!r}")
terminating = os.path.join(directory, "terminating.cdpm")
with open(terminating, "w") as stream:
    stream.write(TERMINATING_MEMBER)
usage("a member whose `when` terminates", terminating,
      says=["application 'plant'", "component 'lag'", "terminates", "run the application on its own"])
usage("--split-results without -o", SAMPLE_HOLD, "--split-results", says=["--split-results needs -o FILE"])
usage("--threads 0", SAMPLE_HOLD, "--threads", "0", says=["--threads must be", "not 0"])
usage("--threads with an application", two, "--app", "Plant", "--threads", "2",
      says=["--threads applies to a system", "application 'Plant'"])
usage("--param without a member", SAMPLE_HOLD, "--param", "plnt.plant.a=2",
      says=["APPLICATION.COMPONENT.NAME", "'plant'", "did you mean 'plant'"])
usage("--param of an unknown name in a member", SAMPLE_HOLD, "--param", "plant.plant.b=2",
      says=["'plant.plant.b'"])
usage("--fs that does not divide the applications' cycles", SAMPLE_HOLD, "--fs", "300",
      says=["application 'plant'", "does not divide the system's period", "200"])

# --param MEMBER.COMPONENT.NAME reaches the member: k = 0 leaves x' = -x.
run = test.run("run", SAMPLE_HOLD, "--param", "ctrl.feedback.k=0", "--stop", "1")
if test.check_code(run, 0, "--param ctrl.feedback.k=0"):
    results = Results(run.stdout)
    test.check_close(results.column("plant.plant.x")[-1], 0.36787944117144233, 1e-10, "k = 0: x(1) = e^-1")
# --rtol reaches the applications whose algorithms take it (CvodeBDF), not RungeKutta4's.
STIFF = os.path.join(HERE, "..", "..", "examples", "systems", "stiff_plant_split.cdpm")
test.check_code(test.run("run", STIFF, "--stop", "0.05", "--rtol", "1e-9"), 0, "--rtol with CvodeBDF and RungeKutta4")
usage("--set of a property no application's algorithm takes", SAMPLE_HOLD, "--set", "MaxOrder=3", says=["MaxOrder"])
# --stop and --fs are the system's.
run = test.run("run", SAMPLE_HOLD, "--fs", "200", "--stop", "0.5")
if test.check_code(run, 0, "--fs 200 --stop 0.5"):
    test.check(len(Results(run.stdout).rows) == 101, "a row every 5 ms to 0.5 s")

# --stats: each application's statistics under its name and rank, then the system's.
run = test.run("run", SAMPLE_HOLD, "--stop", "0.1", "--stats")
if test.check_code(run, 0, "--stats"):
    test.check("application 'plant' (rank 0):" in run.stderr and "application 'ctrl' (rank 0):" in run.stderr,
               f"--stats per application: {run.stderr!r}")
    test.check("system: 10 periods, 12 exchanges" in run.stderr, f"--stats: the system's periods: {run.stderr!r}")

# A signal under threads keeps an application's rule: exit 128 + N, the rows so far kept and marked.
interrupted = os.path.join(directory, "interrupted.csv")
process = subprocess.Popen([test.binary, "run", SAMPLE_HOLD, "--realtime", "-o", interrupted],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
time.sleep(0.5)
process.send_signal(signal.SIGTERM)
_, stderr = process.communicate(timeout=60)
test.check(process.returncode == 128 + signal.SIGTERM, f"SIGTERM: exit {process.returncode}; {stderr!r}")
test.check("interrupted by SIGTERM" in stderr, f"SIGTERM: the message: {stderr!r}")
with open(interrupted) as stream:
    lines = stream.read().splitlines()
test.check(lines and lines[-1].startswith("# run interrupted at t = "), f"SIGTERM: the file is marked: {lines[-1:]}")
test.check(len(lines) > 3, f"SIGTERM: the rows up to the signal are kept ({len(lines)} lines)")

# --split-results names: the member before the extension, or at the end without one.
for output, expected in (("lab.csv", ["lab.ctrl.csv", "lab.plant.csv"]), ("lab", ["lab.ctrl", "lab.plant"])):
    folder = tempfile.mkdtemp(prefix="cdpm-e2e-split-")
    run = test.run("run", SAMPLE_HOLD, "--stop", "0.1", "--split-results", "-o", os.path.join(folder, output))
    if test.check_code(run, 0, f"--split-results -o {output}"):
        test.check(sorted(os.listdir(folder)) == expected, f"-o {output}: {sorted(os.listdir(folder))}")
test.finish()
