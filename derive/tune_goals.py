"""Tuning goals beyond the one fastest gain, at run time, knowing no model:

* :func:`tune_pair`: two gains at once (e.g. P and the act-and-wait period K, or kp and
  Ti of an own PI model) minimizing the abscissa or spectral radius (per sample,
  ρ^(1/K), when one of them is the map's period K, so that periods compare): the exact measure
  on a grid of ``points`` × ``points`` (every integer of an integer parameter's range),
  then a compass search (the eight neighbours at the current step, the step halved
  when none improves, an integer axis never below one) from the best grid point. No
  derivative: the optimum sits where the rightmost roots change.
* :func:`largest_gain`: the largest gain whose delay margin is at least a given delay
  (stable for every delay in [0, margin]): the exact delay margin on a grid, then
  bisection between the largest admissible grid gain and the next one.
* :func:`tune_robust`: the gain with the best worst case over a box of parameter
  tolerances: the worst measure over the box's corners, its centre and optional
  interior points of a Halton sequence, minimized by grid and golden-section search as
  :func:`derive.tune.tune`; at the tuned gain every box point's verdict is certified by
  the exact engine and tallied.

Every result states the accuracy of its search; an undecided verdict never counts as
stable or admissible."""
from __future__ import annotations

import html
import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from . import sweeps, verdicts
from .decide import Undecided
from .lookup import _method, _model
from .tune import TOLERANCE, _measure, checked_range, golden_section

MAX_EVALUATIONS = 4000
"""Most measures of the compass search of :func:`tune_pair`."""
MAX_BOX_PARAMETERS = 8
"""Most toleranced parameters of :func:`tune_robust` (2^8 corners)."""


@dataclass(frozen=True)
class Goal:
    """A tuned point: the ``gains`` by name, the ``measure`` named ``measure_name``
    there (abscissa, spectral radius, worst abscissa, or the delay margin), the search's
    ``accuracy`` in words and the goal's own ``details``."""

    model: str
    method: str
    goal: str
    gains: dict
    measure_name: str
    measure: float
    accuracy: str
    details: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {"model": self.model, "method": self.method, "goal": self.goal, **self.gains,
                self.measure_name: self.measure, "accuracy": self.accuracy, **self.details}

    def __repr__(self) -> str:
        gains = ", ".join(f"{k} = {v:.6g}" for k, v in self.gains.items())
        return f"Goal({self.model}, {self.goal}: {gains}; {self.measure_name} {self.measure:.6g})"

    def _repr_html_(self) -> str:
        rows = "".join(f"<tr><th>{html.escape(str(k))}</th><td>{html.escape(str(v))}</td></tr>"
                       for k, v in self.to_dict().items())
        return f"<table>{rows}</table>"


def _integer(model: str, name: str) -> bool:
    parameter = _model(model).parameters.get(name)
    return parameter is not None and "integer" in parameter.domain


def _axis(model: str, name: str, lo: float, hi: float, points: int) -> np.ndarray:
    """The grid of one gain: every integer of [lo, hi] for an integer parameter, else ``points`` equidistant."""
    if _integer(model, name):
        values = np.arange(math.ceil(lo), math.floor(hi) + 1, dtype=float)
        if values.size == 0 or values.size > 1000:
            raise ValueError(f"the range of the integer {name} must hold 1 to 1000 integers, got {lo!r}:{hi!r}")
        return values
    return np.linspace(lo, hi, points)


def _measure_name(m) -> str:
    return "spectral_radius" if m.discrete else "abscissa"


