#pragma once
// What one low-level search is asked: an agent's start and goal, its constraints, the paths to avoid.
#include <vector>

#include "core/constraints.hpp"
#include "core/solution.hpp"
#include "low_level/conflict_avoidance.hpp"

namespace mlcbs {

struct PathRequest {
  int start, goal;
  const std::vector<int>* distance_to_goal;    // exact BFS distances from every cell to `goal`
  const ConstraintTable* constraints;
  const ConflictAvoidanceTable* avoid = nullptr;  // optional tie-breaking table
  const Path* own_old_path = nullptr;            // excluded from `avoid`
};

}  // namespace mlcbs
