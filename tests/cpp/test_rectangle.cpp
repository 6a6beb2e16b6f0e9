// Barrier constraints and rectangle reasoning. The barrier next to the other kinds: satisfies() (its definition) by
// hand, then the low level, the MDDs and the constraint-set keys against a direct check that enumerates every walk
// of a tiny grid. Rectangle reasoning: by hand on an open grid, and its soundness against a direct check -- on
// small grids with random constraints, no pair of conflict-free paths (enumerated) breaks both children's barriers.
#include <algorithm>
#include <functional>
#include <iostream>
#include <set>
#include <tuple>
#include <utility>

#include "check.hpp"
#include "core/conflict.hpp"
#include "core/constraint_set.hpp"
#include "core/rng.hpp"
#include "core/solution.hpp"
#include "direct_check.hpp"
#include "low_level/cardinality.hpp"
#include "low_level/low_level.hpp"
#include "low_level/mdd.hpp"
#include "reasoning/rectangle_reasoning.hpp"
#include "selection/conflict_selector.hpp"

using namespace mlcbs;
using namespace mlcbs::direct_check;

namespace {

constexpr ConstraintKind kBarrier = ConstraintKind::Barrier;

// A random barrier on agent 0 of the grid: a segment of 1 to 3 cells in a row or a column, ending at time 0..6.
Constraint random_barrier(Rng& rng, const Grid& g) {
  for (;;) {
    const int x = static_cast<int>(rng.below(g.width())), y = static_cast<int>(rng.below(g.height()));
    const int len = static_cast<int>(rng.below(3));
    const bool row = rng.below(2) == 0;
    const int sign = rng.below(2) == 0 ? 1 : -1;
    const int x2 = row ? x + sign * len : x, y2 = row ? y : y + sign * len;
    if (!g.in_bounds(x2, y2)) continue;
    return {0, kBarrier, g.id(x, y), g.id(x2, y2), static_cast<int>(rng.below(7))};
  }
}

// A random vertex, edge or barrier constraint on agent 0 at times 0..6.
Constraint random_constraint(Rng& rng, const Grid& g) {
  const std::vector<int> cells = passable_cells(g);
  const int v = cells[rng.below(cells.size())];
  const int t = static_cast<int>(rng.below(7));
  switch (rng.below(4)) {
    case 0: return {0, ConstraintKind::Vertex, v, -1, t};
    case 1: {
      std::vector<int> to;  // not a move to the left (see test_length_constraints.cpp: a wait is encoded like one)
      for (const int* n = g.neighbours_begin(v); n != g.neighbours_end(v); ++n)
        if (*n != v - 1) to.push_back(*n);
      if (to.empty()) return {0, ConstraintKind::Vertex, v, -1, t};
      return {0, ConstraintKind::Edge, v, to[rng.below(to.size())], std::max(1, t)};
    }
    default: return random_barrier(rng, g);
  }
}

const Grid& small_grid() {
  static const Grid g = Grid::from_rows({"....", ".@..", "...."});  // rows and columns, and a block
  return g;
}

}  // namespace

