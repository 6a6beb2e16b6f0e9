# ML-O over symmetry reasoning (issue 9): target, corridor and rectangle reasoning on, and the shipped model trained
# with them on (feature schema 2), `<map>-ml-o-tcr` (python -m mlcbs.learning.protocol_models --config CBSH2-WDG+T+C+R). A map without
# one is an error naming the missing model.
defaults:
  - base_solver   # mlcbs.experiments.experiment.SolverConfig: a configuration and every option of mlcbs.solve
  - _self_
name: ML-O+TCR
selector: linear   # under the configuration its model was trained for (config: null)
model: "{map}-ml-o-tcr"   # a shipped model name ({map} is filled in) or a model file path
