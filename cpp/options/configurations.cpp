#include "options/configurations.hpp"

#include "core/error.hpp"
#include "core/named.hpp"
#include "reasoning/reasoning.hpp"

namespace mlcbs {

namespace {

std::vector<Configuration> make_configurations() {
  std::vector<Configuration> out = {
      {"CBS", "none", "earliest", false, {}},
      {"ICBS", "none", "o0", true, {}},
      {"CBSH-CG", "cg", "o0", true, {}},
      {"CBSH-DG", "dg", "o0", true, {}},
      {kPaperBaseline, "wdg", "o0", true, {}},
  };
  // CBSH2-WDG with each combination of target (T), corridor (C) and rectangle (R) reasoning, one module first.
  for (int size = 1; size <= 3; ++size)
    for (int mask = 1; mask < 8; ++mask) {
      const bool t = mask & 1, c = mask & 2, r = mask & 4;
      if (t + c + r != size) continue;
      ReasoningSet reasoning;
      reasoning.set(Reasoning::Target, t);
      reasoning.set(Reasoning::Corridor, c);
      reasoning.set(Reasoning::Rectangle, r);
      out.push_back({std::string(kPaperBaseline) + (t ? "+T" : "") + (c ? "+C" : "") + (r ? "+R" : ""), "wdg", "o0",
                     true, reasoning});
    }
  // The strongest reasoning (the last combination) with the cluster bound on top.
  Configuration clusters = out.back();
  clusters.name += "+CH";
  clusters.clusters = true;
  // Area and pseudo-corridor reasoning alone, then the cluster bound's configuration without and with each.
  for (const Reasoning alone : {Reasoning::Area, Reasoning::PseudoCorridor}) {
    ReasoningSet reasoning;
    reasoning.set(alone, true);
    out.push_back({std::string(kPaperBaseline) + reasoning_type(alone)->suffix, "wdg", "o0", true, reasoning});
  }
  out.push_back(clusters);
  Configuration areas = clusters;
  areas.name = std::string(kPaperBaseline) + "+T+C+R+A+CH";
  areas.reasoning.set(Reasoning::Area, true);
  out.push_back(areas);
  Configuration pseudo_corridors = clusters;
  pseudo_corridors.name = std::string(kPaperBaseline) + "+T+C+PC+R+CH";
  pseudo_corridors.reasoning.set(Reasoning::PseudoCorridor, true);
  out.push_back(pseudo_corridors);
  Configuration both = pseudo_corridors;
  both.name = std::string(kPaperBaseline) + "+T+C+PC+R+A+CH";
  both.reasoning.set(Reasoning::Area, true);
  out.push_back(both);
  // Safe-interval planning of long waits under the cluster bound.
  Configuration safe_intervals = clusters;
  safe_intervals.name += "+SIPP";
  safe_intervals.safe_intervals = true;
  out.push_back(safe_intervals);
  // The strongest reasoning with O0's two tie orders in turns.
  Configuration portfolio = both;
  portfolio.name += "+PF";
  portfolio.portfolio = true;
  out.push_back(portfolio);
  return out;
}

}  // namespace

const std::vector<Configuration>& configurations() {
  static const std::vector<Configuration> all = make_configurations();
  return all;
}

const Configuration& configuration(const std::string& name) {
  if (const Configuration* c = find_named(configurations(), name)) return *c;
  throw InputError("", 0, "unknown configuration '" + name + "': one of " + names_of(configurations()));
}

void apply(const Configuration& c, SolverOptions& o) {
  set_named_options(o, c.heuristic, c.selector);
  o.bypass = c.bypass;
  o.reasoning = c.reasoning;
  o.clusters = c.clusters;
  o.safe_intervals = c.safe_intervals;
  o.portfolio = c.portfolio;
}

}  // namespace mlcbs
