#include "mlcbs/reasoning.hpp"

#include "mlcbs/cbs.hpp"
#include "mlcbs/corridor_reasoning.hpp"
#include "mlcbs/rectangle_reasoning.hpp"
#include "mlcbs/target_reasoning.hpp"

namespace mlcbs {

namespace {
template <class M>
std::unique_ptr<ReasoningModule> make(const Grid& grid) {
  return std::make_unique<M>(grid);
}
}  // namespace

const std::vector<ReasoningType>& reasoning_types() {
  static const std::vector<ReasoningType> types{
      {"target", "+T", &SolverOptions::target, make<TargetReasoning>},
      {"corridor", "+C", &SolverOptions::corridor, make<CorridorReasoning>},
      {"rectangle", "+R", &SolverOptions::rectangle, make<RectangleReasoning>},
  };
  return types;
}

ReasoningModules make_reasoning(const SolverOptions& options, const Grid& grid) {
  ReasoningModules modules;
  for (const ReasoningType& type : reasoning_types())
    if (options.*type.option) modules.push_back(type.make(grid));
  return modules;
}

}  // namespace mlcbs
