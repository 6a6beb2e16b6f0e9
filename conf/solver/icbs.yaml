# ICBS: conflicts classified by MDDs, cardinal first (O0), bypass; no heuristic.
defaults:
  - base_solver   # mlcbs.experiment.SolverConfig: every option of mlcbs.solve, with its default
  - _self_
name: ICBS
heuristic: none
selector: o0
bypass: true
