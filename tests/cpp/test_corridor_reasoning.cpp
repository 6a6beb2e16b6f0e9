// Range constraints (corridor reasoning) in the low level, the MDDs and the constraint-set keys against a direct
// check (satisfies(), which defines them, on every walk of a tiny grid up to a horizon), and corridor reasoning
// itself: the chains and segments by hand, earliest arrivals against the walks, and the split's soundness (every
// pair of conflict-free walks obeys one side) and classification on random small instances.
#include <algorithm>
#include <iostream>
#include <set>
#include <tuple>
#include <utility>

#include "check.hpp"
#include "core/constraint_set.hpp"
#include "core/ct_node.hpp"
#include "core/rng.hpp"
#include "core/solution.hpp"
#include "direct_check.hpp"
#include "low_level/low_level.hpp"
#include "low_level/low_level_memo.hpp"  // the engine-internal memo of low-level searches
#include "low_level/mdd.hpp"
#include "reasoning/corridor_reasoning.hpp"
#include "selection/conflict_selector.hpp"

using namespace mlcbs;
using namespace mlcbs::direct_check;

namespace {

bool obeys(const Path& p, const std::vector<Constraint>& cs) {
  return std::all_of(cs.begin(), cs.end(), [&](const Constraint& c) { return satisfies(p, c); });
}

const Grid& ring_grid() {
  static const Grid g = Grid::from_rows({"...", ".@.", "..."});  // a ring of 8 cells around a block
  return g;
}

// Up to four random constraints of the kinds earliest_arrival() reads (no length constraints), for an agent with
// goal `target`.
std::vector<Constraint> relaxation_constraints(Rng& rng, const Grid& g, int target) {
  std::vector<Constraint> cs;
  for (int i = 0, n = static_cast<int>(rng.below(5)); i < n; ++i) {
    const Constraint c = random_any_constraint(rng, g, 0, target);
    if (c.kind != ConstraintKind::LengthAtMost && c.kind != ConstraintKind::LengthMoreThan) cs.push_back(c);
  }
  return cs;
}

}  // namespace

TEST(satisfies_defines_range_constraints) {
  // Cells of a 1 x 5 corridor: 0 1 2 3 4. The path waits at 1, reaches 3 at t = 3 and rests there.
  const Path p{0, 1, 1, 2, 3};
  CHECK(!satisfies(p, range_constraint(0, 1, 0, 1)));
  CHECK(!satisfies(p, range_constraint(0, 1, 2, 2)));
  CHECK(satisfies(p, range_constraint(0, 1, 3, 9)));
  CHECK(satisfies(p, range_constraint(0, 2, 0, 2)));
  CHECK(!satisfies(p, range_constraint(0, 2, 0, 3)));
  CHECK(!satisfies(p, range_constraint(0, 3, 10, 12)));  // its goal: it rests there forever
  CHECK(satisfies(p, range_constraint(0, 3, 0, 3)));
  CHECK(!satisfies(p, range_constraint(0, 3, 0, 4)));
  const Constraint r = range_constraint(2, 7, 1, 5);
  CHECK(r.agent == 2 && r.kind == ConstraintKind::Range && r.loc == 7 && r.loc2 == 1 && r.t == 5);
}

