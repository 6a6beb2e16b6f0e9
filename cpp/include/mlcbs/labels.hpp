#pragma once
// Ranking labels from oracle scores (the paper, Section 5): label 1 for the conflicts in the top `fraction` of
// a CT node's ranking, 0 for the rest. Equal scores always get equal labels: a group of equal scores is
// labelled 1 only if all of it fits in the top fraction, except the best group, which is always labelled 1
// (so at least one conflict is, and when more than the fraction share the best score exactly those are).
#include <vector>

namespace mlcbs {

// `higher_is_better`: true for O1 scores, false for O2's.
std::vector<int> top_fraction_labels(const std::vector<double>& scores, double fraction, bool higher_is_better);

// Whether a node's scores carry ranking information: at least two conflicts and not all scores equal.
bool informative(const std::vector<double>& scores);

}  // namespace mlcbs
