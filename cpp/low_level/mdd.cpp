#include "low_level/mdd.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "core/flat_map.hpp"

namespace mlcbs {

int Mdd::node_at(int t, int cell) const {
  if (t < 0 || t > cost()) return -1;
  int lo = level_begin(t), hi = level_end(t);
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (loc(mid) < cell) lo = mid + 1;
    else hi = mid;
  }
  return lo < level_end(t) && loc(lo) == cell ? lo : -1;
}

int Mdd::width(int t) const {
  if (t < 0 || t > cost()) return 1;
  return level_end(t) - level_begin(t);
}

Mdd MddBuilder::build(int start, int goal, int cost, const std::vector<int>& h, const ConstraintTable& constraints,
                      const Deadline& deadline) {
  // As in the low level: a plain instance for tables of vertex and edge constraints alone.
  return constraints.extended() ? build<true>(start, goal, cost, h, constraints, deadline)
                                : build<false>(start, goal, cost, h, constraints, deadline);
}

template <bool kExtended>
Mdd MddBuilder::build(int start, int goal, int cost, const std::vector<int>& h, const ConstraintTable& constraints,
                      const Deadline& deadline) {
  const int holding = constraints.goal_holding_time();
  auto can_be_at = [&](int v, int t) {
    const bool blocked = kExtended ? constraints.blocks_vertex(v, t) : constraints.blocks_vertex_at(v, t);
    return std::max(h[v], holding - t) <= cost - t && !blocked && (t < cost || v == goal);
  };
  if (cost < 0 || !can_be_at(start, 0)) return Mdd{};
  if (kExtended && (cost > constraints.latest_arrival() || constraints.infeasible())) return Mdd{};
  // With a LengthMoreThan constraint the path must end by a move into the goal (constraints.hpp): the wait at
  // the goal into the last level is left out.
  const bool by_move = kExtended && constraints.arrival_by_move();
  // Forward: the cells reachable at each level without exceeding the cost, all levels back to back in cells_
  // (level t is [level_start_[t], level_start_[t + 1])), and the edges as (parent, child) indices into cells_.
  // Flat scratch arrays kept by the builder: building MDDs is hot in lookaheads, and per-level vectors made it
  // mostly malloc.
  cells_.assign(1, start);
  level_start_.assign({0, 1});
  edges_.clear();
  for (int t = 0; t < cost; ++t) {
    if ((t & 63) == 0) deadline.check();
    const int begin = level_start_[t], end = level_start_[t + 1];
    for (int i = begin; i < end; ++i) {
      const int u = cells_[i];
      auto visit = [&](int v) {
        if (!can_be_at(v, t + 1) || constraints.blocks_move(u, v, t + 1)) return;
        if (by_move && u == goal && v == goal && t + 1 == cost) return;
        if (index_[v] < 0) {
          index_[v] = static_cast<int>(cells_.size());
          cells_.push_back(v);
        }
        edges_.emplace_back(i, index_[v]);
      };
      visit(u);
      for (const int* n = grid_.neighbours_begin(u); n != grid_.neighbours_end(u); ++n) visit(*n);
    }
    for (std::size_t j = end; j < cells_.size(); ++j) index_[cells_[j]] = -1;
    if (static_cast<int>(cells_.size()) == end) return Mdd{};
    level_start_.push_back(static_cast<int>(cells_.size()));
  }
  // Backward: keep the nodes from which the goal at level `cost` (the only cell allowed there) is reachable.
  // Edges of later levels come later in edges_, so one reverse sweep settles each level before the one above.
  alive_.assign(cells_.size(), 0);
  alive_[level_start_[cost]] = 1;
  for (auto e = edges_.rbegin(); e != edges_.rend(); ++e)
    if (alive_[e->second]) alive_[e->first] = 1;
  if (!alive_[0]) return Mdd{};
  // Compact into the flat layout, levels sorted by cell for deterministic iteration, children sorted.
  Mdd mdd;
  new_index_.assign(cells_.size(), -1);
  mdd.level_offset_.reserve(cost + 2);
  mdd.level_offset_.push_back(0);
  for (int t = 0; t <= cost; ++t) {
    order_.clear();
    for (int i = level_start_[t]; i < level_start_[t + 1]; ++i)
      if (alive_[i]) order_.push_back(i);
    std::sort(order_.begin(), order_.end(), [&](int a, int b) { return cells_[a] < cells_[b]; });
    for (int i : order_) {
      new_index_[i] = static_cast<int>(mdd.loc_.size());
      mdd.loc_.push_back(cells_[i]);
    }
    mdd.level_offset_.push_back(static_cast<int>(mdd.loc_.size()));
  }
  const std::size_t nodes = mdd.loc_.size();
  mdd.child_offset_.assign(nodes + 1, 0);  // counts first, then the prefix sums
  for (auto [p, c] : edges_)
    if (new_index_[p] >= 0 && new_index_[c] >= 0) ++mdd.child_offset_[new_index_[p] + 1];
  for (std::size_t i = 0; i < nodes; ++i) mdd.child_offset_[i + 1] += mdd.child_offset_[i];
  mdd.child_.resize(mdd.child_offset_[nodes] + 1);
  order_.assign(mdd.child_offset_.begin(), mdd.child_offset_.end() - 1);  // each node's next free slot
  for (auto [p, c] : edges_)
    if (new_index_[p] >= 0 && new_index_[c] >= 0) mdd.child_[order_[new_index_[p]]++] = new_index_[c];
  for (std::size_t i = 0; i < nodes; ++i)
    std::sort(mdd.child_.begin() + mdd.child_offset_[i], mdd.child_.begin() + mdd.child_offset_[i + 1]);
  mdd.child_.back() = -1;  // keeps children_end() of the last node addressable
  return mdd;
}

