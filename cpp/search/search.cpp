#include "search/search.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <functional>
#include <thread>
#include <optional>
#include <stdexcept>

#include "core/error.hpp"
#include "core/left_to_exit.hpp"
#include "core/memory.hpp"
#include "low_level/cardinality.hpp"
#include "search/node_lookahead.hpp"
#include "selection/node_view.hpp"

namespace mlcbs {

namespace {

constexpr std::size_t kMemoCells = std::size_t(1) << 23;      // about 32 MB of reusable low-level paths

ReasoningModules reasoning_of(const SolverOptions& options, const Grid& grid, const ReasoningModules* enclosing) {
  if (enclosing == nullptr) return make_reasoning(options, grid);
  ReasoningModules modules;
  for (const auto& m : *enclosing)
    if (auto sub = m->for_sub_search()) modules.push_back(std::move(sub));
  return modules;
}

}  // namespace

// Open-list order: lowest f, then fewest conflicts, then the newest node (depth-first among equals).
bool Search::WorseNode::operator()(const CTNode* a, const CTNode* b) const {
  if (a->f() != b->f()) return a->f() > b->f();
  if (a->num_conflicts != b->num_conflicts) return a->num_conflicts > b->num_conflicts;
  return a->id < b->id;
}

Search::Search(const SearchProblem& problem, const SolverOptions& options, const Deadline& deadline, MddCache* mdds,
               NodeObserver* observer, FeatureProvider* features, SearchScratch* scratch,
               const ReasoningModules* enclosing, Heuristic* heuristic)
    : problem_(problem),
      options_(options),
      deadline_(deadline),
      rng_(options.seed),
      selector_(make_selector(*options.selector, options.linear_weights, options.o0_when_cardinals, options.shortlist)),
      own_scratch_(scratch == nullptr ? std::make_unique<SearchScratch>(*problem.grid, static_cast<int>(problem.starts.size()))
                                      : nullptr),
      scratch_(scratch == nullptr ? *own_scratch_ : *scratch),
      astar_(scratch_.astar),
      own_mdds_(mdds == nullptr ? std::make_unique<MddCache>(*problem.grid, kMddCacheNodes) : nullptr),
      mdds_(mdds == nullptr ? own_mdds_.get() : mdds),
      own_heuristic_(heuristic == nullptr ? options.heuristic->instance(options.clusters) : nullptr),
      heuristic_(heuristic != nullptr ? heuristic : own_heuristic_.get()),
      avoid_(scratch_.avoid),
      observer_(observer),
      observer_needs_(observer != nullptr ? observer->needs() : ObserverNeeds{}),
      reasoning_(reasoning_of(options, *problem.grid, enclosing)),
      classify_all_(heuristic_ != nullptr || selector_->needs_cardinality() || observer != nullptr ||
                    std::any_of(reasoning_.begin(), reasoning_.end(), [](const auto& m) { return m->upgrades(); })),
      features_(features),
      threads_(options.threads > 0 ? options.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))),
      memory_limit_mb_(options.memory_limit_mb > 0 ? options.memory_limit_mb : default_memory_limit_mb()) {
  if (!problem.distance_from_start.empty() && options.reuse_lookahead)
    memo_ = std::make_unique<LowLevelMemo>(problem.distance_to_goal, problem.distance_from_start, problem.goals,
                                           kMemoCells);
  for (std::size_t a = 0; a < problem.starts.size(); ++a)
    individual_costs_.push_back((*problem.distance_to_goal[a])[problem.starts[a]]);
  if ((selector_->needs_features() || observer_needs_.features) && features_ == nullptr)
    throw std::logic_error("a search whose selector or observer reads features needs a FeatureProvider");
}

Search::~Search() {
  if (own_scratch_ == nullptr)  // a borrowed table must not keep pointers into this search's nodes
    for (std::size_t a = 0; a < problem_.starts.size(); ++a) avoid_.clear_path(static_cast<int>(a));
}

SolveResult Search::run(bool propagate_timeout) { return *run_until(nullptr, propagate_timeout); }

