"""Hostile inputs too big to check in, generated when the test runs.

Each case returns (header, body): the header holds the directives that
run_hostile.py reads, the body the rest of the file.
"""

import random

MIB = 1024 * 1024


# The scale cases below (a million terms, a megabyte-long line, 20,000 models,
# 100,000 equations, 5,000 compiled links) test that no stage grows worse than linearly; they are allowed more
# than the one second of CPU time every other case gets. Measured in a Release build: the million-term sum
# 1.6 s, the 100,000-link var chain 0.6-0.9 s, the others under 0.5 s.
SCALE_CPU_SECONDS = 3


def header(exit_code, *stderr, args=None, cpu_limit=None):
    lines = [f"// expect-exit: {exit_code}"]
    lines += [f"// expect-stderr: {text}" for text in stderr]
    if args:
        lines.append(f"// args: {args}")
    if cpu_limit:
        lines.append(f"// cpu-limit-seconds: {cpu_limit}")
    return "\n".join(lines) + "\n"


def one_state_model(rhs, declarations=""):
    return f"model M {{\n  state x = 1;\n{declarations}  equations {{\n    x.ddt = {rhs};\n  }}\n}}\n"


def deep_parentheses():
    depth = 200_000
    return header(1, "error: nesting is too deep"), one_state_model("(" * depth + "x" + ")" * depth)


def deep_unary_minus():
    return header(1, "error: nesting is too deep"), one_state_model("-" * 200_000 + "x")


def deep_power_chain():
    return header(1, "error: nesting is too deep"), one_state_model("^".join(["x"] * 100_000))


def deep_conditional_chain():
    rhs = "x > 0 ? 1 : " * 100_000 + "0"
    return header(1, "error: nesting is too deep"), one_state_model(rhs)


def deep_call_chain():
    depth = 100_000
    return header(1, "error: nesting is too deep"), one_state_model("sin(" * depth + "x" + ")" * depth)


def deep_for_loops():
    depth = 20_000
    opening = "".join(f"for i{k} in 0..1 {{ " for k in range(depth))
    body = "model M {\n  state x = 1;\n  equations {\n    " + opening + "x.ddt = -x;" + " }" * depth + "\n  }\n}\n"
    return header(1, "error: nesting is too deep"), body


def wide_sum_expression():
    # A million terms in a left-associative chain: long, but not deep.
    return header(0, cpu_limit=SCALE_CPU_SECONDS), one_state_model(" + ".join(["x"] * 1_000_000))


def long_identifier():
    name = "v" * 100_000
    body = f"model M {{\n  state {name} = 1;\n  equations {{\n    {name}.ddt = -{name};\n  }}\n}}\n"
    return header(0), body


def long_similar_identifiers():
    # An unknown name as long as a declared one: the suggestion search must not
    # compare two 100 KB names letter by letter.
    declared = "a" * 100_000
    used = "a" * 99_999 + "b"
    body = f"model M {{\n  state {declared} = 1;\n  equations {{\n    {declared}.ddt = -{used};\n  }}\n}}\n"
    return header(1, "error: unknown variable"), body


def many_errors():
    lines = ["model M {", "  state x = 1;", "  equations {", "    x.ddt = -x;", "  }", "}"]
    lines += [f"model E{k} {{ state y = 1; equations {{ y.ddt = unknown_name_{k}; }} }}" for k in range(300)]
    return header(1, "error: too many errors emitted, stopping now"), "\n".join(lines) + "\n"


def many_syntax_errors():
    return header(1, "error: too many errors emitted, stopping now"), "model M { state x = ; }\n" * 500


def huge_source():
    return one_state_model("-x") + "/*" + " " * (64 * MIB + 16) + "*/\n"


def huge_file():
    # Refused before it is read: more than the 64 MiB source limit.
    return header(1, "larger than the 64 MiB limit"), huge_source()


def huge_file_run():
    return header(1, "larger than the 64 MiB limit", args="run {file}"), huge_source()


def many_models():
    models = [f"model M{k} {{ state x = {k}; equations {{ x.ddt = -x; }} }}" for k in range(20_000)]
    return header(0, cpu_limit=SCALE_CPU_SECONDS), "\n".join(models) + "\n"


def doubling_function_chain():
    functions = ["function f0(x) = x;"]
    functions += [f"function f{k}(x) = f{k - 1}(x) + f{k - 1}(x);" for k in range(1, 61)]
    # 2^60 calls as a tree; inlining shares equal subexpressions, so it is 61 nodes.
    return header(0), "\n".join(functions) + "\n" + one_state_model("f60(x)")


def doubling_chain_distinct_arguments():
    # Every call gets a different argument, so nothing is shared: 2^60 distinct
    # subexpressions, stopped by the expansion limit.
    functions = ["function f0(x) = x;"]
    functions += [f"function f{k}(x) = f{k - 1}(sin(x)) + f{k - 1}(cos(x));" for k in range(1, 61)]
    return header(1, "past the limit of"), "\n".join(functions) + "\n" + one_state_model("f60(x)")


