# CBSH with the CG heuristic.
defaults:
  - base_solver   # mlcbs.experiment.SolverConfig: every option of mlcbs.solve, with its default
  - _self_
name: CBSH-CG
heuristic: cg
