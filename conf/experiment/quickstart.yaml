# @package _global_
# Quickstart: the paper's method end to end on one map, in minutes on a laptop (mlcbs.experiments.presets.quickstart):
#   mlcbs-experiment experiment=quickstart                [scale=paper: the protocol's collection, 100 instances, 10 min]
# 1. collect: solve `collect.instances` training instances (the protocol's train seeds) following O1 and record
#    their CT nodes (mlcbs.learning.collect; resumable: the folder keeps finished instances);
# 2. merge a training set (at most collect.max_nodes nodes, collect.max_per_instance per instance) and train the
#    ranker (mlcbs.learning.ranker.train, C = collect.C): report.out/model.json;
# 3. compare ML-S (the solver below with the learned model) with that solver (CBSH2) on `instances` evaluation
#    instances (the protocol's evaluation seeds), appending to `results` (resumable);
# 4. print the table and write the tables and plots into report.out (mlcbs.experiments.report).
# The CI test runs it tiny (tests/test_experiment_presets.py).
defaults:
  - override /map: random-20-20-25-v1
  - override /solver: cbsh2

pipeline: quickstart
k: null                   # the protocol's k of the map: 18 on random-20-20-25-v1
instance_set: evaluation
instances: 25             # evaluation instances (the protocol's evaluation seeds)
time_limit: 60
clock: cpu                # CPU seconds: the same result on one core or two, however loaded the machine is
results: ${report.out}/runs.csv
collect:
  instances: null         # training instances: the protocol's 30 train seeds
  time_limit: 20          # per training instance (the protocol's: 60 s)
  max_nodes_per_instance: 500   # (the protocol's: 2,000)
  max_nodes: null         # the training set: the protocol's ML-S sample, 5,000 nodes, 500 per instance at most
  max_per_instance: null
  data: ${report.out}/data
report:
  out: results/quickstart
