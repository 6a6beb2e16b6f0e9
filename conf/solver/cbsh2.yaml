name: CBSH2-WDG
heuristic: wdg
selector: o0
bypass: true
model: null           # a model file for selector=linear
