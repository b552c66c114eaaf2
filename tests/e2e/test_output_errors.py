"""Write failures are reported with a non-zero exit: a full disk, a closed
pipe; an interrupted run keeps its rows and says it was interrupted."""
import os
import signal
import subprocess
import time

from e2e_support import Test, Results, model

test = Test()

run = test.run("run", model("decay.cdpm"), "-o", "/dev/full")
test.check(run.code == 2, f"/dev/full: exit code {run.code}, expected 2")
test.check("No space left on device" in run.stderr, f"/dev/full: the reason is reported: {run.stderr!r}")

# A reader that goes away after the first line: EPIPE, reported, no crash by SIGPIPE.
process = subprocess.Popen([test.binary, "run", model("decay.cdpm"), "--stop", "100000", "--output-step", "0.001"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
process.stdout.readline()
process.stdout.close()
_, stderr = process.communicate(timeout=60)
test.check(process.returncode == 2, f"closed pipe: exit code {process.returncode}, expected 2")
test.check(b"Broken pipe" in stderr, f"closed pipe: reported: {stderr!r}")

# SIGINT: the rows so far are kept and the file says the run was interrupted.
path = test.temporary_path(".csv")
process = subprocess.Popen([test.binary, "run", model("decay.cdpm"), "--stop", "1e6", "--output-step", "0.01", "-o", path],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
time.sleep(1.0)  # the results are written to a temporary file beside `path` until the run ends
process.send_signal(signal.SIGINT)
_, stderr = process.communicate(timeout=30)
test.check(process.returncode == 130, f"SIGINT: exit code {process.returncode}, expected 130")
with open(path) as handle:
    text = handle.read()
lines = text.splitlines()
test.check(lines[-1].startswith("# run interrupted at t = "), f"SIGINT: the last line says so: {lines[-1]!r}")
results = Results(text)
test.check(len(results.rows) > 10, f"SIGINT: rows kept ({len(results.rows)})")
import math
worst = max(abs(x - 2 * math.exp(-t)) for t, x in zip(results.times, results.column("x")))
test.check(worst < 1e-9, f"SIGINT: every kept row is right (off by {worst:.3g})")
test.finish()
