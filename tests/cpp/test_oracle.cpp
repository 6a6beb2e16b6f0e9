// The lookahead oracles' scores and choices, on children given by hand.
#include <limits>
#include <map>
#include <optional>
#include <tuple>
#include <utility>

#include "check.hpp"
#include "learning/features.hpp"
#include "selection/oracle.hpp"

using namespace mlcbs;

namespace {

// Children set by hand; counts the calls so that laziness can be checked.
class FakeLookahead : public Lookahead {
 public:
  std::map<std::pair<std::size_t, int>, ChildOutcome> children;
  int heuristic_requests = 0;
  double floor = -std::numeric_limits<double>::infinity();
  ChildOutcome child(std::size_t conflict, int side, bool with_heuristic) override {
    heuristic_requests += with_heuristic;
    return children.at({conflict, side});
  }
  double bound_floor() const override { return floor; }
  std::map<std::size_t, int> first;  // first_side() per conflict (default 0)
  int first_side(std::size_t conflict) override { return first.count(conflict) ? first.at(conflict) : 0; }
};

ChildOutcome feasible(int g, int h, int conflicts) { return {true, g, h, conflicts}; }

Conflict vertex_conflict(int t, Cardinality cardinality) {
  Conflict c{0, 1, ConflictKind::Vertex, 5, -1, t};
  c.cardinality = cardinality;
  return c;
}

}  // namespace

TEST(o1_scores_are_the_smaller_child_bound_and_ignore_infeasible_children) {
  FakeLookahead look;
  look.children[{0, 0}] = feasible(10, 2, 4);  // f 12
  look.children[{0, 1}] = feasible(11, 0, 1);  // f 11
  look.children[{1, 0}] = ChildOutcome{};      // infeasible
  look.children[{1, 1}] = feasible(10, 3, 0);  // f 13
  look.children[{2, 0}] = ChildOutcome{};
  look.children[{2, 1}] = ChildOutcome{};
  const auto s = o1_scores(3, look);
  CHECK_EQ(s[0], 11.0);
  CHECK_EQ(s[1], 13.0);
  CHECK(s[2] == std::numeric_limits<double>::infinity());
  CHECK_EQ(look.heuristic_requests, 6);
}

TEST(o2_scores_are_the_fewer_child_conflicts_and_a_dead_node_scores_best) {
  FakeLookahead look;
  look.children[{0, 0}] = feasible(10, 2, 4);
  look.children[{0, 1}] = feasible(11, 0, 1);
  look.children[{1, 0}] = ChildOutcome{};
  look.children[{1, 1}] = feasible(10, 3, 6);
  look.children[{2, 0}] = ChildOutcome{};
  look.children[{2, 1}] = ChildOutcome{};
  const auto s = o2_scores(3, look);
  CHECK_EQ(s[0], 1.0);
  CHECK_EQ(s[1], 6.0);
  CHECK_EQ(s[2], -1.0);
  CHECK_EQ(look.heuristic_requests, 0);  // O2 never asks for a heuristic
}

TEST(oracle_selectors_pick_the_best_score_and_break_ties_as_documented) {
  // Conflict 0 and 1 tie on O1 (f 12); 1 has fewer child conflicts; 2 is cardinal but has a worse O1 score;
  // 3 ties with 0 and 1 on O1 and is cardinal.
  std::vector<Conflict> conflicts{vertex_conflict(4, Cardinality::NonCardinal), vertex_conflict(6, Cardinality::SemiCardinal),
                                  vertex_conflict(1, Cardinality::Cardinal), vertex_conflict(9, Cardinality::Cardinal)};
  FakeLookahead look;
  look.children[{0, 0}] = feasible(10, 2, 5);
  look.children[{0, 1}] = feasible(10, 3, 5);
  look.children[{1, 0}] = feasible(12, 0, 1);
  look.children[{1, 1}] = feasible(12, 1, 1);
  look.children[{2, 0}] = feasible(10, 0, 0);
  look.children[{2, 1}] = feasible(11, 0, 0);
  look.children[{3, 0}] = feasible(12, 0, 3);
  look.children[{3, 1}] = feasible(11, 1, 3);
  Rng rng(1);
  SelectionContext context{rng, &look};
  CHECK_EQ(make_selector("o1")->select(conflicts, context), std::size_t{3});    // O1 tie -> cardinal first
  CHECK_EQ(make_selector("o1o2")->select(conflicts, context), std::size_t{1});  // O1 tie -> fewest child conflicts
  CHECK_EQ(make_selector("o2")->select(conflicts, context), std::size_t{2});    // 0 child conflicts
  CHECK(make_selector("o1")->needs_lookahead() && !make_selector("o0")->needs_lookahead());
}

