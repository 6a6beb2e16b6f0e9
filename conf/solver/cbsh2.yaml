# CBSH2-WDG with O0 (cardinal first): the paper's baseline, CBSH2.
defaults:
  - base_solver   # mlcbs.experiment.SolverConfig: every option of mlcbs.solve, with its default
  - _self_
name: CBSH2-WDG
heuristic: wdg
selector: o0
