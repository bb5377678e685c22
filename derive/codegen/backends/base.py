"""What a backend is: its printer, the files it renders from which templates, how it
names a generated function, and whether it renders searches (a loop over a verdict).
Each backend's folder beside this module declares one. Knows no model."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from sympy.printing.codeprinter import CodePrinter


@dataclass(frozen=True)
class Backend:
    """A backend: ``files`` maps an output path pattern (``{model}`` is the model's
    name) to the template that renders it; ``symbol`` is the pattern of a function's
    name (``{model}``, ``{function}``); ``searches``: whether it renders
    :class:`~derive.symbolic.declarations.Search` declarations; ``comment`` says how prose is
    made safe for the backend's comments or docstrings; ``layout`` lays out a rendered file
    (the C backend wraps its lines, :mod:`.c.layout`)."""

    name: str
    printer: CodePrinter
    files: tuple[tuple[str, str], ...]
    symbol: str
    searches: bool
    comment: str
    layout: Callable[[str], str] | None = None

    def paths(self, model: str) -> list[str]:
        """The generated files of ``model`` in this backend, relative to generated/."""
        return [pattern.format(model=model) for pattern, _ in self.files]

    def function_symbol(self, model: str, function: str) -> str:
        return self.symbol.format(model=model, function=function)

    def laid_out(self, text: str) -> str:
        """A rendered file of this backend as it is written."""
        return self.layout(text) if self.layout else text

    def text(self, text: str) -> str:
        """Prose made safe for a comment (C) or a docstring (Python) of this backend."""
        if self.comment == "c":
            return text.replace("*/", "* /")
        return text.replace("\\", "/").replace('"' * 3, "'" * 3)
