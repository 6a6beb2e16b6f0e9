// The portfolio of O0 and O0 with ties to the latest conflict: the same optimum, both searches' nodes counted, the
// node limit over both, and only under O0.
#include <algorithm>
#include <string>
#include <tuple>
#include <vector>

#include "check.hpp"
#include "core/error.hpp"
#include "core/instance.hpp"
#include "core/solution.hpp"
#include "options/configurations.hpp"
#include "solver/solve.hpp"

using namespace mlcbs;

namespace {

Instance movingai(const std::string& map, int scen, int k) {
  const std::string dir = std::string(MLCBS_SOURCE_DIR) + "/maps/movingai/";
  return Instance::load(dir + map + ".map", dir + map + "-random-" + std::to_string(scen) + ".scen", k);
}

SolverOptions options_of(const std::string& configuration, const std::string& selector = "") {
  SolverOptions o;
  apply(mlcbs::configuration(configuration), o);
  if (!selector.empty()) o.selector = &selector_type(selector);
  o.time_limit_s = 60;
  return o;
}

}  // namespace

TEST(the_portfolio_finds_the_optimum_of_each_search_and_counts_both) {
  const std::string strongest = "CBSH2-WDG+T+C+PC+R+A+CH";
  for (const auto& [map, scen, k] : {std::tuple<std::string, int, int>{"random-32-32-20", 1, 40},
                                     {"room-32-32-4", 2, 25}, {"maze-32-32-2", 1, 15}}) {
    const Instance instance = movingai(map, scen, k);
    const SolveResult earliest = solve(instance, options_of(strongest));
    const SolveResult latest = solve(instance, options_of(strongest, "o0-latest"));
    const SolveResult both = solve(instance, options_of(strongest + "+PF"));
    CHECK(earliest.status == Status::Optimal && latest.status == Status::Optimal && both.status == Status::Optimal);
    CHECK_EQ(latest.cost, earliest.cost);
    CHECK_EQ(both.cost, earliest.cost);
    CHECK_EQ(both.lower_bound, both.cost);
    CHECK_EQ(check_solution(instance, both.paths), std::string());
    // The one that answered expanded its own nodes, the other some of its own.
    CHECK(both.stats.hl_expanded >= std::min(earliest.stats.hl_expanded, latest.stats.hl_expanded));
    CHECK(both.stats.hl_expanded <= earliest.stats.hl_expanded + latest.stats.hl_expanded);
    CHECK_EQ(both.stats.root_cost, earliest.stats.root_cost);
  }
}

TEST(the_portfolio_node_limit_counts_both_searches) {
  // Thousands of CT nodes for either search (den312d k = 62 is past the benchmark's 60 s for O0).
  SolverOptions o = options_of("CBSH2-WDG+T+C+PC+R+A+CH+PF");
  o.node_limit = 400;
  const Instance instance = movingai("den312d", 1, 62);
  const SolveResult r = solve(instance, o);
  CHECK(r.status == Status::NodeLimit);
  CHECK_EQ(r.stats.hl_expanded, static_cast<std::uint64_t>(400));
  CHECK(r.paths.empty() && r.lower_bound >= r.stats.root_cost);
}

TEST(the_portfolio_runs_under_o0_only) {
  SolverOptions o = options_of("CBSH2-WDG+T+C+PC+R+A+CH+PF", "random");
  CHECK_THROWS_WITH(validate_options(o), InputError, "--portfolio 1 (portfolio=True) runs O0 beside O0");
  o.selector = &default_selector();
  o.shortlist = 5;  // both searches' shortlist
  validate_options(o);
  o.portfolio = false;
  o.selector = &selector_type("o0-latest");
  validate_options(o);
}
