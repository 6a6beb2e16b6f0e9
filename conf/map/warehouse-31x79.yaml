path: maps/paper/31x79-w5.map
scen_pattern: null    # use instance_seed
