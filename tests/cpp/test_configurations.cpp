// The registry of named configurations: each name is the engine's name of its options, and unknown names are refused.
#include "check.hpp"
#include "core/error.hpp"
#include "options/configurations.hpp"

using namespace mlcbs;

TEST(each_configuration_is_named_as_the_engine_names_its_options) {
  CHECK_EQ(configurations().size(), static_cast<std::size_t>(20));
  for (const Configuration& c : configurations()) {
    SolverOptions o;
    apply(c, o);
    CHECK_EQ(solver_name(o), c.name);
    validate_options(o);
  }
  CHECK_EQ(configuration(kDefaultConfiguration).name, std::string("CBSH2-WDG+T+C+R+CH"));
  CHECK(configuration(kDefaultConfiguration).clusters);
  CHECK(configuration(kPaperBaseline).reasoning.empty());
}

TEST(an_unknown_configuration_is_refused_listing_the_names) {
  CHECK_THROWS_WITH(configuration("CBSH2"), InputError, "unknown configuration 'CBSH2': one of CBS, ICBS");
  CHECK_THROWS_WITH(configuration("cbsh2-wdg"), InputError, "CBSH2-WDG+T+C+R");
}

TEST(applying_a_configuration_leaves_the_other_options) {
  SolverOptions o;
  o.time_limit_s = 7;
  o.seed = 3;
  o.reasoning.set(Reasoning::Target, true);
  apply(configuration("CBS"), o);
  CHECK(o.time_limit_s == 7 && o.seed == 3 && !o.reasoning.has(Reasoning::Target) && !o.bypass && std::string(o.selector->name) == "earliest");
}
