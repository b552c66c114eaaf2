#include "compiler/sema/model_resolver.h"

#include <algorithm>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>

#include "compiler/sema/limits.h"
#include "compiler/sema/parameter_order.h"
#include "compiler/sema/suggest.h"
#include "compiler/sema/when_checks.h"

namespace cdpm::sema {
namespace {

using ast::DeclKind;

constexpr std::array<std::string_view, 6> kAttributeNames = {"start", "ddt", "min", "max", "nominal", "unit"};

bool AttributeAllowed(std::string_view attribute, DeclKind kind) {
  if (kind == DeclKind::Const) return false;
  // On an output or var, `start` is the guess where the value is solved for (an algebraic loop).
  if (attribute == "start") return kind != DeclKind::Parameter && kind != DeclKind::Input;
  if (attribute == "ddt") return kind == DeclKind::State;
  return true;
}

// Where each unknown's equation was first written; invalid while it has none.
struct EquationSlots {
  std::vector<SourceSpan> states, algebraics, defined;

  std::vector<SourceSpan>* For(DeclKind kind) {
    switch (kind) {
      case DeclKind::State: return &states;
      case DeclKind::Algebraic: return &algebraics;
      case DeclKind::Output:
      case DeclKind::Var: return &defined;
      default: return nullptr;
    }
  }
};

class ModelResolver {
 public:
  ModelResolver(const ModelEntry& entry, GlobalScope& globals, DiagnosticEngine& diagnostics)
      : module_(*entry.module), ast_model_(*entry.model), diagnostics_(diagnostics) {
    result_.model.name = ast_model_.name.text;
    result_.model.description = ast_model_.description;
    result_.model.span = ast_model_.name.span;
    result_.model.in_main_file = entry.in_main_file;
    result_.scope.module = &module_;
    result_.scope.model = &ast_model_;
    lowering_ = std::make_unique<ExprLowering>(result_.model.graph, globals, diagnostics, &result_.scope,
                                               kMaxLoweredNodesPerModel);
  }

  ModelResolution Resolve() {
    CollectSymbols();
    CheckEquationBlocks();
    for (Symbol& symbol : result_.scope.symbols) CheckDeclaration(symbol);
    for (Symbol& symbol : result_.scope.symbols) {
      if (symbol.kind == DeclKind::Const) lowering_->ConstValue(symbol);
    }
    AllocateVariables();
    for (Symbol& symbol : result_.scope.symbols) LowerStartAndAttributes(symbol);
    OrderParameters(result_.model, diagnostics_);
    SizeSlots();
    for (Symbol& symbol : result_.scope.symbols) AddShorthandEquations(symbol);
    for (ast::EquationId id : ast_model_.equations) ResolveEquation(id);
    if (!equations_incomplete_) ReportMissingEquations();
    if (!equations_incomplete_) ReportUnassignedDiscretes();
    CheckSimultaneousActions(model(), diagnostics_);
    return std::move(result_);
  }

 private:
  ir::ResolvedModel& model() { return result_.model; }
  ModelScope& scope() { return result_.scope; }

  void CollectSymbols() {
    scope().symbols.reserve(ast_model_.declarations.size());
    scope().index.reserve(ast_model_.declarations.size());
    for (const ast::Declaration& declaration : ast_model_.declarations) {
      auto [it, inserted] = scope().index.try_emplace(declaration.name.text,
                                                      static_cast<std::uint32_t>(scope().symbols.size()));
      if (!inserted) {
        const Symbol& first = scope().symbols[it->second];
        diagnostics_.Emit(declaration.name.span, DiagnosticId::DuplicateDeclaration, declaration.name.text)
            .Note(first.declaration->name.span, DiagnosticId::NoteFirstDefinition, declaration.name.text);
        continue;
      }
      Symbol symbol;
      symbol.declaration = &declaration;
      symbol.kind = declaration.kind;
      scope().symbols.push_back(symbol);
    }
  }

  void CheckEquationBlocks() {
    for (std::size_t i = 1; i < ast_model_.equation_blocks.size(); ++i) {
      diagnostics_.Emit(ast_model_.equation_blocks[i], DiagnosticId::MultipleEquationBlocks, ast_model_.name.text)
          .Note(ast_model_.equation_blocks[0], DiagnosticId::NoteFirstEquationBlock);
    }
  }

