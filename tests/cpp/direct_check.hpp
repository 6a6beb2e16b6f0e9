// The direct check shared by the constraint-kind tests (target, corridor and rectangle reasoning): every walk of a
// tiny grid is enumerated and tested against satisfies(), the definition of each constraint kind, and the
// engine's low level and MDDs are run on the same constraints to compare with it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "check.hpp"
#include "core/conflict.hpp"
#include "core/constraint_set.hpp"
#include "core/grid.hpp"
#include "core/rng.hpp"
#include "core/solution.hpp"
#include "low_level/low_level.hpp"
#include "low_level/mdd.hpp"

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

inline bool valid_walk(const Grid& g, const Path& p) {
  for (std::size_t t = 1; t < p.size(); ++t)
    if (p[t] != p[t - 1] && !g.adjacent(p[t - 1], p[t])) return false;
  return true;
}

using Obeys = std::function<bool(const Path&)>;

// The cheapest cost (path_cost) of a walk of at most `horizon` steps from `start` to `goal` that `obeys` accepts;
// -1 if there is none.
inline int direct_optimum(const Grid& g, int start, int goal, int horizon, const Obeys& obeys) {
  int best = -1;
  for_each_walk(g, start, horizon, [&](const Path& p) {
    if (p.back() == goal && obeys(p) && (best < 0 || path_cost(p) < best)) best = path_cost(p);
  });
  return best;
}

// Every walk of exactly `cost` steps from `start` to `goal` that `obeys` accepts.
inline std::vector<Path> walks_of_cost(const Grid& g, int start, int goal, int cost, const Obeys& obeys) {
  std::vector<Path> walks;
  for_each_walk(g, start, cost, [&](const Path& p) {
    if (static_cast<int>(p.size()) == cost + 1 && p.back() == goal && obeys(p)) walks.push_back(p);
  });
  return walks;
}

// An MDD of cost `cost` against the walks of that cost: at each time its cells are the walks' cells, its edges
// are their moves, and it has as many root-to-goal paths as there are walks (the constraints are all of single
// states or moves, so the walks are closed under splicing where they meet).
inline void check_mdd_is_the_walks(const Mdd& m, int cost, const std::vector<Path>& walks) {
  CHECK(!m.empty());
  if (m.empty()) return;
  CHECK_EQ(m.cost(), cost);
  std::vector<std::set<int>> levels(cost + 1);
  std::set<std::tuple<int, int, int>> edges;  // (time, from, to)
  for (const Path& p : walks) {
    for (int t = 0; t <= cost; ++t) levels[t].insert(p[t]);
    for (int t = 1; t <= cost; ++t) edges.insert({t, p[t - 1], p[t]});
  }
  std::size_t mdd_edges = 0;
  std::vector<double> paths_to(m.num_nodes(), 0);  // paths from the root to each node
  paths_to[m.level_begin(0)] = 1;
  for (int t = 0; t <= cost; ++t) {
    std::set<int> at;
    for (int i = m.level_begin(t); i < m.level_end(t); ++i) {
      at.insert(m.loc(i));
      if (t == cost) continue;
      for (const int* c = m.children_begin(i); c != m.children_end(i); ++c) {
        ++mdd_edges;
        paths_to[*c] += paths_to[i];
        CHECK(edges.count({t + 1, m.loc(i), m.loc(*c)}) == 1);
      }
    }
    CHECK(at == levels[t]);
  }
  CHECK_EQ(mdd_edges, edges.size());
  CHECK_EQ(paths_to[m.level_begin(cost)], static_cast<double>(walks.size()));
}

