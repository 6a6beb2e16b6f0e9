defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/empty-48-48.map
scen_pattern: maps/movingai/empty-48-48-random-{scen}.scen