TEST(range_constraints_in_the_table_by_hand) {
  const Grid g = Grid::from_rows({"....."});
  const ConstraintTable table = set_of({range_constraint(0, 2, 1, 4)})->table(g.width(), 4);
  for (int t = 0; t < 8; ++t) {
    CHECK_EQ(table.blocks_vertex(2, t), t >= 1 && t <= 4);
    CHECK_EQ(table.blocks_vertex_at(2, t), t >= 1 && t <= 4);
    CHECK(!table.blocks_vertex(3, t));
  }
  CHECK(!table.extended());  // the plain instances of the searches honour it
  CHECK_EQ(table.latest_time(), 4);
  CHECK_EQ(table.goal_holding_time(), 0);
  // On the goal: it may rest there only after the range.
  const ConstraintTable at_goal = set_of({range_constraint(0, 4, 2, 6)})->table(g.width(), 4);
  CHECK_EQ(at_goal.goal_holding_time(), 7);
  // The corridor 0..4 from 0 to 4 with cell 2 forbidden during [1, 4]: wait at 1? No, 1 -> 2 at t = 2 is
  // forbidden, so the agent reaches 2 at t = 5 at the earliest: cost 7.
  CHECK_EQ(path_cost(astar(g, 0, 4, {range_constraint(0, 2, 1, 4)})), 7);
  CHECK_EQ(path_cost(astar(g, 0, 4, {range_constraint(0, 4, 2, 6)})), 7);
  CHECK_EQ(path_cost(astar(g, 0, 4, {range_constraint(0, 4, 0, 3)})), 4);
  CHECK(astar(g, 0, 4, {range_constraint(0, 0, 0, 0)}).empty());  // its start at time 0
}

TEST(low_level_optimum_equals_the_direct_optimum_with_range_constraints) {
  const Grid& g = ring_grid();
  constexpr int kHorizon = 8;
  Rng rng(31);
  const std::vector<int> cells = passable_cells(g);
  int feasible = 0, infeasible = 0, ranges = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int start = cells[rng.below(cells.size())], goal = cells[rng.below(cells.size())];
    std::vector<Constraint> cs;
    for (int i = 0, n = 1 + static_cast<int>(rng.below(4)); i < n; ++i) {
      const Constraint c = random_any_constraint(rng, g, 0, goal);
      if (c.kind == ConstraintKind::Range) ++ranges;
      if (satisfies(Path{start}, c) || c.loc != start || c.kind == ConstraintKind::VertexFrom) cs.push_back(c);
    }
    const int best = direct_optimum(g, start, goal, kHorizon, [&](const Path& p) { return obeys(p, cs); });
    const Path p = astar(g, start, goal, cs);
    if (best >= 0) {
      ++feasible;
      CHECK_EQ(path_cost(p), best);
    } else {
      ++infeasible;
      CHECK(p.empty() || path_cost(p) > kHorizon - 1);
    }
    if (!p.empty()) CHECK(p.front() == start && p.back() == goal && valid_walk(g, p) && obeys(p, cs));
  }
  CHECK(feasible > 200 && infeasible > 10 && ranges > 200);
}

TEST(mdd_with_range_constraints_is_the_set_of_cost_minimal_walks) {
  const Grid& g = ring_grid();
  constexpr int kHorizon = 8;
  Rng rng(5);
  const std::vector<int> cells = passable_cells(g);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int start = cells[rng.below(cells.size())], goal = cells[rng.below(cells.size())];
    std::vector<Constraint> cs;
    for (int i = 0, n = static_cast<int>(rng.below(4)); i < n; ++i) cs.push_back(random_any_constraint(rng, g, 0, goal));
    const Obeys obeys_all = [&](const Path& p) { return obeys(p, cs); };
    const int cost = direct_optimum(g, start, goal, kHorizon, obeys_all);
    if (cost < 0 || cost > kHorizon - 1) continue;
    const std::vector<Path> walks = walks_of_cost(g, start, goal, cost, obeys_all);
    const Mdd m = mdd(g, start, goal, cost, cs);
    check_mdd_is_the_walks(m, cost, walks);
    if (m.empty()) continue;
    CHECK(mdd(g, start, goal, cost - 1, cs).empty());
    // mdd_visits_during against the walks, for every cell and range.
    for (int v : cells)
      for (int from = 0; from <= cost + 1; ++from)
        for (int to = from; to <= cost + 2; ++to) {
          const bool all = std::none_of(walks.begin(), walks.end(),
                                        [&](const Path& p) { return satisfies(p, range_constraint(0, v, from, to)); });
          CHECK_EQ(mdd_visits_during(m, v, from, to), all);
        }
    ++checked;
  }
  CHECK(checked > 100);
}

