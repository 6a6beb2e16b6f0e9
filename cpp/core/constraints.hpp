#pragma once
// Constraints on one agent's path, and the per-agent table the low level queries.
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/flat_map.hpp"

namespace mlcbs {

// What a constraint forbids. A path is a cell per time step from 0 to its cost (its final arrival at its
// goal, path_cost(): trailing waits at the goal are not counted), after which the agent rests at its goal
// forever. satisfies() below is the definition of each kind, checked directly on a path.
enum class ConstraintKind : std::uint8_t {
  Vertex,          // not at `loc` at time t
  Edge,            // not moving `loc` -> `loc2` arriving at time t
  LengthAtMost,    // the path ends at or before t: cost <= t, so the agent is at its goal `loc` at every time >= t
  LengthMoreThan,  // the path ends after t: cost > t, i.e. the agent is away from its goal `loc` at some time
                   // >= t (its final arrival, by a move, is at t + 1 or later)
  VertexFrom,      // not at `loc` at any time >= t (another agent's goal that agent holds from t on)
  Range,           // not at `loc` at any time in [loc2, t] (corridor reasoning): `loc2` holds the range's first time
                   // step, so that `t` is, as for every kind, the latest time step the constraint speaks of
  Barrier,         // not at the cells of the straight segment from `loc` to `loc2` (one row or one column) at the
                   // times counting down from t at `loc2`, one per cell: the cell d steps from `loc2` towards `loc`
                   // is forbidden at time t - d (times below 0 forbid nothing); see for_each_barrier_state()
};

struct Constraint {
  int agent;
  ConstraintKind kind;
  int loc;   // Vertex, VertexFrom, Range: the forbidden cell. Edge: the cell the agent may not leave ... Length*: its goal.
             // Barrier: the segment's first cell (its earliest time).
  int loc2;  // Edge: ... towards this cell, arriving at time t. Range: the first time step of the range. Barrier: the
             // segment's last cell (time t). Otherwise -1.
  int t;     // the (last) time step
  bool operator==(const Constraint& o) const {
    return agent == o.agent && kind == o.kind && loc == o.loc && loc2 == o.loc2 && t == o.t;
  }
};

// A Range constraint: `agent` is not at `loc` at any time step in [from, to] (from <= to).
inline Constraint range_constraint(int agent, int loc, int from, int to) {
  return {agent, ConstraintKind::Range, loc, from, to};
}

// Whether `path` (cells from t = 0, ending at the agent's goal) obeys `c`: the direct definition of each kind,
// independent of the table below (tests check the low level and the MDDs against it). `width` is the grid's: a
// Barrier's cells are found with it; the other kinds do not need it (the two-argument form is for them only, and
// throws std::invalid_argument for a Barrier).
bool satisfies(const std::vector<int>& path, const Constraint& c, int width);
bool satisfies(const std::vector<int>& path, const Constraint& c);

// Calls f(cell, time) for every (cell, time) a Barrier constraint forbids, from `loc2` at time t back towards `loc`
// (stopping before time -1). Throws std::invalid_argument when loc and loc2 are not in one row or one column.
template <class F>
void for_each_barrier_state(const Constraint& c, int width, F f);

// Keys that pack a (cell, time) or a (move, time) into one integer. A move is encoded by its origin and its
// direction, derived from the cell difference (width first, so that width-1 maps stay unambiguous).
inline std::uint64_t vertex_key(int loc, int t) {
  return (static_cast<std::uint64_t>(t) << 32) | static_cast<std::uint32_t>(loc);
}
inline std::uint64_t move_key(int from, int to, int t, int width) {
  const int d = to - from;
  const std::uint64_t dir = d == width ? 2 : d == -width ? 0 : d == 1 ? 1 : 3;
  return (static_cast<std::uint64_t>(t) << 34) | (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 2) | dir;
}

template <class F>
void for_each_barrier_state(const Constraint& c, int width, F f) {
  const int diff = c.loc - c.loc2;
  int step, n;
  if (c.loc / width == c.loc2 / width) {
    step = diff > 0 ? 1 : -1, n = diff > 0 ? diff : -diff;
  } else if (diff % width == 0) {
    step = diff > 0 ? width : -width, n = (diff > 0 ? diff : -diff) / width;
  } else {
    throw std::invalid_argument("a barrier constraint must lie in one row or one column");
  }
  for (int d = 0; d <= n && c.t - d >= 0; ++d) f(c.loc2 + d * step, c.t - d);
}

// The constraints of one agent, in a form the space-time search can query in O(1). A Barrier is stored as the
// vertex constraints it stands for, so the searches honour it as they do those (it does not make a table extended()).
class ConstraintTable {
 public:
  static constexpr int kUnbounded = 1 << 29;  // latest_arrival() without a LengthAtMost constraint
  static constexpr int kNever = kUnbounded + 1;  // goal_holding_time() when the agent may never rest at its goal

