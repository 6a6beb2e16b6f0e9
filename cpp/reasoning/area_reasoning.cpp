#include "reasoning/area_reasoning.hpp"

#include <algorithm>
#include <utility>

namespace mlcbs {

namespace {

// Product states the proof may visit before it gives up (a conflict of two long, wide MDDs stays plain).
constexpr std::size_t kMaxProductStates = 50000;
// MDD nodes either MDD may have, and cells the area may hold, before the proposal is dropped: in a maze an agent
// waiting for its goal has an MDD of every cell of its corridor at every level, none of them timed.
constexpr std::size_t kMaxMddNodes = 20000, kMaxAreaCells = 4096;

// Whether the MDD has a node at `cell` at level t and at no other level.
bool timed_at(const Mdd& m, int cell, int t) {
  if (m.node_at(t, cell) < 0) return false;
  for (int level = 0; level <= m.cost(); ++level)
    if (level != t && m.node_at(level, cell) >= 0) return false;
  return true;
}

// Per cell of the grid, how many levels of each MDD have a node there and the level of the last, and whether it
// is in the area: scratch of one proposal, on the calling thread (lookahead threads classify at once), left
// zeroed.
struct CellScratch {
  std::vector<int> count1, level1, count2, level2;
  std::vector<char> in_area;
  std::vector<int> area;  // the area's cells, to clear in_area

  void fill(const Mdd& m1, const Mdd& m2, int cells) {
    if (static_cast<int>(count1.size()) < cells)
      for (auto* v : {&count1, &level1, &count2, &level2}) v->resize(cells, 0);
    if (static_cast<int>(in_area.size()) < cells) in_area.resize(cells, 0);
    count(m1, count1, level1, 1);
    count(m2, count2, level2, 1);
  }
  void clear(const Mdd& m1, const Mdd& m2) {
    count(m1, count1, level1, 0);
    count(m2, count2, level2, 0);
    for (const int u : area) in_area[u] = 0;
    area.clear();
  }
  // The level at which both MDDs have their only node at `cell`, -1 when there is none.
  int common_time(int cell) const {
    return count1[cell] == 1 && count2[cell] == 1 && level1[cell] == level2[cell] ? level1[cell] : -1;
  }

