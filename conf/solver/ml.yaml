# The learned ranker with a chosen model: solver.model=NAME (a shipped model, see mlcbs.models()) or a
# model file path (with a '/' or ending in .json); set a name that tells models apart.
# ml-s / ml-o pick the shipped model of the map being solved.
name: ML
heuristic: wdg
selector: linear
bypass: true
model: random-20-20-25-v1-ml-s
