"""Named solver configurations (keyword arguments of mlcbs.solve), as the CBS literature names them."""

CONFIGS = {
    "CBS": dict(heuristic="none", selector="earliest", bypass=False),
    "ICBS": dict(heuristic="none", selector="o0", bypass=True),
    "CBSH-CG": dict(heuristic="cg", selector="o0", bypass=True),
    "CBSH-DG": dict(heuristic="dg", selector="o0", bypass=True),
    "CBSH2-WDG": dict(heuristic="wdg", selector="o0", bypass=True),
}
