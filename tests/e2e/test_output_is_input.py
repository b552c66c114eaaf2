"""-o that names the model file, one of its imports or the --plot file is
refused (exit 2) and nothing is overwritten, however the path is spelt: the
files are compared, not the names."""
import os
import shutil
import tempfile

from e2e_support import Test

test = Test()
scratch = tempfile.mkdtemp(prefix="cdpm-output-is-input-")
MAIN = 'import "lib.cdpm";\nmodel Main { state x(start = 1); equations { x.ddt = -x; } }\n'
LIB = "model Lib { state y; equations { y.ddt = 1; } }\n"
with open(os.path.join(scratch, "m.cdpm"), "w") as handle:
    handle.write(MAIN)
with open(os.path.join(scratch, "lib.cdpm"), "w") as handle:
    handle.write(LIB)
os.symlink("m.cdpm", os.path.join(scratch, "link.cdpm"))
os.link(os.path.join(scratch, "lib.cdpm"), os.path.join(scratch, "hard.cdpm"))
os.mkdir(os.path.join(scratch, "sub"))


def expect_refused(arguments, words, what):
    run = test.run("run", "m.cdpm", "--stop", "0.1", "--model", "Main", *arguments, cwd=scratch)
    test.check_code(run, 2, what)
    test.check(words in run.stderr, f"{what}: {words!r} in {run.stderr!r}")
    with open(os.path.join(scratch, "m.cdpm")) as handle:
        test.check(handle.read() == MAIN, f"{what}: the model file is unchanged")
    with open(os.path.join(scratch, "lib.cdpm")) as handle:
        test.check(handle.read() == LIB, f"{what}: the imported file is unchanged")


expect_refused(["-o", "m.cdpm"], "the model file", "-o the model file")
expect_refused(["-o", "./m.cdpm"], "the model file", "-o ./m.cdpm")
expect_refused(["-o", "sub/../m.cdpm"], "the model file", "-o sub/../m.cdpm")
expect_refused(["-o", os.path.join(scratch, "m.cdpm")], "the model file", "-o the model file's absolute path")
expect_refused(["-o", "link.cdpm"], "the model file", "-o a symbolic link to the model file")
expect_refused(["-o", "lib.cdpm"], "the imported file", "-o an imported file")
expect_refused(["-o", "hard.cdpm"], "the imported file", "-o a hard link to an imported file")
expect_refused(["-o", "p.svg", "--plot", "./p.svg"], "name the same file", "-o the --plot file, not yet there")
with open(os.path.join(scratch, "old.svg"), "w") as handle:
    handle.write("<svg/>")
expect_refused(["-o", "old.svg", "--plot", os.path.join(scratch, "old.svg")], "name the same file", "-o the existing --plot file")

# A different file is fine.
run = test.run("run", "m.cdpm", "--stop", "0.1", "--model", "Main", "-o", "out.csv", cwd=scratch)
test.check_code(run, 0, "-o another file")

shutil.rmtree(scratch)
test.finish()
