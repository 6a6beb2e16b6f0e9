#include "reasoning/corridor_reasoning.hpp"

#include <algorithm>
#include <deque>

#include "core/flat_map.hpp"

namespace mlcbs {

namespace {

constexpr std::size_t kDistanceCells = std::size_t(1) << 23;  // about 32 MB of distance tables at most

int degree(const Grid& g, int v) { return static_cast<int>(g.neighbours_end(v) - g.neighbours_begin(v)); }

// The first time step at which `path` is at `cell` (resting at its end counts); -1 if never.
int first_visit(const Path& path, int cell) {
  for (std::size_t t = 0; t < path.size(); ++t)
    if (path[t] == cell) return static_cast<int>(t);
  return -1;
}

}  // namespace

std::shared_ptr<const std::vector<int>> DistanceCache::get(int target, int banned_from) {
  const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(target)) << 32) |
                            static_cast<std::uint32_t>(banned_from);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = tables_.find(key);
    if (it != tables_.end()) return it->second;
  }
  // Breadth-first from the target over reversed moves, leaving out banned_from -> target.
  auto table = std::make_shared<std::vector<int>>(grid_.num_cells(), Grid::kUnreachable);
  std::vector<int> queue{target};
  (*table)[target] = 0;
  for (std::size_t i = 0; i < queue.size(); ++i) {
    const int u = queue[i];
    for (const int* n = grid_.neighbours_begin(u); n != grid_.neighbours_end(u); ++n) {
      if ((*table)[*n] != Grid::kUnreachable || (u == target && *n == banned_from)) continue;
      (*table)[*n] = (*table)[u] + 1;
      queue.push_back(*n);
    }
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = tables_.find(key);
  if (it != tables_.end()) return it->second;  // another thread was faster
  if (stored_cells_ + table->size() > max_cells_) {  // bounded memory: start afresh
    tables_.clear();
    stored_cells_ = 0;
  }
  stored_cells_ += table->size();
  tables_.emplace(key, table);
  return table;
}

Corridors::Corridors(const Grid& grid)
    : grid_(grid), chain_of_(grid.num_cells(), -1), index_of_(grid.num_cells(), -1), distances_(grid, kDistanceCells) {
  auto inner = [&](int v) { return grid.passable(v) && degree(grid, v) == 2; };
  for (int seed = 0; seed < grid.num_cells(); ++seed) {
    if (!inner(seed) || chain_of_[seed] >= 0) continue;
    // Walk from the seed both ways through cells of degree 2, up to a cell of another degree (or back to the
    // seed: a ring, which has no ends and is left without reasoning).
    std::vector<int> halves[2];
    bool ring = false;
    for (int side = 0; side < 2 && !ring; ++side) {
      int prev = seed, cur = grid.neighbours_begin(seed)[side];
      while (true) {
        if (cur == seed) {
          ring = true;
          break;
        }
        halves[side].push_back(cur);
        if (!inner(cur)) break;
        const int* n = grid.neighbours_begin(cur);
        const int next = n[0] == prev ? n[1] : n[0];
        prev = cur;
        cur = next;
      }
    }
    const int id = static_cast<int>(chains_.size());
    std::vector<int> cells;
    if (ring) {
      cells.push_back(seed);
      cells.insert(cells.end(), halves[0].begin(), halves[0].end());
      for (int v : cells) chain_of_[v] = id;  // marked, with no index: never a corridor
      chains_.emplace_back();
      continue;
    }
    cells.assign(halves[0].rbegin(), halves[0].rend());
    cells.push_back(seed);
    cells.insert(cells.end(), halves[1].begin(), halves[1].end());
    // (A loop hanging off one cell has both ends at that cell: segments of it that do not end there at both ends
    // are corridors all the same.)
    for (std::size_t i = 1; i + 1 < cells.size(); ++i) {
      chain_of_[cells[i]] = id;
      index_of_[cells[i]] = static_cast<int>(i);
    }
    chains_.push_back(std::move(cells));
  }
}

int Corridors::chain_cells() const {
  int n = 0;
  for (const auto& c : chains_) n += c.empty() ? 0 : static_cast<int>(c.size()) - 2;
  return n;
}

