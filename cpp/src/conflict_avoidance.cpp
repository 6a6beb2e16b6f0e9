#include "mlcbs/conflict_avoidance.hpp"

#include <algorithm>

#include "mlcbs/constraints.hpp"

namespace mlcbs {

ConflictAvoidanceTable::ConflictAvoidanceTable(int width, const std::vector<const Path*>& paths) : width_(width) {
  for (const Path* p : paths) {
    const int cost = path_cost(*p);
    horizon_ = std::max(horizon_, cost);
    for (int t = 0; t < cost; ++t) {
      ++at_[vertex_key((*p)[t], t)];
      visits_[(*p)[t]].push_back(t);
      if (t > 0 && (*p)[t] != (*p)[t - 1]) ++moves_[move_key((*p)[t - 1], (*p)[t], t, width_)];
    }
    if (cost > 0) ++moves_[move_key((*p)[cost - 1], (*p)[cost], cost, width_)];
    rest_from_[p->back()] = cost;
  }
}

namespace {
int lookup(const std::unordered_map<std::uint64_t, int>& table, std::uint64_t key) {
  auto it = table.find(key);
  return it == table.end() ? 0 : it->second;
}
}  // namespace

int ConflictAvoidanceTable::step_conflicts(int from, int to, int t, const Path* own) const {
  int n = lookup(at_, vertex_key(to, t));
  auto rest = rest_from_.find(to);
  if (rest != rest_from_.end() && rest->second <= t) ++n;
  if (from != to) n += lookup(moves_, move_key(to, from, t, width_));
  if (own != nullptr) {  // remove what the agent's own old path contributed
    const int cost = path_cost(*own);
    if (cell_at(*own, t) == to) --n;
    if (from != to && t <= cost && t > 0 && (*own)[t - 1] == to && (*own)[t] == from) --n;
  }
  return n;
}

int ConflictAvoidanceTable::resting_conflicts(int goal, int t, const Path* own) const {
  auto it = visits_.find(goal);
  if (it == visits_.end()) return 0;
  int n = 0;
  for (int s : it->second) n += s > t;
  if (own != nullptr)
    for (int s = t + 1; s < path_cost(*own); ++s) n -= (*own)[s] == goal;
  return n;
}

}  // namespace mlcbs
