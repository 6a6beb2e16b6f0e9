#include "mlcbs/cbs.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <memory>
#include <queue>

#include "mlcbs/conflict_avoidance.hpp"
#include "mlcbs/conflict_selector.hpp"
#include "mlcbs/ct_node.hpp"
#include "mlcbs/deadline.hpp"
#include "mlcbs/error.hpp"
#include "mlcbs/low_level.hpp"
#include "mlcbs/rng.hpp"

namespace mlcbs {

const char* status_name(Status status) {
  switch (status) {
    case Status::Optimal: return "optimal";
    case Status::Timeout: return "timeout";
    case Status::NodeLimit: return "node_limit";
    case Status::MemoryLimit: return "memory_limit";
    case Status::NoSolution: return "no_solution";
  }
  return "?";
}

std::vector<std::pair<std::string, double>> SolverStats::named() const {
  const double other = std::max(0.0, runtime_s - low_level_s - conflicts_s);
  return {{"root_cost", root_cost},
          {"hl_expanded", static_cast<double>(hl_expanded)},
          {"hl_generated", static_cast<double>(hl_generated)},
          {"ll_expanded", static_cast<double>(ll_expanded)},
          {"runtime_s", runtime_s},
          {"peak_rss_mb", peak_rss_mb},
          {"ll_calls", static_cast<double>(ll_calls)},
          {"ll_generated", static_cast<double>(ll_generated)},
          {"time_low_level_s", low_level_s},
          {"time_conflicts_s", conflicts_s},
          {"time_other_s", other}};
}

namespace {

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

// Open-list order: lowest f, then fewest conflicts, then the newest node (depth-first among equals).
struct WorseNode {
  bool operator()(const CTNode* a, const CTNode* b) const {
    if (a->f() != b->f()) return a->f() > b->f();
    if (a->num_conflicts != b->num_conflicts) return a->num_conflicts > b->num_conflicts;
    return a->id < b->id;
  }
};

class Search {
 public:
  Search(const Instance& instance, const SolverOptions& options)
      : instance_(instance),
        options_(options),
        deadline_(options.time_limit_s),
        rng_(options.seed),
        selector_(make_selector(options.selector)),
        astar_(instance.grid()) {
    if (!(options.time_limit_s > 0)) throw InputError("", 0, "time limit must be positive");
  }

  SolveResult run() {
    SolveResult result;
    try {
      result.status = search(result);
    } catch (const TimeLimitReached&) {
      result.status = Status::Timeout;
    }
    finish(result);
    return result;
  }

 private:
  Status search(SolveResult& result) {
    const int k = instance_.num_agents();
    distance_to_goal_.reserve(k);
    for (int a = 0; a < k; ++a) {
      distance_to_goal_.push_back(instance_.grid().distances_from(instance_.goal(a)));
      const int d = distance_to_goal_[a][instance_.start(a)];
      if (d >= Grid::kUnreachable) return Status::NoSolution;
      result.lower_bound += d;
    }
    CTNode* root = make_root();
    if (root == nullptr) return Status::NoSolution;
    stats_.root_cost = root->g;
    open_.push(root);
    while (!open_.empty()) {
      CTNode* node = open_.top();
      open_.pop();
      result.lower_bound = std::max(result.lower_bound, node->f());
      if (node->conflicts.empty()) {
        result.cost = node->g;
        std::vector<const Path*> paths = collect_paths(*node, k);
        for (const Path* p : paths) result.paths.push_back(*p);
        return Status::Optimal;
      }
      if (options_.node_limit != 0 && stats_.hl_expanded >= options_.node_limit) return Status::NodeLimit;
      deadline_.check();
      expand(*node);
    }
    return Status::NoSolution;  // every branch was infeasible
  }

