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

source "$repo_root/scripts/sanitizer_env.sh"
# The hostile-input runner widens its CPU-time and memory limits for the
# sanitizers' slowdown and shadow memory.
export CDPM_TEST_SANITIZED=1
status=0
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" || status=$?
finished=$SECONDS

echo "sanitize: build $((built - started)) s, tests $((finished - built)) s, total $((finished - started)) s"
exit "$status"
