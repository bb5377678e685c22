"""What a model's study returns for the report: tables of numbers and figures drawn
from arrays. A study (:mod:`derive.studies`) takes a derivation and computes; the
declarations here hold plain data only, so a study's result can be compared, cached
and drawn without the derivation. Knows no model."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Mapping


@dataclass(frozen=True)
class Table:
    """A numeric table for REPORT.md (numbers shown to 6 significant digits)."""

    key: str
    title: str
    columns: tuple[str, ...]
    rows: tuple[tuple, ...]
    note: str = ""


@dataclass(frozen=True)
class Figure:
    """A chart of a model, ``generated/figures/<model>_<name>.svg``: ``draw(fig, data)``
    (a module-level function, not a closure) fills a Matplotlib figure from the arrays
    and numbers in ``data``."""

    name: str
    title: str
    caption: str
    draw: Callable[[object, Mapping], None]
    data: Mapping
    size: tuple[float, float] = (6.4, 4.4)


@dataclass(frozen=True)
class Study:
    """The report part of one model: tables and figures, in report order."""

    tables: tuple[Table, ...] = ()
    figures: tuple[Figure, ...] = field(default_factory=tuple)

    def table(self, key: str) -> Table:
        for t in self.tables:
            if t.key == key:
                return t
        raise KeyError(key)