std::optional<CorridorSegment> Corridors::find(const Conflict& c, const Path& p1, const Path& p2) const {
  if (c.kind != ConflictKind::Vertex && c.kind != ConflictKind::Edge) return std::nullopt;
  // A cell of the conflict inside a chain, and the time at which each agent is at an inner cell of it there.
  int id, t1, t2;
  if (c.kind == ConflictKind::Vertex) {
    id = chain_of_[c.loc1];
    t1 = t2 = c.t;
  } else {  // a1 moves loc1 -> loc2 arriving at t, a2 loc2 -> loc1
    const bool second = chain_of_[c.loc2] >= 0 && index_of_[c.loc2] >= 0;
    id = second ? chain_of_[c.loc2] : chain_of_[c.loc1];
    t1 = second ? c.t : c.t - 1;
    t2 = second ? c.t - 1 : c.t;
  }
  if (id < 0 || chains_[id].empty()) return std::nullopt;
  const std::vector<int>& cells = chains_[id];
  const int last = static_cast<int>(cells.size()) - 1;
  auto inner = [&](int v) { return chain_of_[v] == id && index_of_[v] >= 0; };
  // Where an agent's stay among the chain's inner cells around time t begins (an end of the chain, or its start
  // inside) and ends (an end, or its goal inside), as chain indices.
  struct Stay {
    int entry, exit;
  };
  auto stay = [&](const Path& p, int t) -> std::optional<Stay> {
    if (t < 0 || !inner(cell_at(p, t))) return std::nullopt;
    const int size = static_cast<int>(p.size());
    int s = std::min(t, size - 1), e = s;
    while (s > 0 && inner(p[s - 1])) --s;
    while (e + 1 < size && inner(p[e + 1])) ++e;
    // The end an agent steps between and inner cell u: index 0 if u is c_1 and the end c_0, else index last (both
    // ends may be one cell, in a loop: then u tells which).
    auto end_index = [&](int v, int u) { return index_of_[u] == 1 && v == cells.front() ? 0 : last; };
    return Stay{s == 0 ? index_of_[p[0]] : end_index(p[s - 1], p[s]),
                e + 1 == size ? index_of_[p.back()] : end_index(p[e + 1], p[e])};
  };
  const auto s1 = stay(p1, t1), s2 = stay(p2, t2);
  if (!s1 || !s2) return std::nullopt;
  const int d1 = (s1->exit > s1->entry) - (s1->exit < s1->entry), d2 = (s2->exit > s2->entry) - (s2->exit < s2->entry);
  if (d1 == 0 || d2 != -d1) return std::nullopt;  // not crossing in opposite directions
  // Orient the chain so that a1 moves up: position(i) is index i seen that way.
  auto position = [&](int i) { return d1 > 0 ? i : last - i; };
  auto cell = [&](int pos) { return cells[d1 > 0 ? pos : last - pos]; };
  const int e1 = position(s2->exit), e2 = position(s1->exit);
  if (e2 - e1 < 2 || cell(e1) == cell(e2)) return std::nullopt;  // (one cell: both ends of a loop)
  // Both starting inside the segment with a1 already ahead of a2 (nearer e2): they need not meet; refused.
  auto inside = [&](int v) { return inner(v) && position(index_of_[v]) > e1 && position(index_of_[v]) < e2; };
  if (inside(p1[0]) && inside(p2[0]) && position(index_of_[p1[0]]) > position(index_of_[p2[0]])) return std::nullopt;
  return CorridorSegment{cell(e1), cell(e2), cell(e1 + 1), cell(e2 - 1), e2 - e1};
}

void Corridors::mark(Conflict& c, const Path& p1, const Path& p2) const {
  if (c.reasoning == Reasoning::None && find(c, p1, p2)) c.reasoning = Reasoning::Corridor;
}

std::optional<CorridorSplit> Corridors::resolve(const Conflict& c, const AgentState& s1, const AgentState& s2,
                                                const Deadline& deadline) {
  const std::optional<CorridorSegment> found = find(c, s1.path, s2.path);
  if (!found) return std::nullopt;
  return split_on(*found, c, s1, s2, deadline);
}