std::optional<SolveResult> Search::run_until(const std::function<bool()>& pause, bool propagate_timeout) {
  std::optional<Status> status;
  try {
    status = search(pause);
  } catch (const TimeLimitReached&) {
    if (propagate_timeout) throw;
    status = Status::Timeout;
  } catch (const MemoryLimitReached&) {
    if (propagate_timeout) throw;
    status = Status::MemoryLimit;
  } catch (const std::bad_alloc&) {
    status = Status::MemoryLimit;
    nodes_.clear();
  }
  if (!status) return std::nullopt;
  return stop(*status);
}

SolveResult Search::stop(Status status) {
  SolveResult result = std::move(result_);
  result.status = status;
  finish(result);
  return result;
}

std::optional<Status> Search::search(const std::function<bool()>& pause) {
  const int k = static_cast<int>(problem_.starts.size());
  SolveResult& result = result_;
  if (root_ == nullptr) {
    for (int a = 0; a < k; ++a) {
      const int d = (*problem_.distance_to_goal[a])[problem_.starts[a]];
      if (d >= Grid::kUnreachable) return Status::NoSolution;
      result.lower_bound += d;
    }
    root_ = make_root();
    if (root_ == nullptr) return Status::NoSolution;
    stats_.root_cost = root_->g;
    result.lower_bound = std::max(result.lower_bound, root_->g);
    open_.push(root_);
  }
  CTNode* const root = root_;
  while (!open_.empty()) {
    if (pause && pause()) return std::nullopt;
    CTNode* node = open_.top();
    open_.pop();
    result.lower_bound = std::max(result.lower_bound, node->f());  // a deferred node's f is a lower bound too
    if (node->deferred != nullptr) {
      if (build_deferred(*node)) open_.push(node);
      continue;
    }
    if (node->conflicts.empty()) {  // goal test before any heuristic work
      result.cost = node->g;
      for (const AgentState* s : collect_view(*node, k)) result.paths.push_back(s->path);
      return Status::Optimal;
    }
    if (options_.node_limit != 0 && stats_.hl_expanded >= options_.node_limit) return Status::NodeLimit;
    deadline_.check();
    if ((stats_.hl_expanded & 7) == 0 && resident_mb() > memory_limit_mb_) return Status::MemoryLimit;
    std::vector<const AgentState*> view = collect_view(*node, k);
    if (classify_all_) classify(main_worker_, *node, view);
    if (heuristic_ != nullptr && !node->h_computed) {
      const int h = evaluate_heuristic(main_worker_, *node, view);
      node->h_computed = true;
      if (node == root) stats_.root_h = h;
      if (h > node->h) {
        node->h = h;
        if (!open_.empty() && WorseNode{}(node, open_.top())) {  // no longer the best: back into the open list
          open_.push(node);
          continue;
        }
      }
    }
    expand(*node, view);
    if (observer_stopped_) return Status::NodeLimit;
  }
  return Status::NoSolution;  // every branch was infeasible
}

CTNode* Search::make_root() {
  auto root = std::make_unique<CTNode>();
  root->id = stats_.hl_generated++;
  const int k = static_cast<int>(problem_.starts.size());
  root->changed.reserve(static_cast<std::size_t>(k));  // the avoidance table points into it
  // Until the root is kept, a timeout or an unplannable agent destroys it: the table must first forget its paths
  // (a borrowed table outlives this search, and ~Search clears it through them).
  struct ForgetUnlessKept {
    ConflictAvoidanceTable& avoid;
    const CTNode& root;
    bool kept = false;
    ~ForgetUnlessKept() {
      if (!kept)
        for (const AgentState& s : root.changed) avoid.clear_path(s.agent);
    }
  } guard{avoid_, *root};
  for (int a = 0; a < k; ++a) {
    ConstraintSetPtr constraints = problem_.constraints.empty() ? ConstraintSet::empty() : problem_.constraints[a];
    // Each path avoids those planned before it, as a child's replanning avoids the others' paths.
    Path path = problem_.paths.empty() ? plan(main_worker_, a, *constraints, &avoid_, nullptr) : *problem_.paths[a];
    if (path.empty()) return nullptr;
    root->g += path_cost(path);
    root->changed.push_back({a, std::move(path), std::move(constraints), next_version_++});
    avoid_.set_path(a, &root->changed.back().path);
  }
  {
    Profiler::Scope timed(profiler_, Section::Conflicts);
    for (int a = 0; a < k; ++a) {
      deadline_.check();
      for (int b = a + 1; b < k; ++b) find_conflicts(a, root->changed[a].path, b, root->changed[b].path, root->conflicts);
    }
    const ReasoningModule::PathOf path_of = [&](int a) -> const Path& { return root->changed[a].path; };
    for (const auto& m : reasoning_) m->mark(root->conflicts, 0, path_of);
  }
  root->num_conflicts = static_cast<int>(root->conflicts.size());
  guard.kept = true;
  nodes_.push_back(std::move(root));
  return nodes_.back().get();
}

