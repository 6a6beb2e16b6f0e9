# CBSH2-WDG with O0, target, corridor and rectangle reasoning and the cluster heuristic: every door's default
# configuration (mlcbs.DEFAULT_CONFIGURATION).
defaults:
  - base_solver   # mlcbs.experiments.experiment.SolverConfig: a configuration and every option of mlcbs.solve
  - _self_
name: CBSH2-WDG+T+C+R+CH
config: CBSH2-WDG+T+C+R+CH   # a named configuration (mlcbs.configurations()); the options below override it
