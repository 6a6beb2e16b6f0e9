# ML-S: the shipped model trained on the map being solved, `<map>-ml-s` (<map> = the map file's stem, e.g.
# random-20-20-25-v1-ml-s, 31x79-w5-ml-s). A map without one is an error naming the missing model.
name: ML-S
heuristic: wdg
selector: linear
bypass: true
model: "{map}-ml-s"   # a shipped model name ({map} is filled in) or a model file path