// Feature 67 needs a weight for every conflicting pair; after a bypass some pairs may be new.
void Search::complete_pair_weights(CTNode& node, const std::vector<const AgentState*>& view) {
  if (heuristic_ == nullptr) return;
  for (const Conflict& c : node.conflicts) {
    const auto& pw = node.pair_weights;
    if (std::none_of(pw.begin(), pw.end(), [&](const PairWeight& w) {
          return w.a == std::min(c.a1, c.a2) && w.b == std::max(c.a1, c.a2);
        })) {
      evaluate_heuristic(main_worker_, node, view);
      return;
    }
  }
}

std::size_t Search::choose_conflict(const NodeView& node, Lookahead* lookahead, FeatureSource* features) {
  SelectionContext context{rng_, lookahead, features, &node};
  Profiler::Scope timed(profiler_, lookahead == nullptr ? Section::Conflicts : Section::Oracle);
  return selector_->select(node.node.conflicts, context);
}

// What the search itself does when it first pops a node, done early for a lookahead: classify the child's
// conflicts and compute its heuristic.
void Search::evaluate_child(Worker& w, CTNode& child) {
  child.h_computed = true;
  if (heuristic_ == nullptr) return;  // its h stays the pathmax bound
  const std::vector<const AgentState*> view = collect_view(child, static_cast<int>(problem_.starts.size()));
  classify(w, child, view);
  child.h = std::max(child.h, evaluate_heuristic(w, child, view));
}

