#include "compiler/link/refusal_diagnostic.h"

#include <utility>

#include "cdpm/check.h"

namespace cdpm::link {

namespace {

template <typename... Args>
WordedRefusal Word(DiagnosticId id, Args&&... args) {
  return {id, DiagnosticEngine::Format(id, std::forward<Args>(args)...)};
}

}  // namespace

WordedRefusal WordRefusal(const runtime::Refusal& r) {
  using runtime::RefusalKind;
  switch (r.kind) {
    case RefusalKind::OutputNameEmpty: return Word(DiagnosticId::OutputNameEmpty, r.object);
    case RefusalKind::OutputIsDirectory:
      // A file with no stated purpose (an object file of `cdpm emit`).
      if (r.object.empty()) return Word(DiagnosticId::CannotWriteFile, r.subject, "it is a directory");
      return Word(DiagnosticId::OutputIsDirectory, r.object, r.subject);
    case RefusalKind::OutputSystemRefused:
      if (r.object.empty()) return Word(DiagnosticId::CannotWriteFile, r.subject, r.reason);
      return Word(DiagnosticId::OutputSystemRefused, r.object, r.subject, r.reason);
    case RefusalKind::OutputFolderMissing: return Word(DiagnosticId::OutputFolderMissing, r.object, r.subject, r.folder);
    case RefusalKind::OutputFolderRefused:
      return Word(DiagnosticId::OutputFolderRefused, r.object, r.subject, r.folder, r.reason);
    case RefusalKind::OutputFolderNotFolder:
      return Word(DiagnosticId::OutputFolderNotFolder, r.object, r.subject, r.folder);
    case RefusalKind::TimeStepNotPositive: return Word(DiagnosticId::GridTimeStepNotPositive, r.value);
    case RefusalKind::FsNotPositive: return Word(DiagnosticId::GridFsNotPositive, r.value);
    case RefusalKind::StopTimeNegative: return Word(DiagnosticId::GridStopTimeNegative, r.value);
    case RefusalKind::CycleNotWholeSteps: return Word(DiagnosticId::GridCycleNotWholeSteps, r.value, r.bound);
    case RefusalKind::OutputStepNotPositive: return Word(DiagnosticId::GridOutputStepNotPositive, r.value);
    case RefusalKind::OutputStepNotWholeSteps: return Word(DiagnosticId::GridOutputStepNotWholeSteps, r.value, r.bound);
    case RefusalKind::TooManyTimeSteps: return Word(DiagnosticId::GridTooManyTimeSteps, r.value, r.bound);
    case RefusalKind::NoComponents: return Word(DiagnosticId::NoComponents);
    case RefusalKind::OdeModelDaeAlgorithm: return Word(DiagnosticId::OdeModelDaeAlgorithm, r.subject, r.object);
    case RefusalKind::DaeModelOdeAlgorithm: return Word(DiagnosticId::DaeModelOdeAlgorithm, r.subject, r.object);
    case RefusalKind::DenseMatricesTooLarge: return Word(DiagnosticId::DenseMatricesTooLarge, r.reason);
    case RefusalKind::AlgorithmNotInBuild: return Word(DiagnosticId::ComponentAlgorithmNotInBuild, r.object);
    case RefusalKind::OverrideOutOfRange: return Word(DiagnosticId::OverrideOutOfRange, r.subject);
    case RefusalKind::StartValuesFailed: return Word(DiagnosticId::StartValuesFailed, r.subject, r.reason);
    case RefusalKind::RouteNamesNoComponent: return Word(DiagnosticId::RouteNamesNoComponent);
    case RefusalKind::RouteOutOfRange: return Word(DiagnosticId::RouteOutOfRange, r.subject, r.object);
    case RefusalKind::InputHasTwoSources: return Word(DiagnosticId::RouteInputHasTwoSources, r.subject);
    case RefusalKind::TwoComponentsSplitSteps:
      return Word(DiagnosticId::TwoComponentsSplitSteps, r.subject, r.folder, r.object, r.reason);
    case RefusalKind::MinTimeStepAboveMaxTimeStep:
      return Word(DiagnosticId::MinTimeStepAboveMaxTimeStep, r.value, r.object, r.bound, r.bound);
    case RefusalKind::MinTimeStepAboveSyncStep:
      return Word(DiagnosticId::MinTimeStepAboveSyncStep, r.value, r.object, r.folder, r.bound, r.bound);
    case RefusalKind::SystemHasNoApplications: return Word(DiagnosticId::SystemHasNoApplications);
    case RefusalKind::SystemPeriodNotWholeCycles:
      return Word(DiagnosticId::SystemPeriodNotWholeCycles, r.subject, r.value, r.bound,
                  r.folder.empty() ? std::string() : ": " + r.folder + " Hz");
    case RefusalKind::SystemOutputStepNotWholeSteps:
      return Word(DiagnosticId::SystemOutputStepNotWholeSteps, r.value, r.subject, r.bound);
    case RefusalKind::SystemApplicationTerminates:
      return Word(DiagnosticId::SystemApplicationTerminates, r.subject, r.object);
    case RefusalKind::SystemRankOutOfRange: return Word(DiagnosticId::SystemRankOutOfRange, r.subject, r.value, r.bound);
    case RefusalKind::SystemRouteNamesNoApplication: return Word(DiagnosticId::SystemRouteNamesNoApplication);
    case RefusalKind::SystemRouteOutOfRange: return Word(DiagnosticId::SystemRouteOutOfRange, r.subject, r.object);
    case RefusalKind::SystemInputHasTwoSources: return Word(DiagnosticId::SystemInputHasTwoSources, r.object, r.subject);
    case RefusalKind::SystemRefusedOnAnotherRank: return Word(DiagnosticId::SystemRefusedOnAnotherRank, r.subject, r.value);
    case RefusalKind::SystemTransportFailed: return Word(DiagnosticId::SystemTransportFailed, r.reason);
  }
  CDPM_UNREACHABLE("a refusal kind without a diagnostic");
}

void EmitRefusal(const runtime::Refusal& refusal, DiagnosticEngine& diagnostics) {
  WordedRefusal worded = WordRefusal(refusal);
  diagnostics.EmitText(SourceSpan{}, worded.id, std::move(worded.message));
}

}  // namespace cdpm::link
