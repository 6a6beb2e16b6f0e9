# CBSH2-WDG following the lookahead oracle O2 (the paper's Table 1).
defaults:
  - base_solver   # mlcbs.experiment.SolverConfig: every option of mlcbs.solve, with its default
  - _self_
name: CBSH2-WDG+o2
selector: o2
