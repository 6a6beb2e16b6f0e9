#include "reasoning/pseudo_corridor_reasoning.hpp"

#include "low_level/cardinality.hpp"

namespace mlcbs {

std::optional<CorridorSegment> head_on_segment(const Conflict& c, const Path& p1, const Path& p2) {
  if (c.kind == ConflictKind::Edge) return CorridorSegment{c.loc1, c.loc2, c.loc2, c.loc1, 1};
  if (c.kind != ConflictKind::Vertex) return std::nullopt;
  const int t = c.t, cell = c.loc1;
  // Both still moving on at t + 1 (a path's last entry is where it rests).
  if (t < 1 || t + 1 >= static_cast<int>(p1.size()) || t + 1 >= static_cast<int>(p2.size())) return std::nullopt;
  const int x = p1[t - 1], y = p1[t + 1];
  if (x == cell || y == cell || x == y || p2[t - 1] != y || p2[t + 1] != x) return std::nullopt;
  return CorridorSegment{cell, y, y, cell, 1};
}

PseudoCorridorReasoning::PseudoCorridorReasoning(const Grid& grid)
    : ReasoningModule(Reasoning::PseudoCorridor), corridors_(grid) {}

void PseudoCorridorReasoning::mark(std::vector<Conflict>& conflicts, std::size_t from, const PathOf& path_of) const {
  for (std::size_t i = from; i < conflicts.size(); ++i)
    reclassify(conflicts[i], path_of(conflicts[i].a1), path_of(conflicts[i].a2));
}

void PseudoCorridorReasoning::reclassify(Conflict& c, const Path& p1, const Path& p2) const {
  if (c.reasoning == Reasoning::None && head_on_segment(c, p1, p2)) c.reasoning = Reasoning::PseudoCorridor;
}

std::optional<CorridorSplit> PseudoCorridorReasoning::resolve(const Conflict& c, const View& view,
                                                              const Deadline& deadline) {
  const AgentState& s1 = *view[c.a1];
  const AgentState& s2 = *view[c.a2];
  return memo_.get(c, s1, s2, [&]() -> std::optional<CorridorSplit> {
    const std::optional<CorridorSegment> segment = head_on_segment(c, s1.path, s2.path);
    if (!segment) return std::nullopt;
    return corridors_.split_on(*segment, c, s1, s2, deadline);
  });
}

bool PseudoCorridorReasoning::classify(Conflict& c, const View& view, const MddOf& mdd_of, const Deadline& deadline) {
  if (const auto s = resolve(c, view, deadline)) {
    const auto mdd1 = mdd_of(c.a1), mdd2 = mdd_of(c.a2);
    const Cardinality cardinality = classify_corridor(*s, *mdd1, *mdd2);
    // Cardinal < SemiCardinal < NonCardinal: taken unless the plain split's class is better.
    if (static_cast<int>(cardinality) <= static_cast<int>(mlcbs::classify(c, *mdd1, *mdd2))) {
      c.cardinality = cardinality;
      c.symmetry_size = 1;
      return true;
    }
  }
  c.reasoning = Reasoning::None;
  return false;
}

std::optional<ConstraintList> PseudoCorridorReasoning::split(const Conflict& c, int side, const View& view,
                                                             const Deadline& deadline, Profiler& profiler) {
  Profiler::Scope timed(profiler, Section::Conflicts);
  if (const auto s = resolve(c, view, deadline)) return ConstraintList{s->side[side]};
  return std::nullopt;
}

std::unique_ptr<ReasoningModule> PseudoCorridorReasoning::for_sub_search() const { return nullptr; }

}  // namespace mlcbs
