#include "bench/codegen/bench_models.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "compiler/analysis/analyse.h"
#include "compiler/jit/compile_model.h"
#include "compiler/sema/load_program.h"

namespace cdpm::bench {

std::string HiresSource() {
  return R"(model Hires {
  state y1 = 1, y2 = 0, y3 = 0, y4 = 0, y5 = 0, y6 = 0, y7 = 0, y8 = 0.0057;
  equations {
    y1.ddt = -1.71*y1 + 0.43*y2 + 8.32*y3 + 0.0007;
    y2.ddt = 1.71*y1 - 8.75*y2;
    y3.ddt = -10.03*y3 + 0.43*y4 + 0.035*y5;
    y4.ddt = 8.32*y2 + 1.71*y3 - 1.12*y4;
    y5.ddt = -1.745*y5 + 0.43*y6 + 0.43*y7;
    y6.ddt = -280*y6*y8 + 0.69*y4 + 1.71*y5 - 0.43*y6 + 0.69*y7;
    y7.ddt = 280*y6*y8 - 1.81*y7;
    y8.ddt = -y7.ddt;
  }
}
)";
}

std::string PolluSource() {
  return R"(model Pollu {
  const k1 = 0.35, k2 = 26.6, k3 = 1.23e4, k4 = 8.6e-4, k5 = 8.2e-4, k6 = 1.5e4, k7 = 1.3e-4;
  const k8 = 2.4e4, k9 = 1.65e4, k10 = 9.0e3, k11 = 0.022, k12 = 1.2e4, k13 = 1.88, k14 = 1.63e4;
  const k15 = 4.8e6, k16 = 3.5e-4, k17 = 0.0175, k18 = 1.0e8, k19 = 4.44e11, k20 = 1240, k21 = 2.1;
  const k22 = 5.78, k23 = 0.0474, k24 = 1780, k25 = 3.12;
  state y[20] = 0;
  var r[25];
  equations {
    r[0] = k1*y[0];        r[1] = k2*y[1]*y[3];   r[2] = k3*y[4]*y[1];   r[3] = k4*y[6];
    r[4] = k5*y[6];        r[5] = k6*y[6]*y[5];   r[6] = k7*y[8];        r[7] = k8*y[8]*y[5];
    r[8] = k9*y[10]*y[1];  r[9] = k10*y[10]*y[0]; r[10] = k11*y[12];     r[11] = k12*y[9]*y[1];
    r[12] = k13*y[13];     r[13] = k14*y[0]*y[5]; r[14] = k15*y[2];      r[15] = k16*y[3];
    r[16] = k17*y[3];      r[17] = k18*y[15];     r[18] = k19*y[15];     r[19] = k20*y[16]*y[5];
    r[20] = k21*y[18];     r[21] = k22*y[18];     r[22] = k23*y[0]*y[3]; r[23] = k24*y[18]*y[0];
    r[24] = k25*y[19];
    y[0].ddt = -r[0] - r[9] - r[13] - r[22] - r[23] + r[1] + r[2] + r[8] + r[10] + r[11] + r[21] + r[24];
    y[1].ddt = -r[1] - r[2] - r[8] - r[11] + r[0] + r[20];
    y[2].ddt = -r[14] + r[0] + r[16] + r[18] + r[21];
    y[3].ddt = -r[1] - r[15] - r[16] - r[22] + r[14];
    y[4].ddt = -r[2] + r[3] + r[3] + r[5] + r[6] + r[12] + r[19];
    y[5].ddt = -r[5] - r[7] - r[13] - r[19] + r[2] + r[17] + r[17];
    y[6].ddt = -r[3] - r[4] - r[5] + r[12];
    y[7].ddt = r[3] + r[4] + r[5] + r[6];
    y[8].ddt = -r[6] - r[7];
    y[9].ddt = -r[11] + r[6] + r[8];
    y[10].ddt = -r[8] - r[9] + r[7] + r[10];
    y[11].ddt = r[8];
    y[12].ddt = -r[10] + r[9];
    y[13].ddt = -r[12] + r[11];
    y[14].ddt = r[13];
    y[15].ddt = -r[17] - r[18] + r[15];
    y[16].ddt = -r[19];
    y[17].ddt = r[19];
    y[18].ddt = -r[20] - r[21] - r[23] + r[22] + r[24];
    y[19].ddt = -r[24] + r[23];
  }
}
)";
}

