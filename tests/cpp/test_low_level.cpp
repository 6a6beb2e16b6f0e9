#include <cstdlib>

#include "check.hpp"
#include "core/conflict.hpp"
#include "core/instance.hpp"
#include "core/rng.hpp"
#include "low_level/conflict_avoidance.hpp"
#include "low_level/low_level.hpp"

using namespace mlcbs;

namespace {

struct Corridor {  // a 1 x n corridor, cells 0..n-1
  Grid grid;
  std::vector<int> h;
  Corridor(const std::string& row, int goal) : grid(Grid::from_rows({row})), h(grid.distances_from(goal)) {}
};

Path plan(const Grid& grid, int start, int goal, const std::vector<Constraint>& constraints,
          const ConflictAvoidanceTable* avoid = nullptr) {
  ConstraintTable table(grid.width(), goal);
  for (const Constraint& c : constraints) table.add(c);
  const std::vector<int> h = grid.distances_from(goal);
  SpaceTimeAStar astar(grid);
  return astar.find_path({start, goal, &h, &table, avoid, nullptr}, Deadline(10));
}

}  // namespace

TEST(astar_shortest_path_without_constraints) {
  const Grid g = Grid::from_rows({"....."});
  CHECK_EQ(plan(g, 0, 4, {}).size(), 5u);
}

TEST(astar_vertex_constraint_forces_a_wait) {
  const Grid g = Grid::from_rows({"....."});
  const Path p = plan(g, 0, 4, {{0, ConstraintKind::Vertex, 2, -1, 2}});
  CHECK_EQ(path_cost(p), 5);
  CHECK(p[2] != 2);
}

TEST(astar_edge_constraint_forbids_the_move_only) {
  const Grid g = Grid::from_rows({"...", "..."});
  // Forbid moving 0 -> 1 arriving at t = 1: waiting once (cost 3) beats the detour below (cost 4).
  const Path p = plan(g, 0, 2, {{0, ConstraintKind::Edge, 0, 1, 1}});
  CHECK_EQ(path_cost(p), 3);
  CHECK(!(p[0] == 0 && p[1] == 1));
}

TEST(astar_goal_holding_respects_late_goal_constraint) {
  const Grid g = Grid::from_rows({"....."});
  const Path p = plan(g, 0, 2, {{0, ConstraintKind::Vertex, 2, -1, 6}});
  CHECK_EQ(path_cost(p), 7);  // may not rest at the goal before t = 7
  CHECK(cell_at(p, 6) != 2);
}

TEST(astar_unreachable_goal_gives_empty_path) {
  const Grid g = Grid::from_rows({"..@.."});
  CHECK(plan(g, 0, 4, {}).empty());
}

TEST(astar_prefers_the_path_with_fewer_conflicts) {
  // Two equally short routes from (0,0) to (2,1); another agent sits on (1,0) at t = 1 on the top route.
  const Grid g = Grid::from_rows({"...", "..."});
  const Path other{g.id(1, 0), g.id(1, 0), g.id(1, 0)};
  ConflictAvoidanceTable avoid(g, 2);
  avoid.set_path(1, &other);
  const Path p = plan(g, g.id(0, 0), g.id(2, 1), {}, &avoid);
  CHECK_EQ(path_cost(p), 3);
  for (int v : p) CHECK(v != g.id(1, 0));
}

TEST(astar_sees_at_once_that_a_cell_closing_too_early_cuts_off_the_goal) {
  // A 300-cell corridor whose cell 250 is closed from t = 200 on (another agent's goal): the agent cannot pass it
  // in time. Without the bound of closing_cells.hpp the search visited every (cell, t) up to t = 200 to know.
  const Grid g = Grid::from_rows({std::string(300, '.')});
  ConstraintTable table(g.width(), 299);
  table.add({0, ConstraintKind::VertexFrom, 250, -1, 200});
  const std::vector<int> h = g.distances_from(299);
  SpaceTimeAStar astar(g);
  CHECK(astar.find_path({0, 299, &h, &table, nullptr, nullptr}, Deadline(10)).empty());
  CHECK(astar.expanded() < 10);
  // Closing later than the agent can be there, the cell is no obstacle.
  ConstraintTable later(g.width(), 299);
  later.add({0, ConstraintKind::VertexFrom, 250, -1, 251});
  CHECK_EQ(path_cost(astar.find_path({0, 299, &h, &later, nullptr, nullptr}, Deadline(10))), 299);
}

