#pragma once

// Broken invariants. A failed CDPM_CHECK is a bug in cdpm, never a problem
// with the user's input (that is a diagnostic) or a run (that is a status):
// it prints where and what, and aborts. It never throws, so it is safe inside
// the compile threads and behind the C ABI.

#include <cstdio>
#include <cstdlib>

namespace cdpm::detail {

[[noreturn]] inline void CheckFailed(const char* file, int line, const char* condition, const char* explanation) {
  std::fprintf(stderr, "cdpm: internal error: %s:%d: check '%s' failed: %s; please report this with the input that caused it\n",
               file, line, condition, explanation);
  std::fflush(stderr);
  std::abort();
}

}  // namespace cdpm::detail

// CDPM_CHECK(condition, "what it means when it fails")
#define CDPM_CHECK(condition, explanation)                                        \
  do {                                                                            \
    if (!(condition)) ::cdpm::detail::CheckFailed(__FILE__, __LINE__, #condition, explanation); \
  } while (false)

// A point that a correct program never reaches.
#define CDPM_UNREACHABLE(explanation) ::cdpm::detail::CheckFailed(__FILE__, __LINE__, "unreachable", explanation)
