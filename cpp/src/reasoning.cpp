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
      {"target", "+T",
       "target reasoning: split a conflict with an agent resting at its goal by length constraints",
       &SolverOptions::target, make<TargetReasoning>},
      {"corridor", "+C",
       "corridor reasoning: split a conflict of two agents crossing a corridor (a chain of cells with two "
       "neighbours) in opposite directions by range constraints, one agent kept off its exit until the other can "
       "have passed",
       &SolverOptions::corridor, make<CorridorReasoning>},
      {"rectangle", "+R",
       "rectangle reasoning: split a vertex conflict of two agents crossing a rectangle of equally short paths by "
       "barrier constraints, found with the agents' MDDs",
       &SolverOptions::rectangle, make<RectangleReasoning>},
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
