#include "mlcbs/conflict_avoidance.hpp"

#include <algorithm>

#include "mlcbs/constraints.hpp"

namespace mlcbs {

namespace {
int lookup(const std::unordered_map<std::uint64_t, int>& table, std::uint64_t key) {
  auto it = table.find(key);
  return it == table.end() ? 0 : it->second;
}

void bump(std::unordered_map<std::uint64_t, int>& table, std::uint64_t key, int delta) {
  auto it = table.emplace(key, 0).first;
  if ((it->second += delta) == 0) table.erase(it);
}
}  // namespace

void ConflictAvoidanceTable::apply(const Path& p, int delta) {
  const int cost = path_cost(p);
  for (int t = 0; t < cost; ++t) {
    bump(at_, vertex_key(p[t], t), delta);
    std::vector<int>& visits = visits_[p[t]];
    if (delta > 0) visits.push_back(t);
    else visits.erase(std::find(visits.begin(), visits.end(), t));
    if (t > 0 && p[t] != p[t - 1]) bump(moves_, move_key(p[t - 1], p[t], t, width_), delta);
  }
  if (cost > 0) bump(moves_, move_key(p[cost - 1], p[cost], cost, width_), delta);
  if (delta > 0) rest_from_[p.back()] = cost;
  else rest_from_.erase(p.back());
}

void ConflictAvoidanceTable::set_path(int agent, const Path* path) {
  if (paths_[agent] == path) return;
  if (paths_[agent] != nullptr) apply(*paths_[agent], -1);
  paths_[agent] = path;
  apply(*path, +1);
  costs_[agent] = path_cost(*path);
  horizon_ = *std::max_element(costs_.begin(), costs_.end());
}

void ConflictAvoidanceTable::clear_path(int agent) {
  if (paths_[agent] == nullptr) return;
  apply(*paths_[agent], -1);
  paths_[agent] = nullptr;
  costs_[agent] = 0;
  horizon_ = *std::max_element(costs_.begin(), costs_.end());
}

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
