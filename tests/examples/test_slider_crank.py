"""Slider-crank, index 3 (examples/robotics/slider_crank.cdpm).

Checks against laws the solution must obey, independent of cdpm: the rod
length |AB| = l at every row, energy conservation (no friction, a massless
rod), and the velocity constraint that ties the slider's speed to the
crank's, d/dt |AB|^2 = 0, computed from the rows.
"""
import math

from cdpm_harness import main

R, L = 0.1, 0.3


def body(test):
    example = "examples/robotics/slider_crank.cdpm"
    models, _ = test.check(example)
    reduction = models.get("SliderCrank", {}).get("index_reduction", {})
    test.expect("index 3", reduction.get("index") == 3, f"got {reduction.get('index')}")
    table = test.run(example)
    test.expect_grid(table, 2.0, 0.01)
    test.expect_all("|AB| = l at every row", table.column("crank.rod_error"), lambda value: abs(value) < 1e-8,
                    "exceed 1e-8 m^2")
    energy = table.column("crank.energy")
    test.expect_all("energy conserved", energy, lambda value: abs(value - energy[0]) < 1e-6 * abs(energy[0]),
                    f"differ from E(0) = {energy[0]} by more than 1e-6 E(0)")
    phi, w, s, v = (table.column("crank." + name) for name in ("phi", "w", "s", "v"))
    # (s - r cos phi)(v + r sin phi w) + r sin phi (r cos phi w) = 0
    velocity = [(sk - R * math.cos(p)) * (vk + R * math.sin(p) * wk) + R * math.sin(p) * R * math.cos(p) * wk
                for p, wk, sk, vk in zip(phi, w, s, v)]
    test.expect_all("velocity constraint at every row", velocity, lambda value: abs(value) < 1e-7, "exceed 1e-7")
    # The slider stays on the branch it starts on: s = r cos(phi) + sqrt(l^2 - r^2 sin(phi)^2).
    branch = [sk - R * math.cos(p) - math.sqrt(L**2 - (R * math.sin(p))**2) for p, sk in zip(phi, s)]
    test.expect_all("s on the slider's branch", branch, lambda value: abs(value) < 1e-7, "exceed 1e-7 m")
    test.expect_close("w(0) as given", w[0], 8.0, atol=1e-12)


main("slider-crank example", body)
