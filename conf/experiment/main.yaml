# @package _global_
# Table 3 of the paper: CBSH2, ML-S and ML-O on the six maps over a grid of k per map, on the protocol's
# evaluation instances (mlcbs.protocol: seeded random instances; beyond its 25 seeds, the following ones).
#   mlcbs-experiment -m experiment=main [scale=paper] [hydra/launcher=joblib|slurm]
# Default (scale=small): 20 instances per (map, k), three k per map, 60 s on all six maps. scale=paper: 100
# instances, 10 min (60 min on city and game), the k of the paper's full table (its Table 5, the figures).
# Shipped models: ML-S and ML-O of the six maps; a map without its model stops the sweep at once, naming it.
#
# The small grid: three values of k per map, meant to take CBSH2's success from about 90% down to about 20% at 60 s.
# Where the paper's range allows it, the first two are the protocol's collection k and its larger evaluation k
# (mlcbs.protocol on main: k, larger_k), the third a larger one. A first pick from the ML-S evaluation figures
# (README) and the paper's table. Measured at 60 s on the CPU clock (results/main), CBSH2's success: random
# 100/84/56%, warehouse 96/72/36%, room 88/68/28% (calibrated); random's third k would need to be above the paper's
# range (29) to reach 20%. Maze and lak503d: at 60 s no solver solves the paper's range (maze k = 30: 0 of 8;
# lak503d k = 100: 0 of 8, results/main-wall), so their grids are below it, by measurement at 60 s on the CPU
# clock: maze CBSH2 solves 18/16/7 of 20 at k = 15/17/20 (0 of 4 at 25); lak503d 2 of 4 at k = 50, 0 of 4 at 65
# and 80 (results/calibration/lak503d_runs.csv). City (the paper's 180..260) is harder than meant: 6/3/1 of 10.
# Maze's and lak503d's models are collected at the top of these grids (mlcbs.protocol: k 20 and 55, scaled from
# the paper's 30 and 100), so there the grid's last k is the collection k.
# On maze-128-128-2 and lak503d, ML-S runs with solver.shortlist=5 (the first of the model's top 5 cardinal conflicts
# whose children both raise the bound, else its top pick): there the plain learned order is level with O0 (maze) or
# worse (lak503d). With it, ML-S solves at least as many as CBSH2 at every k with fewer CT nodes: at 60 s maze 0.43x,
# lak503d 0.48x (README, results/main-shortlist-deferred/main-60s); lak503d 0.47x and 0.29x at k = 55 and 65 at 300 s,
# the issue's limit there (README, results/main-shortlist-deferred). Run it apart, into its own file, so that CBSH2's
# and ML-O's jobs keep their keys:
#   mlcbs-experiment -m experiment=main map=lak503d k=35,45,55 solver=cbsh2,ml-o
#   mlcbs-experiment -m experiment=main map=lak503d k=35,45,55 instances=25 solver=ml-s solver.shortlist=5 results=results/main-shortlist-deferred/game-60s.csv
#   mlcbs-experiment -m experiment=main map=maze-128-128-2 k=15,17,20 instances=25 solver=ml-s solver.shortlist=5 results=results/main-shortlist-deferred/maze-60s.csv
# (maze k = 22 and game k = 65, outside the grid: README). Game at 300 s, one instance at a time (10 GB a solve):
#   mlcbs-experiment -m map=lak503d k=65 instance=I solver=ml-s solver.shortlist=5 instance_set=evaluation clock=cpu time_limit=300 solver.memory_limit_mb=10000 results=results/main-shortlist-deferred/game-k65-300s.csv hydra/launcher=joblib hydra.launcher.n_jobs=1
# results/main's own maze and lak503d ML-S rows are the earlier settings' (maze: the plain order; lak503d:
# solver.o0_when_cardinals=true, O0's pick at nodes with two or more cardinal conflicts, which decides as O0).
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
