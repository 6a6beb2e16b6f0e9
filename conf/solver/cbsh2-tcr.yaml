# CBSH2-WDG with O0 and target, corridor and rectangle reasoning: the executable's default configuration
# (mlcbs.DEFAULT_CONFIGURATION), the baseline of ml-s-tcr / ml-o-tcr.
defaults:
  - base_solver   # mlcbs.experiment.SolverConfig: every option of mlcbs.solve, with its default
  - _self_
name: CBSH2-WDG+T+C+R
heuristic: wdg
selector: o0
target: true
corridor: true
rectangle: true
