#include <algorithm>

#include "cdpm/check.h"
#include "runtime/system/transport.h"

namespace cdpm::runtime {

namespace {

// One rank: gathering is copying.
class InProcessTransport final : public Transport {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  bool AllGather(std::span<const double> mine, std::span<const int> counts, std::span<double> all) override {
    CDPM_CHECK(counts.size() == 1 && static_cast<std::size_t>(counts[0]) == mine.size() && all.size() == mine.size(),
               "one rank gathers only its own values");
    std::copy(mine.begin(), mine.end(), all.begin());
    return true;
  }
  bool GatherBytes(std::string_view mine, std::vector<std::string>& per_rank) override {
    per_rank.assign(1, std::string(mine));
    return true;
  }
  std::string error() const override { return {}; }
};

}  // namespace

std::unique_ptr<Transport> MakeInProcessTransport() { return std::make_unique<InProcessTransport>(); }

}  // namespace cdpm::runtime
