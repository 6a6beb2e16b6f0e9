// The direct check shared by the constraint-kind tests (target, corridor and rectangle reasoning): every walk of a
// tiny grid is enumerated and tested against satisfies(), the definition of each constraint kind, and the
// engine's low level and MDDs are run on the same constraints to compare with it.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "mlcbs/constraint_set.hpp"
#include "mlcbs/low_level.hpp"
#include "mlcbs/mdd.hpp"
#include "mlcbs/solution.hpp"

namespace mlcbs::direct_check {

// Calls visit(walk) for every sequence of 1 .. horizon + 1 cells from `start` (moves or waits).
inline void for_each_walk(const Grid& g, int start, int horizon, const std::function<void(const Path&)>& visit) {
  Path p{start};
  std::function<void()> extend = [&]() {
    visit(p);
    if (static_cast<int>(p.size()) > horizon) return;
    const int u = p.back();
    p.push_back(u);
    extend();
    p.pop_back();
    for (const int* n = g.neighbours_begin(u); n != g.neighbours_end(u); ++n) {
      p.push_back(*n);
      extend();
      p.pop_back();
    }
  };
  extend();
}

inline ConstraintSetPtr set_of(const std::vector<Constraint>& cs) {
  ConstraintSetPtr s = ConstraintSet::empty();
  for (const Constraint& c : cs) s = s->with(c);
  return s;
}

// The low level's path under `cs`. `tie_break_budget`: 1 makes the search give up fewest conflicts first at once
// and search depth first; 0 keeps the default.
inline Path astar(const Grid& g, int start, int goal, const std::vector<Constraint>& cs,
                  std::uint64_t tie_break_budget = 0) {
  const ConstraintTable table = set_of(cs)->table(g.width(), goal);
  const std::vector<int> h = g.distances_from(goal);
  SpaceTimeAStar search(g);
  if (tie_break_budget > 0) search.set_tie_break_budget(tie_break_budget);
  return search.find_path({start, goal, &h, &table, nullptr, nullptr}, Deadline(10));
}

inline Mdd mdd(const Grid& g, int start, int goal, int cost, const std::vector<Constraint>& cs) {
  MddBuilder builder(g);
  return builder.build(start, goal, cost, g.distances_from(goal), set_of(cs)->table(g.width(), goal), Deadline(10));
}

inline std::vector<int> passable_cells(const Grid& g) {
  std::vector<int> cells;
  for (int v = 0; v < g.num_cells(); ++v)
    if (g.passable(v)) cells.push_back(v);
  return cells;
}

}  // namespace mlcbs::direct_check
