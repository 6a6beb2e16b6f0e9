// The registry of reasoning modules: complete, in the order the search runs them (the outputs depend on it), and each
// module alone switched on names the solver as the configurations always have and changes the search.
#include <string>

#include "check.hpp"
#include "mlcbs/cbs.hpp"
#include "mlcbs/configurations.hpp"
#include "mlcbs/instance.hpp"
#include "mlcbs/reasoning.hpp"

using namespace mlcbs;

namespace {

struct Expected {
  const char* name;
  const char* suffix;
  bool SolverOptions::*option;
  Reasoning owns;
  const char* solver;  // the solver's name with this module alone on CBSH2-WDG
};
const Expected kExpected[] = {
    {"target", "+T", &SolverOptions::target, Reasoning::Target, "CBSH2-WDG+T"},
    {"corridor", "+C", &SolverOptions::corridor, Reasoning::Corridor, "CBSH2-WDG+C"},
    {"rectangle", "+R", &SolverOptions::rectangle, Reasoning::Rectangle, "CBSH2-WDG+R"},
};
constexpr std::size_t kModules = sizeof(kExpected) / sizeof(kExpected[0]);

Instance fixture(const std::string& map, const std::string& scen, int k) {
  const std::string dir = std::string(MLCBS_SOURCE_DIR) + "/tests/fixtures/";
  return Instance::load(dir + map, dir + scen, k);
}

}  // namespace

TEST(reasoning_registry_lists_target_corridor_rectangle_in_order) {
  const std::vector<ReasoningType>& types = reasoning_types();
  CHECK_EQ(types.size(), kModules);
  const Grid grid = Grid::from_rows({"...", "...", "..."});
  SolverOptions all;
  for (std::size_t i = 0; i < types.size() && i < kModules; ++i) {
    CHECK_EQ(std::string(types[i].name), kExpected[i].name);
    CHECK_EQ(std::string(types[i].suffix), kExpected[i].suffix);
    CHECK(types[i].option == kExpected[i].option);
    const auto module = types[i].make(grid);
    CHECK(module->owns() == kExpected[i].owns);
    CHECK(module->for_sub_search()->owns() == kExpected[i].owns);
    CHECK_EQ(module->upgrades(), kExpected[i].owns == Reasoning::Rectangle);  // rectangle needs every node classified
    all.*types[i].option = true;
  }
  const ReasoningModules made = make_reasoning(all, grid);
  CHECK_EQ(made.size(), kModules);
  for (std::size_t i = 0; i < made.size() && i < kModules; ++i) CHECK(made[i]->owns() == kExpected[i].owns);
  CHECK(make_reasoning(SolverOptions{}, grid).empty());
  CHECK_EQ(solver_name(all), std::string(kDefaultConfiguration));
}

TEST(each_reasoning_module_alone_names_the_solver_and_changes_the_search) {
  // Where each matters: agents crossing an open area (target, rectangle) and corridors between rooms (corridor).
  const Instance crossings = fixture("rectangle/empty-16-16.map", "rectangle/empty-16-16-crossings.scen", 8);
  const Instance corridors = fixture("corridor_rooms.map", "corridor_rooms.scen", 4);
  SolverOptions base;
  apply(configuration(kPaperBaseline), base);
  base.time_limit_s = 60;
  base.node_limit = 500;
  for (const Expected& e : kExpected) {
    SolverOptions o = base;
    o.*e.option = true;
    CHECK_EQ(solver_name(o), std::string(e.solver));
    SolverOptions named = base;
    apply(configuration(e.solver), named);
    CHECK(named.*e.option);
    const Instance& instance = e.owns == Reasoning::Corridor ? corridors : crossings;
    const SolveResult with = solve(instance, o), without = solve(instance, base);
    CHECK(with.status == Status::Optimal);
    CHECK(with.stats.hl_expanded != without.stats.hl_expanded);
    if (without.status == Status::Optimal) CHECK_EQ(with.cost, without.cost);
  }
}
