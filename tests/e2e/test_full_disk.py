"""A disk that fills up during a run: the results file ends in whole rows and
the note saying why the run stopped, never in a partial row; `emit --obj`
leaves no truncated object. The full disk is a 64 KiB tmpfs the test mounts,
which needs root (CI runs as root); otherwise the test says so and passes."""
import math
import os
import subprocess
import sys
import tempfile

from e2e_support import Test, model

test = Test()
if os.geteuid() != 0:
    print("SKIPPED: mounting a small tmpfs needs root")
    sys.exit(0)

mount_point = tempfile.mkdtemp(prefix="cdpm-full-disk-")
mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", mount_point], capture_output=True, text=True)
if mounted.returncode != 0:
    print(f"SKIPPED: cannot mount a tmpfs here: {mounted.stderr.strip()}")
    os.rmdir(mount_point)
    sys.exit(0)


def check_whole_rows(text, what):
    """Every line is the header, a whole row of two numbers, or the final note."""
    lines = text.split("\n")
    test.check(lines[-1] == "", f"{what}: the file ends with a newline: {text[-80:]!r}")
    lines = lines[:-1]
    test.check(lines and lines[0] == "time,x", f"{what}: the header is kept")
    rows = [line for line in lines[1:] if not line.startswith("#")]
    test.check(all(not line.startswith("#") for line in lines[1:len(rows) + 1]), f"{what}: a note only at the end")
    worst = 0.0
    for line in rows:
        fields = line.split(",")
        if not test.check(len(fields) == 2, f"{what}: a whole row: {line!r}"):
            return
        t, x = float(fields[0]), float(fields[1])
        worst = max(worst, abs(x - 2 * math.exp(-t)))
    test.check(worst < 1e-9, f"{what}: every row is a computed row (off by {worst:.3g})")
    return lines, rows


try:
    path = os.path.join(mount_point, "r.csv")
    run = test.run("run", model("decay.cdpm"), "--stop", "100", "--output-step", "0.001", "-o", path)
    test.check_code(run, 2, "a full disk")
    test.check("No space left on device" in run.stderr, f"the reason is reported: {run.stderr!r}")
    with open(path) as handle:
        text = handle.read()
    checked = check_whole_rows(text, "full disk")
    if checked:
        lines, rows = checked
        test.check(len(rows) > 100, f"the rows that fitted are kept ({len(rows)})")
        test.check(lines[-1].startswith("# run stopped at t = ") and "No space left on device" in lines[-1],
                   f"the file is marked: {lines[-1]!r}")
    test.check(os.listdir(mount_point) == ["r.csv"], f"no temporary file left: {os.listdir(mount_point)}")

    # The disk is still full: an object file cannot be written, and none is left half written.
    obj = os.path.join(mount_point, "decay.o")
    run = test.run("emit", model("decay.cdpm"), "--obj", obj)
    test.check_code(run, 2, "emit --obj to a full disk")
    test.check("No space left on device" in run.stderr, f"emit --obj: the reason is reported: {run.stderr!r}")
    test.check(not os.path.exists(obj), "emit --obj: no truncated object is left")
    test.check(os.listdir(mount_point) == ["r.csv"], f"emit --obj: no temporary file left: {os.listdir(mount_point)}")

    # Room again: the object is written whole.
    os.unlink(path)
    run = test.run("emit", model("decay.cdpm"), "--obj", obj)
    test.check_code(run, 0, "emit --obj with room")
    test.check(os.path.getsize(obj) > 0 and os.listdir(mount_point) == ["decay.o"], "emit --obj: the object is in place")
finally:
    subprocess.run(["umount", mount_point])
    os.rmdir(mount_point)
test.finish()
