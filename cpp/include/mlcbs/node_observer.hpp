#pragma once
// A hook for recording the search's decisions (data collection): called at every conflict selection with the
// node's conflicts, their features and their O1 scores. The search computes what it passes whether or not its
// own selector needs it, so a recorder can follow any selector (the paper's collection follows O1).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "mlcbs/conflict.hpp"

namespace mlcbs {

struct NodeObservation {
  std::uint64_t node_id;  // generation order in the CT
  int depth, g, h;
  const std::vector<Conflict>* conflicts;
  const Eigen::MatrixXd* raw_features;  // one row per conflict (features.hpp)
  const Eigen::MatrixXd* features;      // normalised per node
  const std::vector<double>* o1_scores; // exact for every conflict (oracle.hpp)
  std::size_t chosen;                   // the conflict the search's selector picked
};

class NodeObserver {
 public:
  virtual ~NodeObserver() = default;
  virtual void observe(const NodeObservation& observation) = 0;
};

}  // namespace mlcbs