TEST(satisfies_defines_barrier_constraints) {
  // A 5 x 4 grid: cell (x, y) is 5y + x.
  const Grid g = Grid::from_rows({".....", ".....", ".....", "....."});
  const int w = g.width();
  auto id = [&](int x, int y) { return g.id(x, y); };
  // A column barrier from (2,0) to (2,3), time 5 at (2,3): (2,3)@5, (2,2)@4, (2,1)@3, (2,0)@2.
  const Constraint column{0, kBarrier, id(2, 0), id(2, 3), 5};
  std::vector<std::pair<int, int>> states;
  for_each_barrier_state(column, w, [&](int cell, int t) { states.emplace_back(cell, t); });
  CHECK(states == (std::vector<std::pair<int, int>>{{id(2, 3), 5}, {id(2, 2), 4}, {id(2, 1), 3}, {id(2, 0), 2}}));
  CHECK(!satisfies(Path{id(0, 1), id(1, 1), id(1, 1), id(2, 1)}, column, w));  // (2,1) at 3
  CHECK(satisfies(Path{id(0, 1), id(1, 1), id(2, 1), id(3, 1)}, column, w));    // (2,1) at 2
  // Crossing the column one step early or late passes; on time it does not.
  CHECK(satisfies(Path{id(0, 2), id(1, 2), id(2, 2), id(3, 2)}, column, w));             // (2,2) at 2, not 4
  CHECK(!satisfies(Path{id(0, 2), id(0, 2), id(0, 2), id(1, 2), id(2, 2)}, column, w));  // (2,2) at 4
  CHECK(satisfies(Path{id(0, 2), id(0, 2), id(0, 2), id(1, 2), id(1, 2), id(2, 2)}, column, w));  // at 5
  // Resting at the goal after the path's end counts: the goal (2,3) is forbidden at 5.
  CHECK(!satisfies(Path{id(0, 3), id(1, 3), id(2, 3)}, column, w));
  // Order of the ends: the times count down from loc2. The same cells the other way round hold other times.
  const Constraint reversed{0, kBarrier, id(2, 3), id(2, 0), 5};
  CHECK(satisfies(Path{id(0, 2), id(0, 2), id(0, 2), id(1, 2), id(2, 2)}, reversed, w));  // (2,2) at 4: free there
  CHECK(!satisfies(Path{id(0, 2), id(0, 2), id(1, 2), id(2, 2)}, reversed, w));           // (2,2) at 3
  // A row barrier, and times below 0 forbid nothing: (0,0)..(3,0) with time 1 at (3,0) is (3,0)@1 and (2,0)@0.
  const Constraint row{0, kBarrier, id(0, 0), id(3, 0), 1};
  states.clear();
  for_each_barrier_state(row, w, [&](int cell, int t) { states.emplace_back(cell, t); });
  CHECK(states == (std::vector<std::pair<int, int>>{{id(3, 0), 1}, {id(2, 0), 0}}));
  CHECK(!satisfies(Path{id(2, 0)}, row, w));
  CHECK(satisfies(Path{id(0, 0)}, row, w));
  // One cell: a vertex constraint.
  CHECK(!satisfies(Path{id(4, 4 - 1), id(4, 2)}, {0, kBarrier, id(4, 2), id(4, 2), 1}, w));
  // Not in one row or column: refused. Without the width: refused.
  CHECK_THROWS_WITH(satisfies(Path{0}, Constraint{0, kBarrier, id(0, 0), id(1, 1), 3}, w), std::invalid_argument,
                    "one row or one column");
  CHECK_THROWS_WITH(satisfies(Path{0}, column), std::invalid_argument, "width");
}

TEST(barrier_is_stored_as_vertex_constraints_and_keeps_the_plain_searches) {
  const Grid& g = small_grid();
  const Constraint b{0, kBarrier, g.id(0, 0), g.id(0, 2), 4};
  const ConstraintTable table = set_of({b})->table(g.width(), g.id(3, 2));
  CHECK(!table.extended());
  CHECK_EQ(table.latest_time(), 4);
  CHECK(table.blocks_vertex(g.id(0, 2), 4) && table.blocks_vertex(g.id(0, 1), 3) && table.blocks_vertex(g.id(0, 0), 2));
  CHECK(!table.blocks_vertex(g.id(0, 2), 3) && !table.blocks_vertex(g.id(0, 1), 4));
  // A barrier over the goal delays holding it, as a vertex constraint there does.
  const ConstraintTable at_goal = set_of({{0, kBarrier, g.id(0, 2), g.id(3, 2), 6}})->table(g.width(), g.id(3, 2));
  CHECK_EQ(at_goal.goal_holding_time(), 7);
}

TEST(low_level_optimum_equals_the_direct_optimum_with_barriers) {
  const Grid& g = small_grid();
  const std::vector<int> cells = passable_cells(g);
  Rng rng(31);
  int feasible = 0, barriers_that_bind = 0;
  constexpr int kHorizon = 8;
  for (int trial = 0; trial < 300; ++trial) {
    const int start = cells[rng.below(cells.size())], goal = cells[rng.below(cells.size())];
    std::vector<Constraint> cs;
    for (int i = 0, n = 1 + static_cast<int>(rng.below(4)); i < n; ++i) cs.push_back(random_constraint(rng, g));
    const int best = direct_optimum(g, start, goal, kHorizon, [&](const Path& p) { return satisfies_all(p, cs, g.width()); });
    const Path p = astar(g, start, goal, cs);
    if (best >= 0 && best <= kHorizon - 1) {
      ++feasible;
      CHECK_EQ(path_cost(p), best);
      barriers_that_bind += best > g.distances_from(goal)[start];
    } else {
      CHECK(p.empty() || path_cost(p) > kHorizon - 1);
    }
    if (!p.empty()) CHECK(p.front() == start && p.back() == goal && valid_walk(g, p) && satisfies_all(p, cs, g.width()));
  }
  CHECK(feasible > 150 && barriers_that_bind > 20);
}

