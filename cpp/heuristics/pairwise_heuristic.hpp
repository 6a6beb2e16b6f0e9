#pragma once
// The heuristics built on agent pairs (Felner et al. 2018; Li et al. 2019): each pair of agents in conflict gets
// a weight, and h is the minimum weighted vertex cover of that graph (vertex_cover.hpp). A subclass says how a
// pair is weighed.
#include <memory>
#include <mutex>
#include <vector>

#include "heuristics/cluster_bound.hpp"
#include "heuristics/heuristic.hpp"

namespace mlcbs {

class PairwiseHeuristic : public Heuristic {
 public:
  // With `clusters`, the cluster bound adds to the vertex cover (cluster_bound.hpp).
  explicit PairwiseHeuristic(bool clusters) : clusters_(clusters ? std::make_unique<ClusterBound>() : nullptr) {}
  int evaluate(CTNode& node, const std::vector<const AgentState*>& view, const MddOf& mdd_of,
               const SolveGroup& solve_group, const Deadline& deadline) final;
  HeuristicStats stats() const final {
    const std::lock_guard<std::mutex> lock(mutex_);
    return stats_;
  }

 protected:
  // The weight of pair a < b at `node`, cardinal if any of its conflicts is; may run on several threads at once.
  virtual int pair_weight(int a, int b, bool cardinal, const CTNode& node, const std::vector<const AgentState*>& view,
                          const MddOf& mdd_of, const SolveGroup& solve_group, const Deadline& deadline) = 0;

  mutable std::mutex mutex_;  // guards stats_ and what a subclass memoises
  HeuristicStats stats_;

 private:
  std::unique_ptr<ClusterBound> clusters_;  // null: off
};

}  // namespace mlcbs
