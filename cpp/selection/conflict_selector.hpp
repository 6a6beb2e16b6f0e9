#pragma once
// Which conflict of a CT node to split on. One interface for every strategy: the cheap rules (O0, earliest,
// random), the lookahead oracles O1 and O2 (which look at the children each conflict would produce), and
// later a learned ranker. Everything a strategy may use reaches it through SelectionContext.
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Dense>

#include "core/conflict.hpp"
#include "core/rng.hpp"
#include "reasoning/reasoning.hpp"

namespace mlcbs {

// What splitting on a conflict would produce on one side: the child as the search would generate it.
struct ChildOutcome {
  bool feasible = false;  // false: the constrained agent has no path, the child is never generated
  int g = 0;              // sum of costs
  int h = 0;              // the search's heuristic of the child (computed only when asked for)
  int num_conflicts = 0;
};

// Builds children on demand for the node being expanded; `side` 0 constrains a1, 1 constrains a2.
class Lookahead {
 public:
  virtual ~Lookahead() = default;
  virtual ChildOutcome child(std::size_t conflict, int side, bool with_heuristic) = 0;
  // A bound no child's g + h falls below: the node's own f, since a child's h starts at the pathmax bound.
  // A child found at this floor settles min(left, right) without building the other side.
  virtual double bound_floor() const { return -std::numeric_limits<double>::infinity(); }
  // The side O1 builds first: the one whose child is the likelier to be at the floor (node_lookahead.cpp says
  // which). Either order gives the same scores; the better guess builds fewer children.
  virtual int first_side(std::size_t /*conflict*/) { return 0; }
  // A lower bound on the child's g + h known without building it (-infinity when there is none): enough to tell
  // that it rises above the floor.
  virtual double bound_without_child(std::size_t /*conflict*/, int /*side*/) { return -std::numeric_limits<double>::infinity(); }
};

// The node's conflict features (features.hpp), one row per conflict; computed on demand.
class FeatureSource {
 public:
  virtual ~FeatureSource() = default;
  virtual const Eigen::MatrixXd& raw() = 0;
  virtual const Eigen::MatrixXd& normalized() = 0;  // per node
};

struct NodeView;  // node_view.hpp

// Where a search gets the features of the nodes it expands when its selector or observer reads them: the learning
// layer's (node_features.hpp), handed to the search, which never computes features itself. It also keeps the
// search-wide history they read: the conflicts split on so far.
class FeatureProvider {
 public:
  virtual ~FeatureProvider() = default;
  // The features of `node`, computed on first use; `before` runs once before that (the search completes the node's
  // pair weights there, which a feature reads).
  virtual std::unique_ptr<FeatureSource> of(const NodeView& node, std::function<void()> before) = 0;
  // The search split a node on `conflict`.
  virtual void split_on(const Conflict& conflict) = 0;
};

struct SelectionContext {
  Rng& rng;                          // the search's seeded generator: the only source of randomness in tie-breaking
  Lookahead* lookahead = nullptr;    // set when the selector needs_lookahead()
  FeatureSource* features = nullptr; // set when the selector needs_features()
  const NodeView* node = nullptr;    // the node being expanded, read-only (set by the search; tests may leave it)
};

class ConflictSelector {
 public:
  virtual ~ConflictSelector() = default;
  // Index into `conflicts` (never empty) of the conflict to resolve.
  virtual std::size_t select(const std::vector<Conflict>& conflicts, SelectionContext& context) = 0;
  // Whether the conflicts must be classified (cardinal / semi / non) before select() is called.
  virtual bool needs_cardinality() const { return false; }
  // Whether select() looks at the children of the conflicts (context.lookahead must be set).
  virtual bool needs_lookahead() const { return false; }
  // Whether select() reads the conflicts' features (context.features must be set).
  virtual bool needs_features() const { return false; }
};

// A selector by name: the option's value and how to make one. The registry (conflict_selector.cpp) has one line per
// selector; options hold a pointer to its entry, so that the engine compares no names.
// "o0": cardinal, then semi-cardinal, then non-cardinal (target, then corridor conflicts first within a class); ties
// to the smallest time step, then uniformly at random (oracle O0 of the paper); with a shortlist of N > 0, the first
// of O0's top N, non-cardinal ones skipped, whose two children both raise the lower bound (an f-cardinal conflict,
// after Boyarski et al.'s f-aware prioritization, AAAI 2021), else O0's pick. "o0-latest": O0 with ties to the
// largest time step. "earliest": smallest time step, ties at random. "random": uniformly at random.
// "o1", "o2", "o1o2": the lookahead oracles (see oracle.hpp).
// "linear": the highest score features . weights (a learned ranker; `weights` must have one entry per feature),
// ties by the O0 key, then at random; with o0_when_cardinals, nodes with two or more cardinal conflicts are
// decided by O0 instead; with a shortlist of N > 0, the first of the model's top N conflicts, non-cardinal ones
// skipped, whose two children both raise the lower bound g + h (O1's lookahead, oracle.hpp's first_rising), else
// the model's top pick.
struct SelectorType {
  const char* name;
  bool takes_weights;  // a learned ranker: the options' linear_weights and o0_when_cardinals apply to it
  std::unique_ptr<ConflictSelector> (*make)(const std::vector<double>& weights, bool o0_when_cardinals,
                                            std::size_t shortlist);
};
// Every selector, in the order an unknown name's error lists them.
const std::vector<SelectorType>& selector_types();
// Throws InputError for an unknown name, listing the known ones.
const SelectorType& selector_type(const std::string& name);
const SelectorType& default_selector();  // "o0"

// Throws InputError for weights of the wrong size (a selector that takes weights needs one per feature).
std::unique_ptr<ConflictSelector> make_selector(const SelectorType& type, const std::vector<double>& weights = {},
                                                bool o0_when_cardinals = false, std::size_t shortlist = 0);
// The same by name (tests and tools); throws InputError for an unknown name too.
std::unique_ptr<ConflictSelector> make_selector(const std::string& name, const std::vector<double>& weights = {},
                                                bool o0_when_cardinals = false, std::size_t shortlist = 0);

// Index of a uniformly random conflict among those with the smallest key(conflict index).
template <class Key>
std::size_t random_among_smallest(std::size_t count, Rng& rng, Key key) {
  std::vector<std::size_t> best;
  for (std::size_t i = 0; i < count; ++i) {
    if (!best.empty() && key(best[0]) < key(i)) continue;
    if (!best.empty() && key(i) < key(best[0])) best.clear();
    best.push_back(i);
  }
  return best[rng.below(best.size())];
}

// The O0 key of a conflict: cardinality class (cardinal first), then the rank its reasoning module takes within the
// class (reasoning.cpp: target, then corridor, then the others), then time step. Without reasoning the middle part
// is the same for every conflict, and the order is the paper's: class, then time.
inline std::tuple<int, int, int> o0_key(const Conflict& c) {
  return {static_cast<int>(c.cardinality), o0_rank(c.reasoning), c.t};
}

}  // namespace mlcbs
