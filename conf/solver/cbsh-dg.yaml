# CBSH2 with the DG heuristic.
defaults:
  - base_solver   # mlcbs.experiment.SolverConfig: every option of mlcbs.solve, with its default
  - _self_
name: CBSH-DG
heuristic: dg