// Constraint sets as keys: each constraint of `universe` alone is a set with a hash of its own, and over random
// pairs of small sets drawn from its first `draw_from` constraints, same_as is equality of the sets in any order
// of insertion, and equal sets hash alike.
inline void check_set_keys(const std::vector<Constraint>& universe, std::size_t draw_from, std::uint64_t seed) {
  std::set<std::uint64_t> hashes;
  for (const Constraint& c : universe) hashes.insert(ConstraintSet::empty()->with(c)->hash());
  CHECK_EQ(hashes.size(), universe.size());
  const auto sorted = [](const std::vector<Constraint>& v) {
    std::vector<std::tuple<int, int, int, int>> k;
    for (const Constraint& c : v) k.emplace_back(c.t, static_cast<int>(c.kind), c.loc, c.loc2);
    std::sort(k.begin(), k.end());
    return k;
  };
  Rng rng(seed);
  int equal = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<Constraint> a, b;
    for (int i = 0, n = static_cast<int>(rng.below(4)); i < n; ++i) a.push_back(universe[rng.below(draw_from)]);
    for (int i = 0, n = static_cast<int>(rng.below(4)); i < n; ++i) b.push_back(universe[rng.below(draw_from)]);
    std::vector<Constraint> shuffled = a;
    rng.shuffle(shuffled);
    CHECK(set_of(a)->same_as(*set_of(shuffled)) && set_of(a)->hash() == set_of(shuffled)->hash());
    const bool same = sorted(a) == sorted(b);
    equal += same;
    CHECK_EQ(set_of(a)->same_as(*set_of(b)), same);
    if (same) CHECK_EQ(set_of(a)->hash(), set_of(b)->hash());
  }
  CHECK(equal > 10);
}

// A random constraint on `agent` (goal `goal`) for corridor and pseudo-corridor reasoning's soundness tests, among
// vertex, edge (never a move to the left: see test_length_constraints.cpp), range, vertex-from and length kinds, at
// times 0..max_t; ranges half the time.
inline Constraint random_any_constraint(Rng& rng, const Grid& g, int agent, int goal, int max_t = 5) {
  const int t = static_cast<int>(rng.below(static_cast<std::uint64_t>(max_t) + 1));
  const std::vector<int> cells = passable_cells(g);
  const int v = cells[rng.below(cells.size())];
  if (rng.below(2) == 0) {
    const int from = static_cast<int>(rng.below(static_cast<std::uint64_t>(t) + 1));
    return range_constraint(agent, v, from, t);
  }
  switch (rng.below(5)) {
    case 0: return {agent, ConstraintKind::Vertex, v, -1, t};
    case 1: {
      std::vector<int> to;
      for (const int* n = g.neighbours_begin(v); n != g.neighbours_end(v); ++n)
        if (*n != v - 1) to.push_back(*n);
      if (to.empty()) return {agent, ConstraintKind::Vertex, v, -1, t};
      return {agent, ConstraintKind::Edge, v, to[rng.below(to.size())], std::max(1, t)};
    }
    case 2: return {agent, ConstraintKind::LengthAtMost, goal, -1, t + 3};
    case 3: return {agent, ConstraintKind::LengthMoreThan, goal, -1, t};
    default: return {agent, ConstraintKind::VertexFrom, v, -1, t + 2};
  }
}

// Whether two walks (each resting at its last cell afterwards) collide: a vertex or a swap conflict.
inline bool walks_collide(const Path& a, const Path& b) {
  const int end = static_cast<int>(std::max(a.size(), b.size()));
  for (int t = 0; t <= end; ++t) {
    if (cell_at(a, t) == cell_at(b, t)) return true;
    if (t > 0 && cell_at(a, t) == cell_at(b, t - 1) && cell_at(b, t) == cell_at(a, t - 1)) return true;
  }
  return false;
}

// A random grid of `min_width` + [0, width_choices) columns and `min_height` + [0, height_choices) rows, each cell an
// obstacle with probability obstacle_percent / 100 (corridor and pseudo-corridor reasoning's soundness tests).
inline Grid random_grid(Rng& rng, int min_width, int width_choices, int min_height, int height_choices,
                        int obstacle_percent) {
  const int width = min_width + static_cast<int>(rng.below(static_cast<std::uint64_t>(width_choices)));
  const int height = min_height + static_cast<int>(rng.below(static_cast<std::uint64_t>(height_choices)));
  std::vector<std::string> rows(height, std::string(width, '.'));
  for (auto& row : rows)
    for (char& ch : row)
      if (static_cast<int>(rng.below(100)) < obstacle_percent) ch = '@';
  return Grid::from_rows(rows);
}

struct Crossing {
  Path p1, p2;
  Mdd m1, m2;
  Conflict c;
  bool conflict = false;
};

