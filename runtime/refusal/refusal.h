#pragma once

// How the runtime says no: a kind of refusal (refusal.def) and the values its
// message needs, never the message itself. The compiler's link stage words it
// as a diagnostic of the registry, with its remedy (compiler/link/refusal_diagnostic.h).

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace cdpm::runtime {

enum class RefusalKind : std::uint8_t {
#define CDPM_REFUSAL(kind, fields) kind,
#include "runtime/refusal/refusal.def"
#undef CDPM_REFUSAL
};

struct Refusal {
  RefusalKind kind = RefusalKind::NoComponents;
  std::string subject = {};  // what is refused: a path, "model 'M'", "component 'c'", an input
  std::string object = {};   // what it was for or met: "results", an algorithm's name, a component
  std::string folder = {};   // a folder of the path, or the name of the bound
  std::string reason = {};   // the system's words (strerror), when the system refused
  double value = 0;          // the number refused
  double bound = 0;          // the limit it breaks
};

// What a runtime step that can be refused returns: nothing, or the refusal.
class [[nodiscard]] MaybeRefusal {
 public:
  MaybeRefusal() = default;
  MaybeRefusal(Refusal refusal) : refusal_(std::move(refusal)) {}  // NOLINT(google-explicit-constructor)

  explicit operator bool() const { return refusal_.has_value(); }
  const Refusal& operator*() const { return *refusal_; }
  const Refusal* operator->() const { return &*refusal_; }
  Refusal& operator*() { return *refusal_; }
  Refusal* operator->() { return &*refusal_; }

 private:
  std::optional<Refusal> refusal_;
};

}  // namespace cdpm::runtime
