#pragma once
// WDG: the weighted dependency graph; a dependent pair weighs its extra cost, the optimum (or, cut off at the
// pair budget, the lower bound) of a 2-agent search under the two agents' constraints minus their current costs,
// at least 1 (Li et al. 2019). Reuse and memo as DG's.
#include <algorithm>

#include "heuristics/dg_heuristic.hpp"

namespace mlcbs {

class WdgHeuristic : public DgHeuristic {
 public:
  using DgHeuristic::DgHeuristic;

 protected:
  int dependent_weight(int a, int b, const std::vector<const AgentState*>& view, const SolveGroup& solve_group) override {
    const int weight = std::max(1, solve_group({a, b}) - view[a]->cost() - view[b]->cost());
    const std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.pair_searches;
    return weight;
  }
};

}  // namespace mlcbs