def many_system_members():
    # Members and connects are not limited: each is looked up in a map, so 10,000 of each stay linear.
    count = 10_000
    members = "".join(f"  application m{k} : App;\n" for k in range(count))
    connects = "".join(f"  connect m{k}.lag.y -> m{(k + 1) % count}.lag.u;\n" for k in range(count))
    body = ("model Lag {\n  input u = 0;\n  output y;\n  state x = 0;\n  equations { x.ddt = u - x; y = x; }\n}\n"
            "application App { component lag : Lag { } }\n"
            "system Big {\n" + members + connects + "}\n")
    return header(0, args="check {file}", cpu_limit=SCALE_CPU_SECONDS), body


def many_arguments_to_min():
    return header(0), one_state_model("min(" + ", ".join(["x"] * 200_000) + ")")


def binary_garbage():
    generator = random.Random(20261213)
    return header(1, "error:"), bytes(generator.randrange(256) for _ in range(200_000))


def long_line_diagnostic():
    # The offending line is a megabyte long; the diagnostic must still be short.
    return header(1, "error: unknown variable 'nowhere'", cpu_limit=SCALE_CPU_SECONDS), one_state_model(" + ".join(["x"] * 200_000) + " + nowhere")


def var_chain(length):
    declarations = "".join(f"  var v{k};\n" for k in range(length))
    equations = "    v0 = x;\n" + "".join(f"    v{k} = v{k - 1} + 1;\n" for k in range(1, length))
    return f"model M {{\n  state x = 1;\n{declarations}  equations {{\n{equations}    x.ddt = -v{length - 1};\n  }}\n}}\n"


def long_var_chain_check():
    # 100,000 vars, each reading the previous: deep in data, flat in syntax.
    return header(0, cpu_limit=SCALE_CPU_SECONDS), var_chain(100_000)


def long_var_chain_run():
    # A chain of 5,000 compiled and run: code generation must not recurse per link.
    return header(0, args="run {file} --stop 0.01", cpu_limit=SCALE_CPU_SECONDS), var_chain(5_000)


def long_derivative_chain_run():
    # Each derivative reads the previous one: an acyclic chain of 5,000 .ddt.
    length = 5_000
    declarations = "".join(f"  state x{k} = 1;\n" for k in range(length))
    equations = "    x0.ddt = -x0;\n" + "".join(f"    x{k}.ddt = x{k - 1}.ddt - x{k};\n" for k in range(1, length))
    return header(0, args="run {file} --stop 0.01", cpu_limit=SCALE_CPU_SECONDS), f"model M {{\n{declarations}  equations {{\n{equations}  }}\n}}\n"


def deep_when_blocks():
    depth = 20_000
    body = "model M {\n  state x = 1;\n  equations {\n    x.ddt = -x;\n    " + "when x > 0 { " * depth + " }" * depth + "\n  }\n}\n"
    return header(1, "error: nesting is too deep"), body


def huge_when_block():
    count = 100_000
    reinits = "".join(f"      reinit(x[{k}], {k});\n" for k in range(count))
    body = (f"model M {{\n  state x[{count}] = 1;\n  equations {{\n    for i in 0..{count} {{ x[i].ddt = -x[i]; }}\n"
            f"    when time > 1 {{\n{reinits}    }}\n  }}\n}}\n")
    return header(0, args="check {file}", cpu_limit=SCALE_CPU_SECONDS), body


def unterminated_when_block():
    statements = "".join(f"      reinit(x, {k});\n" for k in range(10_000))
    body = "model M {\n  state x = 1;\n  equations {\n    x.ddt = -x;\n    when x < 0 {\n" + statements
    return header(1, "error: expected '}' at end of when block", "note: to match this '{'"), body


def terminate_with_huge_reason():
    reason = "a" * (10 * MIB)
    body = one_state_model("-x").replace("    x.ddt = -x;\n", f'    x.ddt = -x;\n    when x < 0.5 {{ terminate("{reason}"); }}\n')
    return header(1, "error: the reason of 'terminate' is 10485760 bytes long, more than the 4096 allowed"), body


def too_many_when_blocks():
    body = ("model M {\n  state x = 1;\n  discrete n[20000];\n  equations {\n    x.ddt = 1;\n"
            "    for i in 0..20000 { when x > i { n[i] = 1; } }\n  }\n}\n")
    return header(1, "error: model 'M' has more than 10000 when blocks once loops are unrolled"), body


def many_exclusive_when_blocks():
    # 10,000 blocks that all assign one discrete, pairwise exclusive: the
    # check compares every pair (50 million), still in about a second.
    body = ("model M {\n  state x = 1;\n  discrete mode = 0, d = 0;\n  equations {\n    x.ddt = 1;\n"
            "    when x > 1 { mode = pre(mode) + 1; }\n"
            "    for i in 0..9999 { when mode == i { d = i; } }\n  }\n}\n")
    return header(0, args="check {file}", cpu_limit=SCALE_CPU_SECONDS), body


CASES = {case.__name__: case for case in (
    deep_parentheses, deep_unary_minus, deep_power_chain, deep_conditional_chain, deep_call_chain,
    deep_for_loops, wide_sum_expression, long_identifier, long_similar_identifiers, many_errors,
    many_syntax_errors, huge_file, huge_file_run, many_models, many_system_members, doubling_function_chain, doubling_chain_distinct_arguments, many_arguments_to_min,
    binary_garbage, long_line_diagnostic, long_var_chain_check, long_var_chain_run, long_derivative_chain_run,
    deep_when_blocks, huge_when_block, unterminated_when_block, terminate_with_huge_reason, too_many_when_blocks,
    many_exclusive_when_blocks)}
