path: maps/paper/lak503d.map
scen_pattern: maps/paper/lak503d-100agents-{scen}.scen
