"""The command line's own mistakes get messages that say what to write:
a mistyped command or option gets the nearest one, a value that is not a
number or not a truth value says which, and --param reads numbers and
whole arrays as a component's override in the file does."""
import math

from e2e_support import Test, model

test = Test()


def expect(arguments, code, words, what):
    run = test.run(*arguments)
    test.check_code(run, code, what)
    for word in words:
        test.check(word in run.stderr, f"{what}: {word!r} in {run.stderr!r}")
    return run


decay = model("decay.cdpm")
expect(["chek", decay], 2, ["cdpm: error: unknown command 'chek'; did you mean 'check'?"], "a mistyped command")
expect(["run", decay, "--stpo", "1"], 2, ["cdpm: error: unknown option '--stpo' of 'cdpm run'; did you mean '--stop'?"],
       "a mistyped option")
expect(["check", decay, "--jsn"], 2, ["unknown option '--jsn' of 'cdpm check'; did you mean '--json'?"], "a mistyped check option")
expect(["run", decay, "--set", "StabilityLimitDetection=maybe"], 2,
       ["StabilityLimitDetection must be true or false, not 'maybe'"], "a truth value that is neither")
expect(["run", decay, "--set", "RelativeTolerance=tight"], 2, ["'tight' is not a number"], "a tolerance that is a word")
expect(["run", decay, "--param", "k=1e999"], 2, ["'1e999' is too large for a double"], "a parameter beyond a double")
expect(["run", decay, "--output-step", "0"], 2, ["--output-step must be a positive number of seconds, not 0"],
       "a zero output step")


# x = x0 e^(-k t): the value at t = 1 tells which k and x0 the run used.
def final_x(*options):
    run = test.run("run", decay, "--stop", "1", "--solver", "DormandPrince", "--rtol", "1e-10", "--atol", "1e-12", *options)
    if not test.check_code(run, 0, f"run {options}"):
        return float("nan")
    return run.results().column("x")[-1]


test.check_close(final_x("--param", "k=+1", "--param", "x0=+3"), 3 * math.exp(-1), 1e-8, "--param with a leading +")
# 1e-400 is below the smallest double: it reads as 0, as the literal 1e-400 does in a model.
test.check_close(final_x("--param", "k=1e-400"), 2.0, 1e-12, "--param k=1e-400 is k = 0")

# A whole array from the command line, as `gains = 2;` in a component.
array_model = test.temporary_path(".cdpm")
with open(array_model, "w") as handle:
    handle.write("model Gains {\n  parameter gain[3] = 1;\n  state x[3] = 1;\n"
                 "  equations { for i in 0..3 { x[i].ddt = -gain[i]*x[i]; } }\n}\n"
                 "application Pair {\n  component a : Gains { }\n  component b : Gains { gain = 2; }\n}\n")
run = test.run("run", array_model, "--stop", "1", "--solver", "DormandPrince", "--rtol", "1e-10", "--atol", "1e-12",
               "--param", "a.gain=3", "--param", "a.x=5")
if test.check_code(run, 0, "--param a.gain=3 on an array parameter"):
    results = run.results()
    for i in range(3):
        test.check_close(results.column(f"a.x[{i}]")[-1], 5 * math.exp(-3), 1e-8, f"a.x[{i}] with every a.gain = 3, a.x = 5")
        test.check_close(results.column(f"b.x[{i}]")[-1], math.exp(-2), 1e-8, f"b.x[{i}] with the file's b.gain = 2")
test.finish()