  void CheckDeclaration(Symbol& symbol) {
    const ast::Declaration& declaration = *symbol.declaration;
    const std::string& name = declaration.name.text;
    if (symbol.kind == DeclKind::Const && declaration.value == ast::kNoExpr) {
      diagnostics_.Emit(declaration.name.span, DiagnosticId::ConstNeedsValue, name);
    }
    if (symbol.kind == DeclKind::Parameter && declaration.value == ast::kNoExpr) {
      diagnostics_.Emit(declaration.name.span, DiagnosticId::ParameterNeedsDefault, name);
    }
    if (symbol.kind == DeclKind::Const && declaration.size != ast::kNoExpr) {
      diagnostics_.Emit(module_.expr(declaration.size).span, DiagnosticId::ConstArray, name);
    }
    CheckAttributes(symbol);
  }

  void CheckAttributes(const Symbol& symbol) {
    const ast::Declaration& declaration = *symbol.declaration;
    std::vector<std::string> known(kAttributeNames.begin(), kAttributeNames.end());
    for (std::size_t i = 0; i < declaration.attributes.size(); ++i) {
      const ast::Attribute& attribute = declaration.attributes[i];
      const std::string& name = attribute.name.text;
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        diagnostics_.Emit(attribute.name.span, DiagnosticId::UnknownAttribute, name, SuggestionSuffix(name, known));
        continue;
      }
      if (!AttributeAllowed(name, symbol.kind)) {
        diagnostics_.Emit(attribute.name.span, DiagnosticId::AttributeNotAllowed, name, DeclKindWithArticle(symbol.kind));
        continue;
      }
      for (std::size_t j = 0; j < i; ++j) {
        if (declaration.attributes[j].name.text != name) continue;
        diagnostics_.Emit(attribute.name.span, DiagnosticId::DuplicateAttribute, name, declaration.name.text)
            .Note(declaration.attributes[j].name.span, DiagnosticId::NoteFirstDefinition, name);
        break;
      }
      if (name == "unit" && !attribute.is_string) {
        diagnostics_.Emit(attribute.span, DiagnosticId::AttributeNeedsString, name);
      }
      if (name != "unit" && attribute.is_string) {
        diagnostics_.Emit(attribute.span, DiagnosticId::AttributeNeedsNumber, name);
      }
      // An output's or var's `= expr` is its equation, not a start value.
      if (name == "start" && declaration.value != ast::kNoExpr && symbol.kind != DeclKind::Output &&
          symbol.kind != DeclKind::Var) {
        diagnostics_.Emit(attribute.name.span, DiagnosticId::StartGivenTwice, declaration.name.text)
            .Note(module_.expr(declaration.value).span, DiagnosticId::NoteStartGivenHere);
      }
    }
  }

  // Array sizes first, so that a model over the scalar limit is refused
  // before millions of elements are made (its arrays then get none); then
  // the element slots.
  void AllocateVariables() {
    SizeArrays();
    ReserveElements();
    for (Symbol& symbol : scope().symbols)
      if (symbol.kind != DeclKind::Const) AllocateElements(symbol);
  }

  void SizeArrays() {
    std::int64_t scalars = 0;
    bool over_limit = false;
    for (Symbol& symbol : scope().symbols) {
      if (symbol.kind == DeclKind::Const) continue;
      const ast::Declaration& declaration = *symbol.declaration;
      if (declaration.size != ast::kNoExpr) {
        std::optional<std::int64_t> size = lowering_->CompileTimeInteger(module_, declaration.size, "an array size");
        if (size && *size <= 0) {
          diagnostics_.Emit(module_.expr(declaration.size).span, DiagnosticId::ArraySizeNotPositive, *size);
          size.reset();
        }
        if (size && !over_limit && scalars + *size > kMaxScalarsPerModel) {
          diagnostics_.Emit(module_.expr(declaration.size).span, DiagnosticId::TooManyScalars, ast_model_.name.text,
                            kMaxScalarsPerModel);
          over_limit = true;
        }
        if (over_limit) size.reset();
        symbol.is_array = true;
        symbol.size_failed = !size;
        equations_incomplete_ = equations_incomplete_ || !size;  // equations of the broken array cannot be matched
        symbol.size = size.value_or(0);
      }
      scalars += symbol.size;
    }
    if (over_limit) DropArrayElements();
  }

