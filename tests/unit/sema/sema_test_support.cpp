#include "tests/unit/sema/sema_test_support.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "compiler/diagnostics/diagnostics.h"

namespace cdpm::sema::testing {
namespace {

namespace fs = std::filesystem;

std::string FreshDirectory() {
  static std::atomic<int> counter{0};
  fs::path directory = fs::temp_directory_path() /
                       ("cdpm-sema-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(directory);
  fs::create_directories(directory);
  return directory.string();
}

std::string Located(const SourceManager& sources, SourceSpan span, const std::string& message) {
  if (!span.valid()) return message;
  LineColumn where = sources.ResolveBegin(span);
  return std::to_string(where.line) + ":" + std::to_string(where.column) + ": " + message;
}

double Leaf(const std::vector<double>& values, std::uint32_t index) { return index < values.size() ? values[index] : 0; }

}  // namespace

const ir::ResolvedModel& LoadResult::model(const std::string& name) const {
  for (const ir::ResolvedModel& model : program.value().models) {
    if (model.name == name) return model;
  }
  throw std::out_of_range("no model " + name);
}

const ir::Application& LoadResult::application(const std::string& name) const {
  for (const ir::Application& application : program.value().applications) {
    if (application.name == name) return application;
  }
  throw std::out_of_range("no application " + name);
}

LoadResult LoadFiles(const std::map<std::string, std::string>& files, const std::string& main, LoadOptions options,
                     const std::string& stdlib_subdirectory) {
  LoadResult result;
  result.directory = FreshDirectory();
  if (!stdlib_subdirectory.empty()) options.stdlib_dir = (fs::path(result.directory) / stdlib_subdirectory).string();
  for (const auto& [path, text] : files) {
    fs::path full = fs::path(result.directory) / path;
    fs::create_directories(full.parent_path());
    std::ofstream(full) << text;
  }
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  result.program = LoadProgram((fs::path(result.directory) / main).string(), sources, diagnostics, options);
  for (const Diagnostic& diagnostic : diagnostics.diagnostics()) {
    std::string text = Located(sources, diagnostic.span, diagnostic.message);
    (diagnostic.severity == Severity::Error ? result.errors : result.warnings).push_back(text);
    for (const DiagnosticNote& note : diagnostic.notes) result.notes.push_back(Located(sources, note.span, note.message));
  }
  fs::remove_all(result.directory);
  return result;
}

LoadResult LoadSource(const std::string& text) { return LoadFiles({{"main.cdpm", text}}); }

double Evaluate(const ir::ResolvedModel& model, ir::ExprId expr, const LeafValues& values) {
  const ir::Node& node = model.graph.node(expr);
  switch (node.op) {
    case ir::Op::Constant: return node.value;
    case ir::Op::Time: return values.time;
    case ir::Op::Parameter: return Leaf(values.parameters, node.index);
    case ir::Op::Input: return Leaf(values.inputs, node.index);
    case ir::Op::State: return Leaf(values.states, node.index);
    case ir::Op::Algebraic: return Leaf(values.algebraics, node.index);
    case ir::Op::Derivative: return Leaf(values.derivatives, node.index);
    case ir::Op::Defined: return Leaf(values.defined, node.index);
#include "compiler/ir/operation_cases.inc"
      break;
  }
  double operands[3] = {0, 0, 0};
  for (int i = 0; i < ir::Arity(node.op); ++i) operands[i] = Evaluate(model, node.operands[i], values);
  return ir::Apply(node.op, operands[0], operands[1], operands[2]);
}

}  // namespace cdpm::sema::testing
