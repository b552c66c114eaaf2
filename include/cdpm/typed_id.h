#pragma once

// An index into one kind of vector, as a type of its own: ids of different
// graphs (an ast expression, an ir expression) do not convert into each other
// or into integers, so mixing them does not compile.

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace cdpm {

template <typename Tag>
struct TypedId {
  std::uint32_t value = 0;

  constexpr TypedId() = default;
  constexpr explicit TypedId(std::uint32_t index) : value(index) {}
  friend constexpr auto operator<=>(TypedId, TypedId) = default;
};

}  // namespace cdpm

template <typename Tag>
struct std::hash<cdpm::TypedId<Tag>> {
  std::size_t operator()(cdpm::TypedId<Tag> id) const noexcept { return std::hash<std::uint32_t>()(id.value); }
};
