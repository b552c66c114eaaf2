"""Results print every number as the shortest decimal that reads back as the
same double, and the time of grid step k is the double nearest to k times
TimeStep's decimal value (docs/output.md): TimeStep 0.0005, 21 steps: 0.0105."""
import decimal

from e2e_support import Test, Results, model

test = Test()


def shortest(value):
    """Python's repr, the shortest round-trip decimal, without the '.0' it adds to whole numbers."""
    text = repr(value)
    return text[:-2] if text.endswith(".0") else text


def expected_time(k, step):
    # The exact decimal k * step (step as the decimal it was written as), rounded once to a double.
    return shortest(float(decimal.Decimal(repr(step)) * k))


for step, output_step, stop in [(0.0005, 0.0105, 1.05), (0.001, 0.01, 10.0), (0.1, 0.1, 10.0), (0.0001, 0.0007, 0.7)]:
    what = f"TimeStep {step}, output step {output_step}"
    run = test.run("run", model("decay.cdpm"), "--step", repr(step), "--output-step", repr(output_step),
                   "--fs", repr(1 / step), "--stop", repr(stop))
    if not test.check_code(run, 0, what):
        continue
    results = Results(run.stdout)
    per_output = round(output_step / step)
    times = [row[0] for row in results.text_rows]
    expected = [expected_time(k * per_output, step) for k in range(len(times))]
    expected[-1] = shortest(stop)  # the last row is StopTime itself
    mismatches = [(a, b) for a, b in zip(times, expected) if a != b]
    test.check(not mismatches and len(times) == round(stop / output_step) + 1,
               f"{what}: times are the shortest decimals of the grid: first differences {mismatches[:3]}")
    long_numbers = [v for row in results.text_rows for v in row if shortest(float(v)) != v]
    test.check(not long_numbers, f"{what}: every number is its shortest round-trip form: {long_numbers[:3]}")

test.check(expected_time(21, 0.0005) == "0.0105", "the rule's example")
test.finish()
