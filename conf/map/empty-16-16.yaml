path: maps/movingai/empty-16-16.map
scen_pattern: maps/movingai/empty-16-16-random-{scen}.scen
