"""Registered models: every module in this package with a ``MODEL`` and a ``derive()``."""
from __future__ import annotations

import functools
import importlib
import pkgutil


def names() -> list[str]:
    """Names of the model modules, sorted."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_"))


def load(name: str):
    """The model module ``name``; ValueError naming the known models otherwise."""
    if name not in names():
        raise ValueError(f"unknown model {name!r}; known models: {', '.join(names())}")
    return importlib.import_module(f"{__name__}.{name}")


@functools.lru_cache(maxsize=None)
def derivation(name: str):
    """``load(name).derive()``, once per process (a derivation depends on the source only)."""
    return load(name).derive()