void Search::expand(CTNode& node, std::vector<const AgentState*>& view) {
  ++stats_.hl_expanded;
  for (const AgentState* s : view) avoid_.set_path(s->agent, &s->path);
  std::unique_ptr<CTNode> children[2];
  while (true) {
    const NodeView node_view{node, view, *problem_.grid, individual_costs_, deadline_,
                             [this, &view](int a) { return mdd_of(*view[a]); }};
    std::unique_ptr<NodeLookahead> lookahead;
    // A timeout that ends the process leaves the lookahead's children (up to two per conflict) to its exit.
    struct LeftOnUnwind {
      std::unique_ptr<NodeLookahead>& lookahead;
      bool leave;
      ~LeftOnUnwind() {
        if (leave && std::uncaught_exceptions() > 0) detail::leave_to_exit(lookahead);
      }
    } left_on_unwind{lookahead, leave_to_exit_};
    if (selector_->needs_lookahead() || observer_needs_.o1_scores)
      lookahead = std::make_unique<NodeLookahead>(*this, node, view);
    // Recording scores every child: build them all at once, on several threads when there are enough.
    if (observer_needs_.o1_scores && threads_ > 1 && node.conflicts.size() >= 4) {
      Profiler::Scope timed(profiler_, Section::Oracle);
      lookahead->build_all(threads_);
    }
    std::unique_ptr<FeatureSource> features;
    if (selector_->needs_features() || observer_needs_.features)
      features = features_->of(node_view, [this, &node, &view] { complete_pair_weights(node, view); });
    const std::size_t chosen =
        choose_conflict(node_view, selector_->needs_lookahead() ? lookahead.get() : nullptr, features.get());
    if (observer_ != nullptr) {
      Profiler::Scope timed(profiler_, Section::Oracle);
      if (report_selection(*observer_, node_view, observer_needs_.o1_scores ? lookahead.get() : nullptr,
                           observer_needs_.features ? features.get() : nullptr, chosen) == Observed::Stop) {
        observer_stopped_ = true;  // the search loop ends with node_limit; this node is left unexpanded
        return;
      }
    }
    for (int side = 0; side < 2; ++side)
      children[side] =
          lookahead != nullptr ? lookahead->take(chosen, side) : make_child(main_worker_, node, view, node.conflicts[chosen], side);
    const CTNode* bypass = nullptr;
    if (options_.bypass)
      for (const auto& child : children)
        if (child != nullptr && child->g == node.g && child->num_conflicts < node.num_conflicts) bypass = child.get();
    if (bypass == nullptr) {
      if (features_ != nullptr) features_->split_on(node.conflicts[chosen]);
      break;
    }
    // Bypass: adopt the child's equally cheap path with fewer conflicts, keep this node's constraints, and
    // choose again. The child's path is cost-minimal under a superset of this node's constraints.
    // A child may have replanned several agents (and given others only new constraints): every agent whose
    // path changed is adopted. Their own constraint sets are read before node.changed (which `view` points
    // into) is modified.
    ++stats_.bypasses;
    struct Adoption {
      int agent;
      const Path* path;
      ConstraintSetPtr own_constraints;
    };
    std::vector<Adoption> adoptions;
    for (const AgentState& s : bypass->changed)
      if (s.path != view[s.agent]->path) adoptions.push_back({s.agent, &s.path, view[s.agent]->constraints});
    for (const AgentState& s : node.changed) avoid_.clear_path(s.agent);  // their memory is about to change
    for (Adoption& adopted : adoptions) {
      auto mine = std::find_if(node.changed.begin(), node.changed.end(),
                               [&](const AgentState& s) { return s.agent == adopted.agent; });
      if (mine != node.changed.end()) mine->path = *adopted.path, mine->version = next_version_++;
      else node.changed.push_back({adopted.agent, *adopted.path, std::move(adopted.own_constraints), next_version_++});
    }
    node.conflicts = bypass->conflicts;
    // A lookahead may have classified the child's conflicts with its agents' MDDs under the child's extra
    // constraints; under this node's constraints their MDDs can be wider, so they are classified afresh.
    node.num_conflicts = bypass->num_conflicts;
    view = collect_view(node, static_cast<int>(view.size()));
    for (Conflict& c : node.conflicts)
      for (const AgentState& s : bypass->changed)
        if (c.a1 == s.agent || c.a2 == s.agent) reclassify(c, view);
    if (node.conflicts.empty()) {  // the bypass solved it: back to the open list for the goal test
      open_.push(&node);
      return;
    }
    for (const AgentState& s : node.changed) avoid_.set_path(s.agent, &s.path);
    if (classify_all_) classify(main_worker_, node, view);
  }
  const bool defers = std::any_of(std::begin(children), std::end(children),
                                  [](const auto& c) { return c != nullptr && c->deferred != nullptr; });
  for (auto& child : children) {
    if (child == nullptr) continue;
    child->id = stats_.hl_generated++;
    open_.push(child.get());
    nodes_.push_back(std::move(child));
  }
  // No longer needed, unless a deferred child is still to be built from them: free them.
  if (!defers) std::vector<Conflict>().swap(node.conflicts);
}

std::optional<int> Search::deferred_g(const CTNode& parent, const std::vector<const AgentState*>& view,
                                      const Conflict& conflict, int side) const {
  if (observer_ != nullptr) return std::nullopt;  // a recorder scores every child, built (node_observer.hpp)
  const ReasoningModule* m = owner(conflict.reasoning);
  const std::optional<int> rise =
      m != nullptr ? m->split_rise(conflict, side, view) : plain_split_rise(conflict, side, view[conflict.a1]->cost());
  if (!rise) return std::nullopt;
  return parent.g + *rise;
}

std::unique_ptr<CTNode> Search::make_deferred(const CTNode& parent, int g, const Conflict& conflict, int side) const {
  auto child = std::make_unique<CTNode>();
  child->parent = &parent;
  child->depth = parent.depth + 1;
  child->g = g;
  child->h = std::max(0, parent.f() - child->g);
  child->num_conflicts = parent.num_conflicts;  // for the open list's ties until it is built: a guess
  child->deferred = std::make_unique<DeferredSplit>(DeferredSplit{conflict, side});
  return child;
}

