# `pre-commit install` once; then every commit runs what CI runs first (.ci/run): ruff's
# lint and format check and mypy, with the project's own virtualenv (.venv, made as the
# README's first lines say), over the whole tree as CI does.
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: .venv/bin/ruff check .
        language: system
        pass_filenames: false
        always_run: true
      - id: ruff-format
        name: ruff format --check
        entry: .venv/bin/ruff format --check .
        language: system
        pass_filenames: false
        always_run: true
      - id: mypy
        name: mypy (a2ml_tamp/, api/; config in pyproject.toml)
        entry: .venv/bin/mypy
        language: system
        pass_filenames: false
        always_run: true
