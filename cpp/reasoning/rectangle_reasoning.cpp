#include "reasoning/rectangle_reasoning.hpp"

#include <algorithm>
#include <tuple>
#include <vector>

namespace mlcbs {

namespace {

// A state of a path in the frame of one diagonal direction: normalised coordinates x' = sx * x, y' = sy * y.
struct Anchor {
  int x, y;  // normalised
  int t;
};

struct Frame {
  int sx, sy;
};

// The anchors of one agent in a frame: the MDD singletons of the stretch of its path around the conflict time t
// that lies in the conflict's layer (phi = tau), split at t into the earlier (starts) and the later (goals); and
// every position of the stretch up to t (entries), singleton or not, for rectangles whose entry the MDDs verify.
struct Anchors {
  std::vector<Anchor> starts, goals, entries;
};

// At most this many anchors of each list are tried (evenly spread, keeping both ends): a long straight stretch of
// singletons (a corridor) would otherwise make the pairs of goals quadratic in its length.
constexpr std::size_t kMaxAnchors = 48;

void thin(std::vector<Anchor>& v) {
  if (v.size() <= kMaxAnchors) return;
  std::vector<Anchor> kept;
  for (std::size_t i = 0; i < kMaxAnchors; ++i) kept.push_back(v[i * (v.size() - 1) / (kMaxAnchors - 1)]);
  v.swap(kept);
}

Anchors anchors_of(const Grid& g, const Path& p, const Mdd& m, int t, Frame f) {
  const int cost = path_cost(p);
  auto at = [&](int time) { return Anchor{f.sx * g.x(p[time]), f.sy * g.y(p[time]), time}; };
  auto phi = [&](int time) {
    const Anchor a = at(time);
    return time - a.x - a.y;
  };
  const int tau = phi(t);
  Anchors out;
  int lo = t, hi = t;
  while (lo > 0 && phi(lo - 1) == tau) --lo;
  while (hi < cost && phi(hi + 1) == tau) ++hi;
  for (int time = lo; time <= t; ++time) {
    if (m.width(time) == 1) out.starts.push_back(at(time));
    out.entries.push_back(at(time));
  }
  for (int time = t; time <= hi; ++time)
    if (m.width(time) == 1 || time == t) out.goals.push_back(at(time));  // the conflict's cell may be Rg itself
  thin(out.starts);
  thin(out.goals);
  thin(out.entries);
  return out;
}

// MDD nodes (up to the barrier's last level) a verified entry may pass over: beyond, its candidates are skipped.
constexpr int kMaxVerifiedNodes = 20000;

// Whether every path of the MDD from its root to a target node passes a node inside (a target node that is inside
// passes it itself). `is_target(node)`, `inside(node, level)`; the targets are at levels up to `last`.
template <class IsTarget, class Inside>
bool every_path_passes(const Mdd& m, const IsTarget& is_target, int last, const Inside& inside) {
  std::vector<char> reached(m.num_nodes(), 0);
  for (int level = 0; level <= std::min(last, m.cost()); ++level)
    for (int node = m.level_begin(level); node < m.level_end(level); ++node) {
      if (level == 0) reached[node] = 1;
      if (!reached[node] || inside(node, level)) continue;
      if (is_target(node)) return false;
      if (level < m.cost())
        for (const int* c = m.children_begin(node); c != m.children_end(node); ++c) reached[*c] = 1;
    }
  return true;
}

// One candidate rectangle: a frame, which agent crosses horizontally (h: 0 for a1, 1 for a2), the anchors that
// give Rs, and Rg.
struct Candidate {
  int frame, h;
  Anchor start_h, start_v;
  int x1, y1;  // Rg, normalised
  int geometric_class;  // 2: both later anchors beyond the barriers (cardinal), 1: one, 0: none
  int area;
  bool verify_entry;  // the starts are path positions, not MDD singletons: the MDDs must confirm the entry
};

// The barrier of agent `agent` along the cells (x', y') of `cells` (in increasing time), at their layer times,
// keeping the states that are MDD nodes at a time >= `from`; consecutive kept cells make one Barrier constraint.
// Marks the kept nodes in `forbidden` (sized to the MDD).
ConstraintList barrier(const Grid& g, int agent, const Mdd& m, int tau, int from, Frame f,
                       const std::vector<std::pair<int, int>>& cells, std::vector<char>& forbidden) {
  ConstraintList out;
  forbidden.assign(m.num_nodes(), 0);
  int first = -1, last = -1, last_t = -1;
  auto close = [&]() {
    if (first >= 0) out.push_back({agent, ConstraintKind::Barrier, first, last, last_t});
    first = -1;
  };
  for (const auto& [xn, yn] : cells) {
    const int x = f.sx * xn, y = f.sy * yn;
    const int time = tau + xn + yn;
    const int cell = g.in_bounds(x, y) ? g.id(x, y) : -1;
    const int node = cell >= 0 && g.passable(cell) && time >= from ? m.node_at(time, cell) : -1;
    if (node < 0) {
      close();
      continue;
    }
    forbidden[node] = 1;
    if (first < 0) first = cell;
    last = cell, last_t = time;
  }
  close();
  return out;
}

}  // namespace

bool mdd_cut_by(const Mdd& m, const ConstraintList& barriers, int width) {
  if (m.empty()) return true;
  std::vector<char> forbidden(m.num_nodes(), 0);
  const int goal = m.loc(m.level_begin(m.cost()));
  bool at_rest = false;  // after its cost every path rests at the goal
  for (const Constraint& b : barriers)
    for_each_barrier_state(b, width, [&](int cell, int time) {
      if (time > m.cost()) at_rest = at_rest || cell == goal;
      const int node = m.node_at(time, cell);
      if (node >= 0) forbidden[node] = 1;
    });
  return at_rest || mdd_cut_by_nodes(m, forbidden);
}

std::shared_ptr<const RectangleConflict> find_rectangle(const Grid& g, const Conflict& c, const Path& p1,
                                                        const Path& p2, const Mdd& m1, const Mdd& m2,
                                                        Cardinality plain) {
  if (c.kind != ConflictKind::Vertex || m1.empty() || m2.empty()) return nullptr;
  if (c.t >= path_cost(p1) || c.t >= path_cost(p2) || c.t > m1.cost() || c.t > m2.cost()) return nullptr;
  const Path* paths[2] = {&p1, &p2};
  const Mdd* mdds[2] = {&m1, &m2};
  const int agents[2] = {c.a1, c.a2};
  static constexpr Frame kFrames[4] = {{1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  const int vx = g.x(c.loc1), vy = g.y(c.loc1);

  // The best few distinct candidates of each kind (singleton starts, verified starts), best first by class then
  // area; among equals the first found (the enumeration order below), so the choice is deterministic.
  constexpr std::size_t kKept[2] = {8, 2};  // each verified one costs two more passes over the MDDs
  std::vector<Candidate> kept[2];
  auto offer = [&](const Candidate& k) {
    std::vector<Candidate>& list = kept[k.verify_entry];
    for (const Candidate& o : list)
      if (o.frame == k.frame && o.h == k.h && o.x1 == k.x1 && o.y1 == k.y1 && o.start_h.t == k.start_h.t &&
          o.start_v.t == k.start_v.t)
        return;
    auto worse = [&](const Candidate& o) {
      return std::make_pair(o.geometric_class, o.area) < std::make_pair(k.geometric_class, k.area);
    };
    const auto at = std::find_if(list.begin(), list.end(), worse);
    if (at == list.end() && list.size() >= kKept[k.verify_entry]) return;
    list.insert(at, k);
    if (list.size() > kKept[k.verify_entry]) list.pop_back();
  };
  // Starts s_h, s_v with s_h.x' <= s_v.x' and s_v.y' <= s_h.y', each s_h with its earliest s_v (the farthest back
  // Rs, so the longest barriers): of singletons, the earliest s_h that has one; of path positions, `count` of them
  // spread from the earliest s_h to the latest (far back the MDDs are wide, and the MDDs may not confirm the entry).
  auto start_pairs = [](const std::vector<Anchor>& hs, const std::vector<Anchor>& vs, std::size_t count) {
    std::vector<std::pair<Anchor, Anchor>> all;
    for (const Anchor& s : hs) {
      if (count == 1 && !all.empty()) break;
      for (const Anchor& u : vs)
        if (s.x <= u.x && u.y <= s.y) {
          all.emplace_back(s, u);
          break;
        }
    }
    if (all.size() <= count) return all;
    std::vector<std::pair<Anchor, Anchor>> spread;
    for (std::size_t i = 0; i < count; ++i) spread.push_back(all[count == 1 ? 0 : i * (all.size() - 1) / (count - 1)]);
    return spread;
  };
  constexpr std::size_t kVerifiedStarts = 6;
  for (int fi = 0; fi < 4; ++fi) {
    const Frame f = kFrames[fi];
    const Anchors a[2] = {anchors_of(g, p1, m1, c.t, f), anchors_of(g, p2, m2, c.t, f)};
    for (int h = 0; h < 2; ++h) {
      const Anchors& ah = a[h];
      const Anchors& av = a[1 - h];
      // The distinct Rg of the later anchors' pairs, each with the class of its first pair (in that order).
      struct Rg {
        int x1, y1, geometric_class;
      };
      std::vector<Rg> rgs;
      for (const Anchor& gh : ah.goals)
        for (const Anchor& gv : av.goals) {
          const int x1 = std::min(gh.x, gv.x), y1 = std::min(gh.y, gv.y);
          if (std::none_of(rgs.begin(), rgs.end(), [&](const Rg& r) { return r.x1 == x1 && r.y1 == y1; }))
            rgs.push_back({x1, y1, (gh.y <= gv.y) + (gv.x <= gh.x)});
        }
      auto offer_goals = [&](const Anchor& sh, const Anchor& sv, bool verify) {
        const int x0 = sv.x, y0 = sh.y;
        for (const Rg& r : rgs) {
          const int area = (r.x1 - x0 + 1) * (r.y1 - y0 + 1);
          if (r.x1 < x0 || r.y1 < y0 || area < 2) continue;
          offer({fi, h, sh, sv, r.x1, r.y1, r.geometric_class, area, verify});
        }
      };
      for (const auto& [sh, sv] : start_pairs(ah.starts, av.starts, 1)) offer_goals(sh, sv, false);
      for (const auto& [sh, sv] : start_pairs(ah.entries, av.entries, kVerifiedStarts)) offer_goals(sh, sv, true);
    }
  }
  // Each kept candidate is checked on the MDDs; the best by exact class, then area, is kept. Verified starts only when
  // the singletons give no rectangle.
  std::shared_ptr<RectangleConflict> best;
  std::vector<char> forbidden;
  for (const std::vector<Candidate>& list : kept)
    for (const Candidate& k : list) {
      if (best != nullptr && (best->cardinality == Cardinality::Cardinal || k.verify_entry)) break;
      const Frame f = kFrames[k.frame];
      const int h = k.h, v = 1 - h;
      const int tau = c.t - f.sx * vx - f.sy * vy;
      const int x0 = k.start_v.x, y0 = k.start_h.y;
      std::vector<std::pair<int, int>> column, row;  // h's barrier: column x1, rows y0..y1; v's: row y1, x0..x1
      for (int y = y0; y <= k.y1; ++y) column.emplace_back(k.x1, y);
      for (int x = x0; x <= k.x1; ++x) row.emplace_back(x, k.y1);
      // A verified entry: every MDD path of h to its barrier passes the rectangle's entry side (in the layer, left of
      // x0 in its rows), and every one of v to its barrier passes v's (above y0 in its columns); see the header.
      auto entry = [&](const Mdd& m, bool of_h) {
        return [&m, &f, &g, &k, tau, x0, y0, of_h](int node, int time) {
          const int xn = f.sx * g.x(m.loc(node)), yn = f.sy * g.y(m.loc(node));
          if (time - xn - yn != tau) return false;  // not in the layer
          return of_h ? xn <= x0 && y0 <= yn && yn <= k.y1 : yn <= y0 && x0 <= xn && xn <= k.x1;
        };
      };
      auto is_barrier = [&forbidden](int node) { return forbidden[node] != 0; };
      // The barriers' last layer times: h's at (x1, y1), v's too.
      const int last = tau + k.x1 + k.y1;
      auto affordable = [&](const Mdd& m) { return m.level_end(std::min(last, m.cost())) <= kMaxVerifiedNodes; };
      if (k.verify_entry && !(affordable(*mdds[h]) && affordable(*mdds[v]))) continue;
      auto rect = std::make_shared<RectangleConflict>();
      bool cuts[2];
      rect->barriers[h] = barrier(g, agents[h], *mdds[h], tau, k.start_h.t, f, column, forbidden);
      if (k.verify_entry && !every_path_passes(*mdds[h], is_barrier, last, entry(*mdds[h], true))) continue;
      cuts[h] = mdd_cut_by_nodes(*mdds[h], forbidden);
      rect->barriers[v] = barrier(g, agents[v], *mdds[v], tau, k.start_v.t, f, row, forbidden);
      if (k.verify_entry && !every_path_passes(*mdds[v], is_barrier, last, entry(*mdds[v], false))) continue;
      cuts[v] = mdd_cut_by_nodes(*mdds[v], forbidden);
      // Both children must exclude the node's paths.
      bool blocked = true;
      for (int i = 0; i < 2; ++i)
        blocked = blocked && std::any_of(rect->barriers[i].begin(), rect->barriers[i].end(), [&](const Constraint& b) {
                    return !satisfies(*paths[i], b, g.width());
                  });
      if (!blocked) continue;
      rect->cardinality = cardinality_of(cuts[0], cuts[1]);
      rect->verified_entry = k.verify_entry;
      rect->rs_x = f.sx * x0, rect->rs_y = f.sy * y0, rect->rg_x = f.sx * k.x1, rect->rg_y = f.sy * k.y1;
      if (best == nullptr ||
          std::make_pair(-static_cast<int>(rect->cardinality), rect->area()) >
              std::make_pair(-static_cast<int>(best->cardinality), best->area()))
        best = rect;
    }
  // Only when at least as good as the vertex split (Cardinal < SemiCardinal < NonCardinal in the enum).
  if (best == nullptr || static_cast<int>(best->cardinality) > static_cast<int>(plain)) return nullptr;
  return best;
}

bool RectangleReasoning::classify(Conflict& c, const View&, const MddOf&, const Deadline&) {
  c.reasoning = Reasoning::None;
  c.payload = nullptr;
  return false;
}

void RectangleReasoning::upgrade(Conflict& c, const Path& p1, const Path& p2, const Mdd& mdd1, const Mdd& mdd2) const {
  // Not a cardinal vertex conflict: its vertex split raises both costs already (candidates, in the header).
  if (c.kind != ConflictKind::Vertex || c.cardinality == Cardinality::Cardinal) return;
  std::shared_ptr<const RectangleConflict> rectangle = find_rectangle(grid_, c, p1, p2, mdd1, mdd2, c.cardinality);
  if (rectangle == nullptr) return;
  c.reasoning = Reasoning::Rectangle;
  c.cardinality = rectangle->cardinality;
  c.symmetry_size = rectangle->area();
  c.payload = std::move(rectangle);
}

std::optional<ConstraintList> RectangleReasoning::split(const Conflict& c, int side, const View&, const Deadline&,
                                                        Profiler&) {
  return rectangle_split(c, side);
}

std::unique_ptr<ReasoningModule> RectangleReasoning::for_sub_search() const {
  return std::make_unique<RectangleReasoning>(grid_);
}

}  // namespace mlcbs
