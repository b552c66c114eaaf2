#!/usr/bin/env bash
# The ThreadSanitizer stage of CI: builds, in build-tsan, only what the tests
# labelled `tsan` need (tests/unit/threads: generated code on two threads at
# once; tests/unit/system: applications on a pool of threads) with clang-14 and -fsanitize=thread (CDPM_SANITIZE_THREAD), and runs
# them; any report fails the run. In this build the JIT runs LLVM's
# ThreadSanitizer pass on the code it generates (compiler/jit/jit_session.cpp),
# so accesses inside generated code are checked too. Prints how long the
# build and the tests took. Without MPI, whose own threads and leaks are not
# ours to check.
# usage: scripts/tsan.sh
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${CDPM_TSAN_BUILD_DIR:-$repo_root/build-tsan}"
jobs="${CDPM_JOBS:-2}"

started=$SECONDS
CC=clang-14 CXX=clang++-14 cmake -S "$repo_root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DCDPM_SANITIZE_THREAD=ON -DCDPM_WITH_MPI=OFF -DCDPM_BUILD_TESTS=ON -DCDPM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build_dir" -j "$jobs" --target threads_test system_runner_test
built=$SECONDS

source "$repo_root/scripts/sanitizer_env.sh"
status=0
ctest --test-dir "$build_dir" -L tsan --no-tests=error --output-on-failure -j "$jobs" || status=$?
finished=$SECONDS

echo "tsan: build $((built - started)) s, tests $((finished - built)) s, total $((finished - started)) s"
exit "$status"
