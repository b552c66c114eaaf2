#!/usr/bin/env bash
# Configures and builds the instrumented build that the sanitizer stage and
# the fuzzers share: clang-14 with AddressSanitizer, UndefinedBehaviorSanitizer
# and libFuzzer coverage on every cdpm library, at -O1 with line tables only
# (symbolised reports at a fraction of the build time of full debug info).
# Assertions stay on. One build serves both stages, so CI compiles it once.
# Without MPI: Open MPI reports leaks of its own under LeakSanitizer, and this
# build exercises the driver's refusal of mpirun when MPI is not built.
# usage: scripts/sanitized_build.sh [target...]   (no target: everything)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${CDPM_SANITIZE_BUILD_DIR:-$repo_root/build-sanitize}"

CC=clang-14 CXX=clang++-14 cmake -S "$repo_root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCDPM_SANITIZE=ON -DCDPM_WITH_MPI=OFF -DCDPM_BUILD_FUZZERS=ON -DCDPM_BUILD_TESTS=ON -DCDPM_BUILD_BENCHMARKS=OFF >/dev/null
if [ "$#" -gt 0 ]; then
  cmake --build "$build_dir" -j "${CDPM_JOBS:-2}" --target "$@"
else
  cmake --build "$build_dir" -j "${CDPM_JOBS:-2}"
fi