TEST(o0_latest_breaks_ties_of_class_and_kind_to_the_latest_conflict) {
  const std::vector<Conflict> conflicts{vertex_conflict(1, Cardinality::SemiCardinal), vertex_conflict(4, Cardinality::Cardinal),
                                        vertex_conflict(9, Cardinality::Cardinal), vertex_conflict(2, Cardinality::Cardinal),
                                        vertex_conflict(20, Cardinality::SemiCardinal)};
  Rng rng(0);
  SelectionContext context{rng};
  CHECK_EQ(make_selector("o0")->select(conflicts, context), std::size_t{3});
  CHECK_EQ(make_selector("o0-latest")->select(conflicts, context), std::size_t{2});
}

TEST(o1_selection_equals_the_argmax_of_full_scores_while_building_fewer_children) {
  // Random children; the selector skips children that cannot matter, yet must choose exactly what the
  // argmax of the full O1 scores (ties by the O0 key, then the generator) chooses.
  Rng gen(7);
  int requests_full = 0, requests_selector = 0;
  for (int round = 0; round < 300; ++round) {
    const std::size_t n = 1 + gen.below(12);
    std::vector<Conflict> conflicts;
    FakeLookahead look;
    for (std::size_t i = 0; i < n; ++i) {
      conflicts.push_back(vertex_conflict(static_cast<int>(gen.below(4)), static_cast<Cardinality>(1 + gen.below(3))));
      for (int side = 0; side < 2; ++side)
        look.children[{i, side}] = gen.below(8) == 0 ? ChildOutcome{}
                                                     : feasible(10 + static_cast<int>(gen.below(3)), static_cast<int>(gen.below(3)), 0);
    }
    const std::vector<double> full = o1_scores(n, look);
    requests_full += look.heuristic_requests;
    look.heuristic_requests = 0;
    Rng a(round), b(round);
    const std::size_t expected = random_among_smallest(n, a, [&](std::size_t i) {
      return std::make_tuple(-full[i], o0_key(conflicts[i]));
    });
    SelectionContext context{b, &look};
    CHECK_EQ(make_selector("o1")->select(conflicts, context), expected);
    requests_selector += look.heuristic_requests;
  }
  CHECK(requests_selector < requests_full);
}

TEST(o1_scores_with_a_floor_are_the_same_and_skip_right_children_of_left_ones_at_the_floor) {
  // Every child bound is >= the floor (the node's f): a left child at the floor settles the minimum.
  Rng gen(11);
  int skipped = 0;
  for (int round = 0; round < 300; ++round) {
    const std::size_t n = 1 + gen.below(12);
    FakeLookahead look;
    for (std::size_t i = 0; i < n; ++i)
      for (int side = 0; side < 2; ++side)
        look.children[{i, side}] = gen.below(8) == 0 ? ChildOutcome{}
                                                     : feasible(10 + static_cast<int>(gen.below(2)), static_cast<int>(gen.below(2)), 0);
    const std::vector<double> full = o1_scores(n, look);
    const int all = look.heuristic_requests;
    look.heuristic_requests = 0;
    look.floor = 10;
    CHECK(o1_scores(n, look) == full);
    skipped += all - look.heuristic_requests;
    // The argmax selection, too, chooses what it chose without the floor.
    std::vector<Conflict> conflicts(n, vertex_conflict(1, Cardinality::NonCardinal));
    Rng a(round), b(round);
    SelectionContext with{a, &look};
    const std::size_t chosen = make_selector("o1")->select(conflicts, with);
    look.floor = -std::numeric_limits<double>::infinity();
    SelectionContext without{b, &look};
    CHECK_EQ(chosen, make_selector("o1")->select(conflicts, without));
  }
  CHECK(skipped > 0);
}

