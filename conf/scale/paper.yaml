# @package _global_
# The paper's scale (Section 6): 100 instances per (map, k), 10 min per solve, 60 min on the two largest maps
# (city and game), the paper's k values where a preset has a grid per scale, and the protocol's collection
# and training set for the quickstart (null: mlcbs.protocol's values).
scale: paper
instances: 100
time_limit: 600
time_limit_by_map:
  Paris_1_256: 3600
  lak503d: 3600
collect:
  instances: null
  time_limit: null
  max_nodes_per_instance: null
  max_nodes: null
  max_per_instance: null
