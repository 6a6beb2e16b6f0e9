defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/warehouse-20-40-10-2-2.map
scen_pattern: maps/movingai/warehouse-20-40-10-2-2-random-{scen}.scen
