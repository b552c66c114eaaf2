#include "runtime/output/plot_writer.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <iterator>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <optional>

#include <fmt/compile.h>
#include <fmt/format.h>

#include "runtime/output/replacement_file.h"

extern char** environ;

namespace cdpm::runtime {

namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A gnuplot string literal in single quotes, where ' is doubled. gnuplot
// substitutes `command` even inside quotes, and a control character could end
// the command, so those become '?' (column names are identifiers: they have none).
std::string GnuplotString(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    const unsigned char byte = static_cast<unsigned char>(c);
    quoted += byte < 0x20 || byte == 0x7f || c == '`' ? '?' : c;
    if (c == '\'') quoted += '\'';
  }
  return quoted + "'";
}

// An unnamed temporary file (unlinked as soon as it is made), so nothing is left behind.
class AnonymousFile {
 public:
  AnonymousFile() {
    const char* directory = std::getenv("TMPDIR");
    std::string path = std::string(directory != nullptr && directory[0] != '\0' ? directory : "/tmp") + "/cdpm-plot-XXXXXX";
    fd_ = mkostemp(path.data(), O_CLOEXEC);
    if (fd_ >= 0) unlink(path.c_str());
  }
  ~AnonymousFile() {
    if (fd_ >= 0) close(fd_);
  }
  AnonymousFile(const AnonymousFile&) = delete;
  AnonymousFile& operator=(const AnonymousFile&) = delete;
  int fd() const { return fd_; }

  // Writes all of `text` and rewinds; false on failure.
  bool WriteAll(const std::string& text) const {
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t written = write(fd_, text.data() + done, text.size() - done);
      if (written < 0 && errno == EINTR) continue;
      if (written < 0) return false;
      done += static_cast<std::size_t>(written);
    }
    return lseek(fd_, 0, SEEK_SET) == 0;
  }

 private:
  int fd_ = -1;
};

// Runs gnuplot reading `script_fd` and writing to `output_fd`; the error text, or empty on success.
std::string RunGnuplot(int script_fd, int output_fd) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, script_fd, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, output_fd, STDOUT_FILENO);
  // cdpm ignores SIGPIPE and may block signals; gnuplot gets the defaults.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults, none;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  char program[] = "gnuplot";
  char* argv[] = {program, nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, program, &actions, &attributes, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) return std::string("cannot run gnuplot: ") + std::strerror(spawned) + "; install gnuplot-nox";
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return std::string("cannot wait for gnuplot: ") + std::strerror(errno);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return "gnuplot failed to draw the plot";
  return {};
}

}  // namespace

PlotWriter::PlotWriter(std::string path, std::vector<std::size_t> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {}

std::string PlotWriter::CheckFileName(const std::string& path) {
  if (EndsWith(path, ".svg") || EndsWith(path, ".png")) return {};
  return "the plot file '" + path + "' must end in .svg or .png";
}

void PlotWriter::OnStart(const ResultLayout& layout, double) {
  layout_ = &layout;
  if (columns_.empty()) {
    for (std::size_t i = 0; i < layout.names.size(); ++i) columns_.push_back(i);
  }
}

bool PlotWriter::OnRow(double time) {
  rows_.push_back(time);
  for (std::size_t column : columns_) rows_.push_back(*layout_->values[column]);
  return true;
}

// The rows are a datablock: numbers, which can never read as its end marker.
std::string PlotWriter::Script() const {
  const bool svg = EndsWith(path_, ".svg");
  std::string script = svg ? "set terminal svg size 960,540 dynamic background rgb 'white'\n"
                           : "set terminal pngcairo size 960,540\n";
  script += "set datafile separator ','\nset key outside right\nset grid\nset xlabel 'time, s'\n";
  script += "$cdpm_rows << EOD\n";
  const std::size_t width = columns_.size() + 1;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    fmt::format_to(std::back_inserter(script), FMT_COMPILE("{}"), rows_[i]);  // shortest round trip, as in the CSV
    script += (i + 1) % width == 0 ? '\n' : ',';
  }
  script += "EOD\nplot ";
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) script += ", ";
    script += fmt::format("$cdpm_rows using 1:{} with lines title {} noenhanced", i + 2,
                          GnuplotString(layout_->names[columns_[i]]));
  }
  return script + "\n";
}

bool PlotWriter::OnEnd(const RunOutcome&) {
  if (layout_ == nullptr || columns_.empty()) {
    error_ = "nothing to plot: the model has no result columns";
    return false;
  }
  const std::string cannot = "cannot draw '" + path_ + "': ";
  AnonymousFile script;
  if (script.fd() < 0 || !script.WriteAll(Script())) {
    error_ = cannot + "cannot write gnuplot's script to a temporary file: " + std::strerror(errno);
    return false;
  }
  ReplacementFile plot;
  if (MaybeRefusal refusal = plot.Open(path_)) {
    error_ = "cannot write the plot to '" + path_ + "': " +
             (refusal->kind == RefusalKind::OutputIsDirectory ? "it is a directory" : refusal->reason);
    return false;
  }
  error_ = RunGnuplot(script.fd(), plot.fd());
  struct stat drawn{};
  if (error_.empty() && (fstat(plot.fd(), &drawn) != 0 || (plot.regular() && drawn.st_size == 0))) {
    error_ = "gnuplot wrote nothing";
  }
  if (error_.empty()) {
    if (MaybeRefusal refusal = plot.Commit()) error_ = refusal->reason;
  }
  if (!error_.empty()) error_ = cannot + error_;
  return error_.empty();
}

}  // namespace cdpm::runtime
