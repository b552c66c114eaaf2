#include "compiler/sema/global_scope.h"

#include "compiler/sema/builtins.h"

namespace cdpm::sema {
namespace {

// Adds `entry` under `name` unless the name is taken; returns the first definition's span otherwise.
template <typename Entry, typename SpanOf>
void AddNamed(NamedTable<Entry>& table, const ast::Identifier& name, Entry entry, SpanOf span_of,
              DiagnosticId duplicate, DiagnosticEngine& diagnostics) {
  auto [it, inserted] = table.index.try_emplace(name.text, static_cast<std::uint32_t>(table.entries.size()));
  if (!inserted) {
    diagnostics.Emit(name.span, duplicate, name.text)
        .Note(span_of(table.entries[it->second]), DiagnosticId::NoteFirstDefinition, name.text);
    return;
  }
  table.entries.push_back(entry);
}

}  // namespace

void GlobalScope::AddModule(const SourceModule& source, DiagnosticEngine& diagnostics) {
  const ast::Module& module = *source.module;
  for (const ast::Function& function : module.functions) {
    if (IsBuiltinName(function.name.text)) {
      diagnostics.Emit(function.name.span, DiagnosticId::FunctionRedefinesBuiltin, function.name.text);
      continue;
    }
    AddNamed(functions_, function.name, FunctionEntry{&module, &function, true},
             [](const FunctionEntry& first) { return first.function->name.span; }, DiagnosticId::DuplicateFunction,
             diagnostics);
  }
  for (const ast::Model& model : module.models) {
    AddNamed(models_, model.name, ModelEntry{&module, &model, source.in_main_file},
             [](const ModelEntry& first) { return first.model->name.span; }, DiagnosticId::DuplicateModel,
             diagnostics);
  }
  for (const ast::Application& application : module.applications) {
    AddNamed(applications_, application.name, ApplicationEntry{&module, &application, source.in_main_file},
             [](const ApplicationEntry& first) { return first.application->name.span; },
             DiagnosticId::DuplicateApplication, diagnostics);
  }
  for (const ast::System& system : module.systems) {
    AddNamed(systems_, system.name, SystemEntry{&module, &system, source.in_main_file},
             [](const SystemEntry& first) { return first.system->name.span; }, DiagnosticId::DuplicateSystem,
             diagnostics);
  }
}

}  // namespace cdpm::sema
