"""A note at the start of the run says when AdaptiveTimeStep exchanges routed
signals less often than every TimeStep, and when it has no effect; the
normal run prints no note (issue 14, item 17)."""
from e2e_support import Test, model

test = Test()
out = test.temporary_path(".csv")
app = model("routed_pair.cdpm")

run = test.run("run", app, "--solver", "DormandPrince", "--adaptive", "--stop", "0.1", "-o", out)
test.check_code(run, 0, "adaptive routed run")
test.check("note: AdaptiveTimeStep: routed signals are exchanged at the end of each stretched sync step" in run.stderr,
           f"the note on routed signals: {run.stderr!r}")
test.check("every TimeStep = 0.001 s" in run.stderr and "leave out --adaptive to exchange them every TimeStep" in run.stderr,
           f"the note says how to keep TimeStep exchange: {run.stderr!r}")

run = test.run("run", app, "--adaptive", "--stop", "0.1", "-o", out)
test.check_code(run, 0, "adaptive run on the default RungeKutta4")
test.check("note: AdaptiveTimeStep has no effect: component 'src' uses RungeKutta4, a fixed-step algorithm" in run.stderr,
           f"the note on a fixed-step algorithm: {run.stderr!r}")

for arguments in (["--solver", "DormandPrince"], []):
    run = test.run("run", app, *arguments, "--stop", "0.1", "-o", out)
    test.check_code(run, 0, f"normal run {arguments}")
    test.check("note:" not in run.stderr, f"no note without --adaptive {arguments}: {run.stderr!r}")
test.finish()
