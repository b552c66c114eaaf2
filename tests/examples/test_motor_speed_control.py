"""Motor speed control application (examples/motor_speed_control).

Checks: the application checks without errors or warnings; the result grid follows fs (a row every 1/fs = 10 ms); the steady
states by hand before and after the load step (speed at the setpoint,
current (T_load + b w)/kt, voltage R i + ke w); that a longer TimeStep,
i.e. a longer hold of the routed signals, costs damping (more overshoot)
while leaving the steady state unchanged; and that the adaptive algorithms,
whose Step sources have no unknowns, reach the same steady states, also when
AdaptiveTimeStep lets the components with unknowns stretch the sync step.
"""
from cdpm_harness import main

R, KE, KT, B = 1.2, 0.06, 0.06, 1e-5
W_SET, T_LOAD = 200.0, 0.02


def expect_steady(test, table, t, load, label):
    current = (load + B * W_SET) / KT
    test.expect_close(f"{label}: speed({t})", table.at("motor.speed", t), W_SET, atol=1e-3)
    test.expect_close(f"{label}: current({t})", table.at("motor.i", t), current, atol=1e-5)
    test.expect_close(f"{label}: voltage({t})", table.at("pid.command", t),
                      R * current + KE * W_SET, atol=1e-4)


def body(test):
    example = "examples/motor_speed_control/motor_speed_control.cdpm"
    _, report = test.check(example)
    problems = [d for d in report.get("diagnostics", []) if d.get("severity") in ("error", "warning")]
    test.expect("checks cleanly", not problems, f"diagnostics {problems}")

    fine = test.run(example)
    test.expect_grid(fine, 1.0, 0.01)
    expect_steady(test, fine, 0.45, 0.0, "TimeStep 0.5 ms")
    expect_steady(test, fine, 1.0, T_LOAD, "TimeStep 0.5 ms")
    test.expect_close("speed at rest before the setpoint step", fine.at("motor.speed", 0.04), 0.0,
                      atol=1e-12)

    coarse = test.run(example, "--step", "0.002")
    test.expect_grid(coarse, 1.0, 0.01)
    expect_steady(test, coarse, 1.0, T_LOAD, "TimeStep 2 ms")
    fine_peak, coarse_peak = max(fine.column("motor.speed")), max(coarse.column("motor.speed"))
    test.expect("longer signal hold overshoots more", coarse_peak > fine_peak + 5,
                f"peak {coarse_peak} with 2 ms, {fine_peak} with 0.5 ms")

    for options in (["--solver", "CvodeBDF"], ["--solver", "Rosenbrock4", "--adaptive"],
                    ["--solver", "CvodeBDF", "--adaptive"]):
        label = " ".join(options)
        adaptive = test.run(example, *options)
        test.expect_grid(adaptive, 1.0, 0.01)
        expect_steady(test, adaptive, 0.45, 0.0, label)
        expect_steady(test, adaptive, 1.0, T_LOAD, label)


main("motor speed control application", body)
