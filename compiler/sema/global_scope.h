#pragma once

// The names every file of a program shares: functions, models,
// applications and systems, visible across a file and its imports regardless of order.

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "compiler/ast/ast.h"
#include "compiler/diagnostics/diagnostics.h"
#include "compiler/sema/model_scope.h"

namespace cdpm::sema {

struct SourceModule {
  const ast::Module* module = nullptr;
  bool in_main_file = false;
};

struct FunctionEntry {
  const ast::Module* module = nullptr;
  const ast::Function* function = nullptr;
  bool usable = true;  // false when recursive or when its body has errors
};

struct ModelEntry {
  const ast::Module* module = nullptr;
  const ast::Model* model = nullptr;
  bool in_main_file = false;
};

struct ApplicationEntry {
  const ast::Module* module = nullptr;
  const ast::Application* application = nullptr;
  bool in_main_file = false;
};

struct SystemEntry {
  const ast::Module* module = nullptr;
  const ast::System* system = nullptr;
  bool in_main_file = false;
};

// A table of named entries that reports a second definition of a name.
template <typename Entry>
struct NamedTable {
  std::vector<Entry> entries;
  StringMap<std::uint32_t> index;

  const Entry* Find(std::string_view name) const {
    auto it = index.find(name);
    return it == index.end() ? nullptr : &entries[it->second];
  }
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& [name, position] : index) names.push_back(name);
    return names;
  }
};

class GlobalScope {
 public:
  // Registers a module's definitions; duplicates are reported with a note at the first.
  void AddModule(const SourceModule& source, DiagnosticEngine& diagnostics);

  NamedTable<FunctionEntry>& functions() { return functions_; }
  const NamedTable<FunctionEntry>& functions() const { return functions_; }
  const NamedTable<ModelEntry>& models() const { return models_; }
  const NamedTable<ApplicationEntry>& applications() const { return applications_; }
  const NamedTable<SystemEntry>& systems() const { return systems_; }
  std::int64_t FunctionIndex(const FunctionEntry* entry) const { return entry - functions_.entries.data(); }

 private:
  NamedTable<FunctionEntry> functions_;
  NamedTable<ModelEntry> models_;
  NamedTable<ApplicationEntry> applications_;
  NamedTable<SystemEntry> systems_;
};

}  // namespace cdpm::sema
