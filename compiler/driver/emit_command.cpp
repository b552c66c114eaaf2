// `cdpm emit FILE [--model NAME] [--solver-type Auto|ODE|DAE] (--llvm | --asm | --obj OUT.o)`:
// compile one model ahead of time, in the form its SolverType gives it.
// --llvm and --asm print to standard output; --obj writes an object file
// exporting the C ABI documented in docs/abi.md.

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "compiler/analysis/analyse.h"
#include "compiler/jit/emit_native.h"
#include "compiler/diagnostics/render.h"
#include "compiler/driver/command.h"
#include "compiler/driver/console.h"
#include "compiler/driver/solver_type_option.h"
#include "compiler/sema/load_program.h"
#include "runtime/output/replacement_file.h"

namespace cdpm::driver {
namespace {

struct EmitOptions {
  std::string file;
  std::vector<std::string> import_dirs;  // -I
  std::string model;
  std::string solver_type;  // empty: Auto
  bool llvm = false;
  bool assembly = false;
  std::string object;
};

// A usage error of kinds/usage.def, printed; the exit code.
template <typename... Args>
int Refuse(DiagnosticId id, Args&&... args) {
  Report(id, std::forward<Args>(args)...);
  return kExitUsage;
}

// The object file appears whole or not at all: a failed write leaves no truncated object.
int WriteObject(const std::string& path, const std::string& bytes) {
  runtime::ReplacementFile file;
  if (runtime::MaybeRefusal refusal = file.Open(path)) {
    ReportRefusal(*refusal);
    return kExitUsage;
  }
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t written = write(file.fd(), bytes.data() + done, bytes.size() - done);
    if (written < 0 && errno == EINTR) continue;
    if (written < 0) return Refuse(DiagnosticId::CannotWriteFile, path, std::strerror(errno));
    done += static_cast<std::size_t>(written);
  }
  if (runtime::MaybeRefusal refusal = file.Commit()) {
    ReportRefusal(*refusal);
    return kExitUsage;
  }
  return kExitSuccess;
}

// The model to emit, or a usage error naming the choices.
std::optional<std::size_t> ChooseModel(const ir::Program& program, const EmitOptions& options,
                                       DiagnosticEngine& diagnostics) {
  std::vector<std::size_t> candidates;
  std::string names;
  for (std::size_t k = 0; k < program.models.size(); ++k) {
    const ir::ResolvedModel& model = program.models[k];
    if (!options.model.empty() && model.name == options.model) return k;
    if (!model.in_main_file) continue;
    candidates.push_back(k);
    names += (names.empty() ? "'" : ", '") + model.name + "'";
  }
  if (!options.model.empty()) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::NoSuchModelToEmit, options.model, options.file,
                     names.empty() ? "" : "; models: " + names);
    return std::nullopt;
  }
  if (candidates.size() == 1) return candidates.front();
  if (candidates.empty()) {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::NoModelToEmit, options.file);
  } else {
    diagnostics.Emit(SourceSpan{}, DiagnosticId::SeveralModelsToEmit, options.file, names);
  }
  return std::nullopt;
}

int RunEmit(const EmitOptions& options) {
  int outputs = (options.llvm ? 1 : 0) + (options.assembly ? 1 : 0) + (options.object.empty() ? 0 : 1);
  if (outputs != 1) return Refuse(DiagnosticId::ChooseOneEmitOutput);
  std::optional<ir::SolverType> solver_type =
      options.solver_type.empty() ? ir::SolverType::Auto : ParseSolverType(options.solver_type);
  if (!solver_type) return Refuse(DiagnosticId::BadSolverType, options.solver_type);
  std::error_code filesystem_error;
  if (!std::filesystem::is_regular_file(options.file, filesystem_error))
    return Refuse(DiagnosticId::CannotReadFile, options.file, "no such file");

  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  auto report = [&] { RenderDiagnostics(diagnostics); };
  std::optional<ir::Program> program = sema::LoadProgram(options.file, sources, diagnostics, {{}, options.import_dirs});
  if (!program) {
    report();
    return kExitModelErrors;
  }
  std::optional<std::size_t> chosen = ChooseModel(*program, options, diagnostics);
  if (!chosen) {
    report();
    return kExitUsage;
  }
  const ir::ResolvedModel& model = program->models[*chosen];
  std::optional<analysis::AnalysedModel> analysed = analysis::Analyse(model, *solver_type, diagnostics);
  if (!analysed) {
    report();
    return kExitModelErrors;
  }
  jit::NativeOutput kind = options.llvm       ? jit::NativeOutput::LlvmIr
                               : options.assembly ? jit::NativeOutput::Assembly
                                                  : jit::NativeOutput::Object;
  llvm::Expected<std::string> emitted = jit::EmitNative(*analysed, kind, &diagnostics.sources());
  if (!emitted) {
    diagnostics.Emit(model.span, DiagnosticId::CannotCompileModel, model.name, llvm::toString(emitted.takeError()));
    report();
    return kExitModelErrors;
  }
  report();
  if (options.object.empty()) return WriteStandardOutput(*emitted) ? kExitSuccess : kExitUsage;
  return WriteObject(options.object, *emitted);
}

void InstallEmit(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<EmitOptions>();
  CLI::App* command = app.add_subcommand("emit", "Compile a model ahead of time to LLVM IR, assembly or an object file");
  command->add_option("FILE", options->file, "the .cdpm file")->required();
  AddImportPathOption(*command, options->import_dirs);
  command->add_option("--model", options->model, "the model to compile (needed when the file has several)");
  AddSolverTypeOption(*command, options->solver_type);
  CLI::Option* llvm = command->add_flag("--llvm", options->llvm, "print the LLVM IR");
  CLI::Option* assembly = command->add_flag("--asm", options->assembly, "print the assembly for this machine");
  CLI::Option* object =
      command->add_option("--obj", options->object, "write an object file exporting cdpm_<Model>_ode_rhs and the rest");
  llvm->excludes(assembly)->excludes(object);
  assembly->excludes(object);
  command->callback([options, &exit_code] { exit_code = RunEmit(*options); });
}

const CommandRegistrar registrar(30, InstallEmit);

}  // namespace
}  // namespace cdpm::driver
