#include <algorithm>
#include <functional>
#include <string>

#include "check.hpp"
#include "core/conflict.hpp"
#include "core/constraint_set.hpp"
#include "core/rng.hpp"
#include "heuristics/vertex_cover.hpp"
#include "low_level/cardinality.hpp"
#include "low_level/mdd.hpp"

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

namespace {

// A grid of 2 to 4 rows of 4 cells (narrow grids make dependent pairs) with `walls` random walls, and its free cells.
struct SmallGrid {
  Grid grid;
  std::vector<int> free;
};

SmallGrid random_small_grid(Rng& rng, int walls) {
  const int height = 2 + static_cast<int>(rng.below(3));
  std::vector<std::string> rows(static_cast<std::size_t>(height), "....");
  for (int i = 0; i < walls; ++i) rows[rng.below(static_cast<std::uint64_t>(height))][rng.below(4)] = '@';
  SmallGrid out{Grid::from_rows(rows), {}};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < 4; ++x)
      if (rows[y][x] == '.') out.free.push_back(y * 4 + x);
  return out;
}

// Every path of the MDD, as cells by time step.
void all_paths(const Mdd& m, int node, std::vector<int>& path, std::vector<std::vector<int>>& out) {
  path.push_back(m.loc(node));
  if (static_cast<int>(path.size()) == m.cost() + 1) out.push_back(path);
  for (const int* c = m.children_begin(node); c != m.children_end(node); ++c) all_paths(m, *c, path, out);
  path.pop_back();
}

// Two paths (cells by time step, resting at their last cell) free of vertex and swap conflicts.
bool compatible(const std::vector<int>& x, const std::vector<int>& y) {
  const int last = static_cast<int>(std::max(x.size(), y.size())) - 1;
  auto at = [](const std::vector<int>& p, int t) { return p[static_cast<std::size_t>(std::min<int>(t, static_cast<int>(p.size()) - 1))]; };
  for (int t = 0; t <= last; ++t) {
    if (at(x, t) == at(y, t)) return false;
    if (t < last && at(x, t) == at(y, t + 1) && at(x, t + 1) == at(y, t)) return false;
  }
  return true;
}

// Dependent by definition: no pair of the MDDs' paths is free of vertex and swap conflicts, resting at the goals.
bool dependent_by_enumeration(const Mdd& a, const Mdd& b) {
  std::vector<std::vector<int>> pa, pb;
  std::vector<int> scratch;
  all_paths(a, a.level_begin(0), scratch, pa);
  all_paths(b, b.level_begin(0), scratch, pb);
  for (const auto& x : pa)
    for (const auto& y : pb)
      if (compatible(x, y)) return false;
  return true;
}

}  // namespace

// The product search against enumerating every pair of paths, on 2x4 to 4x4 grids with walls at costs above the
// shortest (wide MDDs, many states), with the visited set sparse, dense from the start, and switching midway.
TEST(mdd_dependency_matches_enumeration) {
  Rng rng(11);
  int dependent = 0, independent = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const SmallGrid small = random_small_grid(rng, 2);
    const Grid& g = small.grid;
    const std::vector<int>& free = small.free;
    auto pick = [&] { return free[rng.below(free.size())]; };
    const int s1 = pick(), g1 = pick(), s2 = pick(), g2 = pick();
    if (s1 == s2 || g1 == g2) continue;
    const int d1 = g.distances_from(g1)[s1], d2 = g.distances_from(g2)[s2];
    if (d1 >= Grid::kUnreachable || d2 >= Grid::kUnreachable) continue;
    const Mdd a = mdd_for(g, s1 % 4, s1 / 4, g1 % 4, g1 / 4, d1 + static_cast<int>(rng.below(4)));
    const Mdd b = mdd_for(g, s2 % 4, s2 / 4, g2 % 4, g2 / 4, d2 + static_cast<int>(rng.below(4)));
    if (a.empty() || b.empty()) continue;
    const bool expected = dependent_by_enumeration(a, b);
    (expected ? dependent : independent)++;
    CHECK_EQ(mdds_dependent(a, b), expected);
    CHECK_EQ(mdds_dependent(a, b, std::size_t{0}), expected);
    CHECK_EQ(mdds_dependent(a, b, 3), expected);
    CHECK_EQ(mdds_dependent(a, b, ~std::size_t(0)), expected);
  }
  CHECK(dependent > 20);
  CHECK(independent > 20);
}