  CTNode* make_root() {
    auto root = std::make_unique<CTNode>();
    root->id = stats_.hl_generated++;
    const int k = instance_.num_agents();
    for (int a = 0; a < k; ++a) {
      Path path = plan(*root, a, nullptr, nullptr);
      if (path.empty()) return nullptr;
      root->g += path_cost(path);
      root->new_paths.emplace_back(a, std::move(path));
    }
    ScopedTimer timer(stats_.conflicts_s);
    for (int a = 0; a < k; ++a)
      for (int b = a + 1; b < k; ++b)
        find_conflicts(a, root->new_paths[a].second, b, root->new_paths[b].second, root->conflicts);
    root->num_conflicts = static_cast<int>(root->conflicts.size());
    nodes_.push_back(std::move(root));
    return nodes_.back().get();
  }

  void expand(CTNode& node) {
    ++stats_.hl_expanded;
    Conflict conflict;
    {
      ScopedTimer timer(stats_.conflicts_s);
      SelectionContext context{rng_};
      conflict = node.conflicts[selector_->select(node.conflicts, context)];
    }
    const std::vector<const Path*> paths = collect_paths(node, instance_.num_agents());
    const ConflictAvoidanceTable avoid(instance_.grid().width(), paths);
    for (int side = 0; side < 2; ++side) {
      std::unique_ptr<CTNode> child = make_child(node, paths, avoid, conflict, side);
      if (child == nullptr) continue;
      open_.push(child.get());
      nodes_.push_back(std::move(child));
    }
    std::vector<Conflict>().swap(node.conflicts);  // no longer needed: free it
  }

  // The child that forbids side `side` its part in `conflict`, or null when that agent has no path left.
  std::unique_ptr<CTNode> make_child(const CTNode& parent, const std::vector<const Path*>& paths,
                                     const ConflictAvoidanceTable& avoid, const Conflict& conflict, int side) {
    auto child = std::make_unique<CTNode>();
    child->parent = &parent;
    child->depth = parent.depth + 1;
    child->constraints.push_back(resolving_constraint(conflict, side));
    const int agent = child->constraints.back().agent;
    Path path = plan(*child, agent, &avoid, paths[agent]);
    if (path.empty()) return nullptr;
    child->id = stats_.hl_generated++;
    child->g = parent.g - path_cost(*paths[agent]) + path_cost(path);

    ScopedTimer timer(stats_.conflicts_s);
    for (const Conflict& c : parent.conflicts)
      if (c.a1 != agent && c.a2 != agent) child->conflicts.push_back(c);
    for (int other = 0; other < instance_.num_agents(); ++other) {
      if (other == agent) continue;
      if (other < agent) find_conflicts(other, *paths[other], agent, path, child->conflicts);
      else find_conflicts(agent, path, other, *paths[other], child->conflicts);
    }
    child->num_conflicts = static_cast<int>(child->conflicts.size());
    child->new_paths.emplace_back(agent, std::move(path));
    return child;
  }

  Path plan(const CTNode& node, int agent, const ConflictAvoidanceTable* avoid, const Path* old_path) {
    ScopedTimer timer(stats_.low_level_s);
    const ConstraintTable constraints =
        collect_constraints(node, agent, instance_.grid().width(), instance_.goal(agent));
    ++stats_.ll_calls;
    PathRequest request{instance_.start(agent), instance_.goal(agent), &distance_to_goal_[agent], &constraints,
                        avoid, old_path};
    return astar_.find_path(request, deadline_);
  }

  void finish(SolveResult& result) {
    stats_.ll_expanded = astar_.expanded();
    stats_.ll_generated = astar_.generated();
    stats_.runtime_s = deadline_.elapsed();
    stats_.peak_rss_mb = peak_rss_mb();
    if (result.status != Status::Optimal) result.paths.clear();
    result.stats = stats_;
  }

  const Instance& instance_;
  SolverOptions options_;
  Deadline deadline_;
  Rng rng_;
  std::unique_ptr<ConflictSelector> selector_;
  SpaceTimeAStar astar_;
  std::vector<std::vector<int>> distance_to_goal_;
  std::vector<std::unique_ptr<CTNode>> nodes_;
  std::priority_queue<CTNode*, std::vector<CTNode*>, WorseNode> open_;
  SolverStats stats_;
};

}  // namespace

SolveResult solve(const Instance& instance, const SolverOptions& options) { return Search(instance, options).run(); }

}  // namespace mlcbs