 private:
  static void count(const Mdd& m, std::vector<int>& n, std::vector<int>& at, int on) {
    for (int level = 0; level <= m.cost(); ++level)
      for (int node = m.level_begin(level); node < m.level_end(level); ++node) {
        n[m.loc(node)] = on ? n[m.loc(node)] + 1 : 0;
        at[m.loc(node)] = on ? level : 0;
      }
  }
};

// The 4-connected component of v among the cells both MDDs time alike, into scratch.area / in_area; false when it
// outgrows kMaxAreaCells.
bool overlap_area(const Grid& g, int v, CellScratch& scratch) {
  scratch.area.push_back(v);
  scratch.in_area[v] = 1;
  for (std::size_t next = 0; next < scratch.area.size(); ++next) {
    const int u = scratch.area[next];
    for (const int* n = g.neighbours_begin(u); n != g.neighbours_end(u); ++n) {
      if (scratch.in_area[*n] || scratch.common_time(*n) < 0) continue;
      if (scratch.area.size() == kMaxAreaCells) return false;
      scratch.area.push_back(*n);
      scratch.in_area[*n] = 1;
    }
  }
  return true;
}

// The MDD's exits from the area (one flag per node): its nodes in it with a child outside, and its goal node there.
std::vector<char> exits(const Mdd& m, const std::vector<char>& in_area) {
  std::vector<char> out(m.num_nodes(), 0);
  for (int level = 0; level <= m.cost(); ++level)
    for (int node = m.level_begin(level); node < m.level_end(level); ++node) {
      if (!in_area[m.loc(node)]) continue;
      bool leaves = level == m.cost();
      for (const int* c = m.children_begin(node); !leaves && c != m.children_end(node); ++c)
        leaves = !in_area[m.loc(*c)];
      out[node] = leaves;
    }
  return out;
}

// Whether some MDD path reaches a marked node from each node (itself marked included).
std::vector<char> reaches(const Mdd& m, const std::vector<char>& marked) {
  std::vector<char> out(marked);
  for (int level = m.cost() - 1; level >= 0; --level)
    for (int node = m.level_begin(level); node < m.level_end(level); ++node)
      for (const int* c = m.children_begin(node); !out[node] && c != m.children_end(node); ++c) out[node] = out[*c];
  return out;
}

bool passes(const Path& p, const Mdd& m, const std::vector<char>& marked) {
  for (int t = 0; t <= std::min(path_cost(p), m.cost()); ++t) {
    const int node = m.node_at(t, cell_at(p, t));
    if (node >= 0 && marked[node]) return true;
  }
  return false;
}

ConstraintList vertex_constraints(int agent, const Mdd& m, const std::vector<char>& marked) {
  ConstraintList out;
  for (int level = 0; level <= m.cost(); ++level)
    for (int node = m.level_begin(level); node < m.level_end(level); ++node)
      if (marked[node]) out.push_back({agent, ConstraintKind::Vertex, m.loc(node), -1, level});
  return out;
}

}  // namespace

bool barriers_exclusive(const Mdd& m1, const std::vector<char>& in1, const Mdd& m2, const std::vector<char>& in2,
                        std::size_t max_states) {
  const std::vector<char> reach1 = reaches(m1, in1), reach2 = reaches(m2, in2);
  const int last = std::min(m1.cost(), m2.cost());
  std::vector<std::pair<int, int>> level{{m1.level_begin(0), m2.level_begin(0)}}, next;
  std::size_t states = 0;
  for (int t = 0; t <= last && !level.empty(); ++t) {
    next.clear();
    for (const auto& [n1, n2] : level) {
      // A pair that can no longer reach both barriers proves nothing either way.
      if (!reach1[n1] || !reach2[n2]) continue;
      if (in1[n1] || in2[n2]) return false;  // one at its barrier, the other still able to reach its own
      if (t == last) continue;
      for (const int* c1 = m1.children_begin(n1); c1 != m1.children_end(n1); ++c1)
        for (const int* c2 = m2.children_begin(n2); c2 != m2.children_end(n2); ++c2) {
          const int u1 = m1.loc(*c1), u2 = m2.loc(*c2);
          if (u1 == u2 || (u1 == m2.loc(n2) && u2 == m1.loc(n1))) continue;  // a vertex or swap conflict
          next.push_back({*c1, *c2});
        }
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    states += next.size();
    if (states > max_states) return false;
    std::swap(level, next);
  }
  return true;
}

std::optional<AreaProposal> propose_area(const Grid& g, const Conflict& c, const Mdd& m1, const Mdd& m2) {
  if (m1.empty() || m2.empty() || m1.num_nodes() > kMaxMddNodes || m2.num_nodes() > kMaxMddNodes) return std::nullopt;
  if (!timed_at(m1, c.loc1, c.t) || !timed_at(m2, c.loc1, c.t)) return std::nullopt;
  thread_local CellScratch scratch;
  scratch.fill(m1, m2, g.num_cells());
  std::optional<AreaProposal> out;
  // A single cell is the vertex split itself.
  if (overlap_area(g, c.loc1, scratch) && scratch.area.size() >= 2)
    out = AreaProposal{static_cast<int>(scratch.area.size()), exits(m1, scratch.in_area), exits(m2, scratch.in_area)};
  scratch.clear(m1, m2);
  return out;
}

std::shared_ptr<const AreaConflict> find_area_split(const Grid& g, const Conflict& c, const Path& p1, const Path& p2,
                                                    const Mdd& m1, const Mdd& m2, Cardinality plain) {
  if (plain == Cardinality::Cardinal) return nullptr;
  const std::optional<AreaProposal> proposal = propose_area(g, c, m1, m2);
  if (!proposal) return nullptr;
  const std::vector<char>& x1 = proposal->exits1;
  const std::vector<char>& x2 = proposal->exits2;
  if (!passes(p1, m1, x1) || !passes(p2, m2, x2)) return nullptr;
  const Cardinality cardinality = cardinality_of(mdd_cut_by_nodes(m1, x1), mdd_cut_by_nodes(m2, x2));
  if (static_cast<int>(cardinality) >= static_cast<int>(plain)) return nullptr;  // no better than the vertex split
  if (!barriers_exclusive(m1, x1, m2, x2, kMaxProductStates)) return nullptr;
  auto split = std::make_shared<AreaConflict>();
  split->area = proposal->area;
  split->barriers = {vertex_constraints(c.a1, m1, x1), vertex_constraints(c.a2, m2, x2)};
  split->cardinality = cardinality;
  return split;
}

bool AreaReasoning::classify(Conflict& c, const View&, const MddOf&, const Deadline&) {
  c.reasoning = Reasoning::None;
  c.payload = nullptr;
  return false;
}

void AreaReasoning::upgrade(Conflict& c, const Path& p1, const Path& p2, const Mdd& mdd1, const Mdd& mdd2) const {
  if (c.kind != ConflictKind::Vertex || c.cardinality == Cardinality::Cardinal) return;
  std::shared_ptr<const AreaConflict> split = find_area_split(grid_, c, p1, p2, mdd1, mdd2, c.cardinality);
  if (split == nullptr) return;
  c.reasoning = Reasoning::Area;
  c.cardinality = split->cardinality;
  c.symmetry_size = split->area;
  c.payload = std::move(split);
}

std::optional<ConstraintList> AreaReasoning::split(const Conflict& c, int side, const View&, const Deadline&,
                                                   Profiler&) {
  return static_cast<const AreaConflict&>(*c.payload).barriers.at(side);
}

std::unique_ptr<ReasoningModule> AreaReasoning::for_sub_search() const {
  return std::make_unique<AreaReasoning>(grid_);
}

}  // namespace mlcbs
