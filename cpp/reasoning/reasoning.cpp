#include "reasoning/reasoning.hpp"

#include "reasoning/area_reasoning.hpp"
#include "reasoning/corridor_reasoning.hpp"
#include "reasoning/pseudo_corridor_reasoning.hpp"
#include "reasoning/rectangle_reasoning.hpp"
#include "reasoning/target_reasoning.hpp"

namespace mlcbs {

namespace {
template <class M>
std::unique_ptr<ReasoningModule> make(const Grid& grid) {
  return std::make_unique<M>(grid);
}
}  // namespace

// O0's ranks: a symmetric split settles at once what plain splits settle one time step at a time, so target and
// corridor conflicts come first within their class; target before corridor as in the public CBSH2-RTC (a target
// split is a single split on a length, a corridor split may be repeated as the agents' earliest arrival times grow).
// A rectangle's place comes from its class, which the rectangle raises where it matters: a rank of its own within the
// class cost 5-10% more CT nodes on the frontier suite (rectangle_reasoning.hpp). A pseudo-corridor split settles
// one meeting of two agents, as a plain split does, only more firmly: it keeps the plain conflicts' place.
const std::vector<ReasoningType>& reasoning_types() {
  static const std::vector<ReasoningType> types{
      {"target", "target", "+T",
       "target reasoning: split a conflict with an agent resting at its goal by length constraints",
       Reasoning::Target, 0, "is_target_reasoning", nullptr, make<TargetReasoning>},
      {"corridor", "corridor", "+C",
       "corridor reasoning: split a conflict of two agents crossing a corridor (a chain of cells with two "
       "neighbours) in opposite directions by range constraints, one agent kept off its exit until the other can "
       "have passed",
       Reasoning::Corridor, 1, "is_corridor", "corridor_length", make<CorridorReasoning>},
      {"pseudo_corridor", "pseudoCorridor", "+PC",
       "pseudo-corridor reasoning: split a head-on conflict anywhere (the agents swap cells, or meet at one coming "
       "from where the other goes) by the range constraints of a corridor one move long, where its class is at "
       "least the plain split's",
       Reasoning::PseudoCorridor, kPlainRank, nullptr, nullptr, make<PseudoCorridorReasoning>},
      {"rectangle", "rectangle", "+R",
       "rectangle reasoning: split a vertex conflict of two agents crossing a rectangle of equally short paths by "
       "barrier constraints, found with the agents' MDDs",
       Reasoning::Rectangle, kPlainRank, "is_rectangle", "rectangle_area",
       make<RectangleReasoning>},
      {"area", "area", "+A",
       "area reasoning: split a vertex conflict that rectangles leave by vertex constraints on each agent's exits "
       "from the area where the agents' MDDs meet at the same times, when a search of the MDDs proves that no two "
       "paths pass both",
       Reasoning::Area, kPlainRank, nullptr, nullptr, make<AreaReasoning>},
  };
  return types;
}

const ReasoningType* reasoning_type(Reasoning mark) {
  for (const ReasoningType& type : reasoning_types())
    if (type.mark == mark) return &type;
  return nullptr;
}

int o0_rank(Reasoning mark) {
  // Read at every O0 comparison: a table by mark, made once.
  static const std::vector<int> ranks = [] {
    std::vector<int> r;
    for (const ReasoningType& type : reasoning_types()) {
      const auto i = static_cast<std::size_t>(type.mark);
      if (r.size() <= i) r.resize(i + 1, kPlainRank);
      r[i] = type.o0_rank;
    }
    return r;
  }();
  const auto i = static_cast<std::size_t>(mark);
  return i < ranks.size() ? ranks[i] : kPlainRank;
}

}  // namespace mlcbs
