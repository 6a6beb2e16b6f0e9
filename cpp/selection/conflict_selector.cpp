#include "selection/conflict_selector.hpp"

#include <algorithm>
#include <utility>

#include "core/error.hpp"
#include "core/named.hpp"
#include "selection/feature_schema.hpp"
#include "selection/oracle.hpp"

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
    return random_among_smallest(conflicts.size(), context.rng, [&](std::size_t i) { return conflicts[i].t; });
  }
};

// A selector's shortlist: its top n conflicts by `key` (ties by index: no randomness needed), less the non-cardinal
// ones, of which the lookahead takes the first whose children both raise the bound (f-cardinal); else its top pick.
// A non-cardinal conflict's children keep the node's cost, so only a higher h on both sides could raise the bound,
// which is rare and costs a lookahead.
template <typename Key>
std::size_t shortlist_pick(const std::vector<Conflict>& conflicts, SelectionContext& context, std::size_t n,
                           const Key& key) {
  std::vector<std::size_t> order(conflicts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  n = std::min(n, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), order.end(),
                    [&](std::size_t a, std::size_t b) { return std::make_pair(key(a), a) < std::make_pair(key(b), b); });
  order.resize(n);
  const std::size_t top = order.front();
  order.erase(std::remove_if(order.begin(), order.end(),
                             [&](std::size_t i) { return conflicts[i].cardinality == Cardinality::NonCardinal; }),
              order.end());
  return first_rising(order, *context.lookahead).value_or(top);
}

class O0Selector : public ConflictSelector {
 public:
  O0Selector(std::size_t shortlist, bool latest) : shortlist_(shortlist), latest_(latest) {}
  std::size_t select(const std::vector<Conflict>& conflicts, SelectionContext& context) override {
    // Cardinal < SemiCardinal < NonCardinal in the enum order; Unknown is never left when this runs.
    const auto key = [&](std::size_t i) {
      auto k = o0_key(conflicts[i]);
      if (latest_) std::get<2>(k) = -std::get<2>(k);
      return k;
    };
    if (shortlist_ > 0) return shortlist_pick(conflicts, context, shortlist_, key);
    return random_among_smallest(conflicts.size(), context.rng, key);
  }
  bool needs_cardinality() const override { return true; }
  bool needs_lookahead() const override { return shortlist_ > 0; }

 private:
  std::size_t shortlist_;
  bool latest_;
};

class LinearSelector : public ConflictSelector {
 public:
  LinearSelector(const std::vector<double>& weights, bool o0_when_cardinals, std::size_t shortlist)
      : weights_(Eigen::Map<const Eigen::VectorXd>(weights.data(), static_cast<Eigen::Index>(weights.size()))),
        o0_when_cardinals_(o0_when_cardinals),
        shortlist_(shortlist) {}
  std::size_t select(const std::vector<Conflict>& conflicts, SelectionContext& context) override {
    if (o0_when_cardinals_ && std::count_if(conflicts.begin(), conflicts.end(), [](const Conflict& c) {
          return c.cardinality == Cardinality::Cardinal;
        }) >= 2)
      return O0Selector(0, false).select(conflicts, context);
    const Eigen::VectorXd scores = context.features->normalized() * weights_;
    const auto key = [&](std::size_t i) { return std::make_pair(-scores[static_cast<Eigen::Index>(i)], o0_key(conflicts[i])); };
    if (shortlist_ == 0) return random_among_smallest(conflicts.size(), context.rng, key);
    return shortlist_pick(conflicts, context, shortlist_, key);
  }
  bool needs_cardinality() const override { return true; }
  bool needs_features() const override { return true; }
  bool needs_lookahead() const override { return shortlist_ > 0; }

 private:
  Eigen::VectorXd weights_;
  bool o0_when_cardinals_;
  std::size_t shortlist_;
};

}  // namespace

const std::vector<SelectorType>& selector_types() {
  static const std::vector<SelectorType> types{
      {"o0", false, [](const std::vector<double>&, bool, std::size_t shortlist) -> std::unique_ptr<ConflictSelector> { return std::make_unique<O0Selector>(shortlist, false); }},
      {"o0-latest", false, [](const std::vector<double>&, bool, std::size_t shortlist) -> std::unique_ptr<ConflictSelector> { return std::make_unique<O0Selector>(shortlist, true); }},
      {"earliest", false, [](const std::vector<double>&, bool, std::size_t) -> std::unique_ptr<ConflictSelector> { return std::make_unique<EarliestSelector>(); }},
      {"random", false, [](const std::vector<double>&, bool, std::size_t) -> std::unique_ptr<ConflictSelector> { return std::make_unique<RandomSelector>(); }},
      {"o1", false, [](const std::vector<double>&, bool, std::size_t) { return make_oracle_selector(OracleKind::O1); }},
      {"o2", false, [](const std::vector<double>&, bool, std::size_t) { return make_oracle_selector(OracleKind::O2); }},
      {"o1o2", false, [](const std::vector<double>&, bool, std::size_t) { return make_oracle_selector(OracleKind::O1O2); }},
      {"linear", true, [](const std::vector<double>& weights, bool o0_when_cardinals, std::size_t shortlist) -> std::unique_ptr<ConflictSelector> {
         return std::make_unique<LinearSelector>(weights, o0_when_cardinals, shortlist);
       }},
  };
  return types;
}

const SelectorType& selector_type(const std::string& name) {
  if (const SelectorType* type = find_named(selector_types(), name)) return *type;
  throw InputError("", 0, "unknown conflict selector '" + name + "' (known: " + names_of(selector_types()) + ")");
}

const SelectorType& default_selector() {
  static const SelectorType& o0 = selector_type("o0");
  return o0;
}

std::unique_ptr<ConflictSelector> make_selector(const SelectorType& type, const std::vector<double>& weights,
                                                bool o0_when_cardinals, std::size_t shortlist) {
  if (type.takes_weights && weights.size() != static_cast<std::size_t>(kNumFeatures))
    throw InputError("", 0, "the " + std::string(type.name) + " selector needs " + std::to_string(kNumFeatures) +
                                " weights, got " + std::to_string(weights.size()));
  return type.make(weights, o0_when_cardinals, shortlist);
}

std::unique_ptr<ConflictSelector> make_selector(const std::string& name, const std::vector<double>& weights,
                                                bool o0_when_cardinals, std::size_t shortlist) {
  return make_selector(selector_type(name), weights, o0_when_cardinals, shortlist);
}

}  // namespace mlcbs
