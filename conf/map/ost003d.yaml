defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/ost003d.map
scen_pattern: maps/movingai/ost003d-random-{scen}.scen
