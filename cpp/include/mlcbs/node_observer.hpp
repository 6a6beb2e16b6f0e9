#pragma once
// A hook for recording the search's decisions (data collection): called at every conflict selection with the
// node's conflicts, their features and their O1 scores, and a read-only view of the node. The search computes what
// it passes whether or not its own selector needs it, so a recorder can follow any selector (the paper's collection
// follows O1).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "mlcbs/conflict.hpp"
#include "mlcbs/conflict_selector.hpp"
#include "mlcbs/node_features.hpp"
#include "mlcbs/node_view.hpp"

namespace mlcbs {

struct NodeObservation {
  std::uint64_t node_id;  // generation order in the CT
  int depth, g, h;
  const std::vector<Conflict>* conflicts;
  const Eigen::MatrixXd* raw_features;  // one row per conflict (features.hpp)
  const Eigen::MatrixXd* features;      // normalised per node
  const std::vector<double>* o1_scores; // exact for every conflict (oracle.hpp)
  std::size_t chosen;                   // the conflict the search's selector picked
  const NodeView* node;                 // the node itself, read-only, for what the fields above do not say
};

class NodeObserver {
 public:
  virtual ~NodeObserver() = default;
  virtual void observe(const NodeObservation& observation) = 0;
};

// Tells `observer` of the selection of conflict `chosen` at `node`: its features and the conflicts' exact O1 scores,
// from the children `lookahead` builds (the search charges this to the oracle's time).
void report_selection(NodeObserver& observer, const NodeView& node, Lookahead& lookahead, NodeFeatures& features,
                      std::size_t chosen);

}  // namespace mlcbs
