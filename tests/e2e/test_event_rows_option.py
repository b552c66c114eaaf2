"""--event-rows: a model without events keeps the rows of the output grid, byte for byte."""
from e2e_support import Test, model

test = Test()

plain = test.run("run", model("decay.cdpm"), "--stop", "0.5")
with_rows = test.run("run", model("decay.cdpm"), "--stop", "0.5", "--event-rows", "--stats")
if test.check_code(plain, 0, "without --event-rows") and test.check_code(with_rows, 0, "--event-rows"):
    test.check(with_rows.stdout == plain.stdout, "a model without events has no event rows")
    test.check("state events" not in with_rows.stderr, f"no event statistics without events: {with_rows.stderr!r}")

usage = test.run("run", "--help")
if test.check_code(usage, 0, "run --help"):
    test.check("--event-rows" in usage.stdout, f"--help lists --event-rows: {usage.stdout!r}")
test.finish()
