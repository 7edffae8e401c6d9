# The manual: `pip install -e ".[docs]" && mkdocs build --strict` (.ci/run builds it so).
site_name: srbdesign
site_description: Acceleration-based design of sloped rolling-type bearings with an added rotational inerter (Lai, Wang & Hsu 2023)
docs_dir: docs
site_dir: site
strict: true

exclude_docs: |
  hooks/

theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
  palette:
    - scheme: default

hooks:
  - docs/hooks/cli_reference.py

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_root_full_path: false
            heading_level: 3
            members_order: source
            separate_signature: true
            show_signature_annotations: true
            merge_init_into_class: true

nav:
  - Home: index.md
  - Design:
      - The design procedure: design.md
      - Design checks: checks.md
      - Two horizontal components: two-components.md
      - "Vertical ground motion: the model": vertical-model.md
      - Verification, records and pairs: verification.md
      - End stops: end-stops.md
      - Vertical excitation: vertical.md
      - Ground-motion records: records.md
      - What the equipment feels (platform spectra): platform-spectrum.md
  - Batch configs: batch.md
  - Reference:
      - Command reference: cli.md
      - Python API: api.md
      - API reference: reference.md
      - How values are checked: input-checks.md
  - Background:
      - The model: model.md
      - Validation ledger: validation.md
      - The kernel: kernel.md
      - Performance: performance.md
      - Code layout: layout.md