def tune_pair(model: str, first: tuple, second: tuple, /, *, method: str | None = None, points: int = 21,
              **params) -> Goal:
    """The two gains ``first`` = (name, lo, hi) and ``second`` with the smallest
    abscissa or spectral radius (see the module)."""
    (g1, lo1, hi1), (g2, lo2, hi2) = first, second
    if g1 == g2:
        raise ValueError(f"the two tuned gains must differ, got {g1} twice")
    ranges = [checked_range(g1, lo1, hi1), checked_range(g2, lo2, hi2)]
    for name in (g1, g2):
        if name in params:
            raise ValueError(f"{name} is a tuned gain: give its range, not a value")
    if not 3 <= points <= 1000:
        raise ValueError(f"points = {points!r} must be from 3 to 1000")
    m = _method(model, method)
    axes = [_axis(model, name, lo, hi, points) for name, (lo, hi) in zip((g1, g2), ranges)]
    seen: dict = {}
    per_sample = m.discrete and m.period in (g1, g2)

    def measure(p) -> float:
        key = (float(p[0]), float(p[1]))
        if key not in seen:
            value = _measure(model, m.name, g1, key[0], {**params, g2: key[1]})
            seen[key] = value ** (1.0 / key[(g1, g2).index(m.period)]) if per_sample else value
        return seen[key]

    values = np.array([[measure((a, b)) for b in axes[1]] for a in axes[0]])
    if not np.isfinite(values).any():
        raise Undecided(f"no point of the {g1}, {g2} grid could be decided", {})
    i, j = np.unravel_index(int(np.nanargmin(values)), values.shape)
    best, value = np.array([axes[0][i], axes[1][j]]), float(values[i, j])
    integer = [axis.size > 1 and _integer(model, name) for axis, name in zip(axes, (g1, g2))]
    step = np.array([1.0 if integer[k] else (axes[k][1] - axes[k][0] if axes[k].size > 1 else 0.0)
                     for k in range(2)])
    stop = np.array([0.0 if integer[k] else TOLERANCE * (ranges[k][1] - ranges[k][0]) for k in range(2)])
    directions = [np.array(d, dtype=float) for d in itertools.product((-1, 0, 1), repeat=2) if d != (0, 0)]
    while (step > stop).any() and len(seen) < MAX_EVALUATIONS:
        tried = [np.clip(best + d * step, [r[0] for r in ranges], [r[1] for r in ranges]) for d in directions]
        scored = [(measure(p), k) for k, p in enumerate(tried) if not np.array_equal(p, best)]
        better = [(v, k) for v, k in scored if math.isfinite(v) and v < value]
        if better:
            value, k = min(better)
            best = tried[k]
        else:
            step = np.array([s if integer[k] else s / 2 for k, s in enumerate(step)])
            if all(integer[k] or step[k] <= stop[k] for k in range(2)):
                break
    spacing = [float(a[1] - a[0]) if a.size > 1 else 0.0 for a in axes]
    accuracy = (f"a local minimum of the compass search to steps {stop[0]:.3g}, {stop[1]:.3g} from the best point of "
                f"a {axes[0].size} x {axes[1].size} grid (spacing {spacing[0]:.3g}, {spacing[1]:.3g}); at least as "
                "good as every grid point; a minimum narrower than the spacing can be missed")
    return Goal(model, m.name, "fastest decay of two gains", {g1: float(best[0]), g2: float(best[1])},
                _measure_name(m) + ("_per_sample" if per_sample else ""), value, accuracy,
                {"evaluations": len(seen), "skipped_undecided": int(np.count_nonzero(~np.isfinite(values)))})


def largest_gain(model: str, gain: str, lo: float, hi: float, /, *, margin: float, delay: str | None = None,
                 method: str | None = None, points: int = 41, **params) -> Goal:
    """The largest ``gain`` in [lo, hi] whose delay margin (of ``delay``, default the
    method's own) is at least ``margin`` (see the module)."""
    lo, hi = checked_range(gain, lo, hi)
    if not (math.isfinite(margin) and margin > 0):
        raise ValueError(f"the delay margin = {margin!r} must be positive and finite")
    if gain in params:
        raise ValueError(f"{gain} is the tuned gain: give its range, not a value")
    if not 3 <= points <= 10_000:
        raise ValueError(f"points = {points!r} must be from 3 to 10000")
    m = _method(model, method)
    if delay is None:
        if len(m.delays) != 1:
            raise ValueError(f"method {m.name} of {model} has no single delay: name the delay")
        delay = m.delays[0]
    if delay in params:
        raise ValueError(f"{delay} is the delay whose margin is asked: leave its value out")
    margins: dict = {}

    def found(g: float) -> float:
        if g not in margins:
            try:
                margins[g] = float(sweeps.delay_margin(model, delay, method=m.name, **{**params, gain: g})[delay])
            except Undecided:
                margins[g] = math.nan
        return margins[g]

    grid = np.linspace(lo, hi, points)
    admissible = [i for i, g in enumerate(grid) if found(float(g)) >= margin]
    if not admissible:
        raise ValueError(f"no {gain} of {lo!r}:{hi!r} has a {delay} margin of {margin!r} or more "
                         f"(largest found {np.nanmax([found(float(g)) for g in grid]):.6g})")
    i = admissible[-1]
    a, b = float(grid[i]), float(grid[min(i + 1, points - 1)])
    while b - a > TOLERANCE * (hi - lo):
        c = 0.5 * (a + b)
        if found(c) >= margin:
            a = c
        else:
            b = c
    at_end = i == points - 1
    accuracy = ("the upper end of the range (every larger gain is outside it)" if at_end else
                f"the edge within [{a:.9g}, {b:.9g}] (bisection of the exact delay margin); the largest admissible "
                f"gain on a grid of spacing {grid[1] - grid[0]:.3g}: an admissible window narrower than it can be "
                "missed")
    return Goal(model, m.name, f"largest {gain} with a {delay} margin of at least {margin:.6g}", {gain: a},
                f"{delay}_margin", found(a), accuracy,
                {"bracket": [a, b], "skipped_undecided": sum(math.isnan(v) for v in margins.values())})


