#include "runtime/integrators/builtin_algorithms.h"
#include "runtime/integrators/integration_base.h"

namespace cdpm::runtime {

// The built-in algorithms are registered here rather than by static
// registrars, which the linker would drop from a static library.
AlgorithmRegistry::AlgorithmRegistry() {
  AlgorithmCatalogue& catalogue = AlgorithmCatalogue::Instance();
#define CDPM_ALGORITHM(id, ...) factories_.push_back({catalogue.Find(id##Info().name), Make##id});
#include "runtime/catalogue/algorithms.def"
#undef CDPM_ALGORITHM
}

AlgorithmRegistry& AlgorithmRegistry::Instance() {
  static AlgorithmRegistry registry;
  return registry;
}

const AlgorithmInfo& AlgorithmRegistry::Register(AlgorithmInfo info, AlgorithmFactory factory) {
  const AlgorithmInfo& entry = AlgorithmCatalogue::Instance().Add(std::move(info));
  for (Factory& known : factories_) {
    if (known.info == &entry) {
      known.make = std::move(factory);
      return entry;
    }
  }
  factories_.push_back({&entry, std::move(factory)});
  return entry;
}

std::unique_ptr<IntegrationBase> AlgorithmRegistry::Create(const AlgorithmInfo& info) const {
  for (const Factory& factory : factories_) {
    if (factory.info == &info) return factory.make();
  }
  return nullptr;
}

std::unique_ptr<IntegrationBase> AlgorithmRegistry::Create(std::string_view name) const {
  const AlgorithmInfo* info = AlgorithmCatalogue::Instance().Find(name);
  return info != nullptr ? Create(*info) : nullptr;
}

}  // namespace cdpm::runtime