  void DropArrayElements() {
    for (Symbol& symbol : scope().symbols) {
      if (!symbol.is_array) continue;
      symbol.size = 0;
      symbol.size_failed = true;
    }
  }

  // Once arrays are sized the element counts are known: each vector of
  // variables is allocated once, and so are the equations, one per unknown.
  void ReserveElements() {
    std::array<std::size_t, 8> elements{};  // by DeclKind
    for (const Symbol& symbol : scope().symbols) elements[static_cast<std::size_t>(symbol.kind)] += symbol.size;
    auto of = [&](DeclKind kind) { return elements[static_cast<std::size_t>(kind)]; };
    model().parameters.reserve(of(DeclKind::Parameter));
    model().inputs.reserve(of(DeclKind::Input) + of(DeclKind::Discrete));
    model().states.reserve(of(DeclKind::State));
    model().algebraics.reserve(of(DeclKind::Algebraic));
    model().defined.reserve(of(DeclKind::Output) + of(DeclKind::Var));
    model().equations.reserve(of(DeclKind::State) + of(DeclKind::Algebraic) + of(DeclKind::Output) + of(DeclKind::Var));
  }

  void AllocateElements(Symbol& symbol) {
    const ast::Declaration& declaration = *symbol.declaration;
    std::vector<ir::Variable>& variables = VariablesOf(symbol.kind);
    symbol.first = static_cast<std::uint32_t>(variables.size());
    for (std::int64_t element = 0; element < symbol.size; ++element) {
      ir::Variable variable;
      variable.name = ElementName(symbol, element);
      variable.kind = *VarKindOf(symbol.kind);
      variable.span = declaration.name.span;
      variable.description = declaration.description;
      if (symbol.is_array) {
        variable.array_name = symbol.name();
        variable.element = element;
      }
      variables.push_back(std::move(variable));
    }
  }

  std::vector<ir::Variable>& VariablesOf(DeclKind kind) {
    switch (kind) {
      case DeclKind::Parameter: return model().parameters;
      case DeclKind::Input:
      case DeclKind::Discrete: return model().inputs;
      case DeclKind::State: return model().states;
      case DeclKind::Algebraic: return model().algebraics;
      default: return model().defined;
    }
  }

  ir::ExprId LowerStartExpr(ast::ExprId expr) {
    Value value = lowering_->LowerNumber(module_, expr, Context::Start);
    return value.ok() ? value.id : ir::kNoExpr;
  }

  void LowerStartAndAttributes(const Symbol& symbol) {
    if (symbol.kind == DeclKind::Const || symbol.size_failed) return;
    const ast::Declaration& declaration = *symbol.declaration;
    bool value_is_start = symbol.kind == DeclKind::Parameter || symbol.kind == DeclKind::Input ||
                          symbol.kind == DeclKind::State || symbol.kind == DeclKind::Algebraic ||
                          symbol.kind == DeclKind::Discrete;
    ir::ExprId start = ir::kNoExpr, ddt = ir::kNoExpr, min = ir::kNoExpr, max = ir::kNoExpr, nominal = ir::kNoExpr;
    std::string unit;
    if (value_is_start && declaration.value != ast::kNoExpr) start = LowerStartExpr(declaration.value);
    for (const ast::Attribute& attribute : declaration.attributes) {
      const std::string& name = attribute.name.text;
      if (!AttributeAllowed(name, symbol.kind) || attribute.is_string != (name == "unit")) continue;
      if (name == "unit") {
        unit = attribute.string_value;
        continue;
      }
      ir::ExprId value = LowerStartExpr(attribute.value);
      if (name == "start" && (declaration.value == ast::kNoExpr || !value_is_start)) start = value;
      if (name == "ddt") ddt = value;
      if (name == "min") min = value;
      if (name == "max") max = value;
      if (name == "nominal") nominal = value;
    }
    const bool start_given = start != ir::kNoExpr;
    if (value_is_start && start == ir::kNoExpr) start = model().graph.Constant(0);  // the §4.1 default
    std::vector<ir::Variable>& variables = VariablesOf(symbol.kind);
    for (std::int64_t element = 0; element < symbol.size; ++element) {
      ir::Variable& variable = variables[symbol.first + element];
      variable.start = start;
      variable.start_given = start_given;
      variable.ddt_guess = ddt;
      variable.min = min;
      variable.max = max;
      variable.nominal = nominal;
      variable.unit = unit;
    }
  }

