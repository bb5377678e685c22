"""The C backend: a header and a source per model (templates ``templates/c/``), the
printer (:mod:`.printer`), the line wrapping of the rendered files (:mod:`.layout`) and
the firmware build configuration (:mod:`.firmware`)."""
from __future__ import annotations

from ..base import Backend
from . import layout
from .printer import CPrinter

BACKEND = Backend("c", CPrinter(), (("c/{model}.h", "c/header.h.j2"), ("c/{model}.c", "c/source.c.j2")),
                  "forcestab_{model}_{function}", True, "c", layout.wrap)