bool mdd_cut_by_nodes(const Mdd& m, const std::vector<char>& forbidden) {
  std::vector<char> reached(m.num_nodes(), 0);
  reached[m.level_begin(0)] = !forbidden[m.level_begin(0)];
  for (int level = 0; level < m.cost(); ++level)
    for (int node = m.level_begin(level); node < m.level_end(level); ++node)
      if (reached[node])
        for (const int* c = m.children_begin(node); c != m.children_end(node); ++c) reached[*c] |= !forbidden[*c];
  return !reached[m.level_begin(m.cost())];
}

bool mdd_visits_from(const Mdd& m, int v, int t) { return mdd_visits_during(m, v, t, std::numeric_limits<int>::max()); }

bool mdd_visits_during(const Mdd& m, int v, int from, int to) {
  if (m.empty() || from > to) return false;
  const int cost = m.cost();
  if (m.loc(m.level_begin(cost)) == v && to >= cost) return true;  // its goal: it rests there from its cost on
  if (from > cost) return false;                                  // after its cost it is only at its goal
  // Forward through the nodes that avoid v at the levels of [from, to]: does any path reach the last level?
  auto avoids = [&](int node, int level) { return level < from || level > to || m.loc(node) != v; };
  std::vector<char> reached(m.num_nodes(), 0);
  const int root = m.level_begin(0);
  if (!avoids(root, 0)) return true;
  reached[root] = 1;
  for (int level = 0; level < cost; ++level)
    for (int node = m.level_begin(level); node < m.level_end(level); ++node) {
      if (!reached[node]) continue;
      for (const int* c = m.children_begin(node); c != m.children_end(node); ++c)
        if (avoids(*c, level + 1)) reached[*c] = 1;
    }
  return !reached[m.level_begin(cost)];
}

namespace {

// The states (node of a, node of b) pushed by mdds_dependent's search, each at its time step. A hash set while
// there are few (an independent pair is settled after about one path, and a dense set would cost its clearing);
// past `dense_after`, a bitset per level, indexed by the two nodes' ranks in their levels: a dependent pair's
// search visits the whole product, and a hash set's probes there (a cache miss each) were most of the time of
// a lookahead on game (k = 60, validation seed 2005: half of the run).
class ProductStates {
 public:
  ProductStates(const Mdd& a, const Mdd& b, int last, std::size_t dense_after)
      : a_(a), b_(b), last_(last), dense_after_(dense_after), sparse_(64) {}

  // Marks (x, y) at time t; false if it was marked already.
  bool insert(int x, int y, int t) {
    if (!dense_.empty()) {
      const std::size_t i = index(x, y, t);
      std::uint64_t& word = dense_[i >> 6];
      const std::uint64_t bit = std::uint64_t(1) << (i & 63);
      if (word & bit) return false;
      word |= bit;
      return true;
    }
    if (!sparse_.insert((static_cast<std::uint64_t>(x) << 32) | static_cast<std::uint32_t>(y), 1)) return false;
    if (dense_after_ != kNever) {
      inserted_.push_back({x, y, t});
      if (inserted_.size() > dense_after_) go_dense();
    }
    return true;
  }

