#include "core/constraints.hpp"

#include <algorithm>

#include "core/solution.hpp"

namespace mlcbs {

bool satisfies(const std::vector<int>& path, const Constraint& c) {
  if (c.kind == ConstraintKind::Barrier) throw std::invalid_argument("satisfies() needs the grid width for a barrier");
  return satisfies(path, c, 1);
}

bool satisfies(const std::vector<int>& path, const Constraint& c, int width) {
  switch (c.kind) {
    case ConstraintKind::Vertex: return cell_at(path, c.t) != c.loc;
    case ConstraintKind::Edge: return c.t < 1 || !(cell_at(path, c.t - 1) == c.loc && cell_at(path, c.t) == c.loc2);
    case ConstraintKind::LengthAtMost: return path_cost(path) <= c.t;
    case ConstraintKind::LengthMoreThan: return path_cost(path) > c.t;
    case ConstraintKind::VertexFrom:
      for (int t = c.t; t <= std::max(c.t, static_cast<int>(path.size()) - 1); ++t)
        if (cell_at(path, t) == c.loc) return false;
      return true;
    case ConstraintKind::Range:
      for (int t = std::max(0, c.loc2); t <= c.t; ++t)
        if (cell_at(path, t) == c.loc) return false;
      return true;
    case ConstraintKind::Barrier: {
      bool crossed = false;
      for_each_barrier_state(c, width, [&](int cell, int t) { crossed = crossed || cell_at(path, t) == cell; });
      return !crossed;
    }
  }
  return false;
}

void ConstraintTable::mark_time(std::vector<std::uint64_t>& bits, int t) {
  const auto word = static_cast<std::size_t>(t) >> 6;
  if (word >= bits.size()) bits.resize(word + 1, 0);
  bits[word] |= std::uint64_t(1) << (t & 63);
}

int ConstraintTable::goal_holding_time() const {
  return goal_blocked_ ? kNever : std::max(last_goal_constraint_ + 1, earliest_arrival_);
}

void ConstraintTable::add(const Constraint& c) {
  latest_ = std::max(latest_, c.t);
  if (c.kind != ConstraintKind::Vertex && c.kind != ConstraintKind::Edge && c.kind != ConstraintKind::Range &&
      c.kind != ConstraintKind::Barrier)
    extended_ = true;
  auto add_vertex = [this](int loc, int t) {
    if (vertex_.insert(vertex_key(loc, t), 1)) vertex_states_.emplace_back(loc, t);
    mark_time(vertex_times_, t);
    if (loc == goal_) last_goal_constraint_ = std::max(last_goal_constraint_, t);
  };
  switch (c.kind) {
    case ConstraintKind::Vertex:
      add_vertex(c.loc, c.t);
      break;
    case ConstraintKind::Edge:
      move_.insert(move_key(c.loc, c.loc2, c.t, width_), 1);
      mark_time(move_times_, c.t);
      edge_times_.push_back(c.t);
      break;
    case ConstraintKind::LengthAtMost:
      latest_arrival_ = std::min(latest_arrival_, c.t);
      break;
    case ConstraintKind::LengthMoreThan:
      earliest_arrival_ = std::max(earliest_arrival_, c.t + 1);
      arrival_by_move_ = true;
      break;
    case ConstraintKind::VertexFrom: {
      auto it = std::find_if(blocked_from_.begin(), blocked_from_.end(), [&](const auto& e) { return e.first == c.loc; });
      if (it == blocked_from_.end()) blocked_from_.emplace_back(c.loc, c.t);
      else it->second = std::min(it->second, c.t);
      if (c.loc == goal_) goal_blocked_ = true;  // it would rest there forever
      break;
    }
    case ConstraintKind::Range:
      // One vertex constraint per time step: the space-time search and the MDD builder query it in O(1), in their
      // plain instances, and a vertex constraint at a time of the range adds nothing to the table.
      for (int t = std::max(0, c.loc2); t <= c.t; ++t) add_vertex(c.loc, t);
      break;
    case ConstraintKind::Barrier:  // its latest time is c.t, at loc2
      for_each_barrier_state(c, width_, add_vertex);
      break;
  }
}

}  // namespace mlcbs
