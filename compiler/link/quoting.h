#pragma once

// Names in messages: 'name', and lists of them.

#include <string>
#include <vector>

namespace cdpm::link {

inline std::string Quoted(const std::string& text) { return "'" + text + "'"; }

inline std::string JoinQuoted(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + Quoted(name);
  return list;
}

}  // namespace cdpm::link
