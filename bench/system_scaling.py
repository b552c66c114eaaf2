#!/usr/bin/python3
"""What a system of applications costs and gains (docs/systems.md), each
number a ratio against a baseline run in this script:

1. The cost of one synchronisation per application pair: two applications of
   one trivial component each, exchanging two values at 10 kHz for 10 s
   (100,000 instants), against the same two components routed inside one
   application at the same TimeStep (the same integration, the exchange
   inside the manager), start-up excluded. On threads, on one thread, and with MPI (2 ranks on
   localhost) when cdpm is built with it.
2. The speed-up of 2 and 4 applications of equal cost (a nonlinear chain of
   oscillators each, RungeKutta4 at TimeStep 1e-5, coupled in a ring) on one
   thread per application against `--threads 1`, and with MPI.
3. The stiff plant of examples/systems split off at its small TimeStep
   against the whole system at that TimeStep in one application.

Run from the repository root: /usr/bin/python3 bench/system_scaling.py build/compiler/driver/cdpm
Each case is run 3 times; the table shows the fastest wall time.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

cdpm = os.path.abspath(sys.argv[1])
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROUNDS = 3
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe"]


def wall(args, cwd):
    best = None
    for _ in range(ROUNDS):
        start = time.perf_counter()
        p = subprocess.run(args, cwd=cwd, capture_output=True, text=True)
        elapsed = time.perf_counter() - start
        if p.returncode != 0:
            sys.exit(f"{' '.join(args)} failed ({p.returncode}):\n{p.stderr}")
        best = elapsed if best is None else min(best, elapsed)
    return best


def mpi_available(directory):
    if shutil.which("mpirun") is None:
        return False
    probe = os.path.join(directory, "probe.cdpm")
    with open(probe, "w") as f:
        f.write(SYNC_SYSTEM)
    p = subprocess.run(MPIRUN + ["-n", "2", cdpm, "run", probe, "--stop", "0.01", "-o", os.devnull],
                       capture_output=True, text=True)
    return p.returncode == 0


# One state and one input each: the run is nearly all exchange.
SYNC_MODELS = """
model Lag { input u; state x = 1; output y = x; equations { x.ddt = u - x; } }
"""
SYNC_SYSTEM = SYNC_MODELS + """
application A { TimeStep = 1e-4; fs = 10000; StopTime = 10; component lag : Lag { } }
application B { TimeStep = 1e-4; fs = 10000; StopTime = 10; component lag : Lag { } }
system Pair { fs = 10000; StopTime = 10;
  application a : A; application b : B;
  connect a.lag.y -> b.lag.u; connect b.lag.y -> a.lag.u; }
"""
SYNC_ONE_APP = SYNC_MODELS + """
application Pair { TimeStep = 1e-4; fs = 10000; StopTime = 10;
  component a : Lag { } component b : Lag { }
  connect a.y -> b.u; connect b.y -> a.u; }
"""


def work_system(count):
    model = """
model Chain {
  const n = 40;
  input u;
  state x[n] = 0.1, v[n] = 0;
  output y = x[n - 1];
  equations {
    x[0].ddt = v[0];
    v[0].ddt = -x[0] - 0.1*v[0] + 0.5*sin(x[1] - x[0]) + u;
    for i in 1..n - 1 {
      x[i].ddt = v[i];
      v[i].ddt = -x[i] - 0.1*v[i] + 0.5*sin(x[i - 1] - x[i]) + 0.5*sin(x[i + 1] - x[i]);
    }
    x[n - 1].ddt = v[n - 1];
    v[n - 1].ddt = -x[n - 1] - 0.1*v[n - 1] + 0.5*sin(x[n - 2] - x[n - 1]);
  }
}
"""
    apps = "".join(
        f"application W{i} {{ TimeStep = 1e-5; fs = 1000; StopTime = 3; component c : Chain {{ }} }}\n"
        for i in range(count))
    members = "".join(f"  application w{i} : W{i};\n" for i in range(count))
    ring = "".join(f"  connect w{i}.c.y -> w{(i + 1) % count}.c.u;\n" for i in range(count))
    return model + apps + f"system Ring {{ fs = 1000; StopTime = 3;\n{members}{ring}}}\n"


def main():
    with tempfile.TemporaryDirectory() as d:
        def write(name, text):
            path = os.path.join(d, name)
            with open(path, "w") as f:
                f.write(text)
            return path

        mpi = mpi_available(d)
        sync_system = write("sync_system.cdpm", SYNC_SYSTEM)
        sync_app = write("sync_app.cdpm", SYNC_ONE_APP)
        instants = 100000
        out = ["-o", os.devnull]
        # Each case also runs to 1e-4 s, so that start-up (compiling, and
        # mpirun's launch) drops out of the cost per instant.
        short = ["--stop", "0.0001"]
        base = wall([cdpm, "run", sync_app] + out, d)
        base_steps = base - wall([cdpm, "run", sync_app] + out + short, d)
        print("## 1. One synchronisation of two applications (2 values each way), 100,000 instants\n")
        print("| run | wall | over one application | cost per instant over one application (start-up excluded) |")
        print("|---|---|---|---|")
        print(f"| one application, routes inside (baseline) | {base:.3f} s | 1.00 | |")
        cases = [("system, a thread per application", [cdpm, "run", sync_system] + out),
                 ("system, --threads 1", [cdpm, "run", sync_system, "--threads", "1"] + out)]
        if mpi:
            cases.append(("system, MPI, 2 ranks", MPIRUN + ["-n", "2", cdpm, "run", sync_system] + out))
        for label, args in cases:
            t = wall(args, d)
            steps = t - wall(args + short, d)
            print(f"| {label} | {t:.3f} s | {t / base:.2f} | {(steps - base_steps) / instants * 1e6:.2f} µs |")

        print("\n## 2. Applications of equal cost (80-state chain, RungeKutta4, TimeStep 1e-5, 3 s)\n")
        print("| applications | --threads 1 | a thread each | speed-up | MPI, a rank each | speed-up |")
        print("|---|---|---|---|---|---|")
        for count in (2, 4):
            path = write(f"ring{count}.cdpm", work_system(count))
            serial = wall([cdpm, "run", path, "--threads", "1"] + out, d)
            threaded = wall([cdpm, "run", path] + out, d)
            row = f"| {count} | {serial:.3f} s | {threaded:.3f} s | {serial / threaded:.2f} |"
            if mpi:
                ranks = wall(MPIRUN + ["-n", str(count), cdpm, "run", path] + out, d)
                row += f" {ranks:.3f} s | {serial / ranks:.2f} |"
            else:
                row += " not built | |"
            print(row)

        print("\n## 3. A stiff plant split off at its own TimeStep (examples/systems)\n")
        split = os.path.join(root, "examples/systems/stiff_plant_split.cdpm")
        whole = os.path.join(root, "examples/systems/stiff_plant_whole.cdpm")
        t_whole = wall([cdpm, "run", whole] + out, d)
        t_split = wall([cdpm, "run", split] + out, d)
        t_split_one = wall([cdpm, "run", split, "--threads", "1"] + out, d)
        print("| run | wall | over the whole system in one application |")
        print("|---|---|---|")
        print(f"| one application at the plant's TimeStep (baseline) | {t_whole:.3f} s | 1.00 |")
        print(f"| split, a thread per application | {t_split:.3f} s | {t_split / t_whole:.2f} |")
        print(f"| split, --threads 1 | {t_split_one:.3f} s | {t_split_one / t_whole:.2f} |")
        print(f"\n{os.cpu_count()} cores; MPI {'built' if mpi else 'not built'}")


main()
