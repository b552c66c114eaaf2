#include "compiler/driver/solver_type_option.h"

#include <map>

namespace cdpm::driver {

void AddSolverTypeOption(CLI::App& command, std::string& solver_type) {
  command.add_option("--solver-type", solver_type, "SolverType: Auto, ODE or DAE");
}

std::optional<ir::SolverType> ParseSolverType(const std::string& text) {
  static const std::map<std::string, ir::SolverType> kTypes = {
      {"Auto", ir::SolverType::Auto}, {"ODE", ir::SolverType::Ode}, {"DAE", ir::SolverType::Dae}};
  auto type = kTypes.find(text);
  if (type == kTypes.end()) return std::nullopt;
  return type->second;
}

}  // namespace cdpm::driver
