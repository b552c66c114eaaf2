"""With standard error (or input, or output) closed, the results file does not
take its descriptor: statistics and error lines never land in the CSV."""
import os
import subprocess

from e2e_support import Test, Results, model

test = Test()
path = test.temporary_path(".csv")


def closing(*descriptors):
    def close():
        for fd in descriptors:
            os.close(fd)
    return close


for closed in [(2,), (0, 2), (0, 1, 2)]:
    what = f"fds {closed} closed"
    completed = subprocess.run([test.binary, "run", model("decay.cdpm"), "--stop", "0.1", "--stats", "-o", path],
                               preexec_fn=closing(*closed), timeout=120,
                               stdout=None if 1 in closed else subprocess.DEVNULL,
                               stderr=None if 2 in closed else subprocess.DEVNULL)
    test.check(completed.returncode == 0, f"{what}: exit code {completed.returncode}")
    with open(path) as handle:
        text = handle.read()
    lines = text.splitlines()
    test.check(lines[0] == "time,x" and len(lines) == 12, f"{what}: only the header and 11 rows: {text[:300]!r}")
    try:
        test.check(len(Results(text).rows) == 11, f"{what}: the rows are numbers")
    except ValueError as error:
        test.check(False, f"{what}: a line that is not a row of numbers: {error}")

# A usage error with stderr closed: the message goes nowhere, the exit code still says it.
completed = subprocess.run([test.binary, "run", model("decay.cdpm"), "--step", "-1", "-o", path],
                           preexec_fn=closing(2), timeout=120, stdout=subprocess.DEVNULL)
test.check(completed.returncode == 2, f"usage error, stderr closed: exit code {completed.returncode}")
os.unlink(path)
test.finish()