std::optional<CorridorSplit> Corridors::split_on(const CorridorSegment& seg, const Conflict& c, const AgentState& s1,
                                                 const AgentState& s2, const Deadline& deadline) {
  const Path& p1 = s1.path;
  const Path& p2 = s2.path;
  const int k = seg.length;
  // The current first visits: each side must forbid them (and they bound the earliest arrivals from above).
  const int f1 = first_visit(p1, seg.e2), f2 = first_visit(p2, seg.e1);
  if (f1 < 0 || f2 < 0) return std::nullopt;
  // The arrivals under each agent's constraints, memoised; its table is built only when one is searched for.
  std::optional<ConstraintTable> table1, table2;
  auto arrival = [&](const AgentState& s, std::optional<ConstraintTable>& table, int target, int banned_from,
                     int bound) {
    const std::vector<int>& to_target = *distances_.get(target, banned_from);
    return arrivals_.get(s.constraints, s.path[0], target, banned_from, bound, [&](int b) {
      if (!table) table.emplace(s.constraints->table(grid_.width(), s.path.back()));
      return earliest_arrival(grid_, s.path[0], target, banned_from, *table, to_target, b, deadline);
    });
  };
  const int t1 = arrival(s1, table1, seg.e2, -1, f1), t2 = arrival(s2, table2, seg.e1, -1, f2);
  if (f1 > t2 + k || f2 > t1 + k) return std::nullopt;  // T1 <= t2 + k, T2 <= t1 + k: not both forbidden
  // Bypasses: only their arrivals up to t2 + k + 1 (t1 + k + 1) matter.
  const int b1 = arrival(s1, table1, seg.e2, seg.next_to_e2, t2 + k + 1);
  const int b2 = arrival(s2, table2, seg.e1, seg.next_to_e1, t1 + k + 1);
  const int end1 = std::min(t2 + k, b1 - 1), end2 = std::min(t1 + k, b2 - 1);
  if (f1 > end1 || f2 > end2) return std::nullopt;
  return CorridorSplit{seg, {range_constraint(c.a1, seg.e2, 0, end1), range_constraint(c.a2, seg.e1, 0, end2)}};
}

int ArrivalMemo::get(const ConstraintSetPtr& constraints, int start, int target, int banned_from, int bound,
                     const std::function<int(int)>& compute) {
  std::uint64_t key = constraints->hash();
  for (int v : {start, target, banned_from}) key = (key ^ static_cast<std::uint32_t>(v)) * 0x100000001b3ull;
  auto same = [&](const Entry& e) {
    return e.start == start && e.target == target && e.banned_from == banned_from &&
           (e.constraints == constraints || e.constraints->same_as(*constraints));
  };
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(key);
    if (it != entries_.end() && same(it->second)) {
      const Entry& e = it->second;
      if (e.arrival <= e.bound) return e.arrival <= bound ? e.arrival : bound + 1;  // found: exact
      if (bound <= e.bound) return bound + 1;                                      // none by a later bound
    }
  }
  const int arrival = compute(bound);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (entries_.size() >= (std::size_t(1) << 16)) entries_.clear();
  entries_.insert_or_assign(key, Entry{constraints, start, target, banned_from, bound, arrival});
  return arrival;
}

int earliest_arrival(const Grid& grid, int start, int target, int banned_from, const ConstraintTable& table,
                     const std::vector<int>& h, int bound, const Deadline& deadline) {
  if (h[start] >= Grid::kUnreachable || h[start] > bound || table.blocks_vertex(start, 0)) return bound + 1;
  // A* over (cell, time) in order of f = t + h (h is consistent, so the first pop at the target is the earliest),
  // deepest first among equals. Beyond the last constrained time step every (cell, t) has the same future as
  // (cell, t + 1), so the closed list keys on min(t, cap), as the low level does.
  const int cap = table.latest_time() + 1;
  struct Entry {
    int f, t, loc;
  };
  auto worse = [](const Entry& a, const Entry& b) { return a.f != b.f ? a.f > b.f : a.t < b.t; };
  std::vector<Entry> open{{h[start], 0, start}};
  FlatMap closed;
  std::uint64_t expanded = 0;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), worse);
    const Entry e = open.back();
    open.pop_back();
    if (e.loc == target) return e.t;
    if (!closed.insert(vertex_key(e.loc, std::min(e.t, cap)), 1)) continue;
    if ((++expanded & 1023) == 0) deadline.check();
    const int t = e.t + 1;
    auto visit = [&](int to) {
      if (h[to] >= Grid::kUnreachable || t + h[to] > bound) return;
      if (to == target && e.loc == banned_from) return;
      if (table.blocks_vertex(to, t) || (to != e.loc && table.blocks_move(e.loc, to, t))) return;
      if (closed.contains(vertex_key(to, std::min(t, cap)))) return;
      open.push_back({t + h[to], t, to});
      std::push_heap(open.begin(), open.end(), worse);
    };
    visit(e.loc);
    for (const int* n = grid.neighbours_begin(e.loc); n != grid.neighbours_end(e.loc); ++n) visit(*n);
  }
  return bound + 1;
}

