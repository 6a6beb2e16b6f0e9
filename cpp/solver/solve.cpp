#include "solver/solve.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <memory>

#include "core/error.hpp"
#include "core/left_to_exit.hpp"
#include "core/memory.hpp"
#include "learning/node_features.hpp"
#include "search/portfolio.hpp"
#include "search/search.hpp"

namespace mlcbs {

namespace {

SolveResult stopped(Status status, const Deadline& deadline) {
  SolveResult result;
  result.status = status;
  result.stats.runtime_s = deadline.elapsed();
  return result;
}

}  // namespace

SolveResult solve(const Instance& instance, const SolverOptions& options, NodeObserver* observer) {
  validate_options(options);
  return solve(instance, options, observer, Deadline(options.time_limit_s, options.clock));
}

SolveResult solve(const Instance& instance, const SolverOptions& given, NodeObserver* observer,
                  const Deadline& deadline, Teardown teardown) {
  validate_options(given);
  SolverOptions options = given;
  if (options.memory_limit_mb == 0) options.memory_limit_mb = default_memory_limit_mb();  // resolved once
  const int k = instance.num_agents();
  const Grid& grid = instance.grid();
  // A lookahead (oracle or recorder) reuses low-level searches, which needs distances from the starts too.
  const std::unique_ptr<ConflictSelector> selector =
      make_selector(*options.selector, options.linear_weights, options.o0_when_cardinals, options.shortlist);
  const bool lookahead = (observer != nullptr && observer->needs().o1_scores) || selector->needs_lookahead();
  const int tables = lookahead ? 2 : 1;
  // Every agent's distance tables are built up front: refuse at once what cannot fit, rather than fail late.
  const double tables_mb = 4.0 * tables * k * static_cast<double>(grid.num_cells()) / (1024.0 * 1024.0);
  if (resident_mb() + tables_mb > options.memory_limit_mb) return stopped(Status::MemoryLimit, deadline);
  std::vector<std::vector<int>> to_goal, from_start;
  SearchProblem problem{&grid, {}, instance.starts(), instance.goals(), {}, {}, {}, {}};
  SolveResult result;
  std::unique_ptr<SearchFeatures> features;
  std::unique_ptr<Search> search;
  try {
    for (int a = 0; a < k; ++a) {
      deadline.check();
      problem.agent_ids.push_back(a);
      to_goal.push_back(grid.distances_from(instance.goal(a)));
      if (lookahead) from_start.push_back(grid.distances_from(instance.start(a)));
    }
    for (const auto& d : to_goal) problem.distance_to_goal.push_back(&d);
    for (const auto& d : from_start) problem.distance_from_start.push_back(&d);
    // The features, when the selector or the observer reads them (the search itself computes none).
    const bool reads_features = (observer != nullptr && observer->needs().features) || selector->needs_features();
    if (reads_features) features = std::make_unique<SearchFeatures>(k);
    if (options.portfolio) {
      if (observer != nullptr) throw InputError("", 0, "the portfolio (--portfolio 1) records nothing: collect without it");
      result = run_portfolio(problem, options, deadline);
    } else {
      search = std::make_unique<Search>(problem, options, deadline, nullptr, observer, features.get());
      if (teardown == Teardown::LeaveToExit) search->leave_memory_to_exit();
      result = search->run();
    }
  } catch (const TimeLimitReached&) {
    result = stopped(Status::Timeout, deadline);
  } catch (const std::bad_alloc&) {
    result = stopped(Status::MemoryLimit, deadline);
  }
  if (teardown == Teardown::LeaveToExit) detail::leave_to_exit(search);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  result.stats.peak_rss_mb = usage.ru_maxrss / 1024.0;  // Linux reports kilobytes
  return result;
}

}  // namespace mlcbs
