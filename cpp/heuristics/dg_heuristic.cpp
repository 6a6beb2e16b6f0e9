#include "heuristics/dg_heuristic.hpp"

#include <algorithm>

namespace mlcbs {

int DgHeuristic::pair_weight(int a, int b, bool cardinal, const CTNode& node, const std::vector<const AgentState*>& view,
                             const MddOf& mdd_of, const SolveGroup& solve_group, const Deadline& deadline) {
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
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto bucket = memo_.find(key);
    if (bucket != memo_.end())
      for (const MemoEntry& e : bucket->second)
        if (e.a == a && e.b == b && e.ca->same_as(*ca) && e.cb->same_as(*cb)) {
          ++stats_.memo_hits;
          return e.weight;
        }
  }
  const bool dependent = cardinal || mdds_dependent(*mdd_of(a), *mdd_of(b), &deadline);
  const int weight = dependent ? dependent_weight(a, b, view, solve_group) : 0;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!cardinal) ++stats_.merges;
  memo_[key].push_back({a, b, ca, cb, weight});
  return weight;
}

}  // namespace mlcbs
