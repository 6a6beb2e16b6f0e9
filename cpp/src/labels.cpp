#include "mlcbs/labels.hpp"

#include <algorithm>

namespace mlcbs {

std::vector<int> top_fraction_labels(const std::vector<double>& scores, double fraction, bool higher_is_better) {
  const std::size_t n = scores.size();
  std::vector<int> labels(n, 0);
  if (n == 0) return labels;
  auto better = [&](double a, double b) { return higher_is_better ? a > b : a < b; };
  const double best = *std::min_element(scores.begin(), scores.end(), better);
  const double allowed = fraction * static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    // The conflicts ranked at or above this one: all whose score is at least as good.
    const auto at_least = std::count_if(scores.begin(), scores.end(), [&](double s) { return !better(scores[i], s); });
    labels[i] = scores[i] == best || static_cast<double>(at_least) <= allowed;
  }
  return labels;
}

bool informative(const std::vector<double>& scores) {
  return scores.size() >= 2 && std::any_of(scores.begin(), scores.end(), [&](double s) { return s != scores[0]; });
}

}  // namespace mlcbs
