#include "mlcbs/constraints.hpp"

#include <algorithm>

namespace mlcbs {

void ConstraintTable::add(const Constraint& c) {
  latest_ = std::max(latest_, c.t);
  if (c.kind == ConstraintKind::Vertex) {
    vertex_.insert(vertex_key(c.loc, c.t), 1);
    if (c.loc == goal_) last_goal_constraint_ = std::max(last_goal_constraint_, c.t);
  } else {
    move_.insert(move_key(c.loc, c.loc2, c.t, width_), 1);
  }
}

}  // namespace mlcbs