 private:
  static constexpr std::size_t kNever = ~std::size_t(0);
  static constexpr std::size_t kMaxDenseBits = std::size_t(1) << 27;  // 16 MB; past it the hash set stays
  struct State {
    int x, y, t;
  };
  // A node's rank in its level at time t; past its cost an MDD stays at its goal node (rank 0).
  static int rank(const Mdd& m, int node, int t) { return t < m.cost() ? node - m.level_begin(t) : 0; }
  std::size_t index(int x, int y, int t) const {
    return offset_[t] + static_cast<std::size_t>(rank(a_, x, t)) * static_cast<std::size_t>(b_.width(t)) +
           static_cast<std::size_t>(rank(b_, y, t));
  }
  void go_dense() {
    // States are pushed at times 0 .. last - 1 (the search stops on reaching the last level).
    offset_.assign(static_cast<std::size_t>(last_) + 1, 0);
    for (int t = 0; t < last_; ++t)
      offset_[t + 1] = offset_[t] + static_cast<std::size_t>(a_.width(t)) * static_cast<std::size_t>(b_.width(t));
    if (offset_.back() > kMaxDenseBits) {
      dense_after_ = kNever;
    } else {
      dense_.assign(offset_.back() / 64 + 1, 0);
      for (const State& s : inserted_) {
        const std::size_t i = index(s.x, s.y, s.t);
        dense_[i >> 6] |= std::uint64_t(1) << (i & 63);
      }
      sparse_.clear();
    }
    std::vector<State>().swap(inserted_);
  }

  const Mdd& a_;
  const Mdd& b_;
  int last_;
  std::size_t dense_after_;
  FlatMap sparse_;
  std::vector<State> inserted_;  // the sparse phase's states with their times, to carry over
  std::vector<std::size_t> offset_;
  std::vector<std::uint64_t> dense_;
};

}  // namespace

bool mdds_dependent(const Mdd& a, const Mdd& b, const Deadline* deadline) {
  return mdds_dependent(a, b, 4096, deadline);
}

bool mdds_dependent(const Mdd& a, const Mdd& b, std::size_t dense_after, const Deadline* deadline) {
  const int last = std::max(a.cost(), b.cost());
  // Depth-first through the product of the two MDDs, stopping at the first conflict-free joint path: when the
  // agents are independent (the common answer) this visits about one path instead of the whole product.
  // A state (node of a, node of b) fixes its time step (an MDD past its cost stays at its goal node), so a
  // state already pushed is never pushed again: it has been, or will be, explored from the stack.
  struct State {
    int x, y, t;
  };
  const int ra = a.level_begin(0), rb = b.level_begin(0);
  if (a.loc(ra) == b.loc(rb)) return true;
  if (last == 0) return false;
  ProductStates seen(a, b, last, dense_after);
  std::vector<State> stack{{ra, rb, 0}};
  seen.insert(ra, rb, 0);
  for (std::size_t popped = 1; !stack.empty(); ++popped) {
    if (deadline != nullptr && (popped & 4095) == 0) deadline->check();
    const State s = stack.back();
    stack.pop_back();
    const int* xa = s.t >= a.cost() ? &s.x : a.children_begin(s.x);
    const int* xe = s.t >= a.cost() ? &s.x + 1 : a.children_end(s.x);
    const int* ya = s.t >= b.cost() ? &s.y : b.children_begin(s.y);
    const int* ye = s.t >= b.cost() ? &s.y + 1 : b.children_end(s.y);
    const int la = a.loc(s.x), lb = b.loc(s.y);
    for (const int* x = xa; x != xe; ++x)
      for (const int* y = ya; y != ye; ++y) {
        const int lx = a.loc(*x), ly = b.loc(*y);
        if (lx == ly || (lx == lb && ly == la)) continue;  // vertex or swap conflict
        if (s.t + 1 == last) return false;                  // both reached the last level without a conflict
        if (seen.insert(*x, *y, s.t + 1)) stack.push_back({*x, *y, s.t + 1});
      }
  }
  return true;
}

