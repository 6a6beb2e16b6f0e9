name: CBSH2-WDG+o1
heuristic: wdg
selector: o1
bypass: true
model: null
