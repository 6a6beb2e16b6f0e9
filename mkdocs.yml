site_name: mlcbs
site_description: Optimal multi-agent path finding with learned conflict selection
docs_dir: docs
strict: true
theme:
  name: material
  features: [navigation.sections, content.code.copy]
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [python]
          options:
            show_root_heading: true
            show_source: false
            heading_level: 3
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Tutorial: tutorial.md
  - Use it:
      - The executable: executable.md
      - Python: python.md
      - Experiments: experiments.md
      - A look at a solution: solutions.md
  - How it works:
      - The solver: solver.md
      - Learned conflict selection: learning.md
      - Reliability: reliability.md
  - Results:
      - Reproducing the paper: reproducing.md
      - Benchmarks: benchmarks.md
  - Reference:
      - Python API: api.md
      - Layout: layout.md
