#pragma once
// A node of the constraint tree. It stores only what changed relative to its parent (the agents replanned,
// with their new constraint sets); the full state is assembled by walking to the root.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/conflict.hpp"
#include "core/constraint_set.hpp"
#include "core/solution.hpp"

namespace mlcbs {

// An agent's constraints and its cost-minimal path under them, from some CT node on.
struct AgentState {
  int agent;
  Path path;
  ConstraintSetPtr constraints;
  std::uint64_t version = 0;  // unique per (path, constraints) content within a search: equal versions, equal states
  int cost() const { return path_cost(path); }
};

// A dependency-graph edge weight computed at a node; children reuse it while neither agent changes.
struct PairWeight {
  int a, b;  // a < b
  int weight;
};

// Agents, no two of them dependent, that cannot all keep their costs (heuristics/cluster_bound.hpp): `extra` is a
// lower bound on what their costs must rise together. It holds at a descendant while their costs are those here.
struct AgentCluster {
  std::vector<int> agents, costs;
  int extra;
};

// A child generated without its low-level search: the split it stands for (CTNode::deferred).
struct DeferredSplit {
  Conflict conflict;
  int side;
};

struct CTNode {
  const CTNode* parent = nullptr;
  std::uint64_t id = 0;  // generation order
  int depth = 0;
  int g = 0;                   // sum of costs
  int h = 0;                   // admissible estimate of the cost still to add
  bool h_computed = false;     // false: h is only the pathmax bound inherited at generation
  int f() const { return g + h; }

  std::vector<AgentState> changed;        // agents whose state differs from the parent (the root: all)
  std::vector<Conflict> conflicts;        // all conflicts of this node's paths; freed once expanded unless a child is deferred
  int num_conflicts = 0;                  // kept after `conflicts` is freed, for tie-breaking
  std::vector<PairWeight> pair_weights;   // dependency weights of this node's conflicting pairs
  std::vector<std::shared_ptr<const AgentCluster>> clusters;  // the cluster bound's, when it is on
  // Set on a child whose g is a lower bound and whose paths are not planned yet: the search builds it when it is
  // first popped (Search::build_deferred), from its parent, which keeps its conflicts for it (not freed then).
  std::unique_ptr<DeferredSplit> deferred;
};

// The state of every agent at `node` (pointers into the nodes on the way to the root): O(depth + k).
std::vector<const AgentState*> collect_view(const CTNode& node, int num_agents);

// Whether `agent`'s constraints at `node` are those of its parent (it was not replanned with a new constraint).
bool constraints_inherited(const CTNode& node, int agent);

}  // namespace mlcbs