TEST(astar_past_its_tie_break_budget_searches_depth_first_and_stays_optimal) {
  // A long wait (the path must end after t = 150) on an open 12 x 12 grid, and another agent crossing the goal at
  // t = 160: every shortest path then has one conflict (resting there), so fewest conflicts first visits every
  // conflict-free (cell, t) of the plateau f = 151 before it accepts one.
  const Grid g = Grid::from_rows(std::vector<std::string>(12, std::string(12, '.')));
  const int start = g.id(0, 0), goal = g.id(11, 11);
  ConstraintTable table(g.width(), goal);
  table.add({0, ConstraintKind::LengthMoreThan, goal, -1, 150});
  Path other(162, g.id(11, 10));  // next to the goal, on it at t = 160 only
  other[160] = goal;
  ConflictAvoidanceTable avoid(g, 2);
  avoid.set_path(1, &other);
  const std::vector<int> h = g.distances_from(goal);
  const PathRequest request{start, goal, &h, &table, &avoid, nullptr};
  SpaceTimeAStar unbounded(g), bounded(g);
  unbounded.set_tie_break_budget(~std::uint64_t(0));
  bounded.set_tie_break_budget(1000);
  const Path exact = unbounded.find_path(request, Deadline(10)), quick = bounded.find_path(request, Deadline(10));
  CHECK_EQ(path_cost(exact), 151);
  CHECK_EQ(path_cost(quick), 151);
  CHECK(unbounded.expanded() > 10000);
  CHECK(bounded.expanded() < 3000);
}

TEST(conflicts_vertex_edge_and_target) {
  std::vector<Conflict> out;
  find_conflicts(0, {0, 1, 2}, 1, {2, 1, 0}, out);  // meet at cell 1 at t = 1
  CHECK_EQ(out.size(), 1u);
  CHECK(out[0].kind == ConflictKind::Vertex && out[0].loc1 == 1 && out[0].t == 1);
  out.clear();
  find_conflicts(0, {0, 1}, 1, {1, 0}, out);  // swap
  CHECK_EQ(out.size(), 1u);
  CHECK(out[0].kind == ConflictKind::Edge && out[0].loc1 == 0 && out[0].loc2 == 1 && out[0].t == 1);
  const Constraint c0 = resolving_constraint(out[0], 0), c1 = resolving_constraint(out[0], 1);
  CHECK(c0.agent == 0 && c0.loc == 0 && c0.loc2 == 1 && c0.t == 1);
  CHECK(c1.agent == 1 && c1.loc == 1 && c1.loc2 == 0 && c1.t == 1);
  out.clear();
  find_conflicts(0, {5, 6, 7, 8}, 1, {6}, out);  // agent 1 rests at its goal 6 from t = 0
  CHECK_EQ(out.size(), 1u);
  CHECK(out[0].kind == ConflictKind::Target && out[0].a1 == 1 && out[0].a2 == 0 && out[0].t == 1);
}