std::string ChainSource(int states) {
  return fmt::format(R"(model Chain {{
  const N = {};
  parameter k = 1, c = 0.1;
  state x[N] = 1;
  equations {{
    x[0].ddt = k*(x[1] - 2*x[0]) - c*x[0]*x[0]*x[0];
    for i in 1..N-1 {{
      x[i].ddt = k*(x[i-1] - 2*x[i] + x[i+1]) - c*x[i]*x[i]*x[i];
    }}
    x[N-1].ddt = k*(x[N-2] - 2*x[N-1]) - c*x[N-1]*x[N-1]*x[N-1];
  }}
}}
)",
                     states);
}

namespace {

// x{i}' = -a x{i} + b sin(x{i-1}) + c(i) x{i} x{i-1}, wrapping around at x0.
std::string FlatSource(int states, double (*coefficient)(int)) {
  std::string text = "model Flat {\n  parameter a = 0.5, b = 0.25;\n";
  for (int i = 0; i < states; ++i) text += fmt::format("  state x{} = {};\n", i, 1.0 + i % 7);
  text += "  equations {\n";
  for (int i = 0; i < states; ++i) {
    int previous = (i + states - 1) % states;
    text += fmt::format("    x{}.ddt = -a*x{} + b*sin(x{}) + {:.10g}*x{}*x{};\n", i, i, previous, coefficient(i), i,
                        previous);
  }
  text += "  }\n}\n";
  return text;
}

}  // namespace

std::string FlatSource(int states) {
  return FlatSource(states, [](int) { return 0.001; });
}

std::string DistinctFlatSource(int states) {
  return FlatSource(states, [](int i) { return 0.001 + 1e-8 * i; });
}

namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

runtime::CompiledModel CompileSource(const std::string& source, StageSeconds* seconds, unsigned threads, int level,
                                     bool jacobians) {
  StageSeconds local;
  StageSeconds& stage = seconds ? *seconds : local;
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / fmt::format("cdpm_bench_{}_{}.cdpm", getpid(), source.size());
  std::ofstream(path) << source;

  const std::clock_t cpu_start = std::clock();
  auto start = std::chrono::steady_clock::now();
  SourceManager sources;
  DiagnosticEngine diagnostics(sources);
  std::optional<ir::Program> program = sema::LoadProgram(path.string(), sources, diagnostics);
  std::filesystem::remove(path);
  if (!program || program->models.size() != 1) throw std::runtime_error("benchmark model does not load");
  stage.front_end = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  std::optional<analysis::AnalysedModel> analysed =
      analysis::Analyse(program->models.front(), ir::SolverType::Auto, diagnostics);
  if (!analysed) throw std::runtime_error("benchmark model does not analyse");
  stage.analysis = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  jit::CompileOptions options;
  options.threads = threads;
  options.jacobians = jacobians;
  options.statistics = &stage.compile;
  if (level == 0) options.level = jit::OptimizationLevel::O0;
  if (level == 1) options.level = jit::OptimizationLevel::O1;
  if (level == 2) options.level = jit::OptimizationLevel::O2;
  auto compiled = jit::CompileModel(*analysed, options);
  if (!compiled) throw std::runtime_error(llvm::toString(compiled.takeError()));
  stage.codegen = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  std::vector<double> p(compiled->parameter_storage), y(compiled->unknown_count), yp(compiled->unknown_count);
  std::vector<double> u(compiled->input_count), ydot(compiled->unknown_count), out(compiled->output_count);
  std::vector<double> work(compiled->work_size);
  if (compiled->initialize(p.data(), y.data(), yp.data(), u.data(), nullptr, work.data()) != runtime::kModelOk ||
      compiled->ode_rhs(0.0, y.data(), p.data(), u.data(), ydot.data(), out.data(), work.data()) != runtime::kModelOk)
    throw std::runtime_error("benchmark model does not evaluate");
  stage.first_call = SecondsSince(start);
  stage.cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return std::move(*compiled);
}

}  // namespace cdpm::bench
