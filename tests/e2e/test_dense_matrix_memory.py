"""Rosenbrock4 keeps dense n x n matrices (three: the model's Jacobian, the
iteration matrix and uBLAS's temporary, docs/solvers.md). A model whose
matrices cannot fit is refused before it is compiled, with a usage error
naming the bytes, never by a signal; the suggested CvodeBDF then runs it
(issue 14, item 4)."""
import os
import sys
import re
import tempfile
import resource

from e2e_support import Test

# AddressSanitizer reserves terabytes of address space for its shadow, so an
# address-space limit cannot be tested in the sanitized build.
SANITIZED = os.environ.get("CDPM_TEST_SANITIZED", "0") != "0"

test = Test()
folder = tempfile.mkdtemp(prefix="cdpm-e2e-")


def array_model(n):
    path = os.path.join(folder, f"cdpm-e2e-states-{n}.cdpm")
    with open(path, "w") as handle:
        handle.write(f"model Big {{\n  state x[{n}] = 1;\n  equations {{\n"
                     f"    for i in 0..{n} {{ x[i].ddt = -x[i]; }}\n  }}\n}}\n")
    return path


def limit_address_space(limit_bytes):
    return lambda: resource.setrlimit(resource.RLIMIT_AS, (limit_bytes, resource.RLIM_INFINITY))


def check_refused(what, run, n):
    test.check(run.code >= 0 and run.code < 128, f"{what}: no signal (exit {run.code})")
    test.check_code(run, 2, what)
    expected_bytes = 3 * n * n * 8
    test.check(f"{n} unknowns" in run.stderr and f"{expected_bytes} bytes" in run.stderr,
               f"{what}: the message names {n} unknowns and {expected_bytes} bytes: {run.stderr[-600:]!r}")
    test.check("--solver CvodeBDF" in run.stderr, f"{what}: suggests CvodeBDF")


out = test.temporary_path(".csv")

# 200,000 states: 9.6e11 bytes, more than any machine this runs on has.
big = array_model(200000)
check_refused("200,000 states", test.run("run", big, "--solver", "Rosenbrock4", "--stop", "0.01", "-o", out,
                                         timeout=300), 200000)

# A model that fits is not refused: 100 states on Rosenbrock4.
test.check_code(test.run("run", array_model(100), "--solver", "Rosenbrock4", "--stop", "0.01", "-o", out), 0,
                "100 states on Rosenbrock4")

if SANITIZED:
    print("skipped under the sanitizers: the RLIMIT_AS cases")
    test.finish()
    sys.exit(0)

# 20,000 states under a 3 GB address-space limit: 9.6e9 bytes do not fit.
limit = 3_000_000_000
medium = array_model(20000)
arguments = ["run", medium, "--solver", "Rosenbrock4", "--stop", "0.01", "-o", out]
check_refused("20,000 states under RLIMIT_AS", test.run(*arguments, preexec_fn=limit_address_space(limit)), 20000)
test.check(f"the {limit} bytes of memory available" in test.run(*arguments, preexec_fn=limit_address_space(limit)).stderr,
           "the limit is the memory available")

# The remedy works: CvodeBDF's sparse solver runs the same model under the same limit.
fixed = test.run("run", medium, "--solver", "CvodeBDF", "--stop", "0.01", "-o", out,
                 preexec_fn=limit_address_space(limit))
test.check_code(fixed, 0, "CvodeBDF on 20,000 states under RLIMIT_AS")
with open(out) as handle:
    last = handle.read().splitlines()[-1].split(",")
test.check(abs(float(last[0]) - 0.01) < 1e-12, f"ran to 0.01: {last[0]}")
test.check(all(abs(float(x) - 0.990049834) < 1e-6 for x in last[1:]), "x = exp(-0.01) in every column")

test.finish()
