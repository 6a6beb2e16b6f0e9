# ML-O: the shipped model trained on the five other maps, `<map>-ml-o` (<map> = the map file's stem).
# A map without one is an error naming the missing model.
name: ML-O
heuristic: wdg
selector: linear
bypass: true
model: "{map}-ml-o"   # a shipped model name ({map} is filled in) or a model file path
