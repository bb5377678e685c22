# pre-commit install  (the hooks run the tools of your environment: pip install -e '.[dev]')
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff (lint and import order)
        entry: ruff check --force-exclude
        language: system
        types: [python]
      - id: forcestab-check
        name: forcestab check (generated/ is current)
        entry: python -m derive.cli check
        language: system
        pass_filenames: false
        files: ^(derive|templates|generated)/
        stages: [pre-push]
