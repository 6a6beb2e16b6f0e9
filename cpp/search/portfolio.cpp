#include "search/portfolio.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <optional>

namespace mlcbs {

namespace {

// The turns: each search's first runs this long, each later one twice the one before, up to kLongestTurn, so
// that a quick answer from either comes quickly and the two shares stay near half each.
constexpr double kFirstTurn = 0.25, kLongestTurn = 4.0;

// Both searches' counters: sums, but the shared MDD cache's and heuristic's (either's) and the root's (the same
// root paths).
SolverStats combined(const SolverStats& a, const SolverStats& b, double runtime_s) {
  SolverStats s = a;
  s.root_h = std::max(a.root_h, b.root_h);
  s.hl_expanded += b.hl_expanded;
  s.hl_generated += b.hl_generated;
  s.ll_calls += b.ll_calls;
  s.ll_expanded += b.ll_expanded;
  s.ll_generated += b.ll_generated;
  s.pair_searches = std::max(a.pair_searches, b.pair_searches);
  s.pair_memo_hits = std::max(a.pair_memo_hits, b.pair_memo_hits);
  s.pair_parent_reuses = std::max(a.pair_parent_reuses, b.pair_parent_reuses);
  s.mdd_builds = std::max(a.mdd_builds, b.mdd_builds);
  s.mdd_hits = std::max(a.mdd_hits, b.mdd_hits);
  s.bypasses += b.bypasses;
  s.runtime_s = runtime_s;
  s.low_level_s += b.low_level_s;
  s.heuristic_s += b.heuristic_s;
  s.conflicts_s += b.conflicts_s;
  s.oracle_s += b.oracle_s;
  return s;
}

}  // namespace

SolveResult run_portfolio(const SearchProblem& problem, const SolverOptions& options, const Deadline& deadline) {
  SolverOptions each = options;
  each.portfolio = false;
  each.node_limit = 0;  // counted here, over both
  // What depends on the instance and the constraints only is shared: the MDDs and the heuristic's memos (the
  // second search's root, the first's, costs it nothing).
  MddCache mdds(*problem.grid, Search::kMddCacheNodes);
  const std::unique_ptr<Heuristic> heuristic = options.heuristic->instance(options.clusters);
  std::array<SolverOptions, 2> variants{each, each};
  variants[1].selector = &selector_type("o0-latest");
  std::array<std::unique_ptr<Search>, 2> searches;
  for (int i = 0; i < 2; ++i)
    searches[i] = std::make_unique<Search>(problem, variants[i], deadline, &mdds, nullptr, nullptr, nullptr, nullptr,
                                           heuristic.get());
  auto expanded = [&] { return searches[0]->expanded() + searches[1]->expanded(); };
  // Turns on the wall clock (cheap to read at every expansion): both run on this thread, so they share it alike.
  std::optional<SolveResult> ended;
  int last = 0;
  for (double turn = kFirstTurn;; last = 1 - last) {
    const double until = deadline.wall_elapsed() + turn;
    bool at_node_limit = false;
    ended = searches[last]->run_until([&] {
      at_node_limit = options.node_limit != 0 && expanded() >= options.node_limit;
      return at_node_limit || deadline.wall_elapsed() >= until;
    });
    if (!ended && at_node_limit) ended = searches[last]->stop(Status::NodeLimit);
    if (ended) break;
    if (last == 1) turn = std::min(2 * turn, kLongestTurn);
  }
  // A search that ran out of time, memory or nodes ends the other by the same cause; an answer, as stopped.
  const bool answered = ended->status == Status::Optimal || ended->status == Status::NoSolution;
  const SolveResult other = searches[1 - last]->stop(answered ? Status::Timeout : ended->status);
  SolveResult result = std::move(*ended);
  result.lower_bound = std::max(result.lower_bound, other.lower_bound);
  const SolverStats& first = last == 0 ? result.stats : other.stats;
  const SolverStats& second = last == 0 ? other.stats : result.stats;
  result.stats = combined(first, second, deadline.elapsed());
  return result;
}

}  // namespace mlcbs
