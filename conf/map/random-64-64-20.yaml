defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/random-64-64-20.map
scen_pattern: maps/movingai/random-64-64-20-random-{scen}.scen