TEST(constraint_set_keys_tell_range_constraints_apart) {
  // A range and the vertex constraint of its last step, ranges that differ only in their first step, and every
  // other kind on the same cell and time: distinct sets with distinct hashes.
  std::vector<Constraint> universe;
  for (int t = 0; t < 5; ++t)
    for (int v = 0; v < 3; ++v) {
      universe.push_back({0, ConstraintKind::Vertex, v, -1, t});
      universe.push_back({0, ConstraintKind::VertexFrom, v, -1, t});
      universe.push_back({0, ConstraintKind::LengthAtMost, v, -1, t});
      for (int from = 0; from <= t; ++from) universe.push_back(range_constraint(0, v, from, t));
    }
  std::set<std::uint64_t> hashes;
  for (const Constraint& c : universe) hashes.insert(ConstraintSet::empty()->with(c)->hash());
  CHECK_EQ(hashes.size(), universe.size());
  for (std::size_t i = 0; i < universe.size(); ++i)
    for (std::size_t j = 0; j < universe.size(); ++j)
      CHECK_EQ(set_of({universe[i]})->same_as(*set_of({universe[j]})), i == j);
  // In any order of insertion, equal sets are the same.
  Rng rng(3);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Constraint> a;
    for (int i = 0, n = 1 + static_cast<int>(rng.below(4)); i < n; ++i) a.push_back(universe[rng.below(universe.size())]);
    std::vector<Constraint> b = a;
    rng.shuffle(b);
    CHECK(set_of(a)->same_as(*set_of(b)) && set_of(a)->hash() == set_of(b)->hash());
  }
  // The MDD cache does not mix them up.
  const Grid g = Grid::from_rows({"....."});
  MddCache cache(g, 1 << 20);
  const std::vector<int> h = g.distances_from(4);
  const auto vertex = set_of({{0, ConstraintKind::Vertex, 1, -1, 1}});
  const auto range = set_of({range_constraint(0, 1, 1, 2)});
  const auto later = set_of({range_constraint(0, 1, 2, 2)});
  const auto first = [](const Mdd& m) { return m.loc(m.level_begin(1)); };
  CHECK_EQ(first(*cache.get(0, 0, 4, 5, h, vertex, Deadline(10))), 0);  // waits at 0 first
  CHECK(cache.get(0, 0, 4, 5, h, range, Deadline(10))->empty());         // at 1 at t = 3 at the earliest
  CHECK_EQ(first(*cache.get(0, 0, 4, 5, h, later, Deadline(10))), 1);   // 1 at t = 1, then on to 2 at once
  CHECK_EQ(cache.builds(), 3u);
  CHECK(cache.get(0, 0, 4, 5, h, set_of({range_constraint(0, 1, 1, 2)}), Deadline(10)) ==
        cache.get(0, 0, 4, 5, h, range, Deadline(10)));
  CHECK_EQ(cache.hits(), 2u);
}

TEST(low_level_memo_keys_tell_range_constraints_apart) {
  // A stored search is reused for the same state and the same added constraint only: ranges that differ in their
  // first step, and the vertex constraint of a range's last step, are other queries.
  const Grid g = Grid::from_rows({"....."});
  const std::vector<int> to_goal = g.distances_from(4), from_start = g.distances_from(0);
  LowLevelMemo memo({&to_goal}, {&from_start}, {4}, 1 << 10);
  const AgentState state{0, Path{0, 1, 2, 3, 4}, ConstraintSet::empty(), 7};
  const std::vector<const AgentState*> view{&state};
  const LowLevelMemo::Versions now = LowLevelMemo::versions_of(view);
  const Constraint range = range_constraint(0, 2, 1, 4);
  const Path planned = astar(g, 0, 4, {range});
  CHECK_EQ(path_cost(planned), 7);
  memo.store(state, range, view, now, 5, planned);
  CHECK(memo.find(state, range, view, now, 5) == planned);
  CHECK(!memo.find(state, range_constraint(0, 2, 2, 4), view, now, 5));
  CHECK(!memo.find(state, range_constraint(0, 2, 1, 3), view, now, 5));
  CHECK(!memo.find(state, {0, ConstraintKind::Vertex, 2, -1, 4}, view, now, 5));
  CHECK_EQ(memo.hits(), 1u);
}

