#pragma once
// The CT-node heuristic interface and the registry of heuristics by name. A heuristic gives an admissible
// bound on the extra cost a node's conflicts force (its h); the search calls it when it first pops a node whose
// conflicts are all classified. Adding one: its own file pair (a class deriving from Heuristic, or from
// PairwiseHeuristic for one built on agent pairs) and one line in heuristic_types() (heuristic.cpp).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/ct_node.hpp"
#include "core/deadline.hpp"
#include "low_level/mdd.hpp"

namespace mlcbs {

struct HeuristicStats {
  std::uint64_t pair_searches = 0;  // 2-agent sub-searches run (WDG)
  std::uint64_t memo_hits = 0;      // pair weights found in the memo (equal constraint sets)
  std::uint64_t parent_reuses = 0;  // pair weights copied from the parent (neither agent replanned)
  std::uint64_t merges = 0;         // MDD merges run to test dependency
};

class Heuristic {
 public:
  // The MDD of an agent at the node being evaluated, at its current cost.
  using MddOf = std::function<std::shared_ptr<const Mdd>(int agent)>;
  // A lower bound on (ideally, the optimum of) the agents' joint sum of costs under their constraints.
  using SolveGroup = std::function<int(const std::vector<int>& agents)>;

  virtual ~Heuristic() = default;
  // h of `node`, whose conflicts are all classified; stores the pair weights it used in node.pair_weights (the
  // feature of a conflict's pair, features.hpp). Throws TimeLimitReached once the deadline has passed.
  // Thread-safe: lookahead children are evaluated on several threads, sharing what the heuristic memoises (which
  // must not depend on which thread computes it first).
  virtual int evaluate(CTNode& node, const std::vector<const AgentState*>& view, const MddOf& mdd_of,
                       const SolveGroup& solve_group, const Deadline& deadline) = 0;
  virtual HeuristicStats stats() const = 0;
};

// A heuristic by name: the option's value, the name of the configuration it makes (solver_name() in cbs.hpp) and
// what computes it. Options hold a pointer to its registry entry, so that the engine compares no names.
struct HeuristicType {
  const char* name;         // "none", "cg", "dg", "wdg"
  const char* solver_name;  // "ICBS", "CBSH-CG", "CBSH-DG", "CBSH2-WDG"
  // Null for "none": no h beyond the pathmax bound, and no work for it. With `clusters`, the cluster bound
  // (cluster_bound.hpp) adds to the pairwise one.
  std::unique_ptr<Heuristic> (*make)(bool clusters);
  bool bounds() const { return make != nullptr; }
  // A heuristic of this type, null for "none".
  std::unique_ptr<Heuristic> instance(bool clusters) const { return bounds() ? make(clusters) : nullptr; }
};
// Every heuristic, in the order an unknown name's error lists them.
const std::vector<HeuristicType>& heuristic_types();
// Throws InputError for an unknown name, listing the known ones.
const HeuristicType& heuristic_type(const std::string& name);
const HeuristicType& default_heuristic();  // "wdg"

}  // namespace mlcbs
