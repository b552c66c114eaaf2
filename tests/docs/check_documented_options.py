#!/usr/bin/env python3
"""Checks that every command-line option the README and docs/ name exists.

usage: check_documented_options.py CDPM REPO_ROOT

The options are read from `cdpm COMMAND --help` for every command; the few
options of other programs that the docs show (CTest, CMake, the golden
tests' update script, mpirun) are listed here by program.
"""
import glob
import os
import re
import subprocess
import sys

OTHER_PROGRAMS = {
    "ctest": {"--test-dir", "--output-on-failure"},
    "cmake": {"--build"},
    "tests/golden/update.py": {"--update", "--cdpm"},
    "mpirun": {"--host", "--allow-run-as-root", "--oversubscribe"},
}
OPTION = re.compile(r"(?<![\w-])--[a-z][a-z-]*")

cdpm, root = sys.argv[1], sys.argv[2]
known = {"--help", "--version"}
for command in ("check", "run", "emit", "solvers"):
    help_text = subprocess.run([cdpm, command, "--help"], capture_output=True, text=True, timeout=30).stdout
    known |= set(OPTION.findall(help_text))
for options in OTHER_PROGRAMS.values():
    known |= options

failures = 0
for path in [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md"))):
    with open(path, encoding="utf-8") as handle:
        for number, line in enumerate(handle, 1):
            for option in OPTION.findall(line):
                if option not in known:
                    failures += 1
                    print(f"FAIL: {os.path.relpath(path, root)}:{number}: '{option}' is no option of cdpm: {line.strip()}")
if failures:
    sys.exit(1)
print("every documented option exists")