TEST(checker_rejects_each_kind_of_bad_solution) {
  // Cells: 0 1 2 / 3 4 5 / blocked row 6 7 8.
  auto g = std::make_shared<const Grid>(Grid::from_rows({"...", "...", "@@@"}));
  const Instance inst = Instance::from_cells(g, {0, 2}, {2, 0});
  const Path below{2, 5, 4, 3, 0};
  CHECK_EQ(check_solution(inst, {{0, 1, 2}, below}), std::string(""));
  CHECK(check_solution(inst, {{0, 1, 2}, {2, 1, 0}}).find("both at (1,0) at time 1") != std::string::npos);
  CHECK(check_solution(inst, {{0, 1, 1, 2}, {2, 2, 2, 1, 0}}).find("swap") != std::string::npos);
  CHECK(check_solution(inst, {{0, 2}, below}).find("jumps") != std::string::npos);
  CHECK(check_solution(inst, {{0, 3, 6, 3, 0, 1, 2}, below}).find("not passable") != std::string::npos);
  CHECK(check_solution(inst, {{0, 1}, below}).find("goal") != std::string::npos);
  CHECK(check_solution(inst, {{1, 2}, below}).find("start") != std::string::npos);
  CHECK(check_solution(inst, {{0, 1, 2}}).find("1 paths for 2 agents") != std::string::npos);
  // An agent resting at its goal blocks later visitors: agent 0 rests at 2 from t = 2, agent 1 comes back at t = 3.
  CHECK(check_solution(inst, {{0, 1, 2}, {2, 5, 5, 2, 1, 0}}).find("both at (2,0) at time 3") != std::string::npos);
}

namespace {

// The conflicts `path` has with `avoid`, counted as the low level counts them: every step, then resting at the end.
int conflicts_of(const Path& path, const ConflictAvoidanceTable& avoid) {
  int n = 0;
  for (int t = 1; t < static_cast<int>(path.size()); ++t) n += avoid.step_conflicts(path[t - 1], path[t], t, nullptr);
  return n + avoid.resting_conflicts(path.back(), static_cast<int>(path.size()) - 1, nullptr);
}

// A random walk of `steps` moves from a random passable cell (it rests where it ends).
Path random_walk(Rng& rng, const Grid& g, const std::vector<int>& cells, int steps) {
  Path p{cells[rng.below(cells.size())]};
  for (int i = 0; i < steps; ++i) {
    std::vector<int> next{p.back()};
    for (const int* n = g.neighbours_begin(p.back()); n != g.neighbours_end(p.back()); ++n) next.push_back(*n);
    p.push_back(next[rng.below(next.size())]);
  }
  return p;
}

}  // namespace

