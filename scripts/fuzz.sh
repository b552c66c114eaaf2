#!/usr/bin/env bash
# Builds the libFuzzer targets in the instrumented build the sanitizer stage
# uses (scripts/sanitized_build.sh) and runs each for a bounded time; prints
# executions and coverage.
# Exits non-zero when a target finds a crash, a leak, a timeout (2 s, 10 s
# for code generation) or an out-of-memory input (2 GiB); the input is kept under build-sanitize/artifacts/.
# usage: scripts/fuzz.sh [seconds-per-target]
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build_dir="${CDPM_SANITIZE_BUILD_DIR:-$repo_root/build-sanitize}"
targets=(parse_fuzzer check_fuzzer codegen_fuzzer)

CDPM_SANITIZE_BUILD_DIR="$build_dir" "$repo_root/scripts/sanitized_build.sh" "${targets[@]}"

seeds="$build_dir/seeds"
"$repo_root/tests/fuzz/make_seed_corpus.sh" "$seeds"

source "$repo_root/scripts/sanitizer_env.sh"

failed=0
summary=()
for target in "${targets[@]}"; do
  corpus="$build_dir/corpus/$target"
  artifacts="$build_dir/artifacts/$target/"
  log="$build_dir/$target.log"
  mkdir -p "$corpus" "$artifacts"
  # Code generation JIT-compiles every input: small inputs only, and more time each.
  per_input=(-timeout=2)
  [ "$target" = codegen_fuzzer ] && per_input=(-timeout=10 -max_len=4096)
  echo "== $target: ${seconds}s"
  status=0
  "$build_dir/tests/fuzz/$target" -dict="$repo_root/tests/fuzz/cdpm.dict" -max_total_time="$seconds" \
    "${per_input[@]}" -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts" \
    "$corpus" "$seeds" >"$log" 2>&1 || status=$?
  executions="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)"
  coverage="$(grep -E '^#[0-9]+' "$log" | grep -o 'cov: [0-9]* ft: [0-9]*' | tail -1 || true)"
  line="$target: ${executions:-?} executions, ${coverage:-no coverage line}, corpus $(ls "$corpus" | wc -l) inputs"
  if [ "$status" -ne 0 ]; then
    failed=1
    line="$line, FAILED (exit $status; see $log and $artifacts)"
    grep -E 'ERROR: |SUMMARY: |Test unit written' "$log" | head -5 || true
  fi
  echo "$line"
  summary+=("$line")
done

echo "== fuzz summary (${seconds}s per target)"
printf '%s\n' "${summary[@]}"
exit "$failed"