TEST(earliest_arrival_equals_the_direct_check) {
  // Against the walks: the first time a walk that obeys the constraints of the search's relaxation (no length
  // constraints; an edge constraint forbids the move only) is at the target, not arriving from banned_from.
  const Grid& g = ring_grid();
  constexpr int kHorizon = 8;
  Rng rng(77);
  const std::vector<int> cells = passable_cells(g);
  DistanceCache distances(g, 1 << 16);
  int found = 0, banned = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int start = cells[rng.below(cells.size())], target = cells[rng.below(cells.size())];
    const std::vector<Constraint> cs = relaxation_constraints(rng, g, target);
    int ban = -1;
    if (rng.below(2) == 0 && target != start) {
      ban = g.neighbours_begin(target)[rng.below(2)];
      ++banned;
    }
    int best = -1;
    for_each_walk(g, start, kHorizon, [&](const Path& p) {
      const int t = static_cast<int>(p.size()) - 1;
      if (p.back() != target || std::find(p.begin(), p.end() - 1, target) != p.end() - 1) return;  // first visit
      if (t > 0 && p[t - 1] == ban) return;
      for (int u = 0; u <= t; ++u)  // every step of the prefix obeys every constraint
        for (const Constraint& c : cs) {
          const bool at = p[u] == c.loc;
          if ((c.kind == ConstraintKind::Vertex && at && u == c.t) || (c.kind == ConstraintKind::VertexFrom && at && u >= c.t) ||
              (c.kind == ConstraintKind::Range && at && u >= c.loc2 && u <= c.t) ||
              (c.kind == ConstraintKind::Edge && u == c.t && u > 0 && p[u - 1] == c.loc && p[u] == c.loc2))
            return;
        }
      if (best < 0 || t < best) best = t;
    });
    const ConstraintTable table = set_of(cs)->table(g.width(), target);
    for (int bound : {kHorizon - 1, 3}) {
      const int t = earliest_arrival(g, start, target, ban, table, *distances.get(target, ban), bound, Deadline(10));
      if (best >= 0 && best <= bound) {
        CHECK_EQ(t, best);
        ++found;
      } else {
        CHECK_EQ(t, bound + 1);
      }
    }
  }
  CHECK(found > 300 && banned > 100);
}

TEST(the_arrival_memo_answers_every_bound_as_the_search_does) {
  // Each query through one memo, bounds in an order that reuses found and not-found entries and outgrows them, the
  // constraint sets sometimes rebuilt (equal sets, other objects): always the search's own answer.
  const Grid& g = ring_grid();
  Rng rng(78);
  const std::vector<int> cells = passable_cells(g);
  DistanceCache distances(g, 1 << 16);
  ArrivalMemo memo;
  int computed = 0, answered = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int start = cells[rng.below(cells.size())], target = cells[rng.below(cells.size())];
    const std::vector<Constraint> cs = relaxation_constraints(rng, g, target);
    const int ban = rng.below(2) == 0 && target != start ? g.neighbours_begin(target)[rng.below(2)] : -1;
    const ConstraintTable table = set_of(cs)->table(g.width(), target);
    const std::vector<int>& h = *distances.get(target, ban);
    const ConstraintSetPtr first = set_of(cs);
    for (int bound : {2, 5, 3, 7, 1, 7}) {
      const ConstraintSetPtr set = rng.below(2) == 0 ? first : set_of(cs);
      const int direct = earliest_arrival(g, start, target, ban, table, h, bound, Deadline(10));
      const int memoised = memo.get(set, start, target, ban, bound, [&](int b) {
        ++computed;
        return earliest_arrival(g, start, target, ban, table, h, b, Deadline(10));
      });
      CHECK_EQ(memoised, direct);
      ++answered;
    }
  }
  CHECK(computed > 300 && computed < answered - 300);
}

