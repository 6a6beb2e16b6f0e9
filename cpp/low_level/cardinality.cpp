#include "low_level/cardinality.hpp"

namespace mlcbs {

bool cost_must_rise(const Conflict& c, int side, const Mdd& mdd) {
  if (side == 0 && c.kind == ConflictKind::Target) return true;
  return c.kind == ConflictKind::Edge ? mdd.width(c.t - 1) == 1 && mdd.width(c.t) == 1 : mdd.width(c.t) == 1;
}

Cardinality classify(const Conflict& c, const Mdd& mdd1, const Mdd& mdd2) {
  const bool first = cost_must_rise(c, 0, mdd1), second = cost_must_rise(c, 1, mdd2);
  return cardinality_of(first, second);
}

}  // namespace mlcbs