  ConstraintTable(int width, int goal) : width_(width), goal_(goal) {}
  void add(const Constraint& c);

  bool blocks_vertex(int loc, int t) const {
    return blocks_vertex_at(loc, t) || (!blocked_from_.empty() && blocked_from(loc, t));
  }
  // Vertex constraints only: blocks_vertex() of a table without VertexFrom constraints (see extended()).
  bool blocks_vertex_at(int loc, int t) const { return at_time(vertex_times_, t) && vertex_.contains(vertex_key(loc, t)); }
  bool blocks_move(int from, int to, int t) const {
    return at_time(move_times_, t) && move_.contains(move_key(from, to, t, width_));
  }
  // The earliest time from which the agent may rest at its goal forever: after the last vertex constraint there
  // and after every LengthMoreThan; kNever when a VertexFrom constraint forbids its goal.
  int goal_holding_time() const;
  // The latest time the path may end (LengthAtMost), kUnbounded when there is no such constraint.
  int latest_arrival() const { return latest_arrival_; }
  // With a LengthMoreThan constraint, the path must not end by waiting at the goal (a path that waits there
  // arrived earlier): its last step moves into the goal, or the path is the start alone. Without one, a
  // cost-minimal path never ends with a wait anyway, so the low level and the MDDs check this only when set.
  bool arrival_by_move() const { return arrival_by_move_; }
  // Whether the table has any constraint beyond vertex and edge ones (length, vertex-from). Without, the searches
  // take their plain path, which reads nothing of what those kinds need. A Range constraint is not one of them:
  // the table holds it as the vertex constraints of its time steps, which the plain path reads.
  bool extended() const { return extended_; }
  // No path satisfies the constraints (the goal cannot be held in time).
  bool infeasible() const { return goal_holding_time() > latest_arrival_; }
  // The largest time step of any constraint (-1 when there are none).
  int latest_time() const { return latest_; }
  // VertexFrom constraints: (cell, the earliest time it is forbidden from on).
  const std::vector<std::pair<int, int>>& closed_from() const { return blocked_from_; }
  // Every (cell, time) a vertex, Range or Barrier constraint forbids, each once, in the order added.
  const std::vector<std::pair<int, int>>& vertex_states() const { return vertex_states_; }
  // The times of the edge constraints, in the order added (repeats possible).
  const std::vector<int>& edge_times() const { return edge_times_; }

 private:
  // Whether bit t is set: the times at which some constraint of the kind exists. The low level asks about every
  // step it generates, and most times have no constraint, so most questions end here without a hash probe.
  static bool at_time(const std::vector<std::uint64_t>& bits, int t) {
    const auto word = static_cast<std::size_t>(t) >> 6;
    return word < bits.size() && (bits[word] >> (t & 63) & 1);
  }
  static void mark_time(std::vector<std::uint64_t>& bits, int t);
  bool blocked_from(int loc, int t) const {
    for (const auto& [cell, from] : blocked_from_)
      if (cell == loc) return from <= t;
    return false;
  }

  int width_, goal_;
  int last_goal_constraint_ = -1, latest_ = -1;
  int earliest_arrival_ = 0, latest_arrival_ = kUnbounded;
  bool arrival_by_move_ = false, goal_blocked_ = false, extended_ = false;
  FlatMap vertex_, move_;  // keys only
  std::vector<std::pair<int, int>> vertex_states_;  // vertex_'s keys as (cell, time), for per-cell views
  std::vector<int> edge_times_;
  // VertexFrom: (cell, the earliest time it is forbidden from), one entry per cell. Few (one per target conflict
  // the agent had to give way in) and usually none: a vector that allocates nothing until it is needed.
  std::vector<std::pair<int, int>> blocked_from_;
  std::vector<std::uint64_t> vertex_times_, move_times_;
};

}  // namespace mlcbs
