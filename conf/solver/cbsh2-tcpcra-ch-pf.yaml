# CBSH2-WDG with target, corridor, pseudo-corridor, rectangle and area reasoning and the cluster heuristic, O0 and
# O0 with ties to the latest conflict searching in turns (the portfolio).
defaults:
  - base_solver   # mlcbs.experiments.experiment.SolverConfig: a configuration and every option of mlcbs.solve
  - _self_
name: CBSH2-WDG+T+C+PC+R+A+CH+PF
config: CBSH2-WDG+T+C+PC+R+A+CH+PF   # a named configuration (mlcbs.configurations()); the options below override it
