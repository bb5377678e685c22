"""The standalone Python backend: a module per model on ``math`` (template
``templates/python/``), printed by :mod:`.printer`."""
from __future__ import annotations

from ..base import Backend
from .printer import PyPrinter

BACKEND = Backend("python", PyPrinter(), (("python/{model}.py", "python/module.py.j2"),), "{model}.{function}", True,
                  "python")
