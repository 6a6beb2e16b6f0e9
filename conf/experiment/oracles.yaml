# @package _global_
# Table 1 of the paper: CBSH2-WDG following the oracles O0, O1, O2, O1O2, and ML-S, on the 20x20 random maps with
# k = 18 (random-20-20-25-v1..v5, scenarios test1..10: 50 instances) and on lak503d with k = 55 (its 50
# scenarios, first 55 agents), the k of the protocol's random and game maps (game scaled from the paper's 100,
# where no solver gets through in 60 s here). Means on the instances solved by every solver.
#   mlcbs-experiment -m experiment=oracles [scale=paper] [hydra/launcher=joblib]
# The default limit is 60 s (the paper's is 20 min on random and 1 h on lak503d: scale=paper gives 10 and 60 min;
# add time_limit=1200 for the paper's 20 min on random). ML-S on the random maps is random-20-20-25-v1-ml-s
# (map.models_of), on lak503d lak503d-ml-s (collected at k = 55). A map without its model stops the sweep at once,
# naming it; leave ML-S out with solver=cbsh2,cbsh2-o1,cbsh2-o2,cbsh2-o1o2.
defaults:
  - override /solver: cbsh2

time_limit: 60
clock: cpu          # CPU seconds: the figures do not depend on what else the machine runs
results: results/oracles/runs.csv
report:
  out: ${folder_of:${results}}   # the results file's folder: results=X/runs.csv reports into X/
hydra:
  sweeper:
    params:
      solver: cbsh2,cbsh2-o1,cbsh2-o2,cbsh2-o1o2,ml-s
    grid:
      - map: random-20-20-25-v1,random-20-20-25-v2,random-20-20-25-v3,random-20-20-25-v4,random-20-20-25-v5
        k: ${protocol:random,k}
        scen: range(1,11)
      - map: lak503d
        k: ${protocol:game,k}
        scen: range(0,50)
