#include "compiler/analysis/node_names.h"

#include <algorithm>
#include <cstdint>

namespace cdpm::analysis {
namespace {

const char* Suffix(NodeRef ref) { return ref.kind == NodeRef::Kind::Derivative ? ".ddt" : ""; }

// Whether `b` is the array element after (step +1) or before (step -1) `a`.
bool Follows(const ir::ResolvedModel& model, NodeRef a, NodeRef b, std::int64_t step) {
  if (a.kind != b.kind) return false;
  const ir::Variable& first = NodeVariable(model, a);
  const ir::Variable& second = NodeVariable(model, b);
  return !first.array_name.empty() && first.array_name == second.array_name &&
         second.element == first.element + step;
}

// The length of the run of consecutive elements starting at refs[start] with `step`.
std::size_t RunLength(const ir::ResolvedModel& model, const std::vector<NodeRef>& refs, std::size_t start,
                      std::int64_t step) {
  std::size_t end = start + 1;
  while (end < refs.size() && Follows(model, refs[end - 1], refs[end], step)) ++end;
  return end - start;
}

}  // namespace

const ir::Variable& NodeVariable(const ir::ResolvedModel& model, NodeRef ref) {
  switch (ref.kind) {
    case NodeRef::Kind::Derivative: return model.states[ref.index];
    case NodeRef::Kind::Defined: return model.defined[ref.index];
    case NodeRef::Kind::Algebraic: return model.algebraics[ref.index];
  }
  return model.states[ref.index];
}

std::string NodeName(const ir::ResolvedModel& model, NodeRef ref) {
  return NodeVariable(model, ref).name + Suffix(ref);
}

std::string CompactList(const ir::ResolvedModel& model, const std::vector<NodeRef>& refs, bool quoted,
                        std::size_t max_items) {
  std::string text;
  const char* quote = quoted ? "'" : "";
  std::size_t items = 0;
  for (std::size_t i = 0; i < refs.size(); ++items) {
    if (!text.empty()) text += ", ";
    if (items == max_items) {
      text += "...";
      break;
    }
    std::size_t run = RunLength(model, refs, i, 1);
    text += quote;
    if (run >= 3) {
      const ir::Variable& first = NodeVariable(model, refs[i]);
      text += first.array_name + "[" + std::to_string(first.element) + ".." +
              std::to_string(first.element + static_cast<std::int64_t>(run) - 1) + "]" + Suffix(refs[i]);
      i += run;
    } else {
      text += NodeName(model, refs[i]);
      ++i;
    }
    text += quote;
  }
  return text;
}

std::string CycleText(const ir::ResolvedModel& model, const std::vector<NodeRef>& cycle) {
  std::vector<NodeRef> closed = cycle;
  if (!cycle.empty()) closed.push_back(cycle.front());
  std::string text;
  for (std::size_t i = 0; i < closed.size();) {
    if (!text.empty()) text += " -> ";
    std::size_t run = 1;
    for (std::int64_t step : {1, -1}) run = std::max(run, RunLength(model, closed, i, step));
    if (run >= 4) {
      text += NodeName(model, closed[i]) + " -> " + NodeName(model, closed[i + 1]) + " -> ... -> " +
              NodeName(model, closed[i + run - 1]);
      i += run;
    } else {
      text += NodeName(model, closed[i]);
      ++i;
    }
  }
  return text;
}

std::string EquationText(const SourceManager& sources, SourceSpan span) {
  std::string text;
  for (char c : sources.Text(span)) {
    bool space = c == ' ' || c == '\n' || c == '\t' || c == '\r';
    if (space && (text.empty() || text.back() == ' ')) continue;
    text += space ? ' ' : c;
  }
  while (!text.empty() && (text.back() == ' ' || text.back() == ';')) text.pop_back();
  return text;
}

}  // namespace cdpm::analysis
