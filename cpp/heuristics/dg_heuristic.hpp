#pragma once
// DG: the dependency graph; a pair weighs 1 when the two agents are dependent, that is when a conflict of theirs is
// cardinal or their MDDs cannot be merged without one (Li et al. 2019). A pair's weight depends only on the two
// agents' constraint sets, so it is copied from the parent while neither changed, and memoised by those sets.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "heuristics/pairwise_heuristic.hpp"

namespace mlcbs {

class DgHeuristic : public PairwiseHeuristic {
 public:
  using PairwiseHeuristic::PairwiseHeuristic;

 protected:
  int pair_weight(int a, int b, bool cardinal, const CTNode& node, const std::vector<const AgentState*>& view,
                  const MddOf& mdd_of, const SolveGroup& solve_group, const Deadline& deadline) final;
  // The weight of a pair found dependent: 1 here; WDG's is the pair's extra cost (wdg_heuristic.hpp). Runs
  // without the lock.
  virtual int dependent_weight(int /*a*/, int /*b*/, const std::vector<const AgentState*>& /*view*/,
                               const SolveGroup& /*solve_group*/) {
    return 1;
  }

 private:
  struct MemoEntry {
    int a, b;
    ConstraintSetPtr ca, cb;
    int weight;
  };
  std::unordered_map<std::uint64_t, std::vector<MemoEntry>> memo_;  // guarded by mutex_
};

}  // namespace mlcbs
