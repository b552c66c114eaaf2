#pragma once

// What a caller asks of a run beyond the file: the `cdpm run` options, or the
// embedding API's settings, already parsed into values.

#include <optional>
#include <string>
#include <vector>

#include "compiler/ir/resolved_model.h"

namespace cdpm::link {

struct RunOverrides {
  std::string file;   // as the caller named it, for messages
  std::string model;  // a model to run in the default application
  std::string app;    // the application to run; with `model`, neither: the file's only one
  std::string system;  // the system to run; with `app` and `model`, none: the file's only system, if any
  // In a system: the member this request links, which prefixes the names in its messages.
  std::string member;
  std::string solver;  // an algorithm that replaces the application's of its kind; empty: none
  std::optional<ir::SolverType> solver_type;  // replaces every component's
  // "NAME=VALUE" as written (`true`/`false` for 1/0), checked when linking, in order.
  std::vector<std::string> properties;  // integrator properties, for every algorithm used that has them
  std::vector<std::string> params;      // parameters, start values, input defaults: [COMPONENT.]NAME
  std::optional<double> rtol, atol;     // RelativeTolerance and AbsoluteTolerance, after `properties`
  std::optional<double> stop, step, fs, output_step;
  bool adaptive = false;
  bool realtime = false;
};

}  // namespace cdpm::link