  void SizeSlots() {
    discrete_assigned_.resize(model().inputs.size());
    slots_.states.resize(model().states.size());
    slots_.algebraics.resize(model().algebraics.size());
    slots_.defined.resize(model().defined.size());
  }

  void AddShorthandEquations(const Symbol& symbol) {
    const ast::Declaration& declaration = *symbol.declaration;
    if ((symbol.kind != DeclKind::Output && symbol.kind != DeclKind::Var) || declaration.value == ast::kNoExpr) return;
    if (symbol.size_failed) return;
    Value rhs = lowering_->LowerNumber(module_, declaration.value, Context::Equation);
    for (std::int64_t element = 0; element < symbol.size; ++element) {
      std::uint32_t target = symbol.first + static_cast<std::uint32_t>(element);
      slots_.defined[target] = declaration.name.span;
      AddEquation(ir::EquationForm::Definition, *VarKindOf(symbol.kind), target, rhs, declaration.span,
                  declaration.name.span);
    }
  }

  bool AddEquation(ir::EquationForm form, ir::VarKind kind, std::uint32_t target, const Value& rhs, SourceSpan span,
                   SourceSpan target_span) {
    if (!rhs.ok()) return true;  // reported; the unknown still counts as defined
    if (static_cast<std::int64_t>(model().equations.size()) >= kMaxEquationsPerModel) {
      if (!limit_reported_) diagnostics_.Emit(span, DiagnosticId::TooManyEquations, ast_model_.name.text, kMaxEquationsPerModel);
      limit_reported_ = true;
      equations_incomplete_ = true;
      return false;
    }
    model().equations.push_back({form, kind, target, rhs.id, span, target_span});
    return true;
  }

  // False when unrolling should stop: an error here would repeat on every iteration.
  bool ResolveEquation(ast::EquationId id) {
    const ast::Equation& equation = module_.equation(id);
    if (equation.kind == ast::EquationKind::For) return ResolveFor(equation);
    std::size_t errors_before = diagnostics_.error_count();
    bool resolved = false;
    switch (equation.kind) {
      case ast::EquationKind::Assign: resolved = when_ ? ResolveWhenAssignment(equation) : ResolveAssignment(equation); break;
      case ast::EquationKind::When: resolved = ResolveWhen(equation); break;
      case ast::EquationKind::Reinit: resolved = ResolveReinit(equation); break;
      case ast::EquationKind::Terminate: resolved = ResolveTerminate(equation); break;
      case ast::EquationKind::For: break;
    }
    return resolved && diagnostics_.error_count() == errors_before && !limit_reported_;
  }

  // --- events ---

  // The when block being resolved, with what its statements changed so far.
  struct WhenInProgress {
    ir::WhenClause clause;
    SourceSpan keyword;
    std::vector<const Symbol*> assigned_discretes;  // for the check of reads without pre
    std::unordered_map<std::uint32_t, SourceSpan> reinits, assignments;  // by target: the first statement
  };

  bool ResolveWhen(const ast::Equation& when) {
    SourceSpan keyword{when.span.file, when.span.begin, when.span.begin + 4};
    if (when_) {
      diagnostics_.Emit(keyword, DiagnosticId::NestedWhen).Note(when_->keyword, DiagnosticId::NoteOuterWhen);
      return false;
    }
    if (static_cast<std::int64_t>(model().when_clauses.size()) >= kMaxWhenClausesPerModel) {
      diagnostics_.Emit(keyword, DiagnosticId::TooManyWhenClauses, ast_model_.name.text, kMaxWhenClausesPerModel);
      limit_reported_ = true;
      equations_incomplete_ = true;
      return false;
    }
    WhenInProgress progress;
    progress.keyword = keyword;
    progress.clause.span = when.span;
    progress.clause.condition_span = module_.Has(when.condition) ? module_.expr(when.condition).span : when.span;
    Value condition = lowering_->Lower(module_, when.condition, Context::Equation);
    if (condition.type == ValueType::Number) {
      diagnostics_.Emit(progress.clause.condition_span, DiagnosticId::WhenConditionNotTruth);
    }
    progress.clause.condition = condition.id;
    progress.assigned_discretes = AssignedDiscretes(module_, when, scope());
    when_ = &progress;
    bool ok = true;
    for (ast::EquationId id : when.body) ok = ResolveEquation(id) && ok;
    when_ = nullptr;
    if (condition.type == ValueType::Truth) model().when_clauses.push_back(std::move(progress.clause));
    return ok;
  }

