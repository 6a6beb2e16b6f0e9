# CBSH2-WDG following the lookahead oracle O1 (the paper's Table 1).
defaults:
  - base_solver   # mlcbs.experiment.SolverConfig: every option of mlcbs.solve, with its default
  - _self_
name: CBSH2-WDG+o1
selector: o1
