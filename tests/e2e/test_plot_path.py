"""--plot: the path never reaches gnuplot's script (a newline in it cannot run
a command), a control character in it is a usage error, a missing folder is
reported as the plot's, and the plot appears whole by a rename, leaving no
temporary file behind."""
import os
import shutil
import tempfile

from e2e_support import Test, model

test = Test()
scratch = tempfile.mkdtemp(prefix="cdpm-plot-path-")

# The command of issue 14, run in a scratch folder: it must not create ./pwned.
injected = 'q\nsystem "touch pwned"\nx.svg'
run = test.run("run", model("decay.cdpm"), "--stop", "0.1", "-o", "p.csv", "--plot", injected, cwd=scratch)
test.check_code(run, 2, "a plot path with a newline")
test.check(not os.path.exists(os.path.join(scratch, "pwned")), "the newline in the plot path ran no gnuplot command")
test.check("control character" in run.stderr, f"the refusal says why: {run.stderr!r}")
test.check(not os.path.exists(os.path.join(scratch, "p.csv")), "nothing was run")

for name in ["a\tb.svg", "a\x1bb.svg", "a\x7fb.png"]:
    run = test.run("run", model("decay.cdpm"), "--stop", "0.1", "--plot", name, cwd=scratch)
    test.check_code(run, 2, f"a plot path with control character {name!r}")

# A quote, a backquote and shell words in the path are just a file name.
if shutil.which("gnuplot"):
    odd = "it's `touch pwned2` $(touch pwned3).svg"
    run = test.run("run", model("decay.cdpm"), "--stop", "0.1", "-o", "p.csv", "--plot", odd, cwd=scratch)
    test.check_code(run, 0, "an odd but printable plot path")
    with open(os.path.join(scratch, odd)) as handle:
        test.check("<svg" in handle.read(), "the plot was drawn to the odd path")
    test.check(not any(n.startswith("pwned") for n in os.listdir(scratch)), f"nothing ran: {os.listdir(scratch)}")
    test.check(sorted(os.listdir(scratch)) == sorted(["p.csv", odd]),
               f"no temporary file is left beside the plot: {os.listdir(scratch)}")

# A missing folder: the message speaks of the plot and names the folder.
run = test.run("run", model("decay.cdpm"), "--stop", "0.1", "--plot", "/nonexistent/p.svg")
test.check_code(run, 2, "a plot in a missing folder")
test.check("cannot write the plot to '/nonexistent/p.svg'" in run.stderr and "'/nonexistent' does not exist" in run.stderr,
           f"the message names the plot and the missing folder: {run.stderr!r}")
test.check("results" not in run.stderr, f"the message does not speak of results: {run.stderr!r}")

shutil.rmtree(scratch)
test.finish()
