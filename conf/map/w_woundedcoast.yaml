defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/w_woundedcoast.map
scen_pattern: maps/movingai/w_woundedcoast-random-{scen}.scen