  bool ResolveReinit(const ast::Equation& statement) {
    if (!when_) {
      diagnostics_.Emit(statement.span, DiagnosticId::EventStatementOutsideWhen, "reinit");
      return false;
    }
    const ast::EquationTarget& target = statement.target;
    Value value = LowerActionValue(statement.rhs);
    if (target.name.text == "time") {
      diagnostics_.Emit(target.name.span, DiagnosticId::ReinitOfNonState, "time", "the independent variable",
                        "only states change with 'reinit(x, e)'");
      return false;
    }
    std::optional<ElementRef> ref = lowering_->ResolveElement(module_, target.name, target.index, target.span);
    if (!ref) return false;
    const Symbol& symbol = *ref->symbol;
    std::string name = ElementName(symbol, ref->element);
    if (symbol.kind != DeclKind::State) {
      std::string remedy = symbol.kind == DeclKind::Discrete
                               ? fmt::format("assign a discrete with '{} = e;' instead (a state changes with 'reinit(x, e)')", name)
                               : std::string("only states change with 'reinit(x, e)', and discretes with 'd = e;'");
      diagnostics_.Emit(target.span, DiagnosticId::ReinitOfNonState, name, DeclKindWithArticle(symbol.kind), remedy)
          .Note(symbol.declaration->name.span, DiagnosticId::NoteDeclaredHere, symbol.name());
      return false;
    }
    std::uint32_t index = symbol.first + static_cast<std::uint32_t>(ref->element);
    auto [first, inserted] = when_->reinits.try_emplace(index, statement.span);
    if (!inserted) {
      diagnostics_.Emit(target.span, DiagnosticId::ReinitTwiceInWhen, name)
          .Note(first->second, DiagnosticId::NoteFirstAction, name, "reinitialised");
      return false;
    }
    if (!value.ok()) return false;
    when_->clause.actions.push_back({ir::WhenAction::Kind::Reinit, index, value.id, {}, statement.span});
    return true;
  }

  bool ResolveWhenAssignment(const ast::Equation& equation) {
    const ast::EquationTarget& target = equation.target;
    Value value = LowerActionValue(equation.rhs);
    if (target.name.text == "time") {
      diagnostics_.Emit(target.name.span, DiagnosticId::AssignInWhenToNonDiscrete, "time", "the independent variable",
                        "declare a discrete for a value that events change");
      return false;
    }
    std::optional<ElementRef> ref = lowering_->ResolveElement(module_, target.name, target.index, target.span);
    if (!ref) return false;
    const Symbol& symbol = *ref->symbol;
    std::string name = ElementName(symbol, ref->element);
    if (symbol.kind != DeclKind::Discrete) {
      std::string remedy =
          symbol.kind == DeclKind::State
              ? fmt::format("a state changes at an event with 'reinit({}, e);'", name)
              : fmt::format("declare it 'discrete {}' to change it at events, or give it its equation outside the when block",
                            symbol.name());
      diagnostics_.Emit(target.span, DiagnosticId::AssignInWhenToNonDiscrete, name, DeclKindWithArticle(symbol.kind),
                        remedy)
          .Note(symbol.declaration->name.span, DiagnosticId::NoteDeclaredHere, symbol.name());
      return false;
    }
    if (target.suffix != ast::TargetSuffix::None) {
      diagnostics_.Emit(target.span, DiagnosticId::DefinedTakesNoSuffix, DeclKindName(symbol.kind), name,
                        target.suffix == ast::TargetSuffix::Ddt ? "ddt" : "residual");
      return false;
    }
    std::uint32_t index = symbol.first + static_cast<std::uint32_t>(ref->element);
    auto [first, inserted] = when_->assignments.try_emplace(index, equation.span);
    if (!inserted) {
      diagnostics_.Emit(target.span, DiagnosticId::AssignedTwiceInWhen, name)
          .Note(first->second, DiagnosticId::NoteFirstAction, name, "assigned");
      return false;
    }
    discrete_assigned_[index] = true;
    if (!value.ok()) return false;
    when_->clause.actions.push_back({ir::WhenAction::Kind::Assign, index, value.id, {}, equation.span});
    return true;
  }

