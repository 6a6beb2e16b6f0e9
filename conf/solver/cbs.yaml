name: CBS
heuristic: none
selector: earliest
bypass: false
model: null