// Two 3 x 3 rooms joined on row 1 by a corridor x = 3..6 with a dead-end pocket above (4,1):
//   x: 0123456789
//      ...@.@@...
//      ..........
//      ...@@@@...
// Cells of degree 2: (3,1), (5,1), (6,1) and the eight room corners. (4,1) has degree 3, the pocket degree 1.
const Grid& rooms() {
  static const Grid g = Grid::from_rows({"...@.@@...", "..........", "...@@@@..."});
  return g;
}

Path row1(std::initializer_list<int> xs) {
  Path p;
  for (int x : xs) p.push_back(rooms().id(x, 1));
  return p;
}

TEST(chains_and_corridor_segments_by_hand) {
  const Grid& g = rooms();
  auto at = [&](int x) { return g.id(x, 1); };
  Corridors corridors(g);
  CHECK_EQ(corridors.chain_cells(), 11);
  // a1 walks row 1 from x = 0 to 9, a2 back: they swap (4,1) and (5,1) at t = 5. The chain there is
  // (4,1) [(5,1) (6,1)] (7,1); a1 leaves it at (7,1), a2 at (4,1).
  const Path p1 = row1({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}), p2 = row1({9, 8, 7, 6, 5, 4, 3, 2, 1, 0});
  const Conflict swap{0, 1, ConflictKind::Edge, at(4), at(5), 5};
  const auto seg = corridors.find(swap, p1, p2);
  CHECK(seg && seg->e1 == at(4) && seg->e2 == at(7) && seg->next_to_e1 == at(5) && seg->next_to_e2 == at(6) &&
        seg->length == 3);
  // The roles swapped: the segment is mirrored.
  const auto back = corridors.find({1, 0, ConflictKind::Edge, at(5), at(4), 5}, p2, p1);
  CHECK(back && back->e1 == at(7) && back->e2 == at(4) && back->next_to_e1 == at(6) && back->length == 3);
  // A vertex conflict in the one-cell chain (2,1) [(3,1)] (4,1).
  const Path q1 = row1({2, 3, 4}), q2 = row1({4, 3, 2});
  const auto one = corridors.find({0, 1, ConflictKind::Vertex, at(3), -1, 1}, q1, q2);
  CHECK(one && one->e1 == at(2) && one->e2 == at(4) && one->length == 2);
  // Not corridor conflicts: both moving right (a follower), at a cell of degree 3, outside chains, target kind.
  CHECK(!corridors.find({0, 1, ConflictKind::Vertex, at(3), -1, 2}, row1({2, 3, 3, 4}), row1({1, 2, 3, 4})));
  CHECK(!corridors.find({0, 1, ConflictKind::Vertex, at(4), -1, 4}, p1, row1({8, 7, 6, 5, 4})));
  CHECK(!corridors.find({0, 1, ConflictKind::Vertex, at(1), -1, 1}, row1({0, 1}), row1({2, 1})));
  CHECK(!corridors.find({0, 1, ConflictKind::Target, at(3), -1, 1}, q1, q2));
  // a1's goal inside: a1 walks to (6,1) and rests; the segment ends at its goal.
  const auto goal = corridors.find(swap, row1({0, 1, 2, 3, 4, 5, 6}), p2);
  CHECK(goal && goal->e1 == at(4) && goal->e2 == at(6) && goal->next_to_e2 == at(5) && goal->length == 2);
  // a2's goal at (5,1): a2's stay ends there, so the segment (5,1) .. (7,1) has length 2; at (6,1): too short.
  CHECK(!corridors.find({0, 1, ConflictKind::Vertex, at(6), -1, 6}, p1, row1({9, 9, 9, 9, 8, 7, 6})));
  // a2 starts inside at (6,1) and waits there while a1 comes: they meet at (5,1) at t = 3. The segment is the
  // one of the swap: a2's stay begins at its start.
  const Path waits = row1({6, 6, 6, 5, 4, 3});
  const auto start = corridors.find({0, 1, ConflictKind::Vertex, at(5), -1, 3}, row1({2, 3, 4, 5, 6, 7}), waits);
  CHECK(start && start->e1 == at(4) && start->e2 == at(7) && start->length == 3);
  // Both start inside with a1 already ahead of a2 (a1 at (6,1) bound right, a2 at (5,1) bound left): a1 steps
  // back into a2 at t = 1, but they need not meet; refused.
  CHECK(!corridors.find({0, 1, ConflictKind::Vertex, at(5), -1, 1}, row1({6, 5, 6, 7}), row1({5, 5, 4})));
  // They face each other (a1 at (5,1) bound right, a2 at (6,1) bound left): a corridor conflict.
  CHECK(corridors.find({0, 1, ConflictKind::Edge, at(5), at(6), 1}, row1({5, 6, 7}), row1({6, 5, 4})));
  // A loop hanging off one cell, (3,2) (the spur below it makes its degree 3): both ends of the chain are that
  // cell, and the top row is a segment of it.
  const Grid loop = Grid::from_rows({".......", ".@@@@@.", ".......", "@@@.@@@"});
  Corridors looped(loop);
  CHECK_EQ(looped.chain_cells(), 15);
  Path top1, top2;
  for (int x = 0; x < 7; ++x) top1.push_back(loop.id(x, 0)), top2.push_back(loop.id(6 - x, 0));
  const auto arc = looped.find({0, 1, ConflictKind::Edge, loop.id(3, 0), loop.id(4, 0), 4}, top1, top2);
  CHECK(arc && arc->e1 == loop.id(0, 0) && arc->e2 == loop.id(6, 0) && arc->length == 6);
  // A ring has no corridor.
  const Grid ring = Grid::from_rows({"...", ".@.", "..."});
  Corridors none(ring);
  CHECK_EQ(none.chain_cells(), 0);
  CHECK(!none.find({0, 1, ConflictKind::Vertex, 1, -1, 1}, Path{0, 1, 2}, Path{2, 1, 0}));
}