// Plans two agents under their constraints, builds their MDDs and takes their first vertex conflict (rectangle and
// area reasoning's tests).
inline Crossing cross(const Grid& g, int s1, int g1, int s2, int g2, const std::vector<Constraint>& c1 = {},
                      const std::vector<Constraint>& c2 = {}) {
  Crossing x;
  x.p1 = astar(g, s1, g1, c1);
  x.p2 = astar(g, s2, g2, c2);
  if (x.p1.empty() || x.p2.empty()) return x;
  x.m1 = mdd(g, s1, g1, path_cost(x.p1), c1);
  x.m2 = mdd(g, s2, g2, path_cost(x.p2), c2);
  std::vector<Conflict> found;
  find_conflicts(0, x.p1, 1, x.p2, found);
  for (const Conflict& c : found)
    if (c.kind == ConflictKind::Vertex) {
      x.c = c;
      x.conflict = true;
      break;
    }
  return x;
}

// Whether the path obeys every constraint (satisfies(), the definition of each kind).
inline bool satisfies_all(const Path& p, const std::vector<Constraint>& cs, int width) {
  return std::all_of(cs.begin(), cs.end(), [&](const Constraint& c) { return satisfies(p, c, width); });
}

// A random crossing of two agents (rectangle and area reasoning's soundness tests): a 4-6 x 4-6 grid with 0 to
// (densities - 1) * 10 % obstacles, distinct starts and goals, up to two vertex constraints per agent at times 1-4,
// both planned (cross()). None when the draw has fewer than 6 free cells or shared ends.
struct RandomCrossing {
  Grid g;
  int s1, g1, s2, g2;
  std::vector<Constraint> c1, c2;
  Crossing x;
};
inline std::optional<RandomCrossing> random_crossing(Rng& rng, int densities) {
  const int w = 4 + static_cast<int>(rng.below(3)), hgt = 4 + static_cast<int>(rng.below(3));
  std::vector<std::string> rows(hgt, std::string(w, '.'));
  const int density = static_cast<int>(rng.below(densities));
  for (auto& r : rows)
    for (char& ch : r)
      if (static_cast<int>(rng.below(10)) < density) ch = '@';
  Grid g = Grid::from_rows(rows);
  const std::vector<int> cells = passable_cells(g);
  if (cells.size() < 6) return std::nullopt;
  const int s1 = cells[rng.below(cells.size())], g1 = cells[rng.below(cells.size())];
  const int s2 = cells[rng.below(cells.size())], g2 = cells[rng.below(cells.size())];
  if (s1 == s2 || g1 == g2 || s1 == g1 || s2 == g2) return std::nullopt;
  std::vector<Constraint> c1, c2;
  for (int i = 0, n = static_cast<int>(rng.below(3)); i < n; ++i)
    c1.push_back({0, ConstraintKind::Vertex, cells[rng.below(cells.size())], -1, 1 + static_cast<int>(rng.below(4))});
  for (int i = 0, n = static_cast<int>(rng.below(3)); i < n; ++i)
    c2.push_back({1, ConstraintKind::Vertex, cells[rng.below(cells.size())], -1, 1 + static_cast<int>(rng.below(4))});
  Crossing x = cross(g, s1, g1, s2, g2, c1, c2);
  return RandomCrossing{std::move(g), s1, g1, s2, g2, std::move(c1), std::move(c2), std::move(x)};
}

// Every walk from `start` of exactly `horizon` steps that ends at `goal` (then rests there), pruned by distance.
inline std::vector<Path> walks_to(const Grid& g, int start, int goal, int horizon) {
  const std::vector<int> d = g.distances_from(goal);
  std::vector<Path> out;
  Path p{start};
  std::function<void()> extend = [&]() {
    const int t = static_cast<int>(p.size()) - 1;
    if (t == horizon) {
      if (p.back() == goal) out.push_back(p);
      return;
    }
    const int u = p.back();
    auto go = [&](int v) {
      if (d[v] > horizon - t - 1) return;
      p.push_back(v);
      extend();
      p.pop_back();
    };
    go(u);
    for (const int* n = g.neighbours_begin(u); n != g.neighbours_end(u); ++n) go(*n);
  };
  if (d[start] <= horizon) extend();
  return out;
}

}  // namespace mlcbs::direct_check
