defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/brc202d.map
scen_pattern: maps/movingai/brc202d-random-{scen}.scen