TEST(safe_intervals_find_paths_as_short_as_the_space_time_search_and_as_few_conflicts) {
  // Random 7 x 7 grids, constraints of every kind at times up to 40 (long waits), three other agents' random walks
  // to avoid: the same cost, a valid path, and the A*'s conflict count (measured: always; the test allows 2% more).
  Rng rng(11);
  int instances = 0, more_conflicts = 0, waits = 0;
  for (int round = 0; round < 400; ++round) {
    std::vector<std::string> rows(7, std::string(7, '.'));
    for (int i = 0; i < 8; ++i) rows[rng.below(7)][rng.below(7)] = '@';
    const Grid g = Grid::from_rows(rows);
    std::vector<int> cells;
    for (int v = 0; v < g.num_cells(); ++v)
      if (g.passable(v)) cells.push_back(v);
    const int start = cells[rng.below(cells.size())], goal = cells[rng.below(cells.size())];
    const std::vector<int> h = g.distances_from(goal);
    if (h[start] >= Grid::kUnreachable) continue;
    std::vector<Constraint> cs;
    const int n = static_cast<int>(rng.below(12));
    for (int i = 0; i < n; ++i) {
      const int t = 1 + static_cast<int>(rng.below(40)), v = cells[rng.below(cells.size())];
      switch (rng.below(7)) {
        case 0: case 1: cs.push_back({0, ConstraintKind::Vertex, v, -1, t}); break;
        case 2: {
          const int* nb = g.neighbours_begin(v);
          const auto degree = static_cast<std::uint64_t>(g.neighbours_end(v) - nb);
          if (degree > 0) cs.push_back({0, ConstraintKind::Edge, v, nb[rng.below(degree)], t});
          break;
        }
        case 3: cs.push_back({0, ConstraintKind::LengthMoreThan, goal, -1, t}); break;
        case 4: cs.push_back({0, ConstraintKind::LengthAtMost, goal, -1, t + 20}); break;
        case 5: cs.push_back({0, ConstraintKind::VertexFrom, v, -1, t}); break;
        default: cs.push_back(range_constraint(0, v, t, t + static_cast<int>(rng.below(6)))); break;
      }
    }
    ConstraintTable table(g.width(), goal);
    for (const Constraint& c : cs) table.add(c);
    std::vector<Path> others;
    for (int i = 0; i < 3; ++i) others.push_back(random_walk(rng, g, cells, static_cast<int>(rng.below(45))));
    ConflictAvoidanceTable avoid(g, 4);
    for (int i = 0; i < 3; ++i) avoid.set_path(i + 1, &others[i]);
    const PathRequest request{start, goal, &h, &table, &avoid, nullptr};
    SpaceTimeAStar astar(g);
    SafeIntervalSearch sipp(g);
    astar.set_tie_break_budget(~std::uint64_t(0));
    const Path a = astar.find_path(request, Deadline(10)), s = sipp.find_path(request, Deadline(10));
    CHECK_EQ(a.empty(), s.empty());
    if (a.empty() || s.empty()) continue;
    ++instances;
    CHECK_EQ(path_cost(s), path_cost(a));
    CHECK_EQ(s.front(), start);
    CHECK_EQ(s.back(), goal);
    for (std::size_t t = 1; t < s.size(); ++t) {
      const int d = std::abs(s[t] - s[t - 1]);
      CHECK(d == 0 || d == 1 || d == g.width());
      CHECK(g.passable(s[t]));
      CHECK(!table.blocks_vertex(s[t], static_cast<int>(t)) && !table.blocks_move(s[t - 1], s[t], static_cast<int>(t)));
    }
    for (const Constraint& c : cs) CHECK(satisfies(s, c, g.width()));
    const int ca = conflicts_of(a, avoid), csipp = conflicts_of(s, avoid);
    CHECK(csipp >= ca);  // the A*'s count is the fewest
    more_conflicts += csipp > ca;
    waits += path_cost(a) > h[start] + 10;
  }
  CHECK(instances > 250);
  CHECK(waits > 30);
  CHECK(more_conflicts * 50 <= instances);
}

TEST(safe_intervals_wait_out_a_long_goal_hold_in_few_expansions) {
  // The plateau of astar_past_its_tie_break_budget_searches_depth_first_and_stays_optimal: exact, and small.
  const Grid g = Grid::from_rows(std::vector<std::string>(12, std::string(12, '.')));
  const int start = g.id(0, 0), goal = g.id(11, 11);
  ConstraintTable table(g.width(), goal);
  table.add({0, ConstraintKind::LengthMoreThan, goal, -1, 150});
  Path other(162, g.id(11, 10));
  other[160] = goal;
  ConflictAvoidanceTable avoid(g, 2);
  avoid.set_path(1, &other);
  const std::vector<int> h = g.distances_from(goal);
  SpaceTimeAStar sipp(g);
  sipp.set_safe_intervals(true);  // the wait (151 - 22 steps) is long: find_path takes safe intervals
  const Path p = sipp.find_path({start, goal, &h, &table, &avoid, nullptr}, Deadline(10));
  CHECK_EQ(path_cost(p), 151);
  CHECK_EQ(conflicts_of(p, avoid), 1);
  CHECK(sipp.expanded() < 1000);
  // A short wait stays with the step-by-step search.
  ConstraintTable soon(g.width(), goal);
  soon.add({0, ConstraintKind::LengthMoreThan, goal, -1, 22 + SpaceTimeAStar::kLongWait - 1});
  SpaceTimeAStar steps(g);
  steps.set_safe_intervals(true);
  const Path waited = steps.find_path({start, goal, &h, &soon, nullptr, nullptr}, Deadline(10));
  CHECK_EQ(path_cost(waited), 22 + SpaceTimeAStar::kLongWait);
}
