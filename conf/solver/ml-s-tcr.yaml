# ML-S over symmetry reasoning (issue 9): target, corridor and rectangle reasoning on, and the shipped model trained
# with them on (feature schema 2), `<map>-ml-s-tcr` (python -m mlcbs.protocol_models --reasoning). A map without
# one is an error naming the missing model.
defaults:
  - base_solver   # mlcbs.experiment.SolverConfig: every option of mlcbs.solve, with its default
  - _self_
name: ML-S+TCR
selector: linear
target: true
corridor: true
rectangle: true
model: "{map}-ml-s-tcr"   # a shipped model name ({map} is filled in) or a model file path
