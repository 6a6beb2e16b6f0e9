#include "search/solve_result.hpp"

#include <algorithm>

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

}  // namespace mlcbs