def _halton(count: int, dims: int) -> np.ndarray:
    """The first ``count`` points of the Halton sequence in [0, 1]^dims (bases the first primes; deterministic)."""
    primes = [2, 3, 5, 7, 11, 13, 17, 19][:dims]
    out = np.zeros((count, dims))
    for d, base in enumerate(primes):
        for i in range(count):
            k, f, r = i + 1, 1.0, 0.0
            while k:
                f /= base
                r += f * (k % base)
                k //= base
            out[i, d] = r
    return out


def box_points(tolerances: dict, samples: int = 0) -> list[dict]:
    """The corners of the box ``tolerances`` {name: (lo, hi)}, its centre, and ``samples`` Halton interior points."""
    names = list(tolerances)
    lows = np.array([tolerances[n][0] for n in names], dtype=float)
    highs = np.array([tolerances[n][1] for n in names], dtype=float)
    points = [dict(zip(names, corner)) for corner in itertools.product(*zip(lows, highs))]
    points.append(dict(zip(names, (lows + highs) / 2)))
    points += [dict(zip(names, lows + u * (highs - lows))) for u in _halton(samples, len(names))]
    return [{k: float(v) for k, v in p.items()} for p in points]


def tune_robust(model: str, gain: str, lo: float, hi: float, /, *, tolerances: dict, method: str | None = None,
                points: int = 101, samples: int = 0, **params) -> Goal:
    """The gain in [lo, hi] with the smallest worst abscissa or spectral radius over the
    box ``tolerances`` {name: (lo, hi)} (see the module)."""
    lo, hi = checked_range(gain, lo, hi)
    if gain in params or gain in tolerances:
        raise ValueError(f"{gain} is the tuned gain: give its range, not a value or a tolerance")
    if not tolerances or len(tolerances) > MAX_BOX_PARAMETERS:
        raise ValueError(f"give 1 to {MAX_BOX_PARAMETERS} toleranced parameters, got {len(tolerances)}")
    for name, (a, b) in tolerances.items():
        checked_range(name, a, b)
    if not 3 <= points <= 10_000:
        raise ValueError(f"points = {points!r} must be from 3 to 10000")
    if not 0 <= samples <= 10_000:
        raise ValueError(f"samples = {samples!r} must be from 0 to 10000")
    m = _method(model, method)
    rest = {k: v for k, v in params.items() if k not in tolerances}
    box = box_points(tolerances, samples)

    def worst(g: float) -> float:
        found = [_measure(model, m.name, gain, g, {**rest, **p}) for p in box]
        return math.nan if any(math.isnan(v) for v in found) else max(found)

    grid = np.linspace(lo, hi, points)
    values = np.array([worst(float(g)) for g in grid])
    if not np.isfinite(values).any():
        raise Undecided(f"no gain of {lo!r}:{hi!r} could be decided at every point of the box", {})
    i = int(np.nanargmin(values))
    a, b = grid[max(i - 1, 0)], grid[min(i + 1, points - 1)]
    (a, b), (c, fc), (d, fd) = golden_section(worst, a, b, TOLERANCE * (hi - lo))
    measure, best = min((v, g) for v, g in [(values[i], grid[i]), (fc, c), (fd, d)] if math.isfinite(v))
    tally = {"stable": 0, "unstable": 0, "undecided": 0}
    worst_point, worst_value = None, -math.inf
    for p in box:
        found = verdicts.stability(model, method=m.name, **{**rest, **p, gain: float(best)})
        tally[{True: "stable", False: "unstable", None: "undecided"}[found["stable"]]] += 1
        value = _measure(model, m.name, gain, float(best), {**rest, **p})
        if value > worst_value:
            worst_point, worst_value = p, value
    accuracy = (f"the worst case over {len(box)} box points (2^{len(tolerances)} corners, the centre"
                + (f", {samples} Halton points" if samples else "") + "; the worst over the whole box can be worse "
                f"inside it); minimizer within [{a:.9g}, {b:.9g}] when unimodal there, grid spacing "
                f"{grid[1] - grid[0]:.3g}")
    return Goal(model, m.name, f"best worst case of {gain} over the tolerances", {gain: float(best)},
                f"worst_{_measure_name(m)}", float(measure), accuracy,
                {"worst_point": worst_point, "box_points": len(box), "verdicts_at_best": tally,
                 "skipped_undecided": int(np.count_nonzero(~np.isfinite(values)))})
