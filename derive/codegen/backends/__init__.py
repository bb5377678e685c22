"""The backends, one folder each (configuration and printer; the templates are in the
top-level ``templates/<backend>/``), named as :data:`derive.manifest.BACKENDS` names
them: adding a backend is a folder here, its name there and its caller in
:data:`derive.runtime.CALLERS`. The code generator and the manifest both read these.
Knows no model."""
from __future__ import annotations

import importlib

from ... import manifest
from .base import Backend

BACKENDS: dict[str, Backend] = {name: importlib.import_module(f"{__name__}.{name}").BACKEND
                                for name in manifest.BACKENDS}
"""Every backend by name, in the order they are rendered (the folder of each name's ``BACKEND``)."""
