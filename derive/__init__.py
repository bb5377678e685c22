"""forcestab: symbolic derivation and code generation for the stability of
force-controlled machines with delayed and sampled feedback."""

__version__ = "0.2.0.dev0"
"""The package version (``pyproject.toml`` reads it from here; ``forcestab --version`` prints it)."""