bool Search::build_deferred(CTNode& node) {
  const CTNode& parent = *node.parent;
  const std::vector<const AgentState*> view = collect_view(parent, static_cast<int>(problem_.starts.size()));
  for (const AgentState* s : view) avoid_.set_path(s->agent, &s->path);  // the tie-break the parent's expansion had
  std::unique_ptr<CTNode> built = make_child(main_worker_, parent, view, node.deferred->conflict, node.deferred->side);
  node.deferred.reset();
  if (built == nullptr) return false;
  node.g = built->g;
  node.h = built->h;
  node.h_computed = false;
  node.changed = std::move(built->changed);
  node.conflicts = std::move(built->conflicts);
  node.num_conflicts = built->num_conflicts;
  return true;
}

std::unique_ptr<CTNode> Search::make_child(Worker& w, const CTNode& parent, const std::vector<const AgentState*>& view,
                                           const Conflict& conflict, int side, const LowLevelMemo::Versions* versions) {
  deadline_.check();  // a lookahead can build thousands of children without a low-level search (memo hits)
  if ((++children_built_ & 31) == 0 && resident_mb() > memory_limit_mb_) throw MemoryLimitReached{};
  const ConstraintList added = split(w, conflict, side, view);
  auto child = std::make_unique<CTNode>();
  child->parent = &parent;
  child->depth = parent.depth + 1;
  child->g = parent.g;
  std::vector<char> changed(view.size(), 0);  // kConstrained, | kReplanned when its path changed
  const bool reusable = memo_ != nullptr && versions != nullptr;
  for (std::size_t i = 0; i < added.size(); ++i) {
    const int agent = added[i].agent;
    if (changed[agent] != 0) continue;  // its constraints were all added with its first one
    // Every constraint the child gives this agent (one, for every split so far).
    ConstraintSetPtr constraints = view[agent]->constraints;
    int count = 0;
    bool obeyed = true;
    for (std::size_t j = i; j < added.size(); ++j)
      if (added[j].agent == agent) {
        constraints = constraints->with(added[j]);
        obeyed = obeyed && satisfies(view[agent]->path, added[j], problem_.grid->width());
        ++count;
      }
    changed[agent] = kConstrained;
    Path path;
    if (obeyed) {
      // Cost-minimal under fewer constraints and obeys the new ones: still cost-minimal (never so for the
      // constraint a conflict's agent is split by, only for the length constraint of a target split's side 1).
      path = view[agent]->path;
    } else {
      // Reuse is keyed by one added constraint (low_level_memo.hpp).
      const Constraint& constraint = added[i];
      const bool reuse = reusable && count == 1;
      // The low level's closed-list cap (low_level.cpp), part of what makes a stored search repeat itself.
      const int cap = std::max(constraints->constraints().back().t, avoid_.horizon()) + 1;  // sorted by t
      std::optional<Path> reused = reuse ? memo_->find(*view[agent], constraint, view, *versions, cap) : std::nullopt;
      path = reused ? std::move(*reused) : plan(w, agent, *constraints, &avoid_, &view[agent]->path);
      if (path.empty()) return nullptr;
      if (reuse && !reused) memo_->store(*view[agent], constraint, view, *versions, cap, path);
      changed[agent] |= kReplanned;
    }
    child->g += path_cost(path) - view[agent]->cost();
    child->changed.push_back({agent, std::move(path), std::move(constraints), 0});
  }
  child->h = std::max(0, parent.f() - child->g);  // pathmax until its own heuristic is computed
  {
    Profiler::Scope timed(w.profiler, Section::Conflicts);
    // Conflicts between agents not replanned are unchanged, and so is their classification unless an agent got
    // a new constraint (its MDD may be narrower).
    for (const Conflict& c : parent.conflicts)
      if (!((changed[c.a1] | changed[c.a2]) & kReplanned)) {
        child->conflicts.push_back(c);
        if (changed[c.a1] || changed[c.a2]) reclassify(child->conflicts.back(), view);  // their paths are the parent's
      }
    find_replanned_conflicts(changed, view, child->changed, child->conflicts);
  }
  child->num_conflicts = static_cast<int>(child->conflicts.size());
  for (AgentState& s : child->changed) s.version = next_version_++;
  return child;
}

