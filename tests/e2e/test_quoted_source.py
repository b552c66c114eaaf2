"""Quoted source in diagnostics cannot drive the terminal and stays bounded:
control characters from comments, strings and paths are shown as visible
escapes (\\x1b) with the caret still under its token, and a long line is cut
to a window around the caret (docs/limits.md)."""
import json
import os
import subprocess
import tempfile

from e2e_support import Test

test = Test()
folder = tempfile.mkdtemp(prefix="cdpm-e2e-quoted-")


def check_file(name, text, *options):
    path = os.path.join(folder, name)
    with open(path, "wb") as handle:
        handle.write(text)
    completed = subprocess.run([test.binary, "check", path, *options], capture_output=True, timeout=60,
                               env={**os.environ, "NO_COLOR": "1"})
    return completed.returncode, completed.stdout, completed.stderr


def caret_under(stderr, message):
    """The character that the caret of the diagnostic saying `message` points at in its quoted line."""
    lines = stderr.decode().splitlines()
    for number, line in enumerate(lines[:-2]):
        if message in line and "^" in lines[number + 2]:
            return lines[number + 1][lines[number + 2].index("^")]
    return None


# ESC and BEL in a comment and in a string on the line of an error (an unknown name in a start value).
code, stdout, stderr = check_file("controls.cdpm",
                                  b'model M {\n'
                                  b'  state x(unit = "m\x1b[2J", start = q); // \x1b]0;owned\x07 \x1b[31m\n'
                                  b'  equations { x.ddt = -x; }\n'
                                  b'}\n')
test.check(code == 1, f"controls: exit code {code}, expected 1")
test.check(b"\x1b" not in stderr and b"\x07" not in stderr, f"controls: no raw ESC or BEL on stderr: {stderr!r}")
test.check(b"\\x1b[2J" in stderr and b"\\x07" in stderr, f"controls: shown as \\x1b and \\x07: {stderr!r}")
test.check(caret_under(stderr, "unknown variable 'q'") == "q", f"controls: the caret is under 'q': {stderr!r}")

# A message that quotes a string of the source: the path of an import.
code, stdout, stderr = check_file("control_in_path.cdpm", b'import "a\x1b[31mb\x07.cdpm";\n')
test.check(code == 1, f"path: exit code {code}, expected 1")
test.check(b"\x1b" not in stderr and b"\x07" not in stderr, f"path: no raw ESC or BEL on stderr: {stderr!r}")
test.check(b"a\\x1b[31mb\\x07.cdpm" in stderr, f"path: the message shows the escapes: {stderr!r}")

# check --json escapes them as JSON does.
code, stdout, stderr = check_file("controls_json.cdpm",
                                  b'model M {\n  state x(unit = "m\x1b[2J", start = q);\n'
                                  b'  equations { x.ddt = -x; }\n}\nimport "a\x1bb.cdpm";\n', "--json")
test.check(b"\x1b" not in stdout, f"json: no raw ESC on stdout: {stdout!r}")
messages = [d["message"] for d in json.loads(stdout)["diagnostics"]]
test.check(any("a\x1bb.cdpm" in m for m in messages), f"json: the message keeps the path as text: {messages!r}")

# A 20,000-byte line with an error in its middle: a window of bounded width around the caret.
long_line = b"    x.ddt = " + b" + ".join([b"x"] * 2500) + b" + y + " + b" + ".join([b"x"] * 2500) + b";\n"
code, stdout, stderr = check_file("long_line.cdpm",
                                  b"model M {\n  state x = 1;\n  equations {\n" + long_line + b"  }\n}\n")
test.check(code == 1, f"long line: exit code {code}, expected 1")
test.check(b"unknown variable 'y'" in stderr, f"long line: the error is reported: {stderr[:300]!r}")
widest = max(len(line) for line in stderr.splitlines())
test.check(widest <= 200, f"long line: no line of stderr is wider than 200 bytes (widest: {widest})")
test.check(b"| ... x + x" in stderr and stderr.count(b"...") >= 2, f"long line: cut on both sides: {stderr[:600]!r}")
test.check(caret_under(stderr, "unknown variable 'y'") == "y", f"long line: the caret is under 'y': {stderr[:600]!r}")

test.finish()
