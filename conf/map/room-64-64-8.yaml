defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/room-64-64-8.map
scen_pattern: maps/movingai/room-64-64-8-random-{scen}.scen
