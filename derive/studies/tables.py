"""What a model's study returns for the report: tables of numbers and figures drawn
from arrays. A study (:mod:`derive.studies`) takes a derivation and computes; the
declarations here hold plain data only, so a study's result can be compared, cached
and drawn without the derivation. Knows no model."""
from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np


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


def adaptive(f: Callable, xs, *, log: bool = True, tol: float = 0.02, max_points: int = 600,
             rounds: int = 12) -> tuple[np.ndarray, np.ndarray]:
    """A curve y = f(x) sampled where it bends or jumps: from the sorted start points
    ``xs``, every interval whose ends differ by more than ``tol`` (in log y where
    ``log``, else relative to the range of y), or whose midpoint lies more than ``tol``
    off the chord, or where y is not finite at one end only, is halved (geometrically
    where ``log``), for at most ``rounds`` rounds and ``max_points`` points. ``f`` maps
    an array of x to an array of y. Returns (x, y), sorted; so that drawn lobes and
    jumps are resolved, not zigzags between coarse samples."""
    x = np.asarray(xs, dtype=float)
    y = np.asarray(f(x), dtype=float)

    def scale(v):
        with np.errstate(divide="ignore", invalid="ignore"):
            if log:
                return np.log(np.abs(v))
            finite = v[np.isfinite(v)]
            return v / max(float(np.ptp(finite)) if finite.size else 0.0, 1e-300)

    def mid(a, b):
        return np.sqrt(a * b) if log else 0.5 * (a + b)

    for _ in range(rounds):
        sy = scale(y)
        finite = np.isfinite(sy)
        jump = np.abs(np.diff(sy)) > tol
        broken = finite[:-1] != finite[1:]
        flagged = np.flatnonzero((jump & finite[:-1] & finite[1:]) | broken)
        flagged = flagged[(x[flagged + 1] - x[flagged]) > 1e-9 * np.abs(x[flagged + 1])]
        room = max_points - x.size
        if flagged.size == 0 or room <= 0:
            break
        flagged = flagged[np.argsort(-np.nan_to_num(np.abs(np.diff(sy))[flagged], nan=np.inf))][:room]
        xm = mid(x[flagged], x[flagged + 1])
        ym = np.asarray(f(xm), dtype=float)
        order = np.argsort(np.concatenate([x, xm]), kind="stable")
        x, y = np.concatenate([x, xm])[order], np.concatenate([y, ym])[order]
    return x, y
