#include "heuristics/heuristic.hpp"

#include "core/error.hpp"
#include "core/named.hpp"
#include "heuristics/cg_heuristic.hpp"
#include "heuristics/dg_heuristic.hpp"
#include "heuristics/wdg_heuristic.hpp"

namespace mlcbs {

namespace {
template <class H>
std::unique_ptr<Heuristic> make(bool clusters) {
  return std::make_unique<H>(clusters);
}
}  // namespace

const std::vector<HeuristicType>& heuristic_types() {
  static const std::vector<HeuristicType> types{
      {"none", "ICBS", nullptr},
      {"cg", "CBSH-CG", make<CgHeuristic>},
      {"dg", "CBSH-DG", make<DgHeuristic>},
      {"wdg", "CBSH2-WDG", make<WdgHeuristic>},
  };
  return types;
}

const HeuristicType& heuristic_type(const std::string& name) {
  if (const HeuristicType* type = find_named(heuristic_types(), name)) return *type;
  throw InputError("", 0, "unknown heuristic '" + name + "' (known: " + names_of(heuristic_types()) + ")");
}

const HeuristicType& default_heuristic() {
  static const HeuristicType& wdg = heuristic_type("wdg");
  return wdg;
}

}  // namespace mlcbs