namespace {


// What mdd_keep_compatible must keep, by definition: the nodes of a's paths through `alive` nodes that some path
// of b is compatible with.
std::vector<char> kept_by_enumeration(const Mdd& a, const std::vector<char>& alive, const Mdd& b) {
  std::vector<std::vector<int>> pa, pb;
  std::vector<int> scratch;
  all_paths(a, a.level_begin(0), scratch, pa);
  all_paths(b, b.level_begin(0), scratch, pb);
  std::vector<char> kept(a.num_nodes(), 0);
  for (const auto& x : pa) {
    bool through_alive = true;
    for (int t = 0; t <= a.cost(); ++t) through_alive = through_alive && alive[a.node_at(t, x[t])];
    if (!through_alive || std::none_of(pb.begin(), pb.end(), [&](const auto& y) { return compatible(x, y); })) continue;
    for (int t = 0; t <= a.cost(); ++t) kept[a.node_at(t, x[t])] = 1;
  }
  return kept;
}

}  // namespace

// The cluster bound's pruning against enumeration: of a's MDD, pruned by c and then by b, the nodes on a path
// compatible with each in turn; and a product past the state budget changes nothing.
TEST(mdd_pruning_matches_enumeration) {
  Rng rng(5);
  int emptied = 0, pruned = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const SmallGrid small = random_small_grid(rng, 1);
    const Grid& g = small.grid;
    const std::vector<int>& free = small.free;
    auto pick = [&] { return free[rng.below(free.size())]; };
    std::vector<Mdd> mdds;
    std::vector<int> starts, goals;
    for (int i = 0; i < 3; ++i) {
      int s = pick(), e = pick();
      if (std::find(starts.begin(), starts.end(), s) != starts.end() || std::find(goals.begin(), goals.end(), e) != goals.end()) break;
      const int d = g.distances_from(e)[s];
      if (d >= Grid::kUnreachable) break;
      mdds.push_back(mdd_for(g, s % 4, s / 4, e % 4, e / 4, d + static_cast<int>(rng.below(3))));
      if (mdds.back().empty()) break;
      starts.push_back(s);
      goals.push_back(e);
    }
    if (mdds.size() < 3 || mdds[2].empty()) continue;
    const Mdd &a = mdds[0], &b = mdds[1], &c = mdds[2];
    std::vector<char> alive(a.num_nodes(), 1);
    std::vector<char> expected = kept_by_enumeration(a, alive, c);
    CHECK_EQ(mdd_keep_compatible(a, alive, c, 1 << 20), expected != std::vector<char>(a.num_nodes(), 1));
    CHECK(alive == expected);
    expected = kept_by_enumeration(a, alive, b);
    const std::vector<char> before = alive;
    CHECK_EQ(mdd_keep_compatible(a, alive, b, 1 << 20), expected != before);
    CHECK(alive == expected);
    pruned += alive != std::vector<char>(a.num_nodes(), 1);
    emptied += std::none_of(alive.begin(), alive.end(), [](char x) { return x; });
    std::vector<char> untouched(a.num_nodes(), 1);
    CHECK(!mdd_keep_compatible(a, untouched, b, 1));  // over budget: gives up
    CHECK(untouched == std::vector<char>(a.num_nodes(), 1));
  }
  CHECK(pruned > 20);
  CHECK(emptied > 5);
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
  // Up to 6 vertices with weights 0..3, then 7-9 with weights 0..2 (deeper searches, more backtracking).
  for (int trial = 0; trial < 400; ++trial) {
    const bool deep = trial >= 300;
    const int n = deep ? 7 + static_cast<int>(rng.below(3)) : 1 + static_cast<int>(rng.below(6));
    std::vector<WeightedEdge> edges;
    std::vector<std::vector<int>> w(n, std::vector<int>(n, 0));
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (rng.below(2)) {
          w[a][b] = static_cast<int>(rng.below(deep ? 3 : 4));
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
      for (int v = 0; v <= (deep ? 2 : 3); ++v) x[i] = v, enumerate(i + 1, sum + v);
    };
    enumerate(0, 0);
    CHECK_EQ(min_weighted_vertex_cover(edges), best);
    // With a tiny budget the answer may be smaller but never larger than the optimum.
    CHECK(min_weighted_vertex_cover(edges, 2) <= best);
  }
}
