#!/usr/bin/env bash
# The sanitizer options of every instrumented run, kept in this one place.
# Sourced, it exports them (scripts/sanitize.sh, scripts/fuzz.sh); run as
# `sanitizer_env.sh COMMAND...`, it runs COMMAND with them. The fuzz replay
# tests run through it, so they are as strict when ctest is called directly
# on the instrumented build as under scripts/sanitize.sh.
# LLVM keeps some of its global state alive until exit on purpose; those
# reports are suppressed by name in tests/lsan.supp, nothing else is.
sanitizer_suppressions="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/lsan.supp"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$sanitizer_suppressions:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
unset sanitizer_suppressions

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  exec "$@"
fi
