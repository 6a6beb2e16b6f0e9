// Area reasoning: its proof (barriers_exclusive) against a direct check that enumerates every pair of walks, and
// the splits it gives (find_area_split): sound, their class the costs' rise under the barriers, both children
// breaking the node's paths.
#include <iostream>

#include "check.hpp"
#include "core/conflict.hpp"
#include "core/rng.hpp"
#include "core/solution.hpp"
#include "direct_check.hpp"
#include "reasoning/area_reasoning.hpp"

using namespace mlcbs;
using namespace mlcbs::direct_check;

namespace {

// Vertex constraints on `agent` at the marked nodes of the MDD.
std::vector<Constraint> at_marked(int agent, const Mdd& m, const std::vector<char>& marked) {
  std::vector<Constraint> out;
  for (int level = 0; level <= m.cost(); ++level)
    for (int node = m.level_begin(level); node < m.level_end(level); ++node)
      if (marked[node]) out.push_back({agent, ConstraintKind::Vertex, m.loc(node), -1, level});
  return out;
}

}  // namespace

TEST(area_proof_and_split_are_sound_against_every_pair_of_conflict_free_paths) {
  // Small grids with random obstacles, starts, goals and vertex constraints on both agents. For every proposal,
  // when the proof holds, no pair of walks (up to two steps longer than the longer path) obeying the agents'
  // constraints and breaking both barriers is conflict-free; the proof must also refuse proposals that such a pair
  // breaks, or this test would not see an unsound split. For every split, its class must match the costs under its
  // barriers and both children must break the node's paths.
  Rng rng(2026);
  int proposals = 0, proved = 0, refused_unsound = 0, splits = 0, classes[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < 40000 && splits < 200; ++trial) {
    const std::optional<RandomCrossing> drawn = random_crossing(rng, 4);  // 0 to 30 % obstacles
    if (!drawn) continue;
    const Grid& g = drawn->g;
    const int s1 = drawn->s1, g1 = drawn->g1, s2 = drawn->s2, g2 = drawn->g2;
    const std::vector<Constraint>& c1 = drawn->c1;
    const std::vector<Constraint>& c2 = drawn->c2;
    const Crossing& x = drawn->x;
    if (!x.conflict) continue;
    const std::optional<AreaProposal> proposal = propose_area(g, x.c, x.m1, x.m2);
    if (!proposal) continue;
    const std::vector<Constraint> b1 = at_marked(0, x.m1, proposal->exits1), b2 = at_marked(1, x.m2, proposal->exits2);
    const int horizon = std::max(path_cost(x.p1), path_cost(x.p2)) + 2;
    auto breaking = [&](int s, int goal, const std::vector<Constraint>& own, const std::vector<Constraint>& barrier) {
      std::vector<Path> out;
      for (Path& p : walks_to(g, s, goal, horizon))
        if (satisfies_all(p, own, g.width()) && !satisfies_all(p, barrier, g.width())) out.push_back(std::move(p));
      return out;
    };
    const std::vector<Path> w1 = breaking(s1, g1, c1, b1), w2 = breaking(s2, g2, c2, b2);
    if (w1.size() * w2.size() > 400000) continue;  // affordable cases only
    ++proposals;
    bool unsound = false;
    for (const Path& p : w1) {
      for (const Path& q : w2) {
        std::vector<Conflict> cs;
        find_conflicts(0, p, 1, q, cs);
        if (cs.empty()) {
          unsound = true;
          break;
        }
      }
      if (unsound) break;
    }
    const bool holds = barriers_exclusive(x.m1, proposal->exits1, x.m2, proposal->exits2, 1000000);
    proved += holds;
    refused_unsound += !holds && unsound;
    if (holds && unsound) {
      CHECK(!"the proof holds for barriers that a pair of conflict-free paths breaks");
      return;
    }
    const auto split = find_area_split(g, x.c, x.p1, x.p2, x.m1, x.m2, Cardinality::NonCardinal);
    if (split == nullptr) continue;
    ++splits;
    ++classes[static_cast<int>(split->cardinality)];
    CHECK(holds);
    CHECK(split->barriers[0] == b1 && split->barriers[1] == b2);
    CHECK(!satisfies_all(x.p1, b1, g.width()) && !satisfies_all(x.p2, b2, g.width()));
    std::vector<Constraint> with1 = c1, with2 = c2;
    with1.insert(with1.end(), b1.begin(), b1.end());
    with2.insert(with2.end(), b2.begin(), b2.end());
    const Path q1 = astar(g, s1, g1, with1), q2 = astar(g, s2, g2, with2);
    const bool up1 = q1.empty() || path_cost(q1) > path_cost(x.p1), up2 = q2.empty() || path_cost(q2) > path_cost(x.p2);
    CHECK(split->cardinality == (up1 && up2 ? Cardinality::Cardinal : up1 || up2 ? Cardinality::SemiCardinal
                                                                                 : Cardinality::NonCardinal));
  }
  std::cout << "  proposals " << proposals << ", proved " << proved << ", refused with a conflict-free pair "
            << refused_unsound << ", splits " << splits << " (cardinal " << classes[1] << ", semi " << classes[2]
            << ")\n";
  CHECK(proposals >= 300 && proved >= 150 && refused_unsound >= 100 && splits == 200 && classes[1] >= 100 &&
        classes[2] >= 20);
}
