"""Build time, the pipeline that drives every model: generate and check, the outputs under
``generated/`` (manifest, errata, report, figures), reproduce, notebooks, 50-digit
references and the pinned toolchain. Knows no model."""
