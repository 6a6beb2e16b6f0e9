defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/den520d.map
scen_pattern: maps/movingai/den520d-random-{scen}.scen
