#include "compiler/sema/load_program.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unordered_map>
#include <vector>

#include "compiler/parse/parser.h"
#include "compiler/parse/utf8.h"
#include "compiler/sema/follow_on_errors.h"
#include "compiler/sema/limits.h"
#include "compiler/sema/resolve_program.h"

namespace cdpm::sema {
namespace {

namespace fs = std::filesystem;

std::string DefaultStdlibDir(const LoadOptions& options) {
  if (!options.stdlib_dir.empty()) return options.stdlib_dir;
  if (const char* from_environment = std::getenv("CDPM_STDLIB"); from_environment && *from_environment) {
    return from_environment;
  }
  return CDPM_STDLIB_DIR;
}

bool IsStdlibPath(std::string_view path) { return path.substr(0, 4) == "std/"; }

bool HasCdpmExtension(std::string_view path) {
  constexpr std::string_view kExtension = ".cdpm";
  return path.size() > kExtension.size() && path.substr(path.size() - kExtension.size()) == kExtension;
}

constexpr std::string_view kTooLarge = "the file is larger than the 64 MiB limit for source files";

enum class LoadState : std::uint8_t { Loading, Loaded };

// The absolute path with every symbolic link followed (as far as it exists).
fs::path Canonical(const fs::path& path) {
  std::error_code error;
  fs::path absolute = fs::absolute(path, error);
  if (error) return path.lexically_normal();
  fs::path canonical = fs::weakly_canonical(absolute, error);
  return error ? absolute.lexically_normal() : canonical;
}

// Whether `path` is `folder` or lies below it; both canonical.
bool IsUnder(const fs::path& path, const fs::path& folder) {
  auto [folder_end, path_at] = std::mismatch(folder.begin(), folder.end(), path.begin(), path.end());
  if (folder_end == folder.end()) return true;
  // A folder path that ends in a separator has one empty last element.
  return std::next(folder_end) == folder.end() && folder_end->empty();
}

// Where an import may read: the main file's folder tree, the -I folders and the stdlib.
struct ImportFolders {
  fs::path main;
  std::vector<fs::path> extra;  // -I, in search order
  fs::path stdlib;

  bool Allows(const fs::path& canonical) const {
    if (IsUnder(canonical, main) || IsUnder(canonical, stdlib)) return true;
    return std::any_of(extra.begin(), extra.end(), [&](const fs::path& folder) { return IsUnder(canonical, folder); });
  }
};

// The file an import names.
struct ResolvedImport {
  std::string path;  // as shown in diagnostics (lexically normal)
  fs::path canonical;
};

// Loads a file and, depth first, everything it imports. Each file is parsed
// once, however many times it is imported.
class ProgramLoader {
 public:
  ProgramLoader(SourceManager& sources, DiagnosticEngine& diagnostics, ImportFolders folders)
      : sources_(sources), diagnostics_(diagnostics), folders_(std::move(folders)) {}

  void LoadMain(const std::string& path) { Load(path, Canonical(path), nullptr); }

  // Whether a file could not be found, read or imported (errors besides syntax errors).
  bool failed_to_load() const { return diagnostics_.error_count() > syntax_errors_; }

  std::vector<SourceModule> modules() const {
    std::vector<SourceModule> modules;
    for (std::size_t i = 0; i < modules_.size(); ++i) modules.push_back({&modules_[i], i == 0});
    return modules;
  }

 private:
  // `import` is null for the main file.
  void Load(const std::string& path, const fs::path& canonical, const ast::Import* import) {
    SourceSpan import_span = import ? import->span : SourceSpan{};
    std::string key = canonical.string();
    if (auto it = states_.find(key); it != states_.end()) {
      if (it->second == LoadState::Loading) ReportCycle(key, import_span);
      return;
    }
    std::optional<std::string> text = Read(path, import);
    if (!text) return;
    if (import && !IsText(*text, path, import_span)) return;
    states_.emplace(key, LoadState::Loading);
    path_.push_back({key, path});
    FileId file = sources_.AddFile(path, std::move(*text));
    const std::size_t errors_before = diagnostics_.error_count();
    modules_.push_back(parse::Parse(sources_, file, diagnostics_));
    syntax_errors_ += diagnostics_.error_count() - errors_before;
    const ast::Module& module = modules_.back();
    for (const ast::Import& import : module.imports) {
      if (std::optional<ResolvedImport> resolved = Resolve(path, import)) Load(resolved->path, resolved->canonical, &import);
    }
    path_.pop_back();
    states_[key] = LoadState::Loaded;
  }

