// `cdpm solvers [--json]`: CDPSim's table of integration algorithms, generated
// from the registry's metadata.

#include <algorithm>
#include <sstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "compiler/driver/command.h"
#include "compiler/driver/console.h"
#include "runtime/catalogue/algorithm_table.h"
#include "runtime/catalogue/algorithm_catalogue.h"

namespace cdpm::driver {
namespace {

using runtime::AlgorithmInfo;

// A pipe table, each column as wide as its widest cell.
void PrintTable(const std::vector<std::vector<std::string>>& rows, std::ostream& out) {
  std::vector<std::size_t> widths(rows.front().size(), 0);
  for (const auto& row : rows) {
    for (std::size_t column = 0; column < row.size(); ++column) {
      widths[column] = std::max(widths[column], row[column].size());
    }
  }
  auto print_row = [&](const std::vector<std::string>& row) {
    out << '|';
    for (std::size_t column = 0; column < row.size(); ++column) {
      out << ' ' << row[column] << std::string(widths[column] - row[column].size(), ' ') << " |";
    }
    out << '\n';
  };
  print_row(rows.front());
  out << '|';
  for (std::size_t width : widths) out << std::string(width + 2, '-') << '|';
  out << '\n';
  for (std::size_t i = 1; i < rows.size(); ++i) print_row(rows[i]);
}

nlohmann::json AlgorithmJson(const AlgorithmInfo& info) {
  nlohmann::json properties = nlohmann::json::array();
  for (runtime::PropertyId id : info.properties) properties.push_back(std::string(runtime::PropertyName(id)));
  return {
      {"name", info.name},
      {"library", info.library},
      {"kind", runtime::KindText(info.kind)},
      {"order", info.OrderText()},
      {"min_order", info.min_order},
      {"max_order", info.max_order},
      {"concept", info.implicit ? "Implicit" : "Explicit"},
      {"internal_state", info.internal_state},
      {"dense_output", info.dense_output},
      {"error_estimation", info.error_estimation},
      {"error_estimate_order", info.error_estimate_order == 0 ? nlohmann::json() : nlohmann::json(info.error_estimate_order)},
      {"error_estimation_text", runtime::ErrorEstimationText(info)},
      {"uses_jacobian", info.uses_jacobian},
      {"cpu_usage", info.cpu_usage},
      {"properties", properties},
      {"usage", info.usage},
  };
}

int PrintSolvers(bool json) {
  const std::vector<const AlgorithmInfo*> algorithms = runtime::AlgorithmCatalogue::Instance().All();
  if (json) {
    nlohmann::json list = nlohmann::json::array();
    for (const AlgorithmInfo* info : algorithms) list.push_back(AlgorithmJson(*info));
    return WriteStandardOutput(nlohmann::json{{"algorithms", list}}.dump(2) + '\n') ? kExitSuccess : kExitUsage;
  }
  std::vector<std::vector<std::string>> rows = {runtime::AlgorithmTableHeader()};
  for (const AlgorithmInfo* info : algorithms) rows.push_back(runtime::AlgorithmTableRow(*info));
  std::ostringstream table;
  PrintTable(rows, table);
  return WriteStandardOutput(table.str()) ? kExitSuccess : kExitUsage;
}

void InstallSolvers(CLI::App& app, int& exit_code) {
  CLI::App* command = app.add_subcommand("solvers", "List the integration algorithms and their properties");
  auto json = std::make_shared<bool>(false);
  command->add_flag("--json", *json, "Print the table as JSON");
  command->callback([json, &exit_code] { exit_code = PrintSolvers(*json); });
}

const CommandRegistrar registrar(40, InstallSolvers);

}  // namespace
}  // namespace cdpm::driver
