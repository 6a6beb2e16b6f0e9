defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/orz900d.map
scen_pattern: maps/movingai/orz900d-random-{scen}.scen
