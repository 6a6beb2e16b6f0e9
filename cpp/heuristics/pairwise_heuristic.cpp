#include "heuristics/pairwise_heuristic.hpp"

#include <algorithm>
#include <map>

#include "heuristics/vertex_cover.hpp"

namespace mlcbs {

int PairwiseHeuristic::evaluate(CTNode& node, const std::vector<const AgentState*>& view, const MddOf& mdd_of,
                                const SolveGroup& solve_group, const Deadline& deadline) {
  // One entry per conflicting pair, cardinal if any of its conflicts is; ordered for determinism.
  std::map<std::pair<int, int>, bool> pairs;
  for (const Conflict& c : node.conflicts) {
    bool& cardinal = pairs[std::minmax(c.a1, c.a2)];
    cardinal = cardinal || c.cardinality == Cardinality::Cardinal;
  }
  std::vector<WeightedEdge> edges;
  node.pair_weights.clear();
  for (const auto& [pair, cardinal] : pairs) {
    deadline.check();
    const int w = pair_weight(pair.first, pair.second, cardinal, node, view, mdd_of, solve_group, deadline);
    node.pair_weights.push_back({pair.first, pair.second, w});
    if (w > 0) edges.push_back({pair.first, pair.second, w});
  }
  const int cover = min_weighted_vertex_cover(edges, 1 << 20, &deadline);
  if (!clusters_) return cover;
  std::vector<char> covered(view.size(), 0);
  for (const WeightedEdge& e : edges) covered[e.a] = covered[e.b] = 1;
  return cover + clusters_->evaluate(node, view, covered, mdd_of, solve_group, deadline);
}

}  // namespace mlcbs