Cardinality classify_corridor(const CorridorSplit& split, const Mdd& mdd1, const Mdd& mdd2) {
  const Constraint& r1 = split.side[0];
  const Constraint& r2 = split.side[1];
  const bool first = mdd_visits_during(mdd1, r1.loc, r1.loc2, r1.t);
  const bool second = mdd_visits_during(mdd2, r2.loc, r2.loc2, r2.t);
  return cardinality_of(first, second);
}

std::size_t CorridorMemo::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = k.v1 * 0x9e3779b97f4a7c15ull ^ k.v2;
  for (int v : {k.a1, k.a2, k.kind, k.loc1, k.loc2, k.t}) h = (h ^ static_cast<std::uint32_t>(v)) * 0x100000001b3ull;
  return static_cast<std::size_t>(h ^ (h >> 29));
}

std::optional<CorridorSplit> CorridorMemo::get(const Conflict& c, const AgentState& s1, const AgentState& s2,
                                               const std::function<std::optional<CorridorSplit>()>& compute) {
  const Key key{s1.version, s2.version, c.a1, c.a2, static_cast<int>(c.kind), c.loc1, c.loc2, c.t};
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(key);
    if (it != entries_.end()) return it->second;
  }
  std::optional<CorridorSplit> split = compute();
  const std::lock_guard<std::mutex> lock(mutex_);
  if (entries_.size() >= (std::size_t(1) << 16)) entries_.clear();  // bounded: most entries serve one node
  entries_.emplace(key, split);
  return split;
}

CorridorReasoning::CorridorReasoning(const Grid& grid)
    : ReasoningModule(Reasoning::Corridor), own_corridors_(std::make_unique<Corridors>(grid)), corridors_(*own_corridors_) {}

CorridorReasoning::CorridorReasoning(Corridors& shared) : ReasoningModule(Reasoning::Corridor), corridors_(shared) {}

void CorridorReasoning::mark(std::vector<Conflict>& conflicts, std::size_t from, const PathOf& path_of) const {
  for (std::size_t i = from; i < conflicts.size(); ++i) {
    Conflict& c = conflicts[i];
    if (c.reasoning == Reasoning::None) corridors_.mark(c, path_of(c.a1), path_of(c.a2));  // paths of plain ones only
  }
}

void CorridorReasoning::reclassify(Conflict& c, const Path& p1, const Path& p2) const { corridors_.mark(c, p1, p2); }

std::optional<CorridorSplit> CorridorReasoning::resolve(const Conflict& c, const View& view, const Deadline& deadline) {
  return memo_.get(c, *view[c.a1], *view[c.a2], [&] { return corridors_.resolve(c, *view[c.a1], *view[c.a2], deadline); });
}

bool CorridorReasoning::classify(Conflict& c, const View& view, const MddOf& mdd_of, const Deadline& deadline) {
  if (const auto s = resolve(c, view, deadline)) {
    c.cardinality = classify_corridor(*s, *mdd_of(c.a1), *mdd_of(c.a2));
    c.symmetry_size = s->segment.length;
    return true;
  }
  c.reasoning = Reasoning::None;  // split as a plain conflict here (usefulness, in the header)
  return false;
}

std::optional<ConstraintList> CorridorReasoning::split(const Conflict& c, int side, const View& view,
                                                       const Deadline& deadline, Profiler& profiler) {
  Profiler::Scope timed(profiler, Section::Conflicts);
  if (const auto s = resolve(c, view, deadline)) return ConstraintList{s->side[side]};
  return std::nullopt;
}

std::unique_ptr<ReasoningModule> CorridorReasoning::for_sub_search() const {
  return std::make_unique<CorridorReasoning>(corridors_);
}

}  // namespace mlcbs
