# The learned ranker; set solver.model=PATH (and a name that tells models apart).
name: ML
heuristic: wdg
selector: linear
bypass: true
model: models/random-20-20-25-v1-k18.json
