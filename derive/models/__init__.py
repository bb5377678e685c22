"""Registered models: every package in this folder (one per paper, ``derive/models/<name>/``)
whose ``__init__`` exposes ``MODEL`` and ``derive()``; a leading underscore marks physics that
several models share (``_two_dof``), not a model. Model files of users anywhere
(:func:`from_file`) are single modules with the same declarations."""
from __future__ import annotations

import functools
import importlib
import importlib.util
import pkgutil
import sys
from pathlib import Path


def names() -> list[str]:
    """Names of the built-in models, sorted: the packages of this folder without a leading underscore."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if m.ispkg and not m.name.startswith("_"))


def load(name: str):
    """The model package ``name``; ValueError naming the known models otherwise."""
    if name not in names():
        from ..suggest import unknown
        raise ValueError(unknown("model", name, names()))
    return importlib.import_module(f"{__name__}.{name}")


@functools.cache
def derivation(name: str):
    """``load(name).derive()``, once per process (a derivation depends on the source only)."""
    return load(name).derive()


def from_file(path) -> object:
    """The model module in the file ``path`` (anywhere: it imports ``derive.modeling``
    like a built-in model, but no relative imports); ValueError if it is missing or
    lacks ``MODEL`` and ``derive()``. Its folder is importable while it loads, so that
    it may import helpers beside it."""
    path = Path(path).resolve()
    if not path.is_file():
        raise ValueError(f"model file {path} does not exist")
    spec = importlib.util.spec_from_file_location(f"forcestab_user_model_{path.stem}", path)
    if spec is None or spec.loader is None:
        raise ValueError(f"{path} is not a Python file")
    module = importlib.util.module_from_spec(spec)
    sys.path.insert(0, str(path.parent))
    try:
        spec.loader.exec_module(module)
    finally:
        sys.path.remove(str(path.parent))
    missing = [n for n in ("MODEL", "derive") if not hasattr(module, n)]
    if missing:
        raise ValueError(f"{path} defines no {' and no '.join(missing)}: a model file declares MODEL = ModelSpec(...) "
                         "and derive() -> Derivation (see examples/force_1dof.py)")
    if module.MODEL.name in names():
        raise ValueError(f"{path}: the model name {module.MODEL.name!r} is a built-in model's; choose another")
    return module
