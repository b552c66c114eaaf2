#include "compiler/codegen/reroll.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <optional>

namespace cdpm::codegen {
namespace {

using ir::ExprId;
using ir::kNoExpr;
using ir::Op;

constexpr std::size_t kMaximumPeriod = 4;           // assignments per iteration
constexpr std::size_t kMaximumShapeEntries = 256;   // larger assignments are never folded
constexpr std::uint32_t kNoEntry = UINT32_MAX;

// One node of an assignment's expressions, in a canonical post-order walk.
// Two assignments are one computation when their entries agree in everything
// but the slot indices of the values they read from memory.
struct Entry {
  Op op = Op::Constant;
  bool reads_memory = false;  // a leaf, or a derived parameter, loaded from its slot
  Slot slot;
  std::array<std::uint32_t, 3> operands{kNoEntry, kNoEntry, kNoEntry};  // entry numbers
  std::uint64_t constant_bits = 0;
  ExprId id = kNoExpr;
};

struct Shape {
  bool foldable = false;
  std::vector<Entry> entries;  // the value's, then the cj term's
  std::uint32_t value_root = kNoEntry, cj_root = kNoEntry;
  Slot target;
};

bool SameBesidesSlotIndex(const Entry& a, const Entry& b) {
  if (a.reads_memory || b.reads_memory) return a.reads_memory == b.reads_memory && a.slot.buffer == b.slot.buffer;
  return a.op == b.op && a.operands == b.operands && a.constant_bits == b.constant_bits;
}

// How far each memory read and then the target of `b` lie from those of
// `a`, when the two are one computation.
bool Displacement(const Shape& a, const Shape& b, std::vector<std::int64_t>& strides) {
  if (!a.foldable || !b.foldable || a.entries.size() != b.entries.size() || a.value_root != b.value_root ||
      a.cj_root != b.cj_root || a.target.buffer != b.target.buffer)
    return false;
  strides.clear();
  for (std::size_t i = 0; i < a.entries.size(); ++i) {
    const Entry& x = a.entries[i];
    const Entry& y = b.entries[i];
    if (!SameBesidesSlotIndex(x, y)) return false;
    if (x.reads_memory) strides.push_back(std::int64_t{y.slot.index} - std::int64_t{x.slot.index});
  }
  strides.push_back(std::int64_t{b.target.index} - std::int64_t{a.target.index});
  return true;
}

// Walks assignments into shapes, reading leaves the way the emitter does.
class Shaper {
 public:
  explicit Shaper(const ModelPlan& plan)
      : plan_(plan), stamp_(plan.graph.size(), 0), position_(plan.graph.size(), 0) {}

  // Refills `shape`, reusing its storage.
  void Of(const Step& step, Shape& shape) {
    shape.foldable = false;
    shape.entries.clear();
    shape.cj_root = kNoEntry;
    if (step.kind != Step::Kind::Assign || step.assign.unless_preset >= 0) return;
    ++generation_;
    if (!Walk(step.assign.value, shape)) return;
    shape.value_root = position_[step.assign.value];
    if (step.assign.cj_term != kNoExpr) {
      if (!Walk(step.assign.cj_term, shape)) return;
      shape.cj_root = position_[step.assign.cj_term];
    }
    shape.target = step.assign.target;
    shape.foldable = true;
  }

 private:
  bool Terminal(ExprId id, Entry& entry) const {
    const ir::Node& node = plan_.graph.node(id);
    entry.op = node.op;
    if (node.op == Op::Constant) {
      std::memcpy(&entry.constant_bits, &node.value, sizeof node.value);
      return true;
    }
    if (node.op == Op::Time) return true;
    std::optional<Slot> slot = plan_.ReadSlot(id, true);
    if (!slot) return false;
    entry.reads_memory = true;
    entry.slot = *slot;
    return true;
  }

  bool Walk(ExprId root, Shape& shape) {
    pending_.assign({{root, false}});
    while (!pending_.empty()) {
      auto [id, operands_walked] = pending_.back();
      pending_.pop_back();
      if (stamp_[id] == generation_) continue;
      Entry entry;
      entry.id = id;
      const ir::Node& node = plan_.graph.node(id);
      bool terminal = Terminal(id, entry);
      if (!terminal && !operands_walked) {
        pending_.push_back({id, true});
        for (int i = ir::Arity(node.op) - 1; i >= 0; --i) pending_.push_back({node.operands[i], false});
        continue;
      }
      if (!terminal)
        for (int i = 0; i < ir::Arity(node.op); ++i) entry.operands[i] = position_[node.operands[i]];
      stamp_[id] = generation_;
      position_[id] = static_cast<std::uint32_t>(shape.entries.size());
      shape.entries.push_back(entry);
      if (shape.entries.size() > kMaximumShapeEntries) return false;
    }
    return true;
  }

  const ModelPlan& plan_;
  std::vector<std::uint32_t> stamp_, position_;
  std::uint32_t generation_ = 0;
  std::vector<std::pair<ExprId, bool>> pending_;
};

class Folder {
 public:
  Folder(const ModelPlan& plan, const std::vector<Step>& steps)
      : steps_(steps), shaper_(plan), mark_(plan.graph.size(), 0) {}

  std::vector<Step> Run() {
    std::vector<Step> folded;
    for (std::size_t first = 0; first < steps_.size();) {
      std::optional<Step> repeat = LongestRun(first);
      if (repeat) {
        first += repeat->repeat->count * repeat->repeat->body.size();
        folded.push_back(std::move(*repeat));
      } else {
        folded.push_back(steps_[first]);
        ++first;
      }
    }
    return folded;
  }

