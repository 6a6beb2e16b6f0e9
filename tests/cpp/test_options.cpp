// Options by name: the registries of heuristics and selectors, and the typed options the engine works on.
#include <string>

#include "check.hpp"
#include "core/error.hpp"
#include "heuristics/heuristic.hpp"
#include "selection/conflict_selector.hpp"
#include "solver/solve.hpp"

using namespace mlcbs;

TEST(heuristics_are_found_by_name_and_an_unknown_one_lists_the_known) {
  for (const char* name : {"none", "cg", "dg", "wdg"}) CHECK_EQ(std::string(heuristic_type(name).name), name);
  CHECK_THROWS_WITH(heuristic_type("WDG"), InputError, "unknown heuristic 'WDG' (known: none, cg, dg, wdg)");
  CHECK_THROWS_WITH(heuristic_type(""), InputError, "unknown heuristic ''");
  CHECK(&default_heuristic() == &heuristic_type("wdg"));
  // "none" computes nothing (the search skips the work for it); the others make a heuristic each.
  CHECK(!heuristic_type("none").bounds());
  for (const char* name : {"cg", "dg", "wdg"}) CHECK(heuristic_type(name).make(false) != nullptr && heuristic_type(name).make(true) != nullptr);
}

TEST(selectors_are_found_by_name_and_an_unknown_one_lists_the_known) {
  for (const char* name : {"o0", "earliest", "random", "o1", "o2", "o1o2", "linear"})
    CHECK_EQ(std::string(selector_type(name).name), name);
  CHECK_THROWS_WITH(selector_type("o3"), InputError,
                    "unknown conflict selector 'o3' (known: o0, o0-latest, earliest, random, o1, o2, o1o2, linear)");
  CHECK_THROWS_WITH(make_selector("linear", {1.0, 2.0}), InputError, "the linear selector needs 72 weights, got 2");
  CHECK(&default_selector() == &selector_type("o0"));
}

TEST(named_options_are_checked_in_the_order_of_old_and_name_the_configuration) {
  SolverOptions o;
  set_named_options(o, "none", "earliest");
  o.bypass = false;
  CHECK_EQ(solver_name(o), std::string("CBS"));
  set_named_options(o, "none", "o0");
  o.bypass = true;
  CHECK_EQ(solver_name(o), std::string("ICBS"));
  set_named_options(o, "dg", "o1");
  o.reasoning.set(Reasoning::Target, true);
  CHECK_EQ(solver_name(o), std::string("CBSH-DG+T+o1"));
  // The limits come before the names, the names before the weights' count.
  o.pair_node_budget = 0;
  CHECK_THROWS_WITH(set_named_options(o, "bogus", "bogus"), InputError, "pair node budget");
  o.pair_node_budget = 16;
  CHECK_THROWS_WITH(set_named_options(o, "bogus", "bogus"), InputError, "unknown heuristic 'bogus'");
  CHECK_THROWS_WITH(set_named_options(o, "wdg", "bogus"), InputError, "unknown conflict selector 'bogus'");
  CHECK_THROWS_WITH(set_named_options(o, "wdg", "linear"), InputError, "the linear selector needs weights");
  o.linear_weights = {1.0};
  CHECK_THROWS_WITH(set_named_options(o, "wdg", "linear"), InputError, "needs 72 weights, got 1");
  // The learned selector's options are refused without it, whichever front door set them.
  o.linear_weights.clear();
  o.o0_when_cardinals = true;
  CHECK_THROWS_WITH(set_named_options(o, "wdg", "o0"), InputError, "is an option of the learned selector: it needs --model");
  o.o0_when_cardinals = false;
  o.shortlist = 3;
  CHECK_THROWS_WITH(set_named_options(o, "wdg", "o1"), InputError, "--shortlist is an option of O0 and of the learned selector, not of o1");
}