TEST(o1_scores_do_not_depend_on_the_first_side_and_a_first_side_at_the_floor_saves_the_other) {
  FakeLookahead look;
  look.floor = 10;
  look.children[{0, 0}] = feasible(11, 0, 0);  // the side whose cost rose
  look.children[{0, 1}] = feasible(10, 0, 0);  // at the floor
  look.children[{1, 0}] = feasible(10, 1, 0);
  look.children[{1, 1}] = feasible(11, 1, 0);
  const std::vector<double> left_first = o1_scores(2, look);
  CHECK_EQ(look.heuristic_requests, 4);  // conflict 0: side 0 above the floor, so side 1 too
  look.heuristic_requests = 0;
  look.first[0] = 1;
  CHECK(o1_scores(2, look) == left_first);
  CHECK_EQ(look.heuristic_requests, 3);  // conflict 0's side 1 settles it
  CHECK_EQ(left_first[0], 10.0);
  CHECK_EQ(left_first[1], 11.0);
}

TEST(first_rising_takes_the_first_listed_conflict_that_raises_the_bound_and_builds_none_after_it) {
  FakeLookahead look;  // the node's f is 10; conflict 3's children (the highest rise) must never be built
  look.floor = 10;
  look.children[{0, 0}] = feasible(10, 0, 0);  // at the floor: no rise (its other child is not needed)
  look.children[{1, 0}] = feasible(11, 0, 0);  // min 11: rises
  look.children[{1, 1}] = feasible(10, 1, 0);
  look.children[{2, 0}] = feasible(12, 1, 0);  // min 12: rises more, but after 1 in the lists below
  look.children[{2, 1}] = feasible(12, 0, 0);
  look.children[{4, 0}] = ChildOutcome{};      // both infeasible: a closed branch, above every floor
  look.children[{4, 1}] = ChildOutcome{};
  CHECK(first_rising({0, 1, 2}, look) == std::optional<std::size_t>{1});
  CHECK(first_rising({2, 1}, look) == std::optional<std::size_t>{2});
  CHECK(first_rising({0, 4, 1}, look) == std::optional<std::size_t>{4});
  CHECK(!first_rising({0}, look).has_value());  // none rises
  CHECK(!first_rising({}, look).has_value());
  look.heuristic_requests = 0;
  first_rising({0, 1, 2}, look);
  CHECK_EQ(look.heuristic_requests, 3);  // 0's first child, both of 1's; none of 2's
}

namespace {
class GivenFeatures : public FeatureSource {
 public:
  explicit GivenFeatures(Eigen::MatrixXd m) : m_(std::move(m)) {}
  const Eigen::MatrixXd& raw() override { return m_; }
  const Eigen::MatrixXd& normalized() override { return m_; }

 private:
  Eigen::MatrixXd m_;
};
}  // namespace

TEST(the_shortlist_never_builds_a_non_cardinal_candidate_and_falls_back_to_the_models_top_pick) {
  // The model ranks 0 > 1 > 2 > 3 (feature 0 . weight 1); 0 and 2 are non-cardinal: FakeLookahead has no children
  // for them, so building one would throw.
  const std::vector<Conflict> conflicts = {vertex_conflict(1, Cardinality::NonCardinal), vertex_conflict(2, Cardinality::Cardinal),
                                           vertex_conflict(3, Cardinality::NonCardinal), vertex_conflict(4, Cardinality::SemiCardinal)};
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(4, kNumFeatures);
  f.col(0) << 4, 3, 2, 1;
  GivenFeatures features(f);
  std::vector<double> weights(kNumFeatures, 0.0);
  weights[0] = 1.0;
  Rng rng(1);
  FakeLookahead look;
  look.floor = 10;
  SelectionContext context{rng, &look, &features};
  look.children[{1, 0}] = feasible(10, 0, 0);  // 1 at the floor
  look.children[{3, 0}] = feasible(11, 0, 0);  // 3 rises
  look.children[{3, 1}] = feasible(11, 0, 0);
  CHECK_EQ(make_selector("linear", weights, false, 4)->select(conflicts, context), std::size_t{3});
  CHECK_EQ(make_selector("linear", weights, false, 3)->select(conflicts, context), std::size_t{0});  // 1 is all there is
  CHECK_EQ(make_selector("linear", weights, false, 1)->select(conflicts, context), std::size_t{0});  // nothing to build
  look.children[{3, 1}] = feasible(10, 0, 0);
  CHECK_EQ(make_selector("linear", weights, false, 4)->select(conflicts, context), std::size_t{0});  // none rises
}

TEST(a_shortlist_is_an_option_of_the_learned_selector_only) {
  std::vector<double> weights(kNumFeatures, 0.0);
  CHECK(make_selector("linear", weights, false, 3)->needs_lookahead());
  CHECK(!make_selector("linear", weights, false, 0)->needs_lookahead());
}
