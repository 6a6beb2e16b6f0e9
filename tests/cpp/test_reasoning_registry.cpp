// The registry of reasoning modules: complete, in the order the search runs them (the outputs depend on it), and each
// module alone switched on names the solver as the configurations always have and changes the search.
#include <string>

#include "check.hpp"
#include "core/instance.hpp"
#include "options/configurations.hpp"
#include "reasoning/reasoning.hpp"
#include "solver/solve.hpp"

using namespace mlcbs;

namespace {

struct Expected {
  const char* name;
  const char* suffix;
  Reasoning owns;
  int o0_rank;
  const char* solver;  // the solver's name with this module alone on CBSH2-WDG
};
const Expected kExpected[] = {
    {"target", "+T", Reasoning::Target, 0, "CBSH2-WDG+T"},
    {"corridor", "+C", Reasoning::Corridor, 1, "CBSH2-WDG+C"},
    {"pseudo_corridor", "+PC", Reasoning::PseudoCorridor, kPlainRank, "CBSH2-WDG+PC"},
    {"rectangle", "+R", Reasoning::Rectangle, kPlainRank, "CBSH2-WDG+R"},
    {"area", "+A", Reasoning::Area, kPlainRank, "CBSH2-WDG+A"},
};
constexpr std::size_t kModules = sizeof(kExpected) / sizeof(kExpected[0]);

Instance fixture(const std::string& map, const std::string& scen, int k) {
  const std::string dir = std::string(MLCBS_SOURCE_DIR) + "/tests/fixtures/";
  return Instance::load(dir + map, dir + scen, k);
}

}  // namespace

TEST(reasoning_registry_lists_target_corridor_pseudo_corridor_rectangle_area_in_order) {
  const std::vector<ReasoningType>& types = reasoning_types();
  CHECK_EQ(types.size(), kModules);
  const Grid grid = Grid::from_rows({"...", "...", "..."});
  SolverOptions all;
  for (std::size_t i = 0; i < types.size() && i < kModules; ++i) {
    CHECK_EQ(std::string(types[i].name), kExpected[i].name);
    CHECK_EQ(std::string(types[i].suffix), kExpected[i].suffix);
    CHECK(types[i].mark == kExpected[i].owns);
    CHECK_EQ(o0_rank(types[i].mark), kExpected[i].o0_rank);
    CHECK(reasoning_type(types[i].mark) == &types[i]);
    const auto module = types[i].make(grid);
    CHECK(module->owns() == kExpected[i].owns);
    // Every module but pseudo-corridor reasoning also runs in the WDG's 2-agent sub-searches.
    const auto sub = module->for_sub_search();
    CHECK(kExpected[i].owns == Reasoning::PseudoCorridor ? sub == nullptr
                                                         : sub != nullptr && sub->owns() == kExpected[i].owns);
    // Rectangle and area reasoning need every node classified.
    CHECK_EQ(module->upgrades(), kExpected[i].owns == Reasoning::Rectangle || kExpected[i].owns == Reasoning::Area);
    all.reasoning.set(types[i].mark, true);
  }
  const ReasoningModules made = make_reasoning(all, grid);
  CHECK_EQ(made.size(), kModules);
  for (std::size_t i = 0; i < made.size() && i < kModules; ++i) CHECK(made[i]->owns() == kExpected[i].owns);
  CHECK(make_reasoning(SolverOptions{}, grid).empty());
  CHECK_EQ(o0_rank(Reasoning::None), kPlainRank);
  CHECK(reasoning_type(Reasoning::None) == nullptr);
  CHECK_EQ(solver_name(all), std::string("CBSH2-WDG+T+C+PC+R+A"));
}

TEST(each_reasoning_module_alone_names_the_solver_and_changes_the_search) {
  // Where each matters: agents crossing an open area (target, pseudo-corridor, rectangle) and corridors between rooms
  // (corridor).
  const Instance crossings = fixture("rectangle/empty-16-16.map", "rectangle/empty-16-16-crossings.scen", 8);
  const Instance corridors = fixture("corridor_rooms.map", "corridor_rooms.scen", 4);
  SolverOptions base;
  apply(configuration(kPaperBaseline), base);
  base.time_limit_s = 60;
  base.node_limit = 500;
  for (const Expected& e : kExpected) {
    SolverOptions o = base;
    o.reasoning.set(e.owns, true);
    CHECK_EQ(solver_name(o), std::string(e.solver));
    SolverOptions named = base;
    apply(configuration(e.solver), named);
    CHECK(named.reasoning.has(e.owns));
    const Instance& instance = e.owns == Reasoning::Corridor ? corridors : crossings;
    const SolveResult with = solve(instance, o), without = solve(instance, base);
    CHECK(with.status == Status::Optimal);
    CHECK(with.stats.hl_expanded != without.stats.hl_expanded);
    if (without.status == Status::Optimal) CHECK_EQ(with.cost, without.cost);
  }
}
