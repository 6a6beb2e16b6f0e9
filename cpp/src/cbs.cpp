#include "mlcbs/cbs.hpp"

#include <sys/resource.h>

#include <algorithm>

#include "mlcbs/heuristic.hpp"
#include "search.hpp"

namespace mlcbs {

const char* status_name(Status status) {
  switch (status) {
    case Status::Optimal: return "optimal";
    case Status::Timeout: return "timeout";
    case Status::NodeLimit: return "node_limit";
    case Status::MemoryLimit: return "memory_limit";
    case Status::NoSolution: return "no_solution";
  }
  return "?";
}

std::string solver_name(const SolverOptions& o) {
  const HeuristicKind h = parse_heuristic(o.heuristic);
  const bool plain = h == HeuristicKind::None && o.selector != "o0";
  std::string name = plain ? "CBS"
                     : h == HeuristicKind::None ? "ICBS"
                     : h == HeuristicKind::CG   ? "CBSH-CG"
                     : h == HeuristicKind::DG   ? "CBSH-DG"
                                                : "CBSH2-WDG";
  if (!plain && o.selector != "o0") name += "+" + o.selector;
  if (plain && o.selector != "earliest") name += "+" + o.selector;
  if (plain && o.bypass) name += "+bypass";
  if (!plain && !o.bypass) name += "-nobypass";
  if (o.selector == "linear" && o.o0_when_cardinals) name += "+o0cardinals";
  return name;
}

std::vector<std::pair<std::string, double>> SolverStats::named() const {
  const double other = std::max(0.0, runtime_s - low_level_s - heuristic_s - conflicts_s - oracle_s);
  auto n = [](std::uint64_t v) { return static_cast<double>(v); };
  return {{"root_cost", root_cost},
          {"hl_expanded", n(hl_expanded)},
          {"hl_generated", n(hl_generated)},
          {"ll_expanded", n(ll_expanded)},
          {"runtime_s", runtime_s},
          {"peak_rss_mb", peak_rss_mb},
          {"root_h", root_h},
          {"ll_calls", n(ll_calls)},
          {"ll_generated", n(ll_generated)},
          {"pair_searches", n(pair_searches)},
          {"pair_memo_hits", n(pair_memo_hits)},
          {"pair_parent_reuses", n(pair_parent_reuses)},
          {"mdd_builds", n(mdd_builds)},
          {"mdd_hits", n(mdd_hits)},
          {"bypasses", n(bypasses)},
          {"time_low_level_s", low_level_s},
          {"time_heuristic_s", heuristic_s},
          {"time_conflicts_s", conflicts_s},
          {"time_oracle_s", oracle_s},
          {"time_other_s", other}};
}

SolveResult solve(const Instance& instance, const SolverOptions& options, NodeObserver* observer) {
  const Deadline deadline(options.time_limit_s);
  const int k = instance.num_agents();
  std::vector<std::vector<int>> distances;
  SearchProblem problem{&instance.grid(), {}, instance.starts(), instance.goals(), {}, {}, {}};
  for (int a = 0; a < k; ++a) {
    problem.agent_ids.push_back(a);
    distances.push_back(instance.grid().distances_from(instance.goal(a)));
  }
  for (const auto& d : distances) problem.distance_to_goal.push_back(&d);
  SolveResult result = Search(problem, options, deadline, nullptr, observer).run();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  result.stats.peak_rss_mb = usage.ru_maxrss / 1024.0;  // Linux reports kilobytes
  return result;
}

}  // namespace mlcbs
