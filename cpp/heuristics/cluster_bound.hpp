#pragma once
// The cluster bound, after the cluster heuristic of Shen et al. (ICAPS 2023): agents whose conflicts are all with
// agents they are independent of (no pairwise bound covers them) may still be unable to all keep their costs as a
// group. For an agent in conflict with several such agents, its MDD is pruned to the paths each of them can coexist
// with (mdd_keep_compatible); when nothing is left, that agent and those that pruned it form a cluster, whose extra
// cost (at least 1; a budgeted joint search of the group gives more) adds to the pairwise bound, the clusters and the
// pairwise graph's agents being disjoint. A node inherits its parent's clusters while their agents' costs are the
// same (constraints only accumulate down the tree, so the bound still holds).
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "heuristics/heuristic.hpp"

namespace mlcbs {

class ClusterBound {
 public:
  // The bound the clusters add at `node`, over the agents not `covered` (by the pairwise graph's positive edges),
  // stored in node.clusters. `covered` is extended by the clusters' agents. Thread-safe.
  int evaluate(CTNode& node, const std::vector<const AgentState*>& view, std::vector<char>& covered,
               const Heuristic::MddOf& mdd_of, const Heuristic::SolveGroup& solve_group, const Deadline& deadline);

 private:
  // A pruned MDD's surviving nodes, named by the pruning that left them (0: all of them, none pruned yet), so
  // that a memo lookup compares numbers, not node sets.
  struct Alive {
    std::shared_ptr<const std::vector<char>> nodes;
    std::uint64_t id = 0;
  };
  // mdd_keep_compatible, memoised: sibling nodes repeat most prunings (their MDDs are shared, from the cache).
  // True when it pruned some node.
  bool keep_compatible(const std::shared_ptr<const Mdd>& a, Alive& alive, const std::shared_ptr<const Mdd>& b,
                       const Deadline& deadline);

  struct Pruning {
    std::shared_ptr<const Mdd> a, b;  // held, so that their addresses stay theirs
    std::uint64_t from;               // the Alive::id pruned
    Alive kept;
    bool pruned;
  };
  // solve_group() of a cluster, memoised by its agents' constraint sets (what their joint optimum depends on, as a
  // WDG pair weight does): a cluster found again at a sibling or a descendant is not searched again.
  int group_cost(const std::vector<int>& agents, const std::vector<const AgentState*>& view,
                 const Heuristic::SolveGroup& solve_group);

  struct Group {
    std::vector<int> agents;
    std::vector<ConstraintSetPtr> constraints;
    int cost;
  };
  mutable std::mutex mutex_;
  std::unordered_map<std::uint64_t, std::vector<Group>> groups_;
  std::unordered_map<std::uint64_t, std::vector<Pruning>> memo_;
  std::size_t memo_size_ = 0, memo_bytes_ = 0;
  std::uint64_t next_id_ = 1;  // never reused, across the memo's fresh starts
};

}  // namespace mlcbs
