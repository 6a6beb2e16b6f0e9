defaults:
  - base_map   # mlcbs.experiments.experiment.MapConfig: path, scen_pattern, models_of
  - _self_
path: maps/movingai/lt_gallowstemplar_n.map
scen_pattern: maps/movingai/lt_gallowstemplar_n-random-{scen}.scen
