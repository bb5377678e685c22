"""Monte Carlo robustness of a stability verdict: the share of stable samples when
parameters vary within tolerances around their nominal values, for one point or for
every value of a gain.

Each toleranced parameter is drawn uniformly from [v(1 − t), v(1 + t)] (relative
tolerance t around the nominal v), independently, from one seeded generator; the
same samples serve every gain value (common random numbers), and they are drawn
before the work is split, so that every executor (:mod:`derive.sweep`) gives the
same result. Each sample is decided by the method's decider
(:func:`derive.chart.decide_points`); an undecided sample counts apart. The stable
share comes with its 95 % Wilson score interval.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import arguments, chart, lookup, sweep
from .domains import check_value

BATCH = 64
"""Samples per sweep task."""
ROW_KEYS = ("stable", "unstable", "undecided", "outside", "share", "interval")
"""The keys of a result row besides the gain."""
Z95 = 1.959963984540054


def parse_tolerance(text: str) -> tuple[str, float]:
    """``NAME=10%`` or ``NAME=0.1`` (relative); ValueError otherwise."""
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise ValueError(f"a tolerance is NAME=PERCENT% or NAME=FRACTION, got {text!r}")
    try:
        fraction = float(value[:-1]) / 100 if value.endswith("%") else float(value)
    except ValueError:
        raise ValueError(f"tolerance of {name}: {value!r} is not a number") from None
    if not (math.isfinite(fraction) and fraction >= 0):
        raise ValueError(f"tolerance of {name} must be finite and >= 0, got {value!r}")
    return name, fraction


def wilson(successes: int, total: int) -> tuple[float, float]:
    """95 % Wilson score interval of a proportion."""
    if total == 0:
        return math.nan, math.nan
    p = successes / total
    denominator = 1 + Z95**2 / total
    centre = (p + Z95**2 / (2 * total)) / denominator
    half = Z95 * math.sqrt(p * (1 - p) / total + Z95**2 / (4 * total**2)) / denominator
    return max(0.0, centre - half), min(1.0, centre + half)


def stable_share(model: str, tolerances: dict, samples: int = 1000, gain: chart.Axis | None = None,
                 method: str | None = None, seed: int = 0, executor: str = "local", scheduler: str | None = None,
                 workers: int | None = None, progress: bool | None = None, backend: str = "auto", **params) -> dict:
    """Stable share of ``samples`` draws of the toleranced parameters (``tolerances``:
    name → relative tolerance) at the nominal ``params``, for each value of the
    ``gain`` axis if given. Returns the method, the tolerances and one row per gain
    value: ``stable``, ``unstable``, ``undecided``, ``outside`` counts, the stable
    ``share`` (of the decided samples) and its ``interval``."""
    sweep.check_executor(executor, scheduler)
    if samples < 1:
        raise ValueError("samples must be at least 1")
    if not tolerances:
        raise ValueError("give at least one tolerance (NAME=PERCENT%)")
    m = lookup._method(model, method)
    spec = arguments._method_spec(model, m)
    names = spec.input_names
    domains = {i.name: i.domain for i in spec.inputs}
    for name in [*tolerances, *([gain.name] if gain else [])]:
        if name not in names:
            raise ValueError(f"{name!r} is not a parameter of method {m.name}; parameters: {', '.join(names)}")
    if gain is not None:
        if gain.name in tolerances:
            raise ValueError(f"parameter {gain.name} is the gain: it takes no tolerance")
        if gain.name in params:
            raise ValueError(f"parameter {gain.name} is the gain: do not give it a value")
        for value in gain.values:
            check_value(gain.name, value, domains[gain.name])
    gains = gain.values if gain is not None else np.array([np.nan])
    nominal = arguments._inputs(model, dataclasses.replace(spec, constraints=()),
                          {**params, **({gain.name: gains[0]} if gain else {})})
    rng = np.random.default_rng(seed)
    draws = {}
    for name, t in tolerances.items():
        if domains[name] == "positive_integer":
            raise ValueError(f"parameter {name} is an integer: it takes no tolerance")
        lo, hi = nominal[name] * (1 - t), nominal[name] * (1 + t)
        for end in (lo, hi):
            check_value(name, end, domains[name])
        draws[name] = rng.uniform(min(lo, hi), max(lo, hi), samples)
    backend = chart.fastest_backend(model, backend)
    tasks = []
    for start in range(0, samples, BATCH):
        columns = {n: np.full(min(BATCH, samples - start), v) for n, v in nominal.items()}
        columns.update({n: d[start:start + BATCH] for n, d in draws.items()})
        tasks.append(dict(model=model, method=m, backend=backend, columns=columns,
                          gain=gain.name if gain else None, gains=gains))
    results = sweep.run(decide_batch, tasks, executor, scheduler, workers,
                        [len(t["columns"][names[0]]) * len(gains) for t in tasks], progress, "samples")
    verdicts = np.concatenate(results, axis=1)
    rows = []
    for value, row in zip(gains, verdicts):
        counts = {chart.LABELS[v]: int(np.count_nonzero(row == v)) for v in chart.LABELS}
        decided = counts["stable"] + counts["unstable"]
        share = counts["stable"] / decided if decided else math.nan
        rows.append({**({gain.name: float(value)} if gain else {}), **counts,
                     "share": share, "interval": list(wilson(counts["stable"], decided))})
    return {"model": model, "method": m.name, "samples": samples, "seed": seed,
            "tolerances": {k: float(v) for k, v in tolerances.items()},
            "nominal": {k: v for k, v in nominal.items() if not gain or k != gain.name}, "rows": rows}


def decide_batch(task: dict) -> np.ndarray:
    """Verdicts (rows: gain values, columns: the task's samples) of one sweep task."""
    rows = []
    for value in task["gains"]:
        columns = dict(task["columns"])
        if task["gain"]:
            columns[task["gain"]] = np.full(len(next(iter(columns.values()))), value)
        rows.append(chart.decide_points(task["model"], task["method"], task["backend"], columns)[0])
    return np.array(rows)