  // As a C compiler looks for #include "...": relative to the importing file,
  // then below each -I folder in order; "std/..." in the stdlib. A file found
  // outside the folders imports may read is refused, never read.
  std::optional<ResolvedImport> Resolve(const std::string& importer, const ast::Import& import) {
    const std::string& imported = import.path;
    fs::path imported_path(imported);
    std::error_code error;
    if (IsStdlibPath(imported)) {
      fs::path path = (folders_.stdlib / imported).lexically_normal();
      fs::path canonical = Canonical(path);
      if (!IsUnder(canonical, folders_.stdlib)) {
        diagnostics_.Emit(import.span, DiagnosticId::ImportOutsideStdlib, imported, folders_.stdlib.string());
        return std::nullopt;
      }
      return CheckExtension(import, {path.string(), canonical});
    }
    if (imported_path.is_absolute()) {
      fs::path path = imported_path.lexically_normal();
      fs::path canonical = Canonical(path);
      if (!folders_.Allows(canonical)) {
        EmitOutsideFolders(import, path, canonical);
        return std::nullopt;
      }
      return CheckExtension(import, {path.string(), canonical});
    }
    if (!HasCdpmExtension(imported)) return CheckExtension(import, {});
    std::vector<fs::path> candidates = {(fs::path(importer).parent_path() / imported_path).lexically_normal()};
    for (const fs::path& folder : folders_.extra) candidates.push_back((folder / imported_path).lexically_normal());
    std::optional<ResolvedImport> refused;
    for (const fs::path& candidate : candidates) {
      fs::path canonical = Canonical(candidate);
      if (!folders_.Allows(canonical)) {
        if (!refused) refused = ResolvedImport{candidate.string(), canonical};
        continue;
      }
      if (fs::exists(candidate, error)) return CheckExtension(import, {candidate.string(), canonical});
    }
    if (refused) {
      EmitOutsideFolders(import, refused->path, refused->canonical);
      return std::nullopt;
    }
    std::string looked_for = candidates[0].string();
    for (std::size_t i = 1; i < candidates.size(); ++i) looked_for += "', '" + candidates[i].string();
    diagnostics_.Emit(import.span, DiagnosticId::ImportNotFound, imported, looked_for);
    return std::nullopt;
  }

  // The folder to add with -I is named as the import spells it, or where the
  // symbolic link that leads out points.
  void EmitOutsideFolders(const ast::Import& import, const fs::path& path, const fs::path& canonical) {
    std::error_code error;
    bool through_link = canonical != fs::absolute(path, error).lexically_normal();
    std::string link = through_link ? fmt::format(": it leads to '{}'", canonical.string()) : "";
    fs::path folder = (through_link ? canonical : path).parent_path();
    diagnostics_.Emit(import.span, DiagnosticId::ImportOutsideFolders, import.path, link,
                      folder.empty() ? "." : folder.string());
  }

  std::optional<ResolvedImport> CheckExtension(const ast::Import& import, ResolvedImport resolved) {
    if (HasCdpmExtension(import.path)) return resolved;
    diagnostics_.Emit(import.span, DiagnosticId::ImportNotCdpmFile, import.path);
    return std::nullopt;
  }

  // An imported file must be UTF-8 text without NUL bytes; one that is not is
  // refused before it is parsed, so that none of its bytes is ever quoted.
  bool IsText(const std::string& text, const std::string& path, SourceSpan import_span) {
    const char* begin = text.data();
    const char* end = begin + text.size();
    const char* nul = std::find(begin, end, '\0');
    const char* invalid = parse::FindInvalidUtf8(begin, nul);
    if (invalid == end) return true;
    std::string_view what = invalid == nul ? "a NUL byte" : "a byte that is not UTF-8";
    diagnostics_.Emit(import_span, DiagnosticId::ImportNotText, path, what, invalid - begin);
    return false;
  }

