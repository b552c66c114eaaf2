"""SIGTERM, SIGHUP and SIGQUIT end a run as SIGINT does: the rows so far are
kept, the results end with '# run interrupted at t = ...', and cdpm exits
with 128 + the signal. A real-time run's pacing sleep wakes at once."""
import math
import os
import signal
import subprocess
import tempfile
import time

from e2e_support import Test, Results, model

test = Test()
scratch = tempfile.mkdtemp(prefix="cdpm-signals-")

for number in [signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT]:
    name = signal.Signals(number).name
    path = os.path.join(scratch, f"{name}.csv")
    process = subprocess.Popen([test.binary, "run", model("decay.cdpm"), "--stop", "1e6", "--output-step", "0.01", "-o", path],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    time.sleep(1.0)  # compiled and running: the results file is written as a temporary file meanwhile
    process.send_signal(number)
    _, stderr = process.communicate(timeout=30)
    test.check(process.returncode == 128 + number, f"{name}: exit code {process.returncode}, expected {128 + number}")
    if not test.check(os.path.exists(path), f"{name}: the results file is in place"):
        continue
    with open(path) as handle:
        text = handle.read()
    last = text.splitlines()[-1]
    test.check(last.startswith("# run interrupted at t = ") and name in last, f"{name}: the last line says so: {last!r}")
    results = Results(text)
    test.check(len(results.rows) > 10, f"{name}: rows kept ({len(results.rows)})")
    worst = max(abs(x - 2 * math.exp(-t)) for t, x in zip(results.times, results.column("x")))
    test.check(worst < 1e-9, f"{name}: every kept row is right (off by {worst:.3g})")
    test.check(name in stderr.decode(), f"{name}: standard error names the signal: {stderr!r}")
    test.check(sorted(os.listdir(scratch)) == sorted(n for n in os.listdir(scratch) if n.endswith(".csv")),
               f"{name}: no temporary file left: {os.listdir(scratch)}")

# --realtime at fs = 0.01 Hz: each cycle sleeps 100 s; Ctrl-C must not wait for it.
path = os.path.join(scratch, "realtime.csv")
process = subprocess.Popen([test.binary, "run", model("decay.cdpm"), "--realtime", "--fs", "0.01", "--stop", "1000", "-o", path],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
time.sleep(1.0)
process.send_signal(signal.SIGINT)
sent = time.monotonic()
try:
    process.communicate(timeout=5)
    test.check(process.returncode == 130, f"realtime SIGINT: exit code {process.returncode}, expected 130")
    test.check(time.monotonic() - sent < 5, "realtime SIGINT: the run ended within 5 s of the signal")
    with open(path) as handle:
        test.check(handle.read().splitlines()[-1].startswith("# run interrupted at t = "), "realtime SIGINT: marked")
except subprocess.TimeoutExpired:
    process.kill()
    process.communicate()
    test.check(False, "realtime SIGINT: still running 5 s after the signal")

for name in os.listdir(scratch):
    os.unlink(os.path.join(scratch, name))
os.rmdir(scratch)
test.finish()
