#include "mlcbs/heuristic.hpp"

#include "mlcbs/cg_heuristic.hpp"
#include "mlcbs/dg_heuristic.hpp"
#include "mlcbs/error.hpp"
#include "mlcbs/wdg_heuristic.hpp"

namespace mlcbs {

namespace {
template <class H>
std::unique_ptr<Heuristic> make() {
  return std::make_unique<H>();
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
  for (const HeuristicType& type : heuristic_types())
    if (name == type.name) return type;
  std::string known;
  for (const HeuristicType& type : heuristic_types()) known += (known.empty() ? "" : ", ") + std::string(type.name);
  throw InputError("", 0, "unknown heuristic '" + name + "' (known: " + known + ")");
}

const HeuristicType& default_heuristic() {
  static const HeuristicType& wdg = heuristic_type("wdg");
  return wdg;
}

}  // namespace mlcbs