  std::optional<std::string> Read(const std::string& path, const ast::Import* import) {
    SourceSpan import_span = import ? import->span : SourceSpan{};
    std::error_code error;
    if (import && !fs::exists(path, error)) {
      diagnostics_.Emit(import_span, DiagnosticId::ImportNotFound, import->path, path);
      return std::nullopt;
    }
    if (fs::is_directory(path, error)) {
      EmitCannotRead(path, import_span, "it is a directory");
      return std::nullopt;
    }
    if (std::uintmax_t size = fs::file_size(path, error); !error && size > kMaxSourceFileBytes) {
      EmitCannotRead(path, import_span, kTooLarge);
      return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      EmitCannotRead(path, import_span, std::strerror(errno));
      return std::nullopt;
    }
    // Read in bounded pieces: a device such as /dev/zero has no size and never ends.
    std::string contents;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
      contents.append(buffer, static_cast<std::size_t>(in.gcount()));
      if (contents.size() > kMaxSourceFileBytes) {
        EmitCannotRead(path, import_span, kTooLarge);
        return std::nullopt;
      }
    }
    return contents;
  }

  void EmitCannotRead(const std::string& path, SourceSpan import_span, std::string_view reason) {
    diagnostics_.Emit(import_span, DiagnosticId::CannotReadFile, path, reason);
  }

  void ReportCycle(const std::string& key, SourceSpan import_span) {
    std::size_t start = 0;
    while (path_[start].key != key) ++start;
    std::string text;
    for (std::size_t i = start; i < path_.size(); ++i) text += path_[i].shown + " -> ";
    text += path_[start].shown;
    diagnostics_.Emit(import_span, DiagnosticId::ImportCycle, text);
  }

  struct OpenFile {
    std::string key;    // canonical path
    std::string shown;  // as the import chain spelled it
  };

  SourceManager& sources_;
  DiagnosticEngine& diagnostics_;
  ImportFolders folders_;
  std::deque<ast::Module> modules_;  // a deque keeps modules in place while more are loaded
  std::unordered_map<std::string, LoadState> states_;
  std::vector<OpenFile> path_;
  std::size_t syntax_errors_ = 0;
};

// Resolves modules with syntax errors and passes on what the skipped text does not explain.
void ReportErrorsAfterSyntaxErrors(const std::vector<SourceModule>& modules, const SkippedText& skipped,
                                   DiagnosticEngine& diagnostics) {
  DiagnosticEngine resolution(diagnostics.sources());
  ResolveProgram(modules, resolution);
  for (const Diagnostic& diagnostic : resolution.diagnostics()) {
    if (diagnostic.id != DiagnosticId::TooManyErrors && !skipped.Explains(diagnostic)) diagnostics.PassOn(diagnostic);
  }
}

}  // namespace

std::optional<ir::Program> LoadProgram(const std::string& path, SourceManager& sources, DiagnosticEngine& diagnostics,
                                       const LoadOptions& options) {
  ImportFolders folders{Canonical(fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path()), {}, Canonical(DefaultStdlibDir(options))};
  for (const std::string& folder : options.import_dirs) folders.extra.push_back(Canonical(folder));
  ProgramLoader loader(sources, diagnostics, std::move(folders));
  loader.LoadMain(path);
  std::vector<SourceModule> modules = loader.modules();
  if (modules.empty()) return std::nullopt;
  if (diagnostics.has_errors()) {
    // A file that could not be read, or a whole item the parser skipped,
    // leaves too much unknown to resolve the rest usefully.
    const SkippedText skipped(sources, modules);
    if (loader.failed_to_load() || skipped.skipped_top_level_item()) return std::nullopt;
    ReportErrorsAfterSyntaxErrors(modules, skipped, diagnostics);
    return std::nullopt;
  }
  ir::Program program = ResolveProgram(modules, diagnostics);
  if (diagnostics.has_errors()) return std::nullopt;
  return program;
}

}  // namespace cdpm::sema
