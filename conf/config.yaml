# One solve per Hydra job; a multirun sweeps the grid, e.g. from the repository root:
#   python -m mlcbs.experiment --multirun map=random-32-32-20,room-32-32-4 solver=cbsh2,icbs k=20,30 scen=1,2,3
# Each finished run appends a row to `results`; a run already there is skipped, so a sweep resumes.
defaults:
  - map: random-32-32-20
  - solver: cbsh2
  - _self_

k: 20                 # agents: the first k rows of the scenario
scen: 1               # MovingAI scenario number (the map's scen_pattern), or null with instance_seed
instance_seed: null   # seeded random instance in the largest component (the paper's protocol) instead
seed: 0               # tie-breaking seed of the solver
time_limit: 60
results: results/experiments.csv   # relative to the directory the command is run from

hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}
  sweep:
    dir: multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
    subdir: ${hydra.job.num}
  job:
    chdir: false
