#include "low_level/low_level.hpp"

#include <algorithm>

namespace mlcbs {

namespace {
#if defined(__GNUC__)
#define MLCBS_INLINE __attribute__((always_inline))  // the inner loop's lambdas, which gcc would call out of line
#else
#define MLCBS_INLINE
#endif

// Heap order: smallest f, then fewest conflicts, then deepest (closest to the goal); or, depth first, deepest before
// fewest conflicts.
struct Worse {
  bool depth_first;
  template <class E>
  bool operator()(const E& a, const E& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (depth_first && a.t != b.t) return a.t < b.t;
    if (a.conflicts != b.conflicts) return a.conflicts > b.conflicts;
    if (a.t != b.t) return a.t < b.t;
    return a.node > b.node;  // deterministic: older first
  }
};
}  // namespace

Path SpaceTimeAStar::find_path(const PathRequest& r, const Deadline& deadline) {
  // Safe intervals only where the agent must wait long for its goal: there a step-by-step search visits every
  // (cell, time) of the wait, and elsewhere its inner loop is the faster one.
  if (use_safe_intervals_ && r.constraints->goal_holding_time() - (*r.distance_to_goal)[r.start] > kLongWait)
    return safe_intervals_.find_path(r, deadline);
  // Two instances of one search: the plain one for vertex and edge constraints alone (nearly every call), and
  // one that also honours length and vertex-from constraints, so that the plain inner loop pays nothing for them.
  auto run = [&](bool depth_first, std::uint64_t& budget) {
    return r.constraints->extended() ? search<true>(r, deadline, depth_first, budget)
                                     : search<false>(r, deadline, depth_first, budget);
  };
  // Fewest conflicts first explores every conflict-free state of equal f before it accepts a conflict. When an
  // agent must wait long (a length constraint at t ~ 1,200 on a maze) that plateau is every cell at every time
  // step: millions of states per call. Past the budget the search starts again depth first, which still returns a
  // shortest path (the f order is kept) and avoids conflicts among the states of one depth only.
  std::uint64_t budget = tie_break_budget_;
  Path path = run(false, budget);
  if (budget != 0) return path;
  budget = kNoBudget;
  return run(true, budget);
}

template <bool kExtended>
Path SpaceTimeAStar::search(const PathRequest& r, const Deadline& deadline, bool depth_first, std::uint64_t& budget) {
  const Worse worse{depth_first};
  const std::vector<int>& h = *r.distance_to_goal;
  const ConstraintTable& ct = *r.constraints;
  auto blocks_vertex = [&ct](int loc, int t) { return kExtended ? ct.blocks_vertex(loc, t) : ct.blocks_vertex_at(loc, t); };
  if (kExtended) closing_.reset(ct, r.goal, h);
  const bool closing = kExtended && closing_.active();
  // A lower bound on the steps left from loc at time t (exact distances, sharpened by cells closing for good).
  auto distance = [&](int loc, int t) MLCBS_INLINE { return closing ? closing_.at(loc, t) : h[loc]; };
  const int start_distance = distance(r.start, 0);
  if (start_distance >= Grid::kUnreachable || blocks_vertex(r.start, 0)) return {};
  if (kExtended && (ct.infeasible() || start_distance > ct.latest_arrival())) return {};
  const int holding = ct.goal_holding_time();
  const int latest_arrival = ct.latest_arrival();  // LengthAtMost: nothing that cannot arrive by then is generated
  // LengthMoreThan: the path must end with a move into the goal (see ConstraintTable::arrival_by_move). Whether a
  // node at the goal was reached by waiting there is then part of its state (bit 63 of its closed-list key).
  const bool by_move = kExtended && ct.arrival_by_move();
  // Beyond this time no constraint and no other agent's move remains, so (cell, t) and (cell, t + 1) have the
  // same future: the closed list keys on min(t, cap), which makes the search finite.
  const int cap = std::max(ct.latest_time(), r.avoid != nullptr ? r.avoid->horizon() : 0) + 1;
  auto key = [cap](int loc, int t) { return vertex_key(loc, std::min(t, cap)); };
  constexpr std::uint64_t kWaitedAtGoal = std::uint64_t(1) << 63;
  auto state_key = [&](int loc, int t, int from) {
    return kExtended && by_move && loc == r.goal && from == r.goal ? key(loc, t) | kWaitedAtGoal : key(loc, t);
  };

  nodes_.clear();
  open_.clear();
  closed_.clear();
  // `steps_left`: the node's distance() bound (0 for a terminal node); waiting for the goal to be free counts too.
  auto push = [&](int loc, int t, int conflicts, int parent, bool terminal, int steps_left) {
    nodes_.push_back({loc, t, conflicts, parent, terminal});
    const int f = terminal ? t : t + std::max(steps_left, holding - t);
    open_.push_back({f, conflicts, t, static_cast<int>(nodes_.size()) - 1});
    std::push_heap(open_.begin(), open_.end(), worse);
    ++generated_;
  };
  push(r.start, 0, 0, -1, false, start_distance);

  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), worse);
    const Entry e = open_.back();
    open_.pop_back();
    const Node n = nodes_[e.node];
    if (n.terminal) {
      Path path(n.t + 1);
      for (int i = e.node; i >= 0; i = nodes_[i].parent) path[nodes_[i].t] = nodes_[i].loc;
      return path;
    }
    const int from = by_move && n.parent >= 0 ? nodes_[n.parent].loc : -1;  // read only when it matters
    if (!closed_.insert(state_key(n.loc, n.t, from), 1)) continue;
    if ((++expanded_ & 1023) == 0) deadline.check();
    if (budget != kNoBudget && --budget == 0) return {};
    if (n.loc == r.goal && n.t >= holding && !(by_move && from == r.goal)) {
      const int rest = r.avoid != nullptr ? r.avoid->resting_conflicts(n.loc, n.t, r.own_old_path) : 0;
      push(n.loc, n.t, n.conflicts + rest, e.node, true, 0);
    }
    const int t = n.t + 1;
    auto expand_to = [&](int to) MLCBS_INLINE {
      if (blocks_vertex(to, t) || ct.blocks_move(n.loc, to, t) || closed_.contains(state_key(to, t, n.loc))) return;
      const int left = distance(to, t);
      if (kExtended && (left >= Grid::kUnreachable || t + left > latest_arrival)) return;
      const int c = r.avoid != nullptr ? r.avoid->step_conflicts(n.loc, to, t, r.own_old_path) : 0;
      push(to, t, n.conflicts + c, e.node, false, left);
    };
    expand_to(n.loc);
    for (const int* nb = grid_.neighbours_begin(n.loc); nb != grid_.neighbours_end(n.loc); ++nb) expand_to(*nb);
  }
  return {};
}

}  // namespace mlcbs
