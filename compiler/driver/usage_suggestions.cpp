#include "compiler/driver/usage_suggestions.h"

#include <string_view>
#include <vector>

#include "compiler/sema/suggest.h"

namespace cdpm::driver {
namespace {

std::string JoinedNames(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

// Every spelling of every option of `command`: "--stop", "-o", "--help".
std::vector<std::string> OptionNames(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
    for (const std::string& name : option->get_snames()) names.push_back("-" + name);
  }
  return names;
}

}  // namespace

std::optional<std::string> UnknownWordMessage(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2) return std::nullopt;
  const std::string_view first = argv[1];
  if (first.empty() || first.front() == '-') return std::nullopt;
  std::vector<std::string> commands;
  const CLI::App* command = nullptr;
  for (const CLI::App* subcommand : app.get_subcommands({})) {
    commands.push_back(subcommand->get_name());
    if (subcommand->get_name() == first) command = subcommand;
  }
  if (command == nullptr) {
    return "unknown command '" + std::string(first) + "'" + sema::SuggestionSuffix(first, commands) +
           " (commands: " + JoinedNames(commands) + ")";
  }
  const std::vector<std::string> options = OptionNames(*command);
  for (int i = 2; i < argc; ++i) {
    const std::string_view word = argv[i];
    if (word == "--") break;
    if (word.size() < 2 || word.front() != '-' || (word[1] >= '0' && word[1] <= '9') || word[1] == '.') continue;
    const std::string_view name = word.substr(0, word.find('='));
    bool known = false;
    for (const std::string& option : options) known = known || option == name;
    if (!known) {
      return "unknown option '" + std::string(name) + "' of 'cdpm " + command->get_name() + "'" +
             sema::SuggestionSuffix(name, options) + " (see 'cdpm " + command->get_name() + " --help')";
    }
  }
  return std::nullopt;
}

}  // namespace cdpm::driver
