"""Generated code keeps no mutable global (docs/abi.md).

`cdpm emit --llvm` of the ODE form of a loop nonlinear in its members (Newton
start guesses outlive a call) and of a model whose buffers are too large for
the stack defines only constants: what outlives a call or does not fit on the
stack lives in the instance's work memory, whose size the module exports.
`emit` takes --solver-type as `run` does; without it the loop model is
emitted in residual form.
"""
import re

from e2e_support import Test, model

# A global variable's definition: `@name = [linkage and attributes] global|constant TYPE ...`.
DEFINITION = re.compile(r"^@([\w.$-]+) = (?:[\w()\"]+ )*?(global|constant) ", re.M)


def check_only_constants(test, ir, what):
    definitions = DEFINITION.findall(ir)
    test.check(definitions, f"{what}: the module defines its metadata as globals")
    mutable = [name for name, kind in definitions if kind != "constant"]
    test.check(not mutable, f"{what}: mutable globals {mutable}")


def exported_count(test, ir, name, what):
    match = re.search(rf"^@{name} = .*constant i64 (\d+)$", ir, re.M)
    if not test.check(match is not None, f"{what}: no {name} in the module"):
        return None
    return int(match.group(1))


test = Test()

ode = test.run("emit", model("friction_loop.cdpm"), "--solver-type", "ODE", "--llvm")
if test.check_code(ode, 0, "emit --solver-type ODE of the nonlinear loop"):
    check_only_constants(test, ode.stdout, "nonlinear loop, ODE form")
    test.check(exported_count(test, ode.stdout, "cdpm_FrictionLoop_is_dae", "ODE form") == 0,
               "--solver-type ODE emits the ODE form")
    # Newton keeps one start guess per loop member, x.ddt and force, then the
    # report of a failure: 3 header values and a value and residual per member.
    work = exported_count(test, ode.stdout, "cdpm_FrictionLoop_work_size", "ODE form")
    test.check(work == 2 + 3 + 2 * 2, f"the nonlinear loop's work memory holds its 2 guesses and its report, not {work}")

dae = test.run("emit", model("friction_loop.cdpm"), "--llvm")
if test.check_code(dae, 0, "emit of the nonlinear loop, SolverType Auto"):
    test.check(exported_count(test, dae.stdout, "cdpm_FrictionLoop_is_dae", "Auto") == 1,
               "without --solver-type a model with a loop is emitted in residual form")

large = test.run("emit", model("long_chain.cdpm"), "--llvm")
if test.check_code(large, 0, "emit of the 20,000-state chain"):
    check_only_constants(test, large.stdout, "20,000-state chain")
    # Past 16,384 doubles a buffer leaves the stack. The largest entry point is
    # the dense Jacobian: its 20,000 + 19,999 nonzeros (diagonal and the chain's
    # subdiagonal) and its 20,000 derivatives.
    work = exported_count(test, large.stdout, "cdpm_LongChain_work_size", "chain")
    test.check(work == 39999 + 20000, f"the chain's work memory holds the dense Jacobian's buffers, not {work}")

bad = test.run("emit", model("friction_loop.cdpm"), "--solver-type", "Explicit", "--llvm")
if test.check_code(bad, 2, "emit --solver-type Explicit"):
    test.check("--solver-type must be Auto, ODE or DAE, not 'Explicit'" in bad.stderr,
               f"the usage error names the choices: {bad.stderr!r}")
test.finish()
