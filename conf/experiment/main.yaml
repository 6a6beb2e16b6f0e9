# @package _global_
# Table 3 of the paper: CBSH2, ML-S and ML-O on the six maps over a grid of k per map, on the protocol's
# evaluation instances (mlcbs.protocol: seeded random instances; beyond its 25 seeds, the following ones).
#   mlcbs-experiment -m experiment=main [scale=paper] [hydra/launcher=joblib|slurm]
# Default (scale=small): 20 instances per (map, k), three k per map, 60 s on all six maps. scale=paper: 100
# instances, 10 min (60 min on city and game), the k of the paper's full table (its Table 5, the figures).
# Shipped models: ML-S and ML-O of the six maps; a map without its model stops the sweep at once, naming it.
#
# The small grid has three k per map, chosen by measurement to take CBSH2's success at 60 s from about 90% down to
# about 20% (docs/reproducing.md). On maze and game that is below the paper's range, where nothing solves
# in 60 s.
defaults:
  - override /solver: cbsh2

k: null
instance: 0
instance_set: evaluation
instances: 20
time_limit: 60
clock: cpu          # CPU seconds: the figures do not depend on what else the machine runs
results: results/main/runs.csv
report:
  out: ${folder_of:${results}}   # the results file's folder: results=X/runs.csv reports into X/
hydra:
  sweeper:
    params:
      solver: cbsh2,ml-s,ml-o
      instance: range(0,${instances})
    grid:
      small:
        - {map: warehouse-31x79, k: "30,40,48"}     # paper's range 30..54
        - {map: room-32-32-4, k: "22,26,30"}        # 20..34
        - {map: maze-128-128-2, k: "15,17,20"}      # paper 30..46, where nothing solves in 60 s (below)
        - {map: random-20-20-25-v1, k: "18,22,26"}  # 17..29
        - {map: Paris_1_256, k: "180,220,260"}      # 170..290
        - {map: lak503d, k: "35,45,55"}             # 95..130, where nothing solves in 60 s (below)
      paper:                                        # the k of the paper's full table
        - {map: warehouse-31x79, k: "range(30,55,3)"}
        - {map: room-32-32-4, k: "range(20,35,2)"}
        - {map: maze-128-128-2, k: "range(30,47,2)"}
        - {map: random-20-20-25-v1, k: "range(17,30)"}
        - {map: Paris_1_256, k: "range(170,291,10)"}
        - {map: lak503d, k: "range(95,131,5)"}
