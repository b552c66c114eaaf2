"""Half-wave rectifier with a Shockley diode in an algebraic loop (examples/circuits).

Checks: the loop (vd, i) is found; the run under IDA (SolverType Auto, the
loop in residual form) and under SolverType ODE with CvodeBDF and
RungeKutta4 (the loop solved by damped Newton in every evaluation) against
reference/diode_rc.py (scipy Radau at rtol 1e-10, the current by brentq on
the scalar diode equation in every evaluation); the same run without the
`start` guess, which the damped Newton solves from vd = 0; with the source
at 20 V, IDA's initialisation fails without the guess and names vd and the
start to give, and succeeds with it, the loop's two equations holding at
every row.
"""
import math
import os
import tempfile

from cdpm_harness import Fatal, main

R, IS, VT = 100.0, 1e-12, 0.02585
# t: (vc, vd, i), reference/diode_rc.py
REFERENCE = {
    0.001: (0.4057180441815399, 0.6291806706873642, 0.037203838666068634),
    0.005: (0.9749428886289976, -0.9749428885289972, -1e-12),
    0.01: (0.9273943628125144, -5.927394362712515, -1e-12),
    0.02: (1.6312241287785105, 0.6213439786184813, 0.02747431892603008),
    0.03: (1.9612862269973657, -6.961286226897366, -1e-12),
    0.04: (2.2788819204409574, 0.6144789228440399, 0.021066391567150025),
    0.05: (2.39670735311292, -7.3967073530129195, -1e-12),
    0.06: (2.5651849390235317, 0.6107557613293666, 0.018240592996471017),
}
EXAMPLE = "examples/circuits/diode_rc.cdpm"


def expect_reference(test, table, label, rtol):
    for t, (vc, vd, i) in REFERENCE.items():
        test.expect_close(f"{label}: vc({t})", table.at("vc", t), vc, rtol=rtol)
        test.expect_close(f"{label}: vd({t})", table.at("vd", t), vd, rtol=rtol)
        # Conducting: the current to the same relative accuracy; blocking: -Is.
        test.expect_close(f"{label}: i({t})", table.at("i", t), i, rtol=rtol * 10, atol=1e-15)


def expect_loop_holds(test, table, label):
    rows = list(zip(table.column("V"), table.column("vc"), table.column("vd"), table.column("i")))
    test.expect_all(f"{label}: vd = V - vc - R i at every row", rows,
                    lambda r: abs(r[2] - (r[0] - r[1] - R * r[3])) <= 1e-9 * max(1.0, abs(r[0])),
                    "break the loop's linear equation")
    test.expect_all(f"{label}: i = Is (exp(vd/Vt) - 1) at every row", rows,
                    lambda r: abs(r[3] - IS * (math.exp(r[2] / VT) - 1)) <= 1e-6 * abs(r[3]) + 1e-15,
                    "break the diode equation")


def body(test):
    models, _ = test.check(EXAMPLE)
    test.expect_model(models, "DiodeRC", "ODE with algebraic loop", states=["vc"])

    tight = ("--stop", "0.06", "--output-step", "0.001", "--rtol", "1e-8", "--atol", "1e-10")
    expect_reference(test, test.run(EXAMPLE, *tight), "IDA", rtol=1e-6)
    expect_reference(test, test.run(EXAMPLE, *tight, "--solver-type", "ODE", "--solver", "CvodeBDF"),
                     "CvodeBDF", rtol=1e-5)
    expect_reference(test, test.run(EXAMPLE, "--stop", "0.06", "--output-step", "0.001", "--step", "1e-4", "--solver-type", "ODE",
                                    "--solver", "RungeKutta4"), "RungeKutta4", rtol=1e-5)

    with open(test.path(EXAMPLE)) as stream:
        source = stream.read()
    unguessed = source.replace("output vd(start = 0.6)", "output vd")
    if unguessed == source:
        raise Fatal("the example no longer declares 'output vd(start = 0.6)'")
    with tempfile.TemporaryDirectory() as directory:
        path = os.path.join(directory, "diode_no_guess.cdpm")
        with open(path, "w") as stream:
            stream.write(unguessed)
        # test.run joins the repository root with a relative path; an absolute one stays itself.
        expect_reference(test, test.run(path, *tight, "--solver-type", "ODE", "--solver", "CvodeBDF"),
                         "CvodeBDF from no guess", rtol=1e-5)

        failed = test.invoke("run", path, "--stop", "0.01", "--param", "Vm=20", "-o", os.path.join(directory, "x.csv"))
        test.expect("IDA from no guess at 20 V fails", failed.returncode == 3, f"exit {failed.returncode}")
        test.expect("the failure names vd's equation and its residual at the start",
                    "the largest residuals of the algebraic equations at the start: 'vd' -20 (equation at " in
                    failed.stderr, failed.stderr)
        test.expect("the failure says which start to give", "output vd(start = ...)" in failed.stderr, failed.stderr)

    guessed = test.run(EXAMPLE, "--stop", "0.01", "--param", "Vm=20")
    expect_loop_holds(test, guessed, "IDA at 20 V from the guess")


main("diode rectifier example", body)
