# ML-S under the default configuration, symmetry reasoning and the cluster heuristic: the shipped model trained
# under it, `<map>-ml-s-tcrch` (python -m mlcbs.learning.protocol_models --config CBSH2-WDG+T+C+R+CH). A map
# without one is an error naming the missing model.
defaults:
  - base_solver   # mlcbs.experiments.experiment.SolverConfig: a configuration and every option of mlcbs.solve
  - _self_
name: ML-S+TCR+CH
selector: linear   # under the configuration its model was trained for (config: null)
model: "{map}-ml-s-tcrch"   # a shipped model name ({map} is filled in) or a model file path
