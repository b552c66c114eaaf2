"""`check --json` describes each system of the file: fs, StopTime, members with
their application and rank (null when not given) and the connections between
members as "member.component.variable"."""
import json

from e2e_support import Test

test = Test()

TEXT = """model Motor {
  input voltage[3] = 0;
  output speed;
  state w = 0;
  equations { w.ddt = -w + voltage[2]; speed = w; }
}
model Pid {
  input measured = 0;
  output command;
  equations { command = 1 - measured; }
}
application Plant { TimeStep = 1e-4; fs = 1000; component motor : Motor { } }
application Control { fs = 100; component pid : Pid { } }
system Lab {
  fs = 50;
  StopTime = 5;
  application plant : Plant;
  application ctrl : Control { rank = 1; }
  connect plant.motor.speed -> ctrl.pid.measured;
  connect ctrl.pid.command -> plant.motor.voltage[2];
}
system Alone { application plant : Plant; }
"""
path = test.temporary_path(".cdpm")
with open(path, "w") as handle:
    handle.write(TEXT)

run = test.run("check", path, "--json")
test.check_code(run, 0, "check --json")
report = json.loads(run.stdout)
test.check(report["systems"] == [
    {"name": "Lab", "fs": 50, "stop_time": 5,
     "members": [{"name": "plant", "application": "Plant", "rank": None},
                 {"name": "ctrl", "application": "Control", "rank": 1}],
     "connections": [{"from": "plant.motor.speed", "to": "ctrl.pid.measured"},
                     {"from": "ctrl.pid.command", "to": "plant.motor.voltage[2]"}]},
    {"name": "Alone", "fs": 100, "stop_time": 10,
     "members": [{"name": "plant", "application": "Plant", "rank": None}], "connections": []},
], f"systems: {report['systems']}")
test.check([a["name"] for a in report["applications"]] == ["Plant", "Control"], f"applications: {report['applications']}")

# The text form: one line per system, after the models and applications.
run = test.run("check", path)
test.check_code(run, 0, "check")
lines = run.stdout.splitlines()
test.check(lines[-2:] == [
    "system Lab: fs 50 Hz, StopTime 5 s, 2 members (plant: Plant, ctrl: Control on rank 1), "
    "2 connections (plant.motor.speed -> ctrl.pid.measured, ctrl.pid.command -> plant.motor.voltage[2])",
    "system Alone: fs 100 Hz, StopTime 10 s, 1 member (plant: Plant), 0 connections",
], f"check text: {run.stdout!r}")

# A system whose fs does not fit its members: check exits 1 and names the fitting values.
with open(path, "w") as handle:
    handle.write(TEXT.replace("fs = 50;", "fs = 30;"))
run = test.run("check", path, "--json")
test.check_code(run, 1, "check --json with fs = 30")
messages = [d["message"] for d in json.loads(run.stdout)["diagnostics"]]
test.check(any("system fs values that fit every member: 100, 50, 25, 20 or 10 Hz" in m for m in messages),
           f"fitting values: {messages}")

test.finish()