TEST(corridor_split_and_classification_by_hand) {
  const Grid& g = rooms();
  auto at = [&](int x) { return g.id(x, 1); };
  Corridors corridors(g);
  const AgentState s1{0, row1({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}), ConstraintSet::empty(), 1};
  const AgentState s2{1, row1({9, 8, 7, 6, 5, 4, 3, 2, 1, 0}), ConstraintSet::empty(), 2};
  const Conflict swap{0, 1, ConflictKind::Edge, at(4), at(5), 5};
  // t1 = 7 (a1 at (7,1)), t2 = 5 (a2 at (4,1)), k = 3, no bypass around the corridor:
  // side 0: a1 off (7,1) during [0, 5 + 3]; side 1: a2 off (4,1) during [0, 7 + 3].
  const auto split = corridors.resolve(swap, s1, s2, Deadline(10));
  CHECK(split.has_value());
  if (!split) return;
  CHECK(split->side[0] == range_constraint(0, at(7), 0, 8));
  CHECK(split->side[1] == range_constraint(1, at(4), 0, 10));
  CHECK(!satisfies(s1.path, split->side[0]) && !satisfies(s2.path, split->side[1]));
  // Both agents' only shortest paths cross: cardinal.
  MddBuilder builder(g);
  const Mdd m1 = builder.build(at(0), at(9), 9, g.distances_from(at(9)), ConstraintSet::empty()->table(g.width(), at(9)),
                               Deadline(10));
  const Mdd m2 = builder.build(at(9), at(0), 9, g.distances_from(at(0)), ConstraintSet::empty()->table(g.width(), at(0)),
                               Deadline(10));
  CHECK(classify_corridor(*split, m1, m2) == Cardinality::Cardinal);
  CHECK_EQ(path_cost(astar(g, at(0), at(9), {split->side[0]})), 11);  // at (7,1) at t = 9 at the earliest
  CHECK_EQ(path_cost(astar(g, at(9), at(0), {split->side[1]})), 15);  // at (4,1) at t = 11
  // a2 held back by a constraint (off (5,1) until t = 6): it reaches (4,1) at t = 8 at the earliest, so side 0
  // keeps a1 off (7,1) three steps longer. They swap (6,1) and (7,1) at t = 7.
  const AgentState late{1, row1({9, 8, 7, 7, 7, 7, 7, 6, 5, 4, 3, 2, 1, 0}), set_of({range_constraint(1, at(5), 0, 6)}), 3};
  const auto held = corridors.resolve({0, 1, ConflictKind::Edge, at(6), at(7), 7}, s1, late, Deadline(10));
  CHECK(held && held->side[0] == range_constraint(0, at(7), 0, 11) && held->side[1] == range_constraint(1, at(4), 0, 10));
  // Once a1 obeys side 0 of the first split (it waits at (5,1)), their next swap gives no corridor split that
  // forbids both paths: it is left to the plain split.
  const AgentState waited{0, row1({0, 1, 2, 3, 4, 5, 5, 5, 5, 6, 7, 8, 9}), set_of({split->side[0]}), 4};
  CHECK(!corridors.resolve(swap, waited, s2, Deadline(10)));
}

