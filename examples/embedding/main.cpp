// A program outside the tree using the embedding API (include/cdpm/cdpm.h):
// loads decay.cdpm, sets k, runs to t = 1 and prints the last row's x.
//   embedding_example FILE K

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cdpm/cdpm.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: embedding_example FILE K\n";
    return 2;
  }
  cdpm::Project project;
  if (!project.Load(argv[1])) {
    std::cerr << project.DiagnosticsText();
    return 1;
  }
  cdpm::RunSettings settings;
  settings.model = "Decay";
  settings.params = {{"k", std::atof(argv[2])}};
  settings.stop = 1;
  const std::optional<cdpm::Results> results = project.Run(settings);
  if (!results || results->rows.empty()) {
    std::cerr << project.DiagnosticsText();
    return 1;
  }
  const std::vector<double>& last = results->rows.back();
  std::printf("%s=%.17g %s=%.17g\n", results->columns[0].c_str(), last[0], results->columns[1].c_str(), last[1]);
  return 0;
}
