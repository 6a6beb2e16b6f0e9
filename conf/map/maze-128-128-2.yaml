path: maps/movingai/maze-128-128-2.map
scen_pattern: maps/movingai/maze-128-128-2-random-{scen}.scen
