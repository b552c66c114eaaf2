"""-o is written to a temporary file beside it and renamed into place when the
run ends: two runs on one -o leave one run's whole output, and no run, not
even an interrupted one, leaves a temporary file behind."""
import math
import os
import signal
import subprocess
import tempfile
import time

from e2e_support import Test, Results, model

test = Test()
scratch = tempfile.mkdtemp(prefix="cdpm-replaced-")
path = os.path.join(scratch, "out.csv")

# Two runs with different results and lengths, started together on one -o.
commands = [
    [test.binary, "run", model("decay.cdpm"), "--stop", "40", "--output-step", "0.001", "-o", path],
    [test.binary, "run", model("decay.cdpm"), "--stop", "20", "--output-step", "0.001", "--param", "x0=3", "-o", path],
]
processes = [subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE) for command in commands]
for process in processes:
    _, stderr = process.communicate(timeout=120)
    test.check(process.returncode == 0, f"concurrent run: exit code {process.returncode}: {stderr!r}")
with open(path) as handle:
    text = handle.read()
test.check(text.count("time") == 1, f"one header ({text.count('time')})")
results = Results(text)
x0 = {round(x * math.exp(t), 6) for t, x in zip(results.times, results.column("x"))}
test.check(len(x0) == 1, f"every row comes from one run (x0 in {sorted(x0)[:5]})")
expected_rows = 40001 if x0 == {2.0} else 20001
test.check(len(results.rows) == expected_rows and not results.comments,
           f"that run's whole output: {len(results.rows)} rows, expected {expected_rows}")
test.check(os.listdir(scratch) == ["out.csv"], f"no temporary file left: {os.listdir(scratch)}")

# An existing file keeps its permissions when replaced.
os.chmod(path, 0o640)
run = test.run("run", model("decay.cdpm"), "--stop", "0.1", "-o", path)
test.check_code(run, 0, "a run over an existing file")
test.check(os.stat(path).st_mode & 0o777 == 0o640, f"its mode is kept: {oct(os.stat(path).st_mode & 0o777)}")
test.check(len(Results(open(path).read()).rows) == 11, "it holds the new run")

# Interrupted while running: the partial file is renamed into place, marked; no temporary file is left.
os.unlink(path)
process = subprocess.Popen([test.binary, "run", model("decay.cdpm"), "--stop", "1e6", "-o", path],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
time.sleep(1.0)
test.check(not os.path.exists(path), "while the run goes on, the destination is not there yet")
process.send_signal(signal.SIGTERM)
process.communicate(timeout=30)
test.check(process.returncode == 128 + signal.SIGTERM, f"SIGTERM: exit code {process.returncode}")
test.check(os.listdir(scratch) == ["out.csv"], f"SIGTERM: the file is in place, nothing else: {os.listdir(scratch)}")
with open(path) as handle:
    test.check(handle.read().splitlines()[-1].startswith("# run interrupted"), "SIGTERM: the file is marked")

# A symbolic link is followed: the file it names is replaced, the link stays.
target = os.path.join(scratch, "target.csv")
link = os.path.join(scratch, "link.csv")
os.replace(path, target)
os.symlink("target.csv", link)
run = test.run("run", model("decay.cdpm"), "--stop", "0.05", "-o", link)
test.check_code(run, 0, "-o through a symbolic link")
test.check(os.path.islink(link), "the link is still a link")
test.check(len(Results(open(target).read()).rows) == 6, "the file it names holds the run")

for name in os.listdir(scratch):
    os.unlink(os.path.join(scratch, name))
os.rmdir(scratch)
test.finish()
