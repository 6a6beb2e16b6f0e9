#include <functional>

#include "check.hpp"
#include "mlcbs/conflict.hpp"
#include "mlcbs/constraint_set.hpp"
#include "mlcbs/mdd.hpp"
#include "mlcbs/rng.hpp"
#include "mlcbs/vertex_cover.hpp"

using namespace mlcbs;

namespace {

Mdd mdd_for(const Grid& g, int sx, int sy, int gx, int gy, int cost, const std::vector<Constraint>& cs = {}) {
  ConstraintSetPtr set = ConstraintSet::empty();
  for (const Constraint& c : cs) set = set->with(c);
  const int goal = g.id(gx, gy);
  MddBuilder builder(g);
  return builder.build(g.id(sx, sy), goal, cost, g.distances_from(goal), set->table(g.width(), goal), Deadline(10));
}

std::vector<int> widths(const Mdd& m) {
  std::vector<int> w;
  for (int t = 0; t <= m.cost(); ++t) w.push_back(m.width(t));
  return w;
}

std::string str(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += std::to_string(x) + " ";
  return s;
}

}  // namespace

TEST(mdd_widths_in_an_open_3x3) {
  const Grid g = Grid::from_rows({"...", "...", "..."});
  CHECK_EQ(str(widths(mdd_for(g, 0, 0, 2, 2, 4))), std::string("1 2 3 2 1 "));
  const Mdd m = mdd_for(g, 0, 0, 2, 2, 4);
  CHECK_EQ(m.width(-1), 1);
  CHECK_EQ(m.width(9), 1);  // resting at the goal after its cost
}

TEST(mdd_respects_vertex_constraints_and_goal_holding) {
  const Grid g = Grid::from_rows({"...", "...", "..."});
  // The centre is forbidden at t = 2: level 2 keeps only the two corners.
  CHECK_EQ(str(widths(mdd_for(g, 0, 0, 2, 2, 4, {{0, ConstraintKind::Vertex, g.id(1, 1), -1, 2}}))),
           std::string("1 2 2 2 1 "));
  // A constraint on the goal at t = 4 leaves no path of cost 4.
  CHECK(mdd_for(g, 0, 0, 2, 2, 4, {{0, ConstraintKind::Vertex, g.id(2, 2), -1, 4}}).empty());
}

TEST(mdd_at_a_larger_cost_includes_waits) {
  const Grid g = Grid::from_rows({"..."});
  CHECK_EQ(str(widths(mdd_for(g, 0, 0, 2, 0, 2))), std::string("1 1 1 "));
  CHECK_EQ(str(widths(mdd_for(g, 0, 0, 2, 0, 3))), std::string("1 2 2 1 "));
}

TEST(classification_cardinal_semi_non_and_target) {
  const Grid g = Grid::from_rows({"...", "...", "..."});
  const int centre = g.id(1, 1);
  const Mdd across = mdd_for(g, 0, 1, 2, 1, 2), down = mdd_for(g, 1, 0, 1, 2, 2);
  const Mdd diagonal = mdd_for(g, 0, 0, 2, 2, 4);
  const Conflict at_centre{0, 1, ConflictKind::Vertex, centre, -1, 1};
  CHECK(classify(at_centre, across, down) == Cardinality::Cardinal);
  CHECK(classify(at_centre, diagonal, down) == Cardinality::SemiCardinal);
  const Conflict at_centre_t2{0, 1, ConflictKind::Vertex, centre, -1, 2};
  CHECK(classify(at_centre_t2, diagonal, diagonal) == Cardinality::NonCardinal);
  // Edge: a swap in a 2-cell corridor is cardinal; with a width-2 level on one side it is semi-cardinal.
  const Grid c = Grid::from_rows({".."});
  const Conflict swap{0, 1, ConflictKind::Edge, 0, 1, 1};
  CHECK(classify(swap, mdd_for(c, 0, 0, 1, 0, 1), mdd_for(c, 1, 0, 0, 0, 1)) == Cardinality::Cardinal);
  // Target: agent 0 rests at its goal; agent 1 has alternatives at t = 2 -> semi-cardinal (agent 0 must wait).
  const Conflict target{0, 1, ConflictKind::Target, centre, -1, 2};
  CHECK(classify(target, mdd_for(g, 1, 0, 1, 1, 1), diagonal) == Cardinality::SemiCardinal);
  CHECK(classify(target, mdd_for(g, 1, 0, 1, 1, 1), mdd_for(g, 1, 0, 1, 2, 2)) == Cardinality::Cardinal);
}

TEST(mdd_merge_detects_dependency) {
  const Grid g = Grid::from_rows({"...", "...", "..."});
  CHECK(mdds_dependent(mdd_for(g, 0, 1, 2, 1, 2), mdd_for(g, 1, 0, 1, 2, 2)));   // both must cross the centre
  CHECK(!mdds_dependent(mdd_for(g, 0, 0, 2, 0, 2), mdd_for(g, 0, 2, 2, 2, 2)));  // top row and bottom row
  CHECK(!mdds_dependent(mdd_for(g, 0, 0, 2, 2, 4), mdd_for(g, 2, 2, 0, 0, 4)));  // can pass on different sides
  // In a 1x3 corridor, one agent resting at the middle blocks the other for good.
  const Grid c = Grid::from_rows({"..."});
  CHECK(mdds_dependent(mdd_for(c, 1, 0, 1, 0, 0), mdd_for(c, 0, 0, 2, 0, 2)));
}

TEST(constraint_sets_are_equal_regardless_of_order) {
  const Constraint a{0, ConstraintKind::Vertex, 3, -1, 2}, b{0, ConstraintKind::Edge, 3, 4, 5};
  const auto ab = ConstraintSet::empty()->with(a)->with(b), ba = ConstraintSet::empty()->with(b)->with(a);
  CHECK(ab->same_as(*ba));
  CHECK_EQ(ab->hash(), ba->hash());
  CHECK(!ab->same_as(*ConstraintSet::empty()->with(a)));
}

TEST(weighted_vertex_cover_matches_brute_force) {
  Rng rng(42);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(6));
    std::vector<WeightedEdge> edges;
    std::vector<std::vector<int>> w(n, std::vector<int>(n, 0));
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (rng.below(2)) {
          w[a][b] = static_cast<int>(rng.below(4));
          edges.push_back({a + 10, b + 10, w[a][b]});  // ids need not be dense
        }
    int best = 1 << 30;
    std::vector<int> x(n, 0);
    std::function<void(int, int)> enumerate = [&](int i, int sum) {
      if (i == n) {
        for (int a = 0; a < n; ++a)
          for (int b = a + 1; b < n; ++b)
            if (x[a] + x[b] < w[a][b]) return;
        best = std::min(best, sum);
        return;
      }
      for (int v = 0; v <= 3; ++v) x[i] = v, enumerate(i + 1, sum + v);
    };
    enumerate(0, 0);
    CHECK_EQ(min_weighted_vertex_cover(edges), best);
    // With a tiny budget the answer may be smaller but never larger than the optimum.
    CHECK(min_weighted_vertex_cover(edges, 2) <= best);
  }
}
