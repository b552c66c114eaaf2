"""Every line the driver prints on its own (not about a place in a file) has
one prefix, `cdpm: error:`, `cdpm: warning:` or `cdpm: note:`, as Clang's
driver does; a diagnostic in a file keeps `file:line:col: error:`."""
import os
import re

from e2e_support import Test, model

test = Test()
LINE = re.compile(r"^(cdpm: (error|warning|note): |\S+:\d+:\d+: (error|warning|note): |\s+\d* \| |\s+\| )")

cases = [
    ["run", model("no_such_file.cdpm")],
    ["run", model("decay.cdpm"), "--stop", "-1"],
    ["run", model("decay.cdpm"), "--plot", "out.pdf"],
    ["run", model("decay.cdpm"), "--bogus"],
    ["run", model("blow_up.cdpm"), "--stop", "10"],
    ["emit", model("decay.cdpm")],
    ["emit", model("decay.cdpm"), "--model", "Nope", "--llvm"],
    ["check", model("no_such_file.cdpm")],
    ["chek"],
    [],
]
for arguments in cases:
    run = test.run(*arguments)
    what = "cdpm " + " ".join(os.path.basename(a) for a in arguments)
    test.check(run.code != 0, f"{what}: fails")
    lines = [line for line in run.stderr.splitlines() if line.strip()]
    test.check(lines, f"{what}: says something")
    stray = [line for line in lines if not LINE.match(line)]
    test.check(not stray, f"{what}: every line has the prefix: {stray}")
    test.check(any(line.startswith("cdpm: error: ") or re.match(r"\S+:\d+:\d+: error: ", line) for line in lines),
               f"{what}: an error line: {lines}")
test.finish()
