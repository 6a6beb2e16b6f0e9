defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/maze-128-128-1.map
scen_pattern: maps/movingai/maze-128-128-1-random-{scen}.scen
