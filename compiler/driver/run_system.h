#pragma once

// `cdpm run FILE --system NAME`: a system of applications linked, run by the
// SystemRunner on threads of this process or, under mpirun, over its ranks,
// and reported on rank 0.

#include <string>

#include "compiler/diagnostics/diagnostics.h"
#include "compiler/driver/run_support.h"
#include "compiler/ir/resolved_model.h"
#include "compiler/link/run_request.h"

namespace cdpm::driver {

// How cdpm was started: by mpirun (its environment says so), as which rank of how many.
struct Launch {
  bool mpirun = false;
  int rank = 0;
  int size = 1;
};
Launch DetectLaunch();

// -o FILE with `member` inserted before its extension: lab.csv, plant -> lab.plant.csv.
std::string SplitResultsPath(const std::string& output, const std::string& member);

// Links, runs and reports `system`; the exit code. Diagnostics go through `printer`.
int RunSystem(const RunOptions& options, const Launch& launch, const ir::Program& program, const ir::System& system,
              const link::RunOverrides& request, DiagnosticEngine& diagnostics, DiagnosticPrinter& printer);

}  // namespace cdpm::driver
