#!/usr/bin/env bash
# The sanitizer stage of CI: builds the whole project with AddressSanitizer
# and UndefinedBehaviorSanitizer (scripts/sanitized_build.sh) and runs every
# test under them; leaks and undefined behaviour fail the run. Prints how long
# the build and the tests took.
# usage: scripts/sanitize.sh
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${CDPM_SANITIZE_BUILD_DIR:-$repo_root/build-sanitize}"
jobs="${CDPM_JOBS:-2}"

started=$SECONDS
CDPM_SANITIZE_BUILD_DIR="$build_dir" "$repo_root/scripts/sanitized_build.sh"
built=$SECONDS

# LLVM keeps some of its global state alive until exit on purpose; those
# reports are suppressed by name in tests/lsan.supp, nothing else is.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$repo_root/tests/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# The hostile-input runner widens its CPU-time and memory limits for the
# sanitizers' slowdown and shadow memory.
export CDPM_TEST_SANITIZED=1
status=0
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" || status=$?
finished=$SECONDS

echo "sanitize: build $((built - started)) s, tests $((finished - built)) s, total $((finished - started)) s"
exit "$status"
