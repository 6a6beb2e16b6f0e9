// Labels from oracle scores: top fraction, ties kept together, the best group always labelled.
#include <limits>

#include "check.hpp"
#include "mlcbs/labels.hpp"

using namespace mlcbs;

TEST(the_top_fifth_is_labelled_one) {
  // 10 conflicts, 20%: the two best (distinct) scores.
  const std::vector<double> s{5, 9, 1, 8, 3, 2, 7, 0, 4, 6};
  const std::vector<int> expected{0, 1, 0, 1, 0, 0, 0, 0, 0, 0};
  CHECK(top_fraction_labels(s, 0.2, true) == expected);
  const std::vector<int> lowest{0, 0, 1, 0, 0, 0, 0, 1, 0, 0};  // O2: lower is better
  CHECK(top_fraction_labels(s, 0.2, false) == lowest);
}

TEST(a_tie_straddling_the_boundary_is_left_out_and_the_best_group_is_always_in) {
  // Best 9 alone fits; the two 8s would make 3 of 10 > 2: left out.
  CHECK((top_fraction_labels({9, 8, 8, 1, 1, 1, 1, 1, 1, 1}, 0.2, true) == std::vector<int>{1, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  // Four share the best score, more than 20%: exactly those.
  CHECK((top_fraction_labels({9, 9, 9, 9, 1, 1, 1, 1, 1, 1}, 0.2, true) == std::vector<int>{1, 1, 1, 1, 0, 0, 0, 0, 0, 0}));
  // Fewer than 5 conflicts: 20% is less than one, the best still gets 1.
  CHECK((top_fraction_labels({3, 4, 2}, 0.2, true) == std::vector<int>{0, 1, 0}));
  // Infinite scores (an O1 conflict whose children are both infeasible) rank first.
  const double inf = std::numeric_limits<double>::infinity();
  CHECK((top_fraction_labels({3, inf, 2, 3, 3}, 0.2, true) == std::vector<int>{0, 1, 0, 0, 0}));
}

TEST(nodes_without_ranking_information_are_recognised) {
  CHECK(!informative({}));
  CHECK(!informative({4}));
  CHECK(!informative({4, 4, 4}));
  CHECK(informative({4, 4, 5}));
}
