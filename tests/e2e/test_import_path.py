"""-I DIR / --import-path DIR: an import outside the main file's folder tree is
refused until its folder is added with -I; -I folders are searched in order
after the importing file's folder, for check, run and emit alike."""
import os
import tempfile

from e2e_support import Test

test = Test()
root = tempfile.mkdtemp(prefix="cdpm-e2e-import-path-")
project = os.path.join(root, "project")
first = os.path.join(root, "first")
second = os.path.join(root, "second")
for folder in (project, first, second):
    os.makedirs(folder)


def write(path, text):
    with open(path, "w") as handle:
        handle.write(text)


# decay(x) is -x in `first` and -2x in `second`: the run's value at t = 1 tells which was imported.
write(os.path.join(first, "rates.cdpm"), "function decay(x) = -x;\n")
write(os.path.join(second, "rates.cdpm"), "function decay(x) = -2*x;\n")
write(os.path.join(second, "only_here.cdpm"), "function unused(x) = x;\n")
by_name = os.path.join(project, "by_name.cdpm")
write(by_name, 'import "rates.cdpm";\nimport "only_here.cdpm";\n'
               "model M { state x = 1; equations { x.ddt = decay(x); } }\n")
by_path = os.path.join(project, "by_path.cdpm")
write(by_path, 'import "../first/rates.cdpm";\nmodel M { state x = 1; equations { x.ddt = decay(x); } }\n')

run = test.run("check", by_path)
test.check_code(run, 1, "outside the main file's folder, without -I")
test.check(f"add -I {first} to allow imports from there" in run.stderr, f"the refusal names the -I to add: {run.stderr!r}")
test.check("function decay" not in run.stderr, f"nothing of the refused file is quoted: {run.stderr!r}")

run = test.run("check", by_path, "-I", first)
test.check_code(run, 0, "allowed by -I")
run = test.run("check", "--import-path", first, by_path)
test.check_code(run, 0, "allowed by --import-path")
run = test.run("check", by_path, "-I", second)
test.check_code(run, 1, "another folder's -I does not allow it")

run = test.run("check", by_name)
test.check_code(run, 1, "not found without -I")
test.check("cannot find imported file 'rates.cdpm'" in run.stderr, f"not found: {run.stderr!r}")

# Searched in order: the first -I folder holding rates.cdpm wins; only_here.cdpm is found in the second.
run = test.run("run", by_name, "-I", first, "-I", second, "--stop", "1", "--step", "0.001", "--output-step", "1")
test.check_code(run, 0, "run with two -I folders")
if run.code == 0:
    x_at_1 = run.results().column("x")[-1]
    test.check_close(x_at_1, 0.36787944117144233, 1e-6, "decay from the first -I folder: x(1) = exp(-1)")
run = test.run("run", by_name, "-I", second, "-I", first, "--stop", "1", "--step", "0.001", "--output-step", "1")
test.check_code(run, 0, "run with the -I folders swapped")
if run.code == 0:
    x_at_1 = run.results().column("x")[-1]
    test.check_close(x_at_1, 0.1353352832366127, 1e-6, "decay from the second -I folder: x(1) = exp(-2)")

run = test.run("emit", by_path, "--llvm", "-I", first)
test.check_code(run, 0, "emit with -I")

run = test.run("check", by_path, "-I", os.path.join(root, "no_such_folder"))
test.check_code(run, 2, "an -I folder that does not exist is a usage error")

test.finish()