  // The new value of a reinit or an assignment: a number, read before the event.
  Value LowerActionValue(ast::ExprId value) {
    ReportReadsWithoutPre(module_, value, when_->assigned_discretes, diagnostics_);
    return lowering_->LowerNumber(module_, value, Context::Equation);
  }

  bool ResolveTerminate(const ast::Equation& statement) {
    if (!when_) {
      diagnostics_.Emit(statement.span, DiagnosticId::EventStatementOutsideWhen, "terminate");
      return false;
    }
    if (statement.reason.size() > kMaxTerminateReasonBytes) {
      // The caret marks the string's opening quote: a span megabytes long would cost the renderer seconds.
      SourceSpan opening{statement.reason_span.file, statement.reason_span.begin, statement.reason_span.begin + 1};
      diagnostics_.Emit(opening, DiagnosticId::TerminateReasonTooLong, statement.reason.size(),
                        kMaxTerminateReasonBytes);
      return false;
    }
    ir::WhenAction action;
    action.kind = ir::WhenAction::Kind::Terminate;
    action.reason = statement.reason;
    action.span = statement.span;
    when_->clause.actions.push_back(std::move(action));
    return true;
  }

  void ReportUnassignedDiscretes() {
    for (const Symbol& symbol : scope().symbols) {
      if (symbol.kind != DeclKind::Discrete || symbol.size_failed) continue;
      bool assigned = false;
      for (std::int64_t element = 0; element < symbol.size && !assigned; ++element) {
        assigned = discrete_assigned_[symbol.first + element];
      }
      if (!assigned) diagnostics_.Emit(symbol.declaration->name.span, DiagnosticId::DiscreteNeverAssigned, symbol.name());
    }
  }

  bool ResolveFor(const ast::Equation& loop) {
    std::optional<std::int64_t> lower = lowering_->CompileTimeInteger(module_, loop.lower, "a loop bound");
    std::optional<std::int64_t> upper = lowering_->CompileTimeInteger(module_, loop.upper, "a loop bound");
    if (!lower || !upper) {
      equations_incomplete_ = true;
      return false;
    }
    if (!lowering_->PushLoopVariable(loop.iterator.text, loop.iterator.span, *lower)) {
      equations_incomplete_ = true;
      return false;
    }
    bool ok = true;
    for (std::int64_t i = *lower; i < *upper && ok; ++i) {
      if (++iterations_ > kMaxEquationsPerModel) {
        diagnostics_.Emit(loop.span, DiagnosticId::LoopLimit, kMaxEquationsPerModel);
        ok = false;
        limit_reported_ = true;
        break;
      }
      lowering_->SetLoopVariable(i);
      for (ast::EquationId body : loop.body) ok = ResolveEquation(body) && ok;
    }
    lowering_->PopLoopVariable();
    if (!ok) equations_incomplete_ = true;
    return ok;
  }

  // False when the target could not be resolved (reported, or quiet after an array size error).
  bool ResolveAssignment(const ast::Equation& equation) {
    const ast::EquationTarget& target = equation.target;
    std::optional<ElementRef> ref = ResolveTarget(target);
    if (!ref) {
      equations_incomplete_ = true;
      lowering_->LowerNumber(module_, equation.rhs, Context::Equation);  // its own errors are independent
      return false;
    }
    const Symbol& symbol = *ref->symbol;
    std::optional<ir::EquationForm> form = FormOf(symbol, target);
    Value rhs = lowering_->LowerNumber(module_, equation.rhs, Context::Equation);
    std::uint32_t index = symbol.first + static_cast<std::uint32_t>(ref->element);
    SourceSpan& first = (*slots_.For(symbol.kind))[index];
    if (!form) {  // reported; the equation still belongs to its unknown
      if (!first.valid()) first = target.span;
      return true;
    }
    if (first.valid()) {
      diagnostics_.Emit(target.span, DiagnosticId::DuplicateEquation, ElementName(symbol, ref->element))
          .Note(first, DiagnosticId::NoteFirstEquation, ElementName(symbol, ref->element));
      return true;
    }
    first = target.span;
    AddEquation(*form, *VarKindOf(symbol.kind), index, rhs, equation.span, target.span);
    return true;
  }

