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


def adaptive(f: Callable, xs, *, log: bool = True, tol: float = 0.02, pixel: float = 1e-4, max_points: int = 4000,
             rounds: int = 16) -> tuple[np.ndarray, np.ndarray]:
    """A curve y = f(x) sampled finely enough to be drawn smooth: from the sorted start
    points ``xs``, an interval is halved (geometrically where ``log``) while

    - its ends differ by more than ``tol`` (in ln y where ``log``, else relative to the
      range of y: 0.02 is about a pixel of a figure's height), or
    - a sample lies more than ``tol`` off the chord of its two neighbours (a bend), or
    - y is finite at one end only,

    unless the interval is narrower than ``pixel`` of the x span (in ln x where ``log``):
    a rise that steep is drawn as a vertical segment, which it is on the screen. At most
    ``rounds`` rounds and ``max_points`` points, the steepest intervals first. ``f`` maps
    an array of x to an array of y. Returns (x, y), sorted; deterministic (no random
    choices, ties broken by position)."""
    x = np.asarray(xs, dtype=float)
    y = np.asarray(f(x), dtype=float)
    along = np.log if log else np.asarray
    floor = pixel * float(np.ptp(along(x))) if x.size > 1 else 0.0

    def scale(v):
        with np.errstate(divide="ignore", invalid="ignore"):
            if log:
                return np.log(np.abs(v))
            finite = v[np.isfinite(v)]
            return v / max(float(np.ptp(finite)) if finite.size else 0.0, 1e-300)

    def mid(a, b):
        return np.sqrt(a * b) if log else 0.5 * (a + b)

    for _ in range(rounds):
        sy, u = scale(y), along(x)
        finite = np.isfinite(sy)
        both = finite[:-1] & finite[1:]
        with np.errstate(invalid="ignore"):
            step = np.where(both, np.abs(np.diff(sy)), np.where(finite[:-1] | finite[1:], np.inf, 0.0))
            bend = np.zeros_like(step)
            if x.size > 2:
                w = (u[1:-1] - u[:-2]) / (u[2:] - u[:-2])
                off = np.abs(sy[1:-1] - (sy[:-2] + w * (sy[2:] - sy[:-2])))
                off = np.where(both[:-1] & both[1:], off, 0.0)
                bend[:-1], bend[1:] = np.maximum(bend[:-1], off), np.maximum(bend[1:], off)
        need = np.maximum(step, bend)
        flagged = np.flatnonzero((need > tol) & (np.diff(u) > floor) & (np.diff(x) > 1e-12 * np.abs(x[1:])))
        room = max_points - x.size
        if flagged.size == 0 or room <= 0:
            break
        flagged = np.sort(flagged[np.argsort(-need[flagged], kind="stable")][:room])
        xm = mid(x[flagged], x[flagged + 1])
        ym = np.asarray(f(xm), dtype=float)
        order = np.argsort(np.concatenate([x, xm]), kind="stable")
        x, y = np.concatenate([x, xm])[order], np.concatenate([y, ym])[order]
    return x, y
