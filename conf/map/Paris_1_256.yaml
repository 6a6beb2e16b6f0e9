path: maps/movingai/Paris_1_256.map
scen_pattern: maps/movingai/Paris_1_256-random-{scen}.scen