TEST(corridor_splits_are_sound_and_classified_right_on_random_instances) {
  // Random small maps and two agents with random constraints: for every corridor split of a conflict of their
  // shortest paths, (1) each side forbids its agent's current path, (2) every pair of conflict-free walks (within
  // the horizon, obeying the agents' constraints) obeys one side, and (3) the class says which sides raise a cost.
  constexpr int kHorizon = 7;
  Rng rng(2021);
  int splits = 0, odd = 0, pairs_checked = 0, cardinal = 0, semi = 0;
  for (int trial = 0; trial < 40000 && splits < 400; ++trial) {
    const Grid g = random_grid(rng, 3, 4, 2, 3, 30);
    const std::vector<int> cells = passable_cells(g);
    if (cells.size() < 4) continue;
    Corridors corridors(g);
    if (corridors.chain_cells() == 0) continue;
    const int start1 = cells[rng.below(cells.size())], goal1 = cells[rng.below(cells.size())];
    const int start2 = cells[rng.below(cells.size())], goal2 = cells[rng.below(cells.size())];
    if (start1 == start2 || goal1 == goal2) continue;
    std::vector<Constraint> c1, c2;
    for (int i = 0, n = static_cast<int>(rng.below(3)); i < n; ++i)
      c1.push_back(random_any_constraint(rng, g, 0, goal1, 4));
    for (int i = 0, n = static_cast<int>(rng.below(3)); i < n; ++i)
      c2.push_back(random_any_constraint(rng, g, 1, goal2, 4));
    const Path p1 = astar(g, start1, goal1, c1), p2 = astar(g, start2, goal2, c2);
    if (p1.empty() || p2.empty() || path_cost(p1) > kHorizon - 1 || path_cost(p2) > kHorizon - 1) continue;
    // The agents' shortest paths, and a few pairs of other walks that obey the constraints (any current paths
    // must give sound splits; odd ones step back and forth in corridors).
    auto walks_of = [&](int start, int goal, const std::vector<Constraint>& cs) {
      std::vector<Path> out;
      for_each_walk(g, start, kHorizon, [&](const Path& p) {
        if (static_cast<int>(p.size()) == kHorizon + 1 && p.back() == goal && obeys(p, cs)) out.push_back(p);
      });
      return out;
    };
    const std::vector<Path> all1 = walks_of(start1, goal1, c1), all2 = walks_of(start2, goal2, c2);
    std::vector<std::pair<Path, Path>> current{{p1, p2}};
    for (int i = 0; i < 3 && !all1.empty() && !all2.empty(); ++i)
      current.emplace_back(all1[rng.below(all1.size())], all2[rng.below(all2.size())]);
    for (std::size_t which = 0; which < current.size(); ++which) {
      const Path& q1 = current[which].first;
      const Path& q2 = current[which].second;
      std::vector<Conflict> conflicts;
      find_conflicts(0, q1, 1, q2, conflicts);
      const AgentState s1{0, q1, set_of(c1), 1}, s2{1, q2, set_of(c2), 2};
      for (const Conflict& c : conflicts) {
        const auto split = corridors.resolve(c, s1, s2, Deadline(10));
        if (!split) continue;
        ++splits;
        odd += which > 0;
        const Constraint& r1 = split->side[0];
        const Constraint& r2 = split->side[1];
        CHECK(r1.agent == 0 && r2.agent == 1 && r1.kind == ConstraintKind::Range && r2.kind == ConstraintKind::Range);
        CHECK(!satisfies(q1, r1) && !satisfies(q2, r2));
        // (2) The walks of exactly kHorizon steps ending at the goal (the agent rests there after), obeying the
        // agent's constraints and breaking its side: no pair of them may be conflict-free.
        std::vector<const Path*> w1, w2;
        for (const Path& a : all1)
          if (!satisfies(a, r1)) w1.push_back(&a);
        for (const Path& b : all2)
          if (!satisfies(b, r2)) w2.push_back(&b);
        for (const Path* a : w1)
          for (const Path* b : w2) {
            ++pairs_checked;
            if (!walks_collide(*a, *b)) {
              CHECK(walks_collide(*a, *b));
              return;
            }
          }
        if (which > 0) continue;
        // (3) Against the low level: a side raises its agent's cost iff the class says so.
        std::vector<Constraint> more1 = c1, more2 = c2;
        more1.push_back(r1);
        more2.push_back(r2);
        const Path n1 = astar(g, start1, goal1, more1), n2 = astar(g, start2, goal2, more2);
        const bool up1 = n1.empty() || path_cost(n1) > path_cost(p1), up2 = n2.empty() || path_cost(n2) > path_cost(p2);
        const Mdd m1 = mdd(g, start1, goal1, path_cost(p1), c1), m2 = mdd(g, start2, goal2, path_cost(p2), c2);
        const Cardinality expected = up1 && up2 ? Cardinality::Cardinal : up1 || up2 ? Cardinality::SemiCardinal
                                                                                 : Cardinality::NonCardinal;
        CHECK(classify_corridor(*split, m1, m2) == expected);
        cardinal += expected == Cardinality::Cardinal;
        semi += expected == Cardinality::SemiCardinal;
      }
    }
  }
  std::cout << "  corridor splits checked: " << splits << " (" << odd << " of odd paths), walk pairs " << pairs_checked << ", cardinal " << cardinal
            << ", semi " << semi << "\n";
  CHECK(splits >= 300 && odd > 50 && pairs_checked > 100000 && cardinal > 10 && semi > 0);
}

TEST(o0_orders_corridor_conflicts_after_target_ones_and_before_plain_ones) {
  Conflict target{0, 1, ConflictKind::Target, 2, -1, 5}, corridor{0, 1, ConflictKind::Edge, 2, 3, 4},
      plain{0, 1, ConflictKind::Vertex, 2, -1, 1};
  target.reasoning = Reasoning::Target;
  corridor.reasoning = Reasoning::Corridor;
  for (Conflict* c : {&target, &corridor, &plain}) c->cardinality = Cardinality::Cardinal;
  CHECK(o0_key(target) < o0_key(corridor) && o0_key(corridor) < o0_key(plain));  // within a class, even when later
  corridor.cardinality = Cardinality::SemiCardinal;
  CHECK(o0_key(plain) < o0_key(corridor));  // the class comes first
  plain.cardinality = Cardinality::SemiCardinal;
  CHECK(o0_key(corridor) < o0_key(plain));
}
