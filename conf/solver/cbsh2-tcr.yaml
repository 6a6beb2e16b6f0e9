# CBSH2-WDG with O0 and target, corridor and rectangle reasoning: the baseline of ml-s-tcr / ml-o-tcr (the default,
# cbsh2-tcr-ch, adds the cluster heuristic).
defaults:
  - base_solver   # mlcbs.experiments.experiment.SolverConfig: a configuration and every option of mlcbs.solve
  - _self_
name: CBSH2-WDG+T+C+R
config: CBSH2-WDG+T+C+R   # a named configuration (mlcbs.configurations()); the options below override it
