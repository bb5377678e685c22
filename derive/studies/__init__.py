"""The studies of the models: for a model ``name`` the module ``derive.studies.<name>``
(if there is one) exposes ``study(derivation) -> Study`` with the report's tables and
figures. A study computes numbers from the derived expressions; the physics stays in
:mod:`derive.models`."""
from __future__ import annotations

import functools
import importlib
import pkgutil

from ..build.study import Study
from ..models import derivation


def names() -> list[str]:
    """Models that have a study, sorted."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if not m.name.startswith("_"))


@functools.lru_cache(maxsize=None)
def study(name: str) -> Study:
    """The study of the model ``name`` on its derivation (empty if it has none), once per process."""
    if name not in names():
        return Study()
    return importlib.import_module(f"{__name__}.{name}").study(derivation(name))
