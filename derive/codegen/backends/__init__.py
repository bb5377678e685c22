"""The backends, one folder each (configuration and printer; the templates are in the
top-level ``templates/<backend>/``): adding a backend is a folder here and its entry in
:data:`BACKENDS`. The code generator and the manifest both read these. Knows no model."""
from __future__ import annotations

from . import c, casadi, python
from .base import Backend

BACKENDS: dict[str, Backend] = {b.name: b for b in (c.BACKEND, python.BACKEND, casadi.BACKEND)}
"""Every backend by name, in the order they are rendered."""
