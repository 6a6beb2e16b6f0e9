#include "mlcbs/conflict_selector.hpp"

#include "mlcbs/error.hpp"

namespace mlcbs {

namespace {

class RandomSelector : public ConflictSelector {
 public:
  std::size_t select(const std::vector<Conflict>& conflicts, SelectionContext& context) override {
    return context.rng.below(conflicts.size());
  }
};

class EarliestSelector : public ConflictSelector {
 public:
  std::size_t select(const std::vector<Conflict>& conflicts, SelectionContext& context) override {
    std::vector<std::size_t> best;
    for (std::size_t i = 0; i < conflicts.size(); ++i) {
      if (!best.empty() && conflicts[i].t > conflicts[best[0]].t) continue;
      if (!best.empty() && conflicts[i].t < conflicts[best[0]].t) best.clear();
      best.push_back(i);
    }
    return best[context.rng.below(best.size())];
  }
};

}  // namespace

const std::vector<std::string>& selector_names() {
  static const std::vector<std::string> names{"earliest", "random"};
  return names;
}

std::unique_ptr<ConflictSelector> make_selector(const std::string& name) {
  if (name == "earliest") return std::make_unique<EarliestSelector>();
  if (name == "random") return std::make_unique<RandomSelector>();
  std::string known;
  for (const auto& n : selector_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("", 0, "unknown conflict selector '" + name + "' (known: " + known + ")");
}

}  // namespace mlcbs
