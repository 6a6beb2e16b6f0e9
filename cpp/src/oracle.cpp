#include "mlcbs/oracle.hpp"

#include <algorithm>
#include <limits>
#include <tuple>

namespace mlcbs {

std::vector<double> o1_scores(std::size_t num_conflicts, Lookahead& lookahead) {
  std::vector<double> scores(num_conflicts);
  for (std::size_t i = 0; i < num_conflicts; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (int side = 0; side < 2; ++side) {
      const ChildOutcome child = lookahead.child(i, side, /*with_heuristic=*/true);
      if (child.feasible) best = std::min(best, static_cast<double>(child.g + child.h));
    }
    scores[i] = best;
  }
  return scores;
}

std::vector<double> o2_scores(std::size_t num_conflicts, Lookahead& lookahead) {
  std::vector<double> scores(num_conflicts);
  for (std::size_t i = 0; i < num_conflicts; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (int side = 0; side < 2; ++side) {
      const ChildOutcome child = lookahead.child(i, side, /*with_heuristic=*/false);
      if (child.feasible) best = std::min(best, static_cast<double>(child.num_conflicts));
    }
    scores[i] = best == std::numeric_limits<double>::infinity() ? -1.0 : best;
  }
  return scores;
}

namespace {

class OracleSelector : public ConflictSelector {
 public:
  explicit OracleSelector(OracleKind kind) : kind_(kind) {}

  std::size_t select(const std::vector<Conflict>& conflicts, SelectionContext& context) override {
    const std::size_t n = conflicts.size();
    // Smaller keys win, so O1 scores enter negated.
    std::vector<double> primary, secondary(n, 0.0);
    if (kind_ == OracleKind::O2) {
      primary = o2_scores(n, *context.lookahead);
    } else {
      primary = o1_scores(n, *context.lookahead);
      for (double& s : primary) s = -s;
      if (kind_ == OracleKind::O1O2) secondary = o2_scores(n, *context.lookahead);
    }
    return random_among_smallest(n, context.rng, [&](std::size_t i) {
      return std::make_tuple(primary[i], secondary[i], o0_key(conflicts[i]));
    });
  }
  bool needs_cardinality() const override { return true; }
  bool needs_lookahead() const override { return true; }

 private:
  OracleKind kind_;
};

}  // namespace

std::unique_ptr<ConflictSelector> make_oracle_selector(OracleKind kind) { return std::make_unique<OracleSelector>(kind); }

}  // namespace mlcbs
