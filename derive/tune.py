"""The gain that makes a closed loop decay fastest, at run time: the gain in [lo, hi]
that minimizes the spectral abscissa of the exact delay system (the largest real part
of its roots) or the spectral radius of the exact map, with the margins at that gain.

The abscissa is not differentiable where the rightmost roots change (two branches cross
or a pair coalesces), and the optimum usually sits exactly there, so no derivative is
used: the measure is evaluated by the exact engine on an equidistant grid of
``points`` gains (every verdict decided, else the gain is skipped and counted), and the
best grid gain's bracket [g_{i−1}, g_{i+1}] is narrowed by golden-section search to
:data:`TOLERANCE` of the range. The minimum of a maximum of smooth branches is unimodal
inside the bracket when the grid resolves the branches (a minimum narrower than the
grid spacing can be missed: the ``accuracy`` says both the bracket width and the
spacing). Knows no model."""
from __future__ import annotations

import html
import math
from dataclasses import dataclass

import numpy as np

from . import sweeps, verdicts
from .decide import Undecided
from .lookup import _method, _model

TOLERANCE = 1e-7
"""Golden-section stops when the bracket is this share of hi − lo."""
GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0


@dataclass(frozen=True)
class Tuning:
    """The tuned ``gain`` = ``best`` with its ``measure`` (abscissa in 1/s or the model's
    time, or spectral radius), ``bracket`` (the true minimizer lies in it when the
    measure is unimodal there), the grid ``spacing``, the ``critical`` gain (upper edge
    of stability from small gains) and ``gain_margin`` = critical / best, the
    ``delay_margin`` at the best gain (delay methods), and the scanned grid."""

    model: str
    method: str
    gain: str
    best: float
    measure_name: str
    measure: float
    bracket: tuple[float, float]
    spacing: float
    critical: float | None
    gain_margin: float | None
    delay: str | None
    delay_margin: float | None
    skipped: int
    grid: np.ndarray
    values: np.ndarray

    def to_dict(self) -> dict:
        return {"model": self.model, "method": self.method, self.gain: self.best, self.measure_name: self.measure,
                "bracket": list(self.bracket), "grid_spacing": self.spacing,
                "accuracy": f"minimizer within the bracket of width {self.bracket[1] - self.bracket[0]:.3g} "
                            f"(grid spacing {self.spacing:.3g}: a minimum narrower than it can be missed)",
                "critical": self.critical, "gain_margin": self.gain_margin,
                **({f"{self.delay}_margin": self.delay_margin} if self.delay else {}),
                "skipped_undecided": self.skipped}

    def __repr__(self) -> str:
        return (f"Tuning({self.model}, {self.gain} = {self.best:.6g}: {self.measure_name} {self.measure:.6g}, "
                f"gain margin {self.gain_margin})")

    def _repr_html_(self) -> str:
        rows = "".join(f"<tr><th>{html.escape(str(k))}</th><td>{html.escape(str(v))}</td></tr>"
                       for k, v in self.to_dict().items())
        return f"<table>{rows}</table>"


def _measure(model: str, method: str, gain: str, value: float, params: dict) -> float:
    """The abscissa (continuous) or spectral radius (discrete) at ``gain`` = ``value``;
    NaN where undecided."""
    found = verdicts.stability(model, method=method, **{**params, gain: value})
    if found["stable"] is None and not found.get("converged", True):
        return math.nan
    return float(found["spectral_radius"] if "spectral_radius" in found else found["abscissa"])


def tune(model: str, gain: str, lo: float, hi: float, /, *, method: str | None = None, points: int = 201,
         **params) -> Tuning:
    """The gain in [lo, hi] with the smallest abscissa or spectral radius (see the module)."""
    lo, hi = checked_range(gain, lo, hi)
    if gain in params:
        raise ValueError(f"{gain} is the tuned gain: give its range, not a value")
    if not 3 <= points <= 100_000:
        raise ValueError(f"points = {points!r} must be from 3 to 100000")
    m = _method(model, method)
    grid = np.linspace(lo, hi, points)
    values = np.array([_measure(model, m.name, gain, g, params) for g in grid])
    if not np.isfinite(values).any():
        raise Undecided(f"no gain of {lo!r}:{hi!r} could be decided", {})
    i = int(np.nanargmin(values))
    a, b = grid[max(i - 1, 0)], grid[min(i + 1, points - 1)]
    (a, b), (c, fc), (d, fd) = golden_section(lambda x: _measure(model, m.name, gain, x, params), a, b,
                                              TOLERANCE * (hi - lo))
    candidates = [(values[i], grid[i]), (fc, c), (fd, d)]
    measure, best = min((v, g) for v, g in candidates if math.isfinite(v))
    critical = margin = None
    try:
        critical = float(sweeps.critical_gain(model, gain, method=m.name, **params)[gain])
    except (ValueError, Undecided):
        pass
    delay = m.delays[0] if m.delayed and len(m.delays) == 1 else None
    dimensional_delay = _dimensional_delay(model, delay, params) if delay else None
    if delay:
        name = dimensional_delay or delay
        rest = {k: v for k, v in params.items() if k != name}
        try:
            margin = float(sweeps.delay_margin(model, name, method=m.name, **{**rest, gain: best})[name])
        except (ValueError, Undecided):
            margin = None
        delay = name
    return Tuning(model, m.name, gain, float(best), "spectral_radius" if m.discrete else "abscissa", float(measure),
                  (float(a), float(b)), float(grid[1] - grid[0]), critical,
                  critical / best if critical is not None and best > 0 else None, delay, margin,
                  int(np.count_nonzero(~np.isfinite(values))), grid, values)


def checked_range(name: str, lo: float, hi: float) -> tuple[float, float]:
    """``lo``, ``hi`` as floats; ValueError naming ``name`` unless both are finite with lo < hi."""
    lo, hi = float(lo), float(hi)
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise ValueError(f"the range of {name} must be finite with lo < hi, got {lo!r}:{hi!r}")
    return lo, hi


def golden_section(fun, a: float, b: float, stop: float):
    """Golden-section search for a minimum of ``fun`` in [a, b] until b − a ≤ ``stop``:
    the final bracket and its two inner points with their values ((a, b), (c, f(c)),
    (d, f(d))). NaN on the right keeps the left part."""
    c, d = b - GOLDEN * (b - a), a + GOLDEN * (b - a)
    fc, fd = fun(c), fun(d)
    while b - a > stop:
        if not fd < fc:
            b, d, fd = d, c, fc
            c = b - GOLDEN * (b - a)
            fc = fun(c)
        else:
            a, c, fc = c, d, fd
            d = a + GOLDEN * (b - a)
            fd = fun(d)
    return (a, b), (c, fc), (d, fd)


def _dimensional_delay(model: str, delay: str, params: dict) -> str | None:
    """The dimensional partner of the method's delay (e.g. T for tau) when the call gives it."""
    scaling = _model(model).scaling
    if scaling and scaling.time and scaling.time[1] == delay and scaling.time[0] in params:
        return scaling.time[0]
    return None
