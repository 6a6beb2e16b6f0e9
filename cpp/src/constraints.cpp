#include "mlcbs/constraints.hpp"

#include <algorithm>

namespace mlcbs {

void ConstraintTable::mark_time(std::vector<std::uint64_t>& bits, int t) {
  const auto word = static_cast<std::size_t>(t) >> 6;
  if (word >= bits.size()) bits.resize(word + 1, 0);
  bits[word] |= std::uint64_t(1) << (t & 63);
}

void ConstraintTable::add(const Constraint& c) {
  latest_ = std::max(latest_, c.t);
  if (c.kind == ConstraintKind::Vertex) {
    vertex_.insert(vertex_key(c.loc, c.t), 1);
    mark_time(vertex_times_, c.t);
    if (c.loc == goal_) last_goal_constraint_ = std::max(last_goal_constraint_, c.t);
  } else {
    move_.insert(move_key(c.loc, c.loc2, c.t, width_), 1);
    mark_time(move_times_, c.t);
  }
}

}  // namespace mlcbs
