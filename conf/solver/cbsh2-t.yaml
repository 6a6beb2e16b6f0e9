# CBSH2-WDG with O0 and target reasoning: a conflict with an agent resting at its goal is split by length
# constraints (target_reasoning.hpp) instead of vertex constraints.
defaults:
  - base_solver   # mlcbs.experiment.SolverConfig: every option of mlcbs.solve, with its default
  - _self_
name: CBSH2-WDG+T
heuristic: wdg
selector: o0
target: true
