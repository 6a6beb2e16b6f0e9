#pragma once
// Named solver configurations, as the CBS literature names them: the one registry the executable (--config),
// Python (mlcbs.configurations(), mlcbs.configs) and the tests read. A configuration's name is the solver name the
// engine gives its options (solver_name()), checked by a test.
//
// CBS, ICBS, CBSH-CG, CBSH-DG, CBSH2-WDG are the paper's (CBSH2-WDG is its baseline, no symmetry reasoning);
// CBSH2-WDG+T, +C, +R, +T+C, +T+R, +C+R, +T+C+R add target, corridor and rectangle reasoning, CBSH2-WDG+A area
// reasoning, CBSH2-WDG+PC pseudo-corridor reasoning; CBSH2-WDG+T+C+R+CH the cluster heuristic on top,
// CBSH2-WDG+T+C+R+A+CH area and CBSH2-WDG+T+C+PC+R+CH pseudo-corridor reasoning beside those (CBSH2-WDG+T+C+PC+R+A+CH
// both),
// CBSH2-WDG+T+C+R+CH+SIPP safe-interval planning of long waits, CBSH2-WDG+T+C+PC+R+A+CH+PF O0's two tie orders in
// turns (portfolio.hpp). Every door's default is kDefaultConfiguration, the
// strongest measured on the frontier suite (README, Benchmarks).
#include <string>
#include <vector>

#include "options/solver_options.hpp"

namespace mlcbs {

struct Configuration {
  std::string name;
  std::string heuristic, selector;
  bool bypass;
  ReasoningSet reasoning;
  bool clusters = false;        // the cluster bound (+CH)
  bool safe_intervals = false;  // safe-interval planning of long waits (+SIPP)
  bool portfolio = false;       // O0's two tie orders in turns (+PF)
};

inline constexpr const char* kDefaultConfiguration = "CBSH2-WDG+T+C+R+CH";
inline constexpr const char* kPaperBaseline = "CBSH2-WDG";

// Every named configuration, the paper's first.
const std::vector<Configuration>& configurations();
// The configuration of that name; InputError listing the names for any other.
const Configuration& configuration(const std::string& name);
// Sets the options a configuration names (heuristic, selector, bypass, the reasoning); leaves the others.
void apply(const Configuration& configuration, SolverOptions& options);

}  // namespace mlcbs
