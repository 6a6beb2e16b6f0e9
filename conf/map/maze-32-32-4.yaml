defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/maze-32-32-4.map
scen_pattern: maps/movingai/maze-32-32-4-random-{scen}.scen
