defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/random-32-32-10.map
scen_pattern: maps/movingai/random-32-32-10-random-{scen}.scen
