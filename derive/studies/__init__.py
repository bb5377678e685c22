"""The studies of the models: for a model ``name`` the module ``derive.studies.<name>``
(if there is one) exposes ``study(derivation) -> Study`` with the report's tables and
figures. A study computes numbers from the derived expressions; the physics stays in
:mod:`derive.models`."""
from __future__ import annotations

import functools
import importlib
import pkgutil

from .. import models
from ..models import derivation
from .tables import Study


def names() -> list[str]:
    """Models that have a study (a module of this package named after the model), sorted;
    the other modules (:mod:`.tables`, :mod:`.comparison`) are what studies share."""
    return sorted(m.name for m in pkgutil.iter_modules(__path__) if m.name in models.names())


@functools.cache
def study(name: str) -> Study:
    """The study of the model ``name`` on its derivation (empty if it has none), once per process."""
    if name not in names():
        return Study()
    return importlib.import_module(f"{__name__}.{name}").study(derivation(name))
