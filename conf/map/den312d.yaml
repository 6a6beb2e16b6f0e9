path: maps/movingai/den312d.map
scen_pattern: maps/movingai/den312d-random-{scen}.scen
