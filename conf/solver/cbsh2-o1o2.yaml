# CBSH2-WDG following O1 with ties broken by O2 (how the authors' released models were trained).
defaults:
  - base_solver   # mlcbs.experiment.SolverConfig: every option of mlcbs.solve, with its default
  - _self_
name: CBSH2-WDG+o1o2
selector: o1o2
