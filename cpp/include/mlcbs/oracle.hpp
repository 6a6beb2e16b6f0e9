#pragma once
// The lookahead oracles of Huang, Dilkina and Koenig (AAAI 2021). Each builds, for every conflict of the node,
// both children as the search would and scores the conflict from them:
//   O1: min(g_left + h_left, g_right + h_right) with the search's heuristic; higher is better (tighter bound).
//   O2: min(conflicts of the left child, conflicts of the right child); lower is better.
// An infeasible child is a closed branch: it counts +infinity in O1's minimum and is skipped in O2's
// (a conflict whose children are both infeasible scores -1 there, the best, since choosing it prunes the node).
// O1 builds a right child only when the left one's bound is above the lookahead's bound_floor(): at the floor,
// the minimum is known without it.
#include <cstddef>
#include <vector>

#include "mlcbs/conflict_selector.hpp"

namespace mlcbs {

std::vector<double> o1_scores(std::size_t num_conflicts, Lookahead& lookahead);
std::vector<double> o2_scores(std::size_t num_conflicts, Lookahead& lookahead);
// The candidate (a conflict index; the list is not empty) of the highest O1 score, the first listed on ties,
// building the children in the listed order and as few as O1's argmax needs (the learned shortlist's decision).
std::size_t o1_best_of(const std::vector<std::size_t>& candidates, Lookahead& lookahead);

enum class OracleKind {
  O1,    // highest O1 score; ties by the O0 key, then at random
  O2,    // lowest O2 score; ties by the O0 key, then at random
  O1O2,  // highest O1 score; ties by the lowest O2 score, then the O0 key, then at random (the authors' models)
};
std::unique_ptr<ConflictSelector> make_oracle_selector(OracleKind kind);

}  // namespace mlcbs