ReasoningModule* Search::owner(Reasoning reasoning) const {
  if (reasoning != Reasoning::None)
    for (const auto& m : reasoning_)
      if (m->owns() == reasoning) return m.get();
  return nullptr;
}

ConstraintList Search::split(Worker& w, const Conflict& conflict, int side, const std::vector<const AgentState*>& view) {
  if (ReasoningModule* m = owner(conflict.reasoning))
    if (std::optional<ConstraintList> list = m->split(conflict, side, view, deadline_, w.profiler)) return std::move(*list);
  return {resolving_constraint(conflict, side)};
}

void Search::reclassify(Conflict& c, const std::vector<const AgentState*>& view) const {
  c.cardinality = Cardinality::Unknown;
  for (const auto& m : reasoning_) m->reclassify(c, view[c.a1]->path, view[c.a2]->path);
}

void Search::find_replanned_conflicts(const std::vector<char>& changed, const std::vector<const AgentState*>& view,
                                      const std::vector<AgentState>& states, std::vector<Conflict>& out) const {
  const std::size_t first = out.size();
  auto replanned = [&](int a) { return (changed[a] & kReplanned) != 0; };
  auto path_of = [&](int a) -> const Path& {  // the child's path
    if (replanned(a))
      for (const AgentState& s : states)
        if (s.agent == a) return s.path;
    return view[a]->path;
  };
  const int k = static_cast<int>(view.size());
  for (int agent = 0; agent < k; ++agent) {
    if (!replanned(agent)) continue;
    const Path& path = path_of(agent);
    for (int other = 0; other < k; ++other) {
      if (other == agent || (replanned(other) && other < agent)) continue;  // a replanned pair once
      if (other < agent) find_conflicts(other, path_of(other), agent, path, out);
      else find_conflicts(agent, path, other, path_of(other), out);
    }
  }
  if (reasoning_.empty()) return;
  const ReasoningModule::PathOf marked_path_of = path_of;  // made once for every module
  for (const auto& m : reasoning_) m->mark(out, first, marked_path_of);
}

void Search::classify(Worker& w, CTNode& node, const std::vector<const AgentState*>& view) {
  Profiler::Scope timed(w.profiler, Section::Conflicts);
  const ReasoningModule::MddOf module_mdd_of = [this, &view](int a) { return mdd_of(*view[a]); };
  std::size_t classified = 0;
  for (Conflict& c : node.conflicts) {
    if (c.cardinality != Cardinality::Unknown) continue;
    if ((++classified & 15) == 0) deadline_.check();  // a node's conflicts may be thousands, each with its MDDs
    ReasoningModule* m = owner(c.reasoning);
    if (m != nullptr && m->classify(c, view, module_mdd_of, deadline_)) continue;
    // A plain conflict, or one its module gave up here.
    const auto mdd1 = mdd_of(*view[c.a1]), mdd2 = mdd_of(*view[c.a2]);
    c.cardinality = mlcbs::classify(c, *mdd1, *mdd2);
    for (const auto& upgrading : reasoning_)
      if (c.reasoning == Reasoning::None) upgrading->upgrade(c, view[c.a1]->path, view[c.a2]->path, *mdd1, *mdd2);
  }
}

int Search::evaluate_heuristic(Worker& w, CTNode& node, const std::vector<const AgentState*>& view) {
  Profiler::Scope timed(w.profiler, Section::Heuristic);
  return heuristic_->evaluate(
      node, view, [&](int a) { return mdd_of(*view[a]); }, [&](const std::vector<int>& agents) { return solve_group(w, view, agents); },
      deadline_);
}

