# The documentation site: `mkdocs build --strict` (CI) or `mkdocs serve`; the `docs` extra installs it.
site_name: smartx
site_description: Recognise every object in a dense clutter with several RGB-D cameras and pushes where recognition is least certain.
docs_dir: docs
site_dir: site
strict: true

theme:
  name: material
  font: false  # no web fonts fetched: the site reads offline
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight

hooks:
  - scripts/docs_hooks.py  # the CLI reference, generated from the Typer app

plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src, plugins]
          options:
            show_source: false
            show_root_heading: true
            show_root_full_path: false
            members_order: source
            heading_level: 3
            docstring_style: google
            show_signature_annotations: true
            separate_signature: true
            filters: ["!^_"]

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences:
      custom_fences:
        - name: mermaid
          class: mermaid
          format: !!python/name:pymdownx.superfences.fence_code_format
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Concepts:
      - The pipeline: concepts/pipeline.md
      - The code's layers: architecture.md
      - Scene files: concepts/scene-format.md
      - Recorded frames: concepts/frames-format.md
      - Determinism and seeding: concepts/determinism.md
  - Guides:
      - Train a segmenter: guides/train-segmenter.md
      - Add a plugin: guides/plugins.md
      - Run a sweep: guides/sweeps.md
      - Sweeps on a cluster: guides/cluster.md
      - The gym environment: guides/gym.md
      - Recognising objects from a real camera: guides/real-camera.md
  - Reference:
      - Command line: reference/cli.md
      - Python API: reference/api.md
      - Model card: model-card.md
      - Performance: performance.md
  - Guarantees: guarantees.md
  - Security: security.md
  - Known limits: limits.md
  - Experiments:
      - experiments/README.md
      - Table I: experiments/2026-12-table-i-exploration.md
      - The segmenter's rounds: experiments/2026-12-segmenter-rounds.md
      - Every budget from one run: experiments/2026-12-anytime-budgets.md
      - Candidate push rules: experiments/2026-12-candidate-strategies.md
      - What a push changes: experiments/2026-12-push-lookahead.md
      - Fusion v2: experiments/2026-12-fusion-v2.md
      - Performance passes: experiments/2026-12-performance.md
      - Object map and error evidence: experiments/2026-12-object-map.md
      - Segmenter runtimes: experiments/runtime.md
      - Aimed pushes: experiments/aimed-pushes.md
      - Error evidence: experiments/error-evidence.md
      - Fusion settings: experiments/fusion.md
      - Uncertainty scale: experiments/uncertainty.md
      - Stop rules: experiments/stop-rules.md
      - Combining looks: experiments/combining-looks.md
      - Pushing: experiments/pushing.md
      - Clutter generation: experiments/clutter-generation.md
      - Segmenter notes: experiments/segmenter.md
