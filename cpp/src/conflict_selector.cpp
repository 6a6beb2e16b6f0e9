#include "mlcbs/conflict_selector.hpp"

#include <utility>

#include "mlcbs/error.hpp"

namespace mlcbs {

namespace {

class RandomSelector : public ConflictSelector {
 public:
  std::size_t select(const std::vector<Conflict>& conflicts, SelectionContext& context) override {
    return context.rng.below(conflicts.size());
  }
};

// Picks uniformly at random among the conflicts with the smallest key.
template <class Key>
std::size_t random_among_smallest(const std::vector<Conflict>& conflicts, SelectionContext& context, Key key) {
  std::vector<std::size_t> best;
  for (std::size_t i = 0; i < conflicts.size(); ++i) {
    if (!best.empty() && key(conflicts[best[0]]) < key(conflicts[i])) continue;
    if (!best.empty() && key(conflicts[i]) < key(conflicts[best[0]])) best.clear();
    best.push_back(i);
  }
  return best[context.rng.below(best.size())];
}

class EarliestSelector : public ConflictSelector {
 public:
  std::size_t select(const std::vector<Conflict>& conflicts, SelectionContext& context) override {
    return random_among_smallest(conflicts, context, [](const Conflict& c) { return c.t; });
  }
};

class O0Selector : public ConflictSelector {
 public:
  std::size_t select(const std::vector<Conflict>& conflicts, SelectionContext& context) override {
    // Cardinal < SemiCardinal < NonCardinal in the enum order; Unknown is never left when this runs.
    return random_among_smallest(conflicts, context,
                                 [](const Conflict& c) { return std::make_pair(static_cast<int>(c.cardinality), c.t); });
  }
  bool needs_cardinality() const override { return true; }
};

}  // namespace

const std::vector<std::string>& selector_names() {
  static const std::vector<std::string> names{"o0", "earliest", "random"};
  return names;
}

std::unique_ptr<ConflictSelector> make_selector(const std::string& name) {
  if (name == "o0") return std::make_unique<O0Selector>();
  if (name == "earliest") return std::make_unique<EarliestSelector>();
  if (name == "random") return std::make_unique<RandomSelector>();
  std::string known;
  for (const auto& n : selector_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("", 0, "unknown conflict selector '" + name + "' (known: " + known + ")");
}

}  // namespace mlcbs