int Search::solve_group(Worker& w, const std::vector<const AgentState*>& view, const std::vector<int>& agents) {
  SearchProblem group{problem_.grid, {}, {}, {}, {}, {}, {}, {}};  // no distances from the start: no lookahead reuse
  for (int a : agents) {
    group.agent_ids.push_back(problem_.agent_ids[a]);
    group.starts.push_back(problem_.starts[a]);
    group.goals.push_back(problem_.goals[a]);
    group.distance_to_goal.push_back(problem_.distance_to_goal[a]);
    group.constraints.push_back(view[a]->constraints);
    group.paths.push_back(&view[a]->path);
  }
  SolverOptions options = options_;
  static const HeuristicType* const cg = &heuristic_type("cg");  // looked up once, not per group
  options.heuristic = cg;
  options.clusters = false;
  options.selector = &default_selector();  // plain O0: no shortlist, no learned options
  options.shortlist = 0;
  options.o0_when_cardinals = false;
  options.bypass = true;
  options.node_limit = static_cast<std::uint64_t>(options_.pair_node_budget);
  options.threads = 1;
  if (w.pair_scratch == nullptr)
    w.pair_scratch = std::make_unique<SearchScratch>(*problem_.grid, static_cast<int>(problem_.starts.size()));
  const SolveResult r = Search(group, options, deadline_, mdds_, nullptr, nullptr, w.pair_scratch.get(), &reasoning_)
                            .run(/*propagate_timeout=*/true);
  return r.status == Status::Optimal ? r.cost : r.lower_bound;
}

std::shared_ptr<const Mdd> Search::mdd_of(const AgentState& state) {
  const int a = state.agent;
  return mdds_->get(problem_.agent_ids[a], problem_.starts[a], problem_.goals[a], state.cost(),
                    *problem_.distance_to_goal[a], state.constraints, deadline_);
}

Path Search::plan(Worker& w, int agent, const ConstraintSet& constraints, const ConflictAvoidanceTable* avoid,
                  const Path* old_path) {
  Profiler::Scope timed(w.profiler, Section::LowLevel);
  const ConstraintTable table = constraints.table(problem_.grid->width(), problem_.goals[agent]);
  ++w.stats.ll_calls;
  const PathRequest request{problem_.starts[agent], problem_.goals[agent], problem_.distance_to_goal[agent], &table,
                            avoid, old_path};
  w.astar.set_safe_intervals(options_.safe_intervals);
  return w.astar.find_path(request, deadline_);
}

Worker& Search::worker(int i) {
  if (i == 0) return main_worker_;
  while (static_cast<int>(extra_workers_.size()) < i) extra_workers_.push_back(std::make_unique<ExtraWorker>(*problem_.grid));
  return extra_workers_[static_cast<std::size_t>(i) - 1]->worker;
}

void Search::finish(SolveResult& result) {
  stats_.ll_expanded = astar_.expanded();
  stats_.ll_generated = astar_.generated();
  for (const auto& extra : extra_workers_) {  // their timers fall inside the oracle's time
    stats_.ll_expanded += extra->astar.expanded();
    stats_.ll_generated += extra->astar.generated();
    stats_.ll_calls += extra->stats.ll_calls;
  }
  if (heuristic_ != nullptr) {
    const HeuristicStats h = heuristic_->stats();
    stats_.pair_searches = h.pair_searches;
    stats_.pair_memo_hits = h.memo_hits;
    stats_.pair_parent_reuses = h.parent_reuses;
  }
  stats_.mdd_builds = mdds_->builds();
  stats_.mdd_hits = mdds_->hits();
  stats_.runtime_s = deadline_.elapsed();
  // Under a CPU budget the split is the wall-clock split scaled to the CPU runtime, each part keeping its share:
  // reading the CPU clock (a system call) at every section change cost a third of some solves.
  const double wall = deadline_.wall_elapsed();
  const double scale = deadline_.clock() == BudgetClock::Cpu && wall > 0 ? stats_.runtime_s / wall : 1.0;
  stats_.low_level_s = scale * profiler_.seconds(Section::LowLevel);
  stats_.heuristic_s = scale * profiler_.seconds(Section::Heuristic);
  stats_.conflicts_s = scale * profiler_.seconds(Section::Conflicts);
  stats_.oracle_s = scale * profiler_.seconds(Section::Oracle);
  stats_.peak_rss_mb = 0;
  if (result.status != Status::Optimal) result.paths.clear();
  result.stats = stats_;
}

}  // namespace mlcbs
