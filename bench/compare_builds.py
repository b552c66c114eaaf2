#!/usr/bin/env python3
"""Runs every benchmark of two builds in one session and prints, per
benchmark, the ratio of the new build's time to the old one's.

The two builds take turns (old, new, old, new, ...), so a change in the
machine's load affects both alike; each time is the median over the rounds.
A ratio above 1 means the new build is slower. Times are CPU times, except
for benchmarks that time themselves (manual_time), whose wall time is used.

usage: bench/compare_builds.py OLD_DIR NEW_DIR [--rounds N] [--filter TEXT]
OLD_DIR and NEW_DIR each hold the benchmark executables (a build's bench/*/
folders, or a flat copy of them).
"""

import argparse
import json
import os
import statistics
import subprocess
import sys

# Executable, and the cases to run: the 100,000-equation compiles take
# seconds each and add nothing the 10,000 ones do not show.
BENCHMARKS = [
    ("analysis_bench", "."),
    ("bench_load_program", "/(10000|30000)$"),
    ("codegen_evaluation_bench", "."),
    ("codegen_compile_time_bench", "/(1000|10000)/"),
    ("codegen_loop_jacobian_bench", "."),
    ("bench_solvers", "."),
    ("bench_manager_overhead", "."),
]


def find(directory, name):
    for folder, _, files in os.walk(directory):
        if name in files:
            return os.path.join(folder, name)
    sys.exit(f"compare_builds: no '{name}' under {directory}")


def run(executable, case_filter):
    result = subprocess.run([executable, f"--benchmark_filter={case_filter}", "--benchmark_format=json"],
                            capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"compare_builds: {executable} failed:\n{result.stderr}")
    times = {}
    for entry in json.loads(result.stdout)["benchmarks"]:
        if entry.get("run_type", "iteration") == "iteration":
            # CPU time, which other work on the machine disturbs less; a
            # benchmark that times itself (manual_time, the compiles on
            # several threads) reports wall time in real_time.
            clock = "real_time" if "manual_time" in entry["name"] else "cpu_time"
            times[entry["name"]] = entry[clock] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[entry["time_unit"]]
    return times


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--filter", default=None, help="only executables whose name contains TEXT")
    options = parser.parse_args()

    ratios = []
    print(f"{'benchmark':70} {'old':>11} {'new':>11} {'new/old':>8}")
    for name, case_filter in BENCHMARKS:
        if options.filter and options.filter not in name:
            continue
        builds = {"old": find(options.old, name), "new": find(options.new, name)}
        samples = {"old": {}, "new": {}}
        for _ in range(options.rounds):
            for build, executable in builds.items():
                for case, seconds in run(executable, case_filter).items():
                    samples[build].setdefault(case, []).append(seconds)
        for case in samples["old"]:
            if case not in samples["new"]:
                print(f"{name}/{case}: only in the old build")
                continue
            old = statistics.median(samples["old"][case])
            new = statistics.median(samples["new"][case])
            ratios.append(new / old)
            print(f"{(name + ' ' + case)[:70]:70} {old:11.4g} {new:11.4g} {new / old:8.3f}")
    if ratios:
        print(f"geometric mean of new/old over {len(ratios)} benchmarks: "
              f"{statistics.geometric_mean(ratios):.3f} (min {min(ratios):.3f}, max {max(ratios):.3f})")


if __name__ == "__main__":
    main()
