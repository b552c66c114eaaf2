"""Four-bar linkage DAE (examples/robotics).

The example writes the loop closure as a position constraint (index 3,
reduced by cdpm); tests/examples/models/four_bar_hand_reduced.cdpm is the
same linkage differentiated to index 1 by hand with Baumgarte terms.
Checks, for both: the DAE classification; the loop-closure constraint
|AB| = l2 and energy conservation (no friction, the massless coupler stores
none) at every row; the state at t = 2 s against reference/four_bar.py (the
multiplier eliminated by solving the 3x3 system, scipy Radau at 1e-12); and
that the two agree with each other at every row, to 3e-4 (rad, rad/s):
against the reference trajectory on the same grid the hand-reduced form's
speeds are off by up to 2.3e-4 rad/s near t = 1.86 s, cdpm's reduction by
up to 3.9e-5 rad/s.
"""
from cdpm_harness import main

AT_2 = {"theta1": -0.9905337231571493, "w1": -12.335116467453792,
        "theta3": 1.9177574406069493, "w3": 7.4283495003773}


def check_run(test, path):
    table = test.run(path)
    test.expect_grid(table, 2.0, 0.01)
    test.expect_all(f"{path}: |AB| = l2 at every row", table.column("linkage.coupler_error"),
                    lambda value: abs(value) < 1e-7, "exceed 1e-7 m")
    energy = table.column("linkage.energy")
    test.expect_all(f"{path}: energy conserved", energy, lambda value: abs(value - energy[0]) < 1e-5,
                    f"differ from E(0) = {energy[0]} by more than 1e-5 J")
    for name, value in AT_2.items():
        test.expect_close(f"{path}: {name}(2)", table.final("linkage." + name), value, rtol=1e-5, atol=1e-6)
    return table


def body(test):
    example = "examples/robotics/four_bar_linkage.cdpm"
    hand_reduced = "tests/examples/models/four_bar_hand_reduced.cdpm"
    for path in (example, hand_reduced):
        models, _ = test.check(path)
        test.expect_model(models, "FourBarLinkage", "DAE", states=["theta1", "w1", "theta3", "w3"],
                          algebraics=["lambda"])
    reduced = check_run(test, example)
    by_hand = check_run(test, hand_reduced)
    for name in ("theta1", "w1", "theta3", "w3"):
        ours, theirs = reduced.column("linkage." + name), by_hand.column("linkage." + name)
        test.expect_all(f"{name}: reduced by cdpm and by hand agree",
                        [abs(a - b) for a, b in zip(ours, theirs)],
                        lambda difference: difference < 3e-4, "differ by more than 3e-4")


main("four-bar linkage example", body)
