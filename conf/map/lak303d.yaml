defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/lak303d.map
scen_pattern: maps/movingai/lak303d-random-{scen}.scen
