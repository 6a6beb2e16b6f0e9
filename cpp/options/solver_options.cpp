#include "options/solver_options.hpp"

#include <cmath>

#include "core/error.hpp"
#include "reasoning/reasoning.hpp"

namespace mlcbs {

std::string solver_name(const SolverOptions& o) {
  static const SelectorType* const earliest = &selector_type("earliest");  // plain CBS's selector
  const SelectorType* const o0 = &default_selector();
  const bool plain = !o.heuristic->bounds() && o.selector != o0;
  std::string name = plain ? "CBS" : o.heuristic->solver_name;
  for (const ReasoningType& reasoning : reasoning_types())
    if (o.reasoning.has(reasoning.mark)) name += reasoning.suffix;
  if (o.clusters && o.heuristic->bounds()) name += "+CH";
  // The learned selector is "+ML" at every door (the executable and Python add ":<model>" when they know it).
  const std::string selector = o.selector->takes_weights ? "ML" : o.selector->name;
  if (!plain && o.selector != o0) name += "+" + selector;
  if (plain && o.selector != earliest) name += "+" + selector;
  if (plain && o.bypass) name += "+bypass";
  if (!plain && !o.bypass) name += "-nobypass";
  if (o.selector->takes_weights && o.o0_when_cardinals) name += "+o0cardinals";
  if (o.shortlist > 0) name += "+shortlist" + std::to_string(o.shortlist);
  if (o.safe_intervals) name += "+SIPP";
  if (o.portfolio) name += "+PF";
  return name;
}

namespace {

// What validate_options checks before the heuristic's name, when there was a name.
void check_limits(const SolverOptions& o) {
  if (!(o.time_limit_s > 0)) throw InputError("", 0, "the time limit must be a positive number of seconds");
  if (!(o.memory_limit_mb >= 0) || std::isinf(o.memory_limit_mb))
    throw InputError("", 0, "the memory limit must be a finite number of MB >= 0 (0: the default)");
  if (o.pair_node_budget < 1) throw InputError("", 0, "the pair node budget must be at least 1");
  if (o.threads < 0) throw InputError("", 0, "the number of threads must be >= 0 (0: all cores)");
}

// What validate_options checks after it, before the selector's name.
void check_weights(const SolverOptions& o) {
  for (std::size_t i = 0; i < o.linear_weights.size(); ++i)
    if (!std::isfinite(o.linear_weights[i]))
      throw InputError("", 0, "linear weight " + std::to_string(i + 1) + " is not a finite number");
}

}  // namespace

void validate_options(const SolverOptions& o) {
  check_limits(o);
  if (o.heuristic == nullptr) throw InputError("", 0, "no heuristic given");
  check_weights(o);
  if (o.selector == nullptr) throw InputError("", 0, "no conflict selector given");
  // The learned selector's options, checked here for every front door (the executable's flags and Python's
  // keyword arguments are both named).
  const std::string python_way = " (Python: selector='linear', linear_weights=mlcbs.load_model(...))";
  if (o.selector->takes_weights && o.linear_weights.empty())
    throw InputError("", 0, "the " + std::string(o.selector->name) + " selector needs weights: use --model NAME|FILE.json" + python_way);
  if (!o.selector->takes_weights && o.o0_when_cardinals)
    throw InputError("", 0, "--o0WhenCardinals 1 (o0_when_cardinals=True) is an option of the learned selector: it needs --model" + python_way);
  static const SelectorType* const o0_latest = &selector_type("o0-latest");
  if (!o.selector->takes_weights && o.selector != &default_selector() && o.selector != o0_latest && o.shortlist > 0)
    throw InputError("", 0, "--shortlist is an option of O0 and of the learned selector, not of " +
                                std::string(o.selector->name));
  if (o.portfolio && o.selector != &default_selector())
    throw InputError("", 0, "--portfolio 1 (portfolio=True) runs O0 beside O0 with its ties to the latest conflict: "
                            "it takes the o0 selector, not " + std::string(o.selector->name));
  make_selector(*o.selector, o.linear_weights, o.o0_when_cardinals, o.shortlist);  // the weight count
}

void set_named_options(SolverOptions& o, const std::string& heuristic, const std::string& selector) {
  check_limits(o);
  o.heuristic = &heuristic_type(heuristic);
  check_weights(o);
  o.selector = &selector_type(selector);
  validate_options(o);
}

ReasoningModules make_reasoning(const SolverOptions& options, const Grid& grid) {
  ReasoningModules modules;
  for (const ReasoningType& type : reasoning_types())
    if (options.reasoning.has(type.mark)) modules.push_back(type.make(grid));
  return modules;
}

}  // namespace mlcbs
