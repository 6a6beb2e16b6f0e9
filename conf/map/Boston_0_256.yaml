defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/Boston_0_256.map
scen_pattern: maps/movingai/Boston_0_256-random-{scen}.scen
