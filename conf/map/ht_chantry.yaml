defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/ht_chantry.map
scen_pattern: maps/movingai/ht_chantry-random-{scen}.scen
