# Plain CBS (Sharon et al. 2015): no heuristic, the earliest conflict, no bypass.
defaults:
  - base_solver   # mlcbs.experiment.SolverConfig: every option of mlcbs.solve, with its default
  - _self_
name: CBS
heuristic: none
selector: earliest
bypass: false
