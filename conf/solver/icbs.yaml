name: ICBS
heuristic: none
selector: o0
bypass: true
model: null
