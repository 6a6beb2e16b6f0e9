# @package _global_
# The whole MovingAI benchmark: its 33 maps, five k each over which CBSH2-WDG+T+C+R's success falls from all to none
# (mlcbs.experiments.suites.MOVINGAI), random scenarios 1-5: the default (with the cluster heuristic) against the
# paper's CBSH2-WDG.
#   mlcbs-experiment -m experiment=movingai [hydra/launcher=joblib|slurm]
# Scenarios 6-25 (from the MovingAI site) are found beside the maps under `root` (root/maps/movingai).
defaults:
  - override /solver: cbsh2-tcr-ch

time_limit: 60
clock: cpu
results: results/movingai/runs.csv
report:
  out: ${folder_of:${results}}
hydra:
  sweeper:
    params:
      solver: cbsh2-tcr-ch,cbsh2
      scen: range(1,6)
    grid: ${suite_grid:movingai}
