#!/usr/bin/env python3
"""Checks that scripts/quickstart.sh builds only the `cdpm` program, then runs the flagship.

usage: check_quickstart.py REPO_ROOT BUILD_DIR

The quick start runs against this (already configured and built) build
directory with a `cmake` first on PATH that records its arguments: a
configure call is recorded and skipped, a `--build` call is recorded and
passed to the real cmake, so the build itself is a no-op here. A quick
start that built every test and benchmark (10 minutes on a fresh two-core
machine) would ask for the build without naming a target.
"""
import os
import shutil
import stat
import subprocess
import sys
import tempfile

repo_root, build_dir = sys.argv[1], sys.argv[2]
real_cmake = shutil.which("cmake")
if real_cmake is None:
    sys.exit("FAIL: no cmake on PATH")

with tempfile.TemporaryDirectory() as scratch:
    log = os.path.join(scratch, "cmake-calls")
    shim = os.path.join(scratch, "cmake")
    with open(shim, "w") as handle:
        handle.write(f"""#!/usr/bin/env bash
printf '%s\\n' "$*" >> {log!r}
if [ "$1" = --build ]; then exec {real_cmake!r} "$@"; fi
""")
    os.chmod(shim, os.stat(shim).st_mode | stat.S_IXUSR)
    environment = dict(os.environ, PATH=scratch + os.pathsep + os.environ["PATH"], CDPM_BUILD_DIR=build_dir,
                       CDPM_STDLIB=os.path.join(repo_root, "stdlib"))
    run = subprocess.run(["bash", os.path.join(repo_root, "scripts", "quickstart.sh")], capture_output=True,
                         text=True, env=environment, timeout=280)
    with open(log) as handle:
        calls = handle.read().splitlines()

failures = []
if run.returncode != 0:
    failures.append(f"quickstart.sh exited {run.returncode}: {run.stderr[-1000:]}")
builds = [call.split() for call in calls if call.startswith("--build")]
if len(builds) != 1:
    failures.append(f"expected one build call, got {builds}")
else:
    build = builds[0]
    targets = [build[i + 1] for i, word in enumerate(build[:-1]) if word == "--target"]
    if targets != ["cdpm"]:
        failures.append(f"the quick start builds {targets or 'every target'}, not just cdpm: cmake {' '.join(build)}")
if "model RotaryPendulum: " not in run.stdout:
    failures.append(f"the flagship's check line is missing: {run.stdout[:500]!r}")
for failure in failures:
    print("FAIL:", failure)
sys.exit(1 if failures else 0)
