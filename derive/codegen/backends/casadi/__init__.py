"""The CasADi backend: a module per model building SX functions (template
``templates/casadi/``), printed by :mod:`.printer`; it renders no searches."""
from __future__ import annotations

from ..base import Backend
from .printer import CasadiPrinter

BACKEND = Backend("casadi", CasadiPrinter(), (("casadi/{model}.py", "casadi/module.py.j2"),),
                  "forcestab_{model}_{function}", False, "python")