TEST(mdd_is_the_set_of_cost_minimal_paths_with_barriers) {
  const Grid& g = small_grid();
  const std::vector<int> cells = passable_cells(g);
  Rng rng(5);
  int checked = 0;
  constexpr int kHorizon = 8;
  for (int trial = 0; trial < 250; ++trial) {
    const int start = cells[rng.below(cells.size())], goal = cells[rng.below(cells.size())];
    std::vector<Constraint> cs;
    for (int i = 0, n = 1 + static_cast<int>(rng.below(3)); i < n; ++i) cs.push_back(random_constraint(rng, g));
    const Obeys obeys = [&](const Path& p) { return satisfies_all(p, cs, g.width()); };
    const int cost = direct_optimum(g, start, goal, kHorizon, obeys);
    if (cost < 0 || cost > kHorizon - 1) continue;
    const std::vector<Path> walks = walks_of_cost(g, start, goal, cost, obeys);
    const Mdd m = mdd(g, start, goal, cost, cs);
    check_mdd_is_the_walks(m, cost, walks);
    if (m.empty()) continue;
    CHECK(mdd(g, start, goal, cost - 1, cs).empty());
    // mdd_cut_by against the walks: a barrier cuts the MDD iff no cost-minimal walk obeys it.
    for (int i = 0; i < 6; ++i) {
      const Constraint b = random_barrier(rng, g);
      const bool avoided =
          std::any_of(walks.begin(), walks.end(), [&](const Path& p) { return satisfies(p, b, g.width()); });
      CHECK_EQ(mdd_cut_by(m, {b}, g.width()), !avoided);
    }
    ++checked;
  }
  CHECK(checked > 100);
}

TEST(constraint_set_keys_tell_barriers_apart) {
  const Grid& g = small_grid();
  std::vector<Constraint> universe;
  for (int t = 0; t < 5; ++t)
    for (int v = 0; v < 4; ++v) {
      universe.push_back({0, ConstraintKind::Vertex, v, -1, t});
      universe.push_back({0, kBarrier, v, v, t});                   // one cell: the same states as the vertex one
      universe.push_back({0, kBarrier, v, v + g.width(), t});       // a column of two
      universe.push_back({0, kBarrier, v + g.width(), v, t});       // the same cells, the other way
      universe.push_back({0, kBarrier, v, v + 2 * g.width(), t});   // a column of three
      universe.push_back({0, ConstraintKind::VertexFrom, v, -1, t});
    }
  check_set_keys(universe, 18, 12);
}

TEST(mdd_cache_keys_on_barriers) {
  const Grid& g = small_grid();  // from (0,0) to (3,0): cost 3 along the top row, or around the block
  MddCache cache(g, 1 << 20);
  const int goal = g.id(3, 0);
  const std::vector<int> h = g.distances_from(goal);
  const auto top = set_of({{0, kBarrier, g.id(1, 0), g.id(1, 2), 3}});      // (1,0) forbidden at 1: blocks the top
  const auto down = set_of({{0, kBarrier, g.id(1, 2), g.id(1, 0), 3}});     // (1,0) at 3: harmless
  const auto vertex = set_of({{0, ConstraintKind::Vertex, g.id(1, 0), -1, 1}});
  CHECK(cache.get(0, 0, goal, 3, h, top, Deadline(10))->empty());
  CHECK_EQ(cache.get(0, 0, goal, 3, h, down, Deadline(10))->width(1), 1);
  CHECK(cache.get(0, 0, goal, 3, h, vertex, Deadline(10))->empty());
  CHECK_EQ(cache.builds(), 3u);
  CHECK(cache.get(0, 0, goal, 3, h, set_of({{0, kBarrier, g.id(1, 0), g.id(1, 2), 3}}), Deadline(10)) ==
        cache.get(0, 0, goal, 3, h, top, Deadline(10)));
  CHECK_EQ(cache.hits(), 2u);
}


