path: maps/movingai/empty-32-32.map
scen_pattern: maps/movingai/empty-32-32-random-{scen}.scen
