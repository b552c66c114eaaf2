#pragma once

// The embedding API: load a .cdpm file, look at what it declares, run a model
// or an application with values set from the program, and read the results.
// Standard headers only; everything else stays behind the Project.
//
//   cdpm::Project project;
//   if (!project.Load("decay.cdpm")) { std::cerr << project.DiagnosticsText(); return 1; }
//   cdpm::RunSettings settings;
//   settings.params = {{"k", 2.0}};
//   std::optional<cdpm::Results> results = project.Run(settings);

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cdpm {

struct RunSettings {
  std::string model;  // a model to run in the default application
  std::string app;    // or an application; neither: the file's only one
  std::string solver;  // an algorithm replacing the application's of its kind
  std::vector<std::pair<std::string, double>> params;      // [COMPONENT.]NAME = value
  std::vector<std::pair<std::string, double>> properties;  // integrator properties, such as RelativeTolerance
  std::optional<double> stop, step, fs, output_step;
};

struct Results {
  std::vector<std::string> columns;       // "time" first, then the result columns
  std::vector<std::vector<double>> rows;  // one per output instant, one value per column
};

// Called at every output instant with the row's values, columns as in Results; false stops the run.
using RowCallback = std::function<bool(const std::vector<double>& row)>;

class Project {
 public:
  explicit Project(std::vector<std::string> import_paths = {});
  ~Project();
  Project(const Project&) = delete;
  Project& operator=(const Project&) = delete;

  // Reads `path` and its imports; false when it has errors (see DiagnosticsText).
  bool Load(const std::string& path);

  std::vector<std::string> Models() const;        // of the loaded file itself
  std::vector<std::string> Applications() const;
  std::vector<std::string> Components(const std::string& application) const;
  std::vector<std::string> Parameters(const std::string& model) const;

  // Compiles, links and runs; nothing after a problem (see DiagnosticsText).
  // With `on_row` the rows go to it instead of into the Results.
  std::optional<Results> Run(const RunSettings& settings, const RowCallback& on_row = {});

  // Every diagnostic so far, as `cdpm` prints them.
  std::string DiagnosticsText() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace cdpm
