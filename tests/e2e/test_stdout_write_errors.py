"""Every command checks its writes to standard output: a full device or a
closed standard output is an error (exit 2), and a reader that goes away
(`cdpm emit --llvm | head`) is reported as EPIPE, not a death by SIGPIPE."""
import os
import subprocess

from e2e_support import Test, model

test = Test()
DECAY = model("decay.cdpm")
COMMANDS = [
    ["check", DECAY],
    ["check", "--json", DECAY],
    ["emit", DECAY, "--llvm"],
    ["emit", DECAY, "--asm"],
    ["solvers"],
    ["solvers", "--json"],
    ["--help"],
]


def close_stdout():
    os.close(1)


for arguments in COMMANDS:
    what = "cdpm " + " ".join(os.path.basename(a) for a in arguments)
    with open("/dev/full", "w") as full:
        completed = subprocess.run([test.binary, *arguments], stdout=full, stderr=subprocess.PIPE, text=True, timeout=120)
    test.check(completed.returncode == 2, f"{what} > /dev/full: exit code {completed.returncode}, expected 2")
    test.check("cdpm: error: cannot write to standard output: No space left on device" in completed.stderr,
               f"{what} > /dev/full: reported: {completed.stderr!r}")
    completed = subprocess.run([test.binary, *arguments], stderr=subprocess.PIPE, text=True, timeout=120,
                               preexec_fn=close_stdout)
    test.check(completed.returncode == 2, f"{what} with standard output closed: exit code {completed.returncode}, expected 2")
    test.check("cannot write to standard output" in completed.stderr, f"{what} closed: reported: {completed.stderr!r}")

# A reader that reads one line and goes away: the IR is larger than a pipe's buffer only
# for a large model, so the pipe is closed before cdpm writes anything.
read_end, write_end = os.pipe()
os.close(read_end)
completed = subprocess.run([test.binary, "emit", DECAY, "--llvm"], stdout=write_end, stderr=subprocess.PIPE, text=True,
                           timeout=120)
os.close(write_end)
test.check(completed.returncode == 2, f"emit --llvm into a closed pipe: exit code {completed.returncode}, expected 2 (not -13)")
test.check("Broken pipe" in completed.stderr, f"emit --llvm into a closed pipe: reported: {completed.stderr!r}")
test.finish()