  std::optional<ElementRef> ResolveTarget(const ast::EquationTarget& target) {
    const std::string& name = target.name.text;
    if (name == "time") {
      diagnostics_.Emit(target.name.span, DiagnosticId::EquationForReadOnly, "the independent variable", name);
      return std::nullopt;
    }
    std::optional<ElementRef> ref = lowering_->ResolveElement(module_, target.name, target.index, target.span);
    if (!ref) return std::nullopt;
    DeclKind kind = ref->symbol->kind;
    if (kind == DeclKind::Const || kind == DeclKind::Parameter || kind == DeclKind::Input) {
      diagnostics_.Emit(target.name.span, DiagnosticId::EquationForReadOnly, DeclKindName(kind), name)
          .Note(ref->symbol->declaration->name.span, DiagnosticId::NoteDeclaredHere, name);
      return std::nullopt;
    }
    if (kind == DeclKind::Discrete) {
      diagnostics_.Emit(target.span, DiagnosticId::DiscreteEquationOutsideWhen, name)
          .Note(ref->symbol->declaration->name.span, DiagnosticId::NoteDeclaredHere, name);
      return std::nullopt;
    }
    return ref;
  }

  std::optional<ir::EquationForm> FormOf(const Symbol& symbol, const ast::EquationTarget& target) {
    const std::string& name = symbol.name();
    switch (symbol.kind) {
      case DeclKind::State:
        if (target.suffix == ast::TargetSuffix::Ddt) return ir::EquationForm::Derivative;
        if (target.suffix == ast::TargetSuffix::Residual) return ir::EquationForm::Residual;
        diagnostics_.Emit(target.span, DiagnosticId::StateNeedsSuffix, name);
        return std::nullopt;
      case DeclKind::Algebraic:
        if (target.suffix == ast::TargetSuffix::Residual) return ir::EquationForm::Residual;
        diagnostics_.Emit(target.span, DiagnosticId::AlgebraicNeedsResidual, name);
        return std::nullopt;
      default:
        if (target.suffix == ast::TargetSuffix::None) return ir::EquationForm::Definition;
        diagnostics_.Emit(target.span, DiagnosticId::DefinedTakesNoSuffix, DeclKindName(symbol.kind), name,
                          target.suffix == ast::TargetSuffix::Ddt ? "ddt" : "residual");
        return std::nullopt;
    }
  }

  void ReportMissingEquations() {
    for (const Symbol& symbol : scope().symbols) {
      std::vector<SourceSpan>* slots = slots_.For(symbol.kind);
      if (!slots || symbol.size_failed) continue;
      for (std::int64_t element = 0; element < symbol.size; ++element) {
        if ((*slots)[symbol.first + element].valid()) continue;
        std::string element_name = ElementName(symbol, element);
        DiagnosticId id = symbol.kind == DeclKind::State       ? DiagnosticId::MissingStateEquation
                          : symbol.kind == DeclKind::Algebraic ? DiagnosticId::MissingAlgebraicEquation
                                                               : DiagnosticId::MissingDefinition;
        diagnostics_.Emit(symbol.declaration->name.span, id, element_name);
        if (diagnostics_.limit_reached()) return;
      }
    }
  }

  const ast::Module& module_;
  const ast::Model& ast_model_;
  DiagnosticEngine& diagnostics_;
  ModelResolution result_;
  std::unique_ptr<ExprLowering> lowering_;
  EquationSlots slots_;
  WhenInProgress* when_ = nullptr;
  std::vector<bool> discrete_assigned_;  // by input: a discrete some when block assigns
  std::int64_t iterations_ = 0;
  bool equations_incomplete_ = false;  // some equations could not be read: missing ones would be noise
  bool limit_reported_ = false;
};

}  // namespace

ModelResolution ResolveModel(const ModelEntry& entry, GlobalScope& globals, DiagnosticEngine& diagnostics) {
  return ModelResolver(entry, globals, diagnostics).Resolve();
}

}  // namespace cdpm::sema
