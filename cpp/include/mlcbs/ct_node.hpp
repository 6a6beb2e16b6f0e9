#pragma once
// A node of the constraint tree. It stores only what changed relative to its parent: the constraint added
// and the path replanned; full path sets and constraint tables are assembled by walking to the root.
#include <cstdint>
#include <utility>
#include <vector>

#include "mlcbs/conflict.hpp"
#include "mlcbs/constraints.hpp"
#include "mlcbs/solution.hpp"

namespace mlcbs {

struct CTNode {
  const CTNode* parent = nullptr;
  std::uint64_t id = 0;  // generation order
  int depth = 0;
  int g = 0;  // sum of costs
  int h = 0;  // admissible estimate of the cost still to add
  int f() const { return g + h; }

  std::vector<Constraint> constraints;           // added at this node
  std::vector<std::pair<int, Path>> new_paths;   // agent, its path from this node on (the root: every agent)
  std::vector<Conflict> conflicts;               // all conflicts of this node's paths; freed once expanded
  int num_conflicts = 0;                         // kept after `conflicts` is freed, for tie-breaking
};

// The path of every agent at `node` (pointers into the nodes on the way to the root).
std::vector<const Path*> collect_paths(const CTNode& node, int num_agents);
// The constraints on `agent` at `node`, as a table for the low level.
ConstraintTable collect_constraints(const CTNode& node, int agent, int width, int goal);

}  // namespace mlcbs
