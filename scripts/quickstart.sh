#!/usr/bin/env bash
# Installs the dependencies, builds cdpm and runs the flagship example: the
# CDPSim rotary inverted pendulum, whose algebraic loop cdpm finds and solves.
# It builds only the `cdpm` program (the standard library is source);
# scripts/test.sh builds the tests and benchmarks.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${CDPM_BUILD_DIR:-$repo_root/build}"
CDPM_BUILD_TARGETS=cdpm "$repo_root/scripts/bootstrap.sh" "$build_dir"
cdpm="$build_dir/compiler/driver/cdpm"
example="$repo_root/examples/rotary_pendulum/pendulum_coupled.cdpm"
"$cdpm" check "$example"
"$cdpm" run "$example" --stop 2 --output-step 0.1 --stats
