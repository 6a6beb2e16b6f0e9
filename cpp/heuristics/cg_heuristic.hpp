#pragma once
// CG: the cardinal conflict graph; a pair weighs 1 when one of its conflicts is cardinal (Felner et al. 2018).
#include "heuristics/pairwise_heuristic.hpp"

namespace mlcbs {

class CgHeuristic : public PairwiseHeuristic {
 public:
  using PairwiseHeuristic::PairwiseHeuristic;

 protected:
  int pair_weight(int, int, bool cardinal, const CTNode&, const std::vector<const AgentState*>&, const MddOf&,
                  const SolveGroup&, const Deadline&) override {
    return cardinal ? 1 : 0;
  }
};

}  // namespace mlcbs