bool mdd_keep_compatible(const Mdd& a, std::vector<char>& alive, const Mdd& b, std::size_t max_states,
                         const Deadline* deadline) {
  if (a.empty() || !alive[a.level_begin(0)]) return false;
  const int last = std::max(a.cost(), b.cost());
  // The joint states (node of a, node of b) of time t, dense: rank in a's level times b's width plus rank in b's
  // (an MDD past its cost stays at its goal node, rank 0). Flags per state: 1 reached without a conflict, 2 also
  // reaching the last level.
  std::vector<std::size_t> offset(last + 2, 0);
  for (int t = 0; t <= last; ++t)
    offset[t + 1] = offset[t] + static_cast<std::size_t>(a.width(t)) * static_cast<std::size_t>(b.width(t));
  if (offset[last + 1] > max_states) return false;
  thread_local std::vector<char> flags;
  flags.assign(offset[last + 1], 0);
  auto first = [](const Mdd& m, int t) { return m.level_begin(std::min(t, m.cost())); };
  auto for_each_child = [&](int t, int x, int y, auto&& visit) {
    const int* xa = t >= a.cost() ? &x : a.children_begin(x);
    const int* xe = t >= a.cost() ? &x + 1 : a.children_end(x);
    const int* ya = t >= b.cost() ? &y : b.children_begin(y);
    const int* ye = t >= b.cost() ? &y + 1 : b.children_end(y);
    const int la = a.loc(x), lb = b.loc(y);
    const int fa = first(a, t + 1), fb = first(b, t + 1), wb = b.width(t + 1);
    for (const int* cx = xa; cx != xe; ++cx) {
      if (!alive[*cx]) continue;
      for (const int* cy = ya; cy != ye; ++cy) {
        const int lx = a.loc(*cx), ly = b.loc(*cy);
        if (lx == ly || (lx == lb && ly == la)) continue;  // vertex or swap conflict
        visit(offset[t + 1] + static_cast<std::size_t>(*cx - fa) * wb + (*cy - fb));
      }
    }
  };
  if (a.loc(a.level_begin(0)) != b.loc(b.level_begin(0))) flags[0] = 1;
  for (int t = 0; t < last; ++t) {
    if (deadline != nullptr) deadline->check();
    const int fa = first(a, t), fb = first(b, t), wb = b.width(t);
    for (std::size_t i = offset[t]; i < offset[t + 1]; ++i)
      if (flags[i]) {
        const int r = static_cast<int>(i - offset[t]);
        for_each_child(t, fa + r / wb, fb + r % wb, [&](std::size_t j) { flags[j] = 1; });
      }
  }
  // Backward: the reached states from which the last level is reached (past it both rest at their distinct goals).
  for (std::size_t i = offset[last]; i < offset[last + 1]; ++i)
    if (flags[i]) flags[i] = 2;
  std::vector<char> kept(alive.size(), 0);
  for (int t = last; t >= 0; --t) {
    const int fa = first(a, t), fb = first(b, t), wb = b.width(t);
    for (std::size_t i = offset[t]; i < offset[t + 1]; ++i) {
      if (!flags[i]) continue;
      const int r = static_cast<int>(i - offset[t]);
      const int x = fa + r / wb;
      if (t < last) for_each_child(t, x, fb + r % wb, [&](std::size_t j) {
          if (flags[j] == 2) flags[i] = 2;
        });
      if (flags[i] == 2) kept[x] = 1;
    }
  }
  const bool pruned = kept != alive;
  alive.swap(kept);
  return pruned;
}

std::shared_ptr<const Mdd> MddCache::find(std::uint64_t key, int agent, int cost, const ConstraintSet& constraints) const {
  const auto bucket = entries_.find(key);
  if (bucket != entries_.end())
    for (const Entry& e : bucket->second)
      if (e.agent == agent && e.cost == cost && e.constraints->same_as(constraints)) return e.mdd;
  return nullptr;
}

std::shared_ptr<const Mdd> MddCache::get(int agent, int start, int goal, int cost, const std::vector<int>& h,
                                         const ConstraintSetPtr& constraints, const Deadline& deadline) {
  const std::uint64_t key = constraints->hash() ^ (static_cast<std::uint64_t>(agent) * 0x9E3779B97F4A7C15ULL) ^
                            (static_cast<std::uint64_t>(cost) << 48);
  std::unique_ptr<MddBuilder> builder;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (auto mdd = find(key, agent, cost, *constraints)) {
      ++hits_;
      return mdd;
    }
    ++builds_;
    if (!idle_builders_.empty()) {
      builder = std::move(idle_builders_.back());
      idle_builders_.pop_back();
    }
  }
  if (builder == nullptr) builder = std::make_unique<MddBuilder>(grid_);
  std::shared_ptr<const Mdd> mdd;
  try {
    mdd = std::make_shared<const Mdd>(builder->build(start, goal, cost, h, constraints->table(grid_.width(), goal), deadline));
  } catch (...) {
    const std::lock_guard<std::mutex> lock(mutex_);
    idle_builders_.push_back(std::move(builder));
    throw;
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  idle_builders_.push_back(std::move(builder));
  if (auto stored = find(key, agent, cost, *constraints)) return stored;  // another thread was faster
  if (stored_nodes_ + mdd->num_nodes() > max_nodes_) {  // bounded memory: start afresh
    entries_.clear();
    stored_nodes_ = 0;
  }
  stored_nodes_ += mdd->num_nodes();
  entries_[key].push_back({agent, cost, constraints, mdd});
  return mdd;
}

std::uint64_t MddCache::hits() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

std::uint64_t MddCache::builds() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return builds_;
}

}  // namespace mlcbs