TEST(rectangle_of_two_agents_crossing_an_open_grid_by_hand) {
  // An empty 8 x 8 grid. a1 (0,2) -> (6,4) and a2 (2,0) -> (4,6) are in one layer (time = x + y - 2 on any
  // shortest path): every pair of their shortest paths collides in the rectangle (2,2)-(4,4).
  const Grid g = Grid::from_rows(std::vector<std::string>(8, "........"));
  auto id = [&](int x, int y) { return g.id(x, y); };
  Crossing x = cross(g, id(0, 2), id(6, 4), id(2, 0), id(4, 6));
  CHECK(x.conflict);
  const Cardinality plain = classify(x.c, x.m1, x.m2);
  CHECK(plain == Cardinality::NonCardinal);  // both MDDs are wide at the conflict
  const auto r = find_rectangle(g, x.c, x.p1, x.p2, x.m1, x.m2, plain);
  CHECK(r != nullptr);
  if (r == nullptr) return;
  CHECK(r->cardinality == Cardinality::Cardinal);
  CHECK_EQ(r->rs_x, 2);
  CHECK_EQ(r->rs_y, 2);
  CHECK_EQ(r->rg_x, 4);
  CHECK_EQ(r->rg_y, 4);
  CHECK_EQ(r->area(), 9);
  // a1's barrier is the column x = 4, rows 2..4, at times 4, 5, 6; a2's the row y = 4, columns 2..4.
  CHECK_EQ(r->barriers[0].size(), 1u);
  CHECK_EQ(r->barriers[1].size(), 1u);
  CHECK(r->barriers[0][0] == (Constraint{0, kBarrier, id(4, 2), id(4, 4), 6}));
  CHECK(r->barriers[1][0] == (Constraint{1, kBarrier, id(2, 4), id(4, 4), 6}));
  // Each barrier raises its agent's cost by exactly one (it waits a step), and the split excludes both paths.
  CHECK_EQ(path_cost(astar(g, id(0, 2), id(6, 4), r->barriers[0])), path_cost(x.p1) + 1);
  CHECK_EQ(path_cost(astar(g, id(2, 0), id(4, 6), r->barriers[1])), path_cost(x.p2) + 1);
  CHECK(!satisfies(x.p1, r->barriers[0][0], g.width()) && !satisfies(x.p2, r->barriers[1][0], g.width()));
  // Not in one layer (a2 one step behind): no conflict in the first place. A cardinal vertex conflict (both
  // straight) has no rectangle of area > 1.
  CHECK(!cross(g, id(0, 2), id(6, 4), id(3, 0), id(4, 6)).conflict);
  Crossing straight = cross(g, id(0, 3), id(6, 3), id(3, 0), id(3, 6));
  CHECK(straight.conflict);
  CHECK(find_rectangle(g, straight.c, straight.p1, straight.p2, straight.m1, straight.m2,
                       classify(straight.c, straight.m1, straight.m2)) == nullptr);
}


