#include "mlcbs/low_level.hpp"

#include <algorithm>

namespace mlcbs {

namespace {
#if defined(__GNUC__)
#define MLCBS_INLINE __attribute__((always_inline))  // the inner loop's lambdas, which gcc would call out of line
#else
#define MLCBS_INLINE
#endif

// Heap order: smallest f, then fewest conflicts, then deepest (closest to the goal).
struct Worse {
  template <class E>
  bool operator()(const E& a, const E& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.conflicts != b.conflicts) return a.conflicts > b.conflicts;
    if (a.t != b.t) return a.t < b.t;
    return a.node > b.node;  // deterministic: older first
  }
};
}  // namespace

Path SpaceTimeAStar::find_path(const PathRequest& r, const Deadline& deadline) {
  // Two instances of one search: the plain one for vertex and edge constraints alone (nearly every call), and
  // one that also honours length and vertex-from constraints, so that the plain inner loop pays nothing for them.
  return r.constraints->extended() ? search<true>(r, deadline) : search<false>(r, deadline);
}

template <bool kExtended>
Path SpaceTimeAStar::search(const PathRequest& r, const Deadline& deadline) {
  const std::vector<int>& h = *r.distance_to_goal;
  const ConstraintTable& ct = *r.constraints;
  auto blocks_vertex = [&ct](int loc, int t) { return kExtended ? ct.blocks_vertex(loc, t) : ct.blocks_vertex_at(loc, t); };
  if (h[r.start] >= Grid::kUnreachable || blocks_vertex(r.start, 0)) return {};
  if (kExtended && (ct.infeasible() || h[r.start] > ct.latest_arrival())) return {};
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
  auto heuristic = [&](int loc, int t) { return std::max(h[loc], holding - t); };

  nodes_.clear();
  open_.clear();
  closed_.clear();
  auto push = [&](int loc, int t, int conflicts, int parent, bool terminal) {
    nodes_.push_back({loc, t, conflicts, parent, terminal});
    open_.push_back({t + (terminal ? 0 : heuristic(loc, t)), conflicts, t, static_cast<int>(nodes_.size()) - 1});
    std::push_heap(open_.begin(), open_.end(), Worse{});
    ++generated_;
  };
  push(r.start, 0, 0, -1, false);

  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), Worse{});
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
    if (n.loc == r.goal && n.t >= holding && !(by_move && from == r.goal)) {
      const int rest = r.avoid != nullptr ? r.avoid->resting_conflicts(n.loc, n.t, r.own_old_path) : 0;
      push(n.loc, n.t, n.conflicts + rest, e.node, true);
    }
    const int t = n.t + 1;
    auto expand_to = [&](int to) MLCBS_INLINE {
      if (blocks_vertex(to, t) || ct.blocks_move(n.loc, to, t) || closed_.contains(state_key(to, t, n.loc))) return;
      if (kExtended && t + h[to] > latest_arrival) return;
      const int c = r.avoid != nullptr ? r.avoid->step_conflicts(n.loc, to, t, r.own_old_path) : 0;
      push(to, t, n.conflicts + c, e.node, false);
    };
    expand_to(n.loc);
    for (const int* nb = grid_.neighbours_begin(n.loc); nb != grid_.neighbours_end(n.loc); ++nb) expand_to(*nb);
  }
  return {};
}

}  // namespace mlcbs
