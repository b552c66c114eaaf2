"""`check` reports on applications what `run` would refuse, with the place at
fault, and describes every application, component and model it checks."""
import json
import os

from e2e_support import Test, model

test = Test()
path = model("check_applications.cdpm")

# Applications that `run` refuses: `check` and `run` both exit 1 with the
# error at the line and column written here by hand.
LAG = """model Lag {
  parameter T = 0.1;
  state y = 0;
  equations { y.ddt = -y/T; }
}
"""
STIFF = """model Stiff {
  state x = 1;
  algebraic z = 0;
  equations { x.ddt = -z; z.residual = z - x^3; }
}
"""
refused = [
    (LAG + "application Forever {\n  StopTime = 1e300;\n  component l : Lag { }\n}\n",
     ["7:3: error: StopTime = 1e+300 s is 1e+303 TimeSteps of 0.001 s, more than the 9007199254740992 a run can count"]),
    (LAG + "application NotANumber {\n  component l : Lag { T = 0/0; }\n}\n",
     ["7:27: error: the override of 'T' must be a finite number, but it is NaN"]),
]
for text, places in refused:
    case = test.temporary_path(".cdpm")
    with open(case, "w") as handle:
        handle.write(text)
    for command in ("check", "run"):
        run = test.run(command, case)
        test.check_code(run, 1, f"{command} {text.splitlines()[-3]}")
        for place in places:
            test.check(f"{case}:{place}" in run.stderr, f"{command}: says {place!r}: {run.stderr[-800:]!r}")
    os.unlink(case)

# A DAE component with SolverType ODE: `check` and `run` both accept it; the
# run solves z = x^3 inside each evaluation, so x.ddt = -x^3, x = 1/sqrt(1 + 2t).
case = test.temporary_path(".cdpm")
with open(case, "w") as handle:
    handle.write(STIFF + "application DaeAsOde {\n  StopTime = 0.5;\n  component s : Stiff { SolverType = ODE; }\n}\n")
run = test.run("check", case)
test.check_code(run, 0, "check DaeAsOde")
test.check("s: Stiff by RungeKutta4" in run.stdout, f"check DaeAsOde: the ODE algorithm: {run.stdout!r}")
run = test.run("run", case, "--output-step", "0.5")
if test.check_code(run, 0, "run DaeAsOde"):
    test.check_close(run.results().column("s.x")[-1], 2 ** -0.5, 1e-9, "DaeAsOde: x(0.5)")
    test.check_close(run.results().column("s.z")[-1], 2 ** -1.5, 1e-9, "DaeAsOde: z(0.5)")
    test.check("DAE model 'Stiff' is solved as an ODE" in run.stderr, f"DaeAsOde: the note: {run.stderr!r}")
os.unlink(case)

# The whole file: every model and application.
run = test.run("check", path, "--json")
test.check_code(run, 0, "check --json of the whole file")
report = json.loads(run.stdout)
test.check([m["name"] for m in report["models"]] == ["Lag", "Stiff"], f"models: {[m['name'] for m in report['models']]}")
test.check([a["name"] for a in report["applications"]] == ["Chain"], f"applications: {report['applications']}")

# A good application, alone: its summary line, its JSON, its models.
run = test.run("check", path, "--app", "Chain")
test.check_code(run, 0, "check --app Chain")
test.check(run.stdout.splitlines() == [
    "model Lag: ODE, 1 state, 0 algebraics, 0 loops",
    "application Chain: 2 components (first: Lag by DormandPrince, second: Lag by DormandPrince), 1 connection, "
    "TimeStep 0.002 s, fs 50 Hz, StopTime 1 s",
], f"check --app Chain prints the application and its model: {run.stdout!r}")

run = test.run("check", path, "--app", "Chain", "--json")
test.check_code(run, 0, "check --app Chain --json")
report = json.loads(run.stdout)
lag = report["models"][0]
test.check(lag["parameters"] == ["T", "gains[0]", "gains[1]"], f"parameters: {lag['parameters']}")
test.check(lag["inputs"] == ["u"] and lag["states"] == ["y"] and lag["outputs"] == ["out"] and lag["algebraics"] == [],
           f"inputs, states, outputs: {lag}")
chain = report["applications"][0]
test.check((chain["time_step"], chain["fs"], chain["stop_time"], chain["adaptive_time_step"]) == (0.002, 50, 1, False),
           f"timing: {chain}")
test.check(chain["integrators"]["ODE"] == {"algorithm": "DormandPrince", "properties": {"RelativeTolerance": 1e-7}},
           f"ODE integrator: {chain['integrators']}")
test.check(chain["integrators"]["DAE"] == {"algorithm": "IDA", "properties": {}}, f"DAE integrator: {chain['integrators']}")
first, second = chain["components"]
test.check(first == {"name": "first", "model": "Lag", "solver_type": "Auto", "solved_as": "ODE", "algorithm": "DormandPrince",
                     "overrides": {"u": 1, "gains[0]": 2, "gains[1]": 2}}, f"first component: {first}")
test.check(second["overrides"] == {"T": 0.2}, f"second component: {second}")
test.check(chain["connections"] == [{"from": "first.out", "to": "second.u"}], f"connections: {chain['connections']}")

# --model reports on that model alone; a name that is not there is a usage error with a suggestion.
run = test.run("check", path, "--model", "Stiff")
test.check(run.stdout == "model Stiff: DAE, 1 state, 1 algebraic, 0 loops\n", f"check --model Stiff: {run.stdout!r}")
run = test.run("check", path, "--model", "Stif")
test.check_code(run, 2, "check --model Stif")
test.check("no model 'Stif'" in run.stderr and "did you mean 'Stiff'?" in run.stderr, f"check --model Stif: {run.stderr!r}")
run = test.run("check", path, "--app", "Chian")
test.check_code(run, 2, "check --app Chian")
test.check("did you mean 'Chain'?" in run.stderr, f"check --app Chian: {run.stderr!r}")

# A file with nothing in it says so instead of printing nothing.
empty = test.temporary_path(".cdpm")
run = test.run("check", empty)
test.check_code(run, 0, "check of an empty file")
test.check("declares no model or application; nothing to check" in run.stderr, f"empty file: {run.stderr!r}")
os.unlink(empty)
test.finish()