TEST(rectangle_split_is_sound_against_every_pair_of_conflict_free_paths) {
  // Small grids with random obstacles, random starts and goals, and random vertex constraints on both agents, so
  // that their paths need not be Manhattan-optimal nor start or end at the rectangle's corners. Wherever a
  // rectangle is found (of any class), every pair of walks (up to two steps longer than the longer path) that obey
  // the agents' constraints and do not collide must obey one child's barriers; the class must match the costs
  // under the barriers; both children must exclude the node's paths.
  Rng rng(77);
  int found = 0, classes[4] = {0, 0, 0, 0}, pairs_checked = 0, delayed = 0, inner_corners = 0, verified = 0;
  for (int trial = 0; trial < 60000 && found < 300; ++trial) {
    const std::optional<RandomCrossing> drawn = random_crossing(rng, 3);  // 0, 10 or 20 % obstacles
    if (!drawn) continue;
    const Grid& g = drawn->g;
    const int s1 = drawn->s1, g1 = drawn->g1, s2 = drawn->s2, g2 = drawn->g2;
    const std::vector<Constraint>& c1 = drawn->c1;
    const std::vector<Constraint>& c2 = drawn->c2;
    const Crossing& x = drawn->x;
    if (!x.conflict) continue;
    const auto rect = find_rectangle(g, x.c, x.p1, x.p2, x.m1, x.m2, Cardinality::NonCardinal);
    if (rect == nullptr) continue;
    const int horizon = std::max(path_cost(x.p1), path_cost(x.p2)) + 2;
    const ConstraintList& b1 = rect->barriers[0];
    const ConstraintList& b2 = rect->barriers[1];
    auto breaking = [&](int s, int goal, const std::vector<Constraint>& own, const ConstraintList& barrier) {
      std::vector<Path> out;
      for (Path& p : walks_to(g, s, goal, horizon))
        if (satisfies_all(p, own, g.width()) && !satisfies_all(p, barrier, g.width())) out.push_back(std::move(p));
      return out;
    };
    const std::vector<Path> w1 = breaking(s1, g1, c1, b1), w2 = breaking(s2, g2, c2, b2);
    if (w1.size() * w2.size() > 400000) continue;  // affordable cases only
    ++found;
    ++classes[static_cast<int>(rect->cardinality)];
    delayed += path_cost(x.p1) > g.distances_from(g1)[s1] || path_cost(x.p2) > g.distances_from(g2)[s2];
    inner_corners += g.id(rect->rs_x, rect->rs_y) != s1 && g.id(rect->rs_x, rect->rs_y) != s2;
    verified += rect->verified_entry;
    CHECK(!satisfies_all(x.p1, b1, g.width()) && !satisfies_all(x.p2, b2, g.width()));
    // Classification: a side is cut iff its agent's cost rises under its barriers.
    std::vector<Constraint> with1 = c1, with2 = c2;
    with1.insert(with1.end(), b1.begin(), b1.end());
    with2.insert(with2.end(), b2.begin(), b2.end());
    const Path q1 = astar(g, s1, g1, with1), q2 = astar(g, s2, g2, with2);
    const bool up1 = q1.empty() || path_cost(q1) > path_cost(x.p1), up2 = q2.empty() || path_cost(q2) > path_cost(x.p2);
    CHECK(rect->cardinality == (up1 && up2 ? Cardinality::Cardinal : up1 || up2 ? Cardinality::SemiCardinal
                                                                                : Cardinality::NonCardinal));
    CHECK_EQ(mdd_cut_by(x.m1, b1, g.width()), up1);
    CHECK_EQ(mdd_cut_by(x.m2, b2, g.width()), up2);
    // Soundness: every walk of a1 that obeys c1 and breaks B1 collides with every walk of a2 that obeys c2 and
    // breaks B2.
    CHECK(!w1.empty() && !w2.empty());  // the node's own paths, padded to the horizon, are among them
    for (const Path& p : w1)
      for (const Path& q : w2) {
        ++pairs_checked;
        std::vector<Conflict> cs;
        find_conflicts(0, p, 1, q, cs);
        if (cs.empty()) {
          CHECK(!"a pair of conflict-free paths breaks both barriers");
          return;
        }
      }
  }
  std::cout << "  rectangles " << found << " (cardinal " << classes[1] << ", semi " << classes[2] << ", non "
            << classes[3] << "), with a delayed agent " << delayed << ", Rs at neither start " << inner_corners
            << ", entry verified on the MDDs " << verified << ", pairs of walks checked " << pairs_checked << "\n";
  CHECK(found >= 300 && classes[1] >= 100 && classes[2] >= 20 && delayed >= 12 && inner_corners >= 100 &&
        verified >= 30 && pairs_checked > 100000);
}

TEST(o0_places_rectangle_conflicts_by_their_class_after_target_ones) {
  Conflict target{0, 1, ConflictKind::Target, 0, -1, 5}, rect{0, 1, ConflictKind::Vertex, 0, -1, 4},
      plain{0, 1, ConflictKind::Vertex, 0, -1, 1};
  target.reasoning = Reasoning::Target;
  rect.reasoning = Reasoning::Rectangle;
  target.cardinality = rect.cardinality = plain.cardinality = Cardinality::SemiCardinal;
  CHECK(o0_key(target) < o0_key(plain) && o0_key(plain) < o0_key(rect));  // with the plain ones, by time
  rect.t = 0;
  CHECK(o0_key(rect) < o0_key(plain) && o0_key(target) < o0_key(rect));
  rect.cardinality = Cardinality::Cardinal;
  CHECK(o0_key(rect) < o0_key(target));  // the class comes first
}
