// Pseudo-corridor reasoning: which conflicts are head-on, and that its splits are sound (every pair of conflict-free
// walks obeys one side) on random open grids, where the degree-2 chains of corridor reasoning are mostly absent.
#include <iostream>
#include <string>
#include <vector>

#include "check.hpp"
#include "core/ct_node.hpp"
#include "core/rng.hpp"
#include "direct_check.hpp"
#include "low_level/cardinality.hpp"
#include "reasoning/pseudo_corridor_reasoning.hpp"

using namespace mlcbs;
using namespace mlcbs::direct_check;

TEST(head_on_conflicts_by_hand) {
  const Grid g = Grid::from_rows({"....", "....", "...."});
  auto at = [&](int x, int y) { return g.id(x, y); };
  const Path east{at(0, 1), at(1, 1), at(2, 1), at(3, 1)}, west{at(2, 1), at(1, 1), at(0, 1), at(0, 0)};
  // Meeting at (1,1) at t = 1, each leaving for where the other came from: e1 = (1,1), e2 = (2,1).
  const auto vertex = head_on_segment({0, 1, ConflictKind::Vertex, at(1, 1), -1, 1}, east, west);
  CHECK(vertex && vertex->e1 == at(1, 1) && vertex->e2 == at(2, 1) && vertex->length == 1);
  CHECK(vertex && vertex->next_to_e1 == at(2, 1) && vertex->next_to_e2 == at(1, 1));
  // A swap is head-on as it is.
  const auto swap = head_on_segment({0, 1, ConflictKind::Edge, at(1, 1), at(2, 1), 2}, east, west);
  CHECK(swap && swap->e1 == at(1, 1) && swap->e2 == at(2, 1));
  // Crossing at a right angle, or one agent turning away: not head-on.
  const Path south{at(1, 0), at(1, 1), at(1, 2)};
  CHECK(!head_on_segment({0, 1, ConflictKind::Vertex, at(1, 1), -1, 1}, east, south));
  const Path turns{at(2, 1), at(1, 1), at(1, 0)};
  CHECK(!head_on_segment({0, 1, ConflictKind::Vertex, at(1, 1), -1, 1}, east, turns));
  // An agent resting at the conflict cell (its path ends there) or at its start: not head-on.
  CHECK(!head_on_segment({0, 1, ConflictKind::Vertex, at(1, 1), -1, 1}, east, Path{at(2, 1), at(1, 1)}));
  CHECK(!head_on_segment({0, 1, ConflictKind::Vertex, at(0, 1), -1, 0}, east, Path{at(0, 1), at(0, 0)}));
}

TEST(pseudo_corridor_splits_are_sound_on_random_open_grids) {
  // Random small grids and two agents with random constraints: for every split of a head-on conflict of their
  // current walks, (1) each side forbids its agent's walk, (2) every pair of conflict-free walks within the horizon
  // obeys one side, (3) the module takes the conflict only where its class is at least the plain split's. A split
  // with each range one step longer must break (2) somewhere, or the check would not tell a sound split from another.
  constexpr int kHorizon = 7;
  Rng rng(2023);
  int splits = 0, pairs_checked = 0, widened_broken = 0, taken = 0, left_plain = 0;
  for (int trial = 0; trial < 60000 && splits < 400; ++trial) {
    const Grid g = random_grid(rng, 3, 3, 2, 3, 15);
    const std::vector<int> cells = passable_cells(g);
    if (cells.size() < 4) continue;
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
    std::vector<Conflict> conflicts;
    find_conflicts(0, p1, 1, p2, conflicts);
    const AgentState s1{0, p1, set_of(c1), 1}, s2{1, p2, set_of(c2), 2};
    Corridors corridors(g);
    // The walks of exactly kHorizon steps to each goal (the agent rests there after) under its constraints, listed
    // at the instance's first split.
    std::vector<Path> all1, all2;
    bool listed = false;
    auto walks = [&](int start, int goal, const std::vector<Constraint>& cs) {
      return walks_of_cost(g, start, goal, kHorizon, [&](const Path& p) { return satisfies_all(p, cs, g.width()); });
    };
    for (const Conflict& c : conflicts) {
      const auto segment = head_on_segment(c, p1, p2);
      if (!segment) continue;
      const auto split = corridors.split_on(*segment, c, s1, s2, Deadline(10));
      if (!split) continue;
      ++splits;
      const Constraint& r1 = split->side[0];
      const Constraint& r2 = split->side[1];
      CHECK(!satisfies(p1, r1, g.width()) && !satisfies(p2, r2, g.width()));
      const Constraint wide1 = range_constraint(0, r1.loc, 0, r1.t + 1);
      const Constraint wide2 = range_constraint(1, r2.loc, 0, r2.t + 1);
      if (!listed) all1 = walks(start1, goal1, c1), all2 = walks(start2, goal2, c2), listed = true;
      bool widened_free = false;
      for (const Path& a : all1)
        for (const Path& b : all2) {
          if (walks_collide(a, b)) continue;
          ++pairs_checked;
          if (!satisfies(a, r1, g.width()) && !satisfies(b, r2, g.width())) {
            CHECK(false);  // a conflict-free pair breaks both sides: unsound
            return;
          }
          widened_free = widened_free || (!satisfies(a, wide1, g.width()) && !satisfies(b, wide2, g.width()));
        }
      widened_broken += widened_free;
      // (3) The module's choice, from the MDDs at the agents' costs.
      const auto m1 = std::make_shared<const Mdd>(mdd(g, start1, goal1, path_cost(p1), c1));
      const auto m2 = std::make_shared<const Mdd>(mdd(g, start2, goal2, path_cost(p2), c2));
      PseudoCorridorReasoning module(g);
      Conflict marked = c;
      std::vector<Conflict> one{c};
      module.mark(one, 0, [&](int a) -> const Path& { return a == 0 ? p1 : p2; });
      CHECK(one[0].reasoning == Reasoning::PseudoCorridor);
      marked.reasoning = Reasoning::PseudoCorridor;
      const std::vector<const AgentState*> view{&s1, &s2};
      const bool took = module.classify(marked, view, [&](int a) { return a == 0 ? m1 : m2; }, Deadline(10));
      const Cardinality plain = classify(c, *m1, *m2), ranged = classify_corridor(*split, *m1, *m2);
      CHECK_EQ(took, static_cast<int>(ranged) <= static_cast<int>(plain));
      CHECK(took ? marked.reasoning == Reasoning::PseudoCorridor && marked.cardinality == ranged
                 : marked.reasoning == Reasoning::None);
      taken += took;
      left_plain += !took;
    }
  }
  std::cout << "  pseudo-corridor splits checked: " << splits << ", conflict-free walk pairs " << pairs_checked
            << ", widened splits broken " << widened_broken << ", taken " << taken << ", left plain " << left_plain
            << "\n";
  CHECK(splits >= 300 && pairs_checked > 100000 && widened_broken > 10 && taken > 100 && left_plain > 0);
}
