#include "mlcbs/heuristic.hpp"

#include <algorithm>
#include <map>

#include "mlcbs/error.hpp"
#include "mlcbs/vertex_cover.hpp"

namespace mlcbs {

const std::vector<HeuristicType>& heuristic_types() {
  static const std::vector<HeuristicType> types{
      {"none", "ICBS", HeuristicKind::None},
      {"cg", "CBSH-CG", HeuristicKind::CG},
      {"dg", "CBSH-DG", HeuristicKind::DG},
      {"wdg", "CBSH2-WDG", HeuristicKind::WDG},
  };
  return types;
}

const HeuristicType& heuristic_type(const std::string& name) {
  for (const HeuristicType& type : heuristic_types())
    if (name == type.name) return type;
  std::string known;
  for (const HeuristicType& type : heuristic_types()) known += (known.empty() ? "" : ", ") + std::string(type.name);
  throw InputError("", 0, "unknown heuristic '" + name + "' (known: " + known + ")");
}

const HeuristicType& default_heuristic() {
  static const HeuristicType& wdg = heuristic_type("wdg");
  return wdg;
}

int PairwiseHeuristic::evaluate(CTNode& node, const std::vector<const AgentState*>& view, const MddOf& mdd_of,
                                const SolvePair& solve_pair, const Deadline& deadline) {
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
    const int w = kind_ == HeuristicKind::CG ? (cardinal ? 1 : 0)
                                             : pair_weight(pair.first, pair.second, cardinal, node, view, mdd_of, solve_pair);
    node.pair_weights.push_back({pair.first, pair.second, w});
    if (w > 0) edges.push_back({pair.first, pair.second, w});
  }
  return min_weighted_vertex_cover(edges, 1 << 20, &deadline);
}

int PairwiseHeuristic::pair_weight(int a, int b, bool cardinal, const CTNode& node,
                                   const std::vector<const AgentState*>& view, const MddOf& mdd_of,
                                   const SolvePair& solve_pair) {
  // The weight depends only on the two agents' constraint sets, so the parent's value holds while neither changed.
  if (node.parent != nullptr && constraints_inherited(node, a) && constraints_inherited(node, b)) {
    const auto& pw = node.parent->pair_weights;
    auto it = std::find_if(pw.begin(), pw.end(), [&](const PairWeight& p) { return p.a == a && p.b == b; });
    if (it != pw.end()) {
      const std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.parent_reuses;
      return it->weight;
    }
  }
  const ConstraintSetPtr& ca = view[a]->constraints;
  const ConstraintSetPtr& cb = view[b]->constraints;
  const std::uint64_t key = ca->hash() * 31 + cb->hash() + (static_cast<std::uint64_t>(a) << 40) + b;
  const std::uint64_t kind_salt = kind_ == HeuristicKind::DG ? 1 : 2;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto bucket = memo_.find(key ^ kind_salt);
    if (bucket != memo_.end())
      for (const MemoEntry& e : bucket->second)
        if (e.a == a && e.b == b && e.ca->same_as(*ca) && e.cb->same_as(*cb)) {
          ++stats_.memo_hits;
          return e.weight;
        }
  }
  bool dependent = cardinal;
  if (!dependent) dependent = mdds_dependent(*mdd_of(a), *mdd_of(b));
  int weight = dependent ? 1 : 0;
  if (dependent && kind_ == HeuristicKind::WDG) weight = std::max(1, solve_pair(a, b) - view[a]->cost() - view[b]->cost());
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!cardinal) ++stats_.merges;
  if (dependent && kind_ == HeuristicKind::WDG) ++stats_.pair_searches;
  memo_[key ^ kind_salt].push_back({a, b, ca, cb, weight});
  return weight;
}

}  // namespace mlcbs