 private:
  // The shapes of the last few steps looked at. Every caller looks at most
  // 2 * kMaximumPeriod consecutive steps at once, so those never evict each other.
  const Shape& ShapeAt(std::size_t step) {
    CachedShape& cached = recent_[step % recent_.size()];
    if (cached.step != step) {
      shaper_.Of(steps_[step], cached.shape);
      cached.step = step;
    }
    return cached.shape;
  }

  std::optional<Step> LongestRun(std::size_t first) {
    std::size_t best_period = 0;
    std::uint32_t best_count = 0;
    for (std::size_t period = 1; period <= kMaximumPeriod; ++period) {
      // A multiple of a period that repeats covers no more than that period does.
      if (best_period != 0 && period % best_period == 0) continue;
      std::uint32_t count = RunLength(first, period);
      if (count >= kMinimumRepetitions && count * period > best_count * best_period) {
        best_count = count;
        best_period = period;
      }
    }
    if (best_count == 0) return std::nullopt;
    return Fold(first, best_period, best_count);
  }

  // How many groups of `period` steps from `first` on repeat one computation
  // with the same displacement from each group to the next.
  std::uint32_t RunLength(std::size_t first, std::size_t period) {
    if (first + 2 * period > steps_.size()) return 1;
    for (std::size_t r = 0; r < period; ++r)
      if (!Displacement(ShapeAt(first + r), ShapeAt(first + period + r), strides_[r])) return 1;
    if (SharesWorkWithNext(first, period)) return 1;
    std::uint32_t count = 2;
    for (std::size_t group = first + period; group + 2 * period <= steps_.size(); group += period) {
      for (std::size_t r = 0; r < period; ++r)
        if (!Displacement(ShapeAt(group + r), ShapeAt(group + period + r), next_) || next_ != strides_[r]) return count;
      if (SharesWorkWithNext(group, period)) return count;
      ++count;
    }
    return count;
  }

  // True when the group after `group` recomputes, in another place, a value
  // this group computes: unrolled, the two would share it.
  bool SharesWorkWithNext(std::size_t group, std::size_t period) {
    ++tag_;
    for (std::size_t r = 0; r < period; ++r)
      for (const Entry& entry : ShapeAt(group + r).entries)
        if (Computed(entry)) mark_[entry.id] = tag_;
    for (std::size_t r = 0; r < period; ++r) {
      const Shape& now = ShapeAt(group + r);
      const Shape& next = ShapeAt(group + period + r);
      for (std::size_t q = 0; q < next.entries.size(); ++q) {
        const Entry& entry = next.entries[q];
        if (Computed(entry) && mark_[entry.id] == tag_ && entry.id != now.entries[q].id) return true;
      }
    }
    return false;
  }

  static bool Computed(const Entry& entry) {
    return !entry.reads_memory && entry.op != Op::Constant && entry.op != Op::Time;
  }

  std::optional<Step> Fold(std::size_t first, std::size_t period, std::uint32_t count) {
    Repetition repetition;
    repetition.count = count;
    std::vector<std::pair<ExprId, std::int64_t>> reads;
    std::vector<std::pair<Slot, std::int64_t>> slots;
    std::vector<std::int64_t> strides;
    for (std::size_t r = 0; r < period; ++r) {
      const Shape& shape = ShapeAt(first + r);
      Displacement(shape, ShapeAt(first + period + r), strides);
      if (strides.back() == 0) return std::nullopt;  // every iteration would write one slot
      repetition.body.push_back(steps_[first + r].assign);
      repetition.target_strides.push_back(strides.back());
      std::size_t k = 0;
      for (const Entry& entry : shape.entries) {
        if (!entry.reads_memory) continue;
        reads.push_back({entry.id, strides[k]});
        slots.push_back({entry.slot, strides[k]});
        ++k;
      }
    }
    std::sort(reads.begin(), reads.end());
    reads.erase(std::unique(reads.begin(), reads.end()), reads.end());
    for (std::size_t k = 1; k < reads.size(); ++k)
      if (reads[k].first == reads[k - 1].first) return std::nullopt;  // one value, two strides
    for (const auto& [slot, stride] : slots)
      if (stride == 0 && WrittenByRun(repetition, slot)) return std::nullopt;  // it would be read before the loop
    for (const auto& read : reads)
      if (read.second != 0) repetition.moving.push_back(read);
    Step step;
    step.kind = Step::Kind::Repeat;
    step.repeat = std::make_shared<const Repetition>(std::move(repetition));
    return step;
  }

  static bool WrittenByRun(const Repetition& repetition, Slot slot) {
    for (std::size_t r = 0; r < repetition.body.size(); ++r) {
      const Slot& target = repetition.body[r].target;
      if (target.buffer != slot.buffer) continue;
      std::int64_t offset = std::int64_t{slot.index} - std::int64_t{target.index};
      std::int64_t stride = repetition.target_strides[r];
      if (offset % stride == 0 && offset / stride >= 0 && offset / stride < repetition.count) return true;
    }
    return false;
  }

  struct CachedShape {
    std::size_t step = SIZE_MAX;
    Shape shape;
  };

  const std::vector<Step>& steps_;
  Shaper shaper_;
  std::array<CachedShape, 2 * kMaximumPeriod> recent_;
  // RunLength's displacements, kept to reuse their storage.
  std::array<std::vector<std::int64_t>, kMaximumPeriod> strides_;
  std::vector<std::int64_t> next_;
  std::vector<std::uint32_t> mark_;
  std::uint32_t tag_ = 0;
};

}  // namespace

std::vector<Step> RerollUniformRuns(const ModelPlan& plan, const std::vector<Step>& steps) {
  return Folder(plan, steps).Run();
}

}  // namespace cdpm::codegen
