"""The gain that makes a closed loop decay fastest, at run time: the gain in [lo, hi]
that minimizes the spectral abscissa of the exact delay system (the largest real part
of its roots) or the spectral radius of the exact map, with the margins at that gain.

A polynomial method (``hurwitz``, ``schur``) whose coefficients are affine in the gain,
p = D + g N (checked at five gains of the range), is solved as a value by
:mod:`derive.tune_poly`: the best of a complete candidate set (the ends, the multiple
roots, the gains where two branches level, the stationary points), each candidate
solved by Newton on its own equations, then confirmed by the method's certified verdict
at the tuned gain. Every other method takes the search below, and an exact-delay, state
matrix or map method then solves the level point of its two top branches where the search
ends next to one (:mod:`derive.tune_delay`).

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

from . import decide, runtime, sweeps, tune_delay, tune_poly, verdicts
from .arguments import _call, _checked, _method_spec
from .decide import Undecided
from .lookup import _function, _method, _model

TOLERANCE = 1e-7
"""Golden-section stops when the bracket is this share of hi − lo."""
GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0
POLYNOMIAL_KINDS = ("hurwitz", "schur")
AFFINE_TOL = 1e-10
"""The coefficients at the five probe gains must lie on D + g N to this share of their largest."""
AGREEMENT = 1e-4
"""The certified verdict's measure at the tuned gain must agree with the solved one to this
share of max(1, |measure|) (the verdict's roots are numpy's: a k-fold root to about
EPS^(1/k), 6e-6 for a triple one)."""


@dataclass(frozen=True)
class Tuning:
    """The tuned ``gain`` = ``best`` with its ``measure`` (abscissa in 1/s or the model's
    time, or spectral radius), ``bracket`` (the true minimizer lies in it when the
    measure is unimodal there), the grid ``spacing``, the ``critical`` gain (upper edge
    of stability from small gains) and ``gain_margin`` = critical / best, the
    ``delay_margin`` at the best gain (delay methods), and the scanned grid. A polynomial
    loop solved as a value (:mod:`derive.tune_poly`) also has the candidate's ``kind``,
    the estimated rounding ``gain_error`` and ``measure_error``, the ``candidates`` count
    and the certified ``verdict`` (stable True, False, None undecided) at the best gain;
    ``bracket`` is then best ± gain_error. So has a searched optimum refined to a level
    point (``kind`` "level of two branches (refined)", no ``candidates``)."""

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
    kind: str | None = None
    gain_error: float | None = None
    measure_error: float | None = None
    candidates: int | None = None
    verdict: bool | None = None

    def to_dict(self) -> dict:
        if self.kind is None:
            accuracy = (f"minimizer within the bracket of width {self.bracket[1] - self.bracket[0]:.3g} "
                        f"(grid spacing {self.spacing:.3g}: a minimum narrower than it can be missed)")
            solved = {}
        else:
            how = (f"the optimum of D + {self.gain} N solved as a value ({self.kind}, the best of "
                   f"{self.candidates} candidates)" if self.candidates is not None else
                   f"the search's optimum solved as the level point of the two rightmost branches (a minimum "
                   f"narrower than the grid spacing {self.spacing:.3g} can be missed)")
            accuracy = (f"{how}: {self.gain} to {self.gain_error:.2g}, the {self.measure_name} to "
                        f"{self.measure_error:.2g} (rounding estimates)")
            solved = {"optimum": self.kind, "stable_at_best": self.verdict}
        return {"model": self.model, "method": self.method, self.gain: self.best, self.measure_name: self.measure,
                **solved, "bracket": list(self.bracket), "grid_spacing": self.spacing, "accuracy": accuracy,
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
    solved = _solved(model, m, gain, lo, hi, params)
    refined = None
    if solved is not None:
        found, rate, loop = solved
        best, measure = found.gain, found.measure * rate
        values = np.array([loop.measure(g) * rate for g in grid])
        a, b = max(best - found.gain_error, lo), min(best + found.gain_error, hi)
    else:
        values = np.array([_measure(model, m.name, gain, g, params) for g in grid])
        if not np.isfinite(values).any():
            raise Undecided(f"no gain of {lo!r}:{hi!r} could be decided", {})
        i = int(np.nanargmin(values))
        a, b = grid[max(i - 1, 0)], grid[min(i + 1, points - 1)]
        (a, b), (c, fc), (d, fd) = golden_section(lambda x: _measure(model, m.name, gain, x, params), a, b,
                                                  TOLERANCE * (hi - lo))
        candidates = [(values[i], grid[i]), (fc, c), (fd, d)]
        measure, best = min((v, g) for v, g in candidates if math.isfinite(v))
        refined = _refined(model, m, gain, lo, hi, best, measure, params) if m.kind in REFINED_KINDS else None
        if refined is not None:
            best, measure, gain_error, measure_error, verdict = refined
            a, b = max(best - gain_error, lo), min(best + gain_error, hi)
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
    extra = {}
    if solved is not None:
        extra = dict(kind=found.kind, gain_error=found.gain_error, measure_error=found.measure_error * rate,
                     candidates=len(solved[2].candidates), verdict=solved[2].verdict)
    elif refined is not None:
        extra = dict(kind="level of two branches (refined)", gain_error=gain_error, measure_error=measure_error,
                     verdict=verdict)
    return Tuning(model, m.name, gain, float(best), "spectral_radius" if m.discrete else "abscissa", float(measure),
                  (float(a), float(b)), float(grid[1] - grid[0]), critical,
                  critical / best if critical is not None and best > 0 else None, delay, margin,
                  int(np.count_nonzero(~np.isfinite(values))), grid, values, **extra)


def _outputs(model: str, m, gain: str, g: float, params: dict) -> tuple[list, dict, float]:
    """The outputs of method ``m``'s generated function at ``gain`` = g, the method's
    values, and the factor from its roots to the reported ones (the time scale of a
    dimensional call, else 1)."""
    spec = _method_spec(model, m)
    call = _call(model, spec, {**params, gain: g})
    values = _checked(model, spec, call.values())
    function = _function(model, m.function)
    inputs = {k: v for k, v in values.items() if k in set(function.input_names)}
    out = runtime.call(model, function, "python", inputs, flatten=False)
    rate = 1.0 if m.discrete else verdicts._root_rate(call)
    return [out[o.name] for o in function.outputs], values, float(rate)


def _coefficients(model: str, m, gain: str, g: float, params: dict) -> tuple[np.ndarray, float]:
    """The generated polynomial's coefficients (highest first) of method ``m`` at ``gain`` = g
    and the factor from its roots to the reported ones."""
    outputs, _, rate = _outputs(model, m, gain, g, params)
    return np.ravel(outputs).astype(float), rate


REFINED_KINDS = ("delay", "eigenvalues", "map")
"""Methods whose search's optimum is refined to a level point (:mod:`derive.tune_delay`)."""


def _matrices(model: str, m, gain: str, params: dict):
    """g → (A0, [(A_i, τ_i), …]) of an exact-delay method (zero delays folded into A0), or
    (A, []) of a state matrix or a map."""
    def matrices(g: float):
        outputs, values, _ = _outputs(model, m, gain, g, params)
        if m.kind != "delay":
            return np.array(outputs[0], dtype=float), []
        return decide._undelayed_terms(*decide._delayed(outputs, m, values), m)
    return matrices


def _refined(model: str, m, gain: str, lo: float, hi: float, best: float, measure: float, params: dict):
    """(gain, measure, gain error, measure error, verdict) of the level point of the two
    top branches next to the searched ``best`` of a matrix method (:mod:`derive.tune_delay`),
    confirmed by the verdict there; None where the optimum is no such point or the
    refinement is not confirmed (the search's answer stands)."""
    name = "spectral_radius" if m.discrete else "abscissa"
    try:
        found = verdicts.stability(model, method=m.name, **{**params, gain: best})
        rate = _outputs(model, m, gain, best, params)[2]
        roots = [complex(re, im) / rate for re, im in found["roots"]]
        solved = tune_delay.refined(_matrices(model, m, gain, params), roots, best, lo, hi, m.discrete)
        if solved is None:
            return None
        g, la, _, gain_error, measure_error = solved
        checked = verdicts.stability(model, method=m.name, **{**params, gain: float(g)})
    except (ValueError, ArithmeticError, np.linalg.LinAlgError, Undecided):
        return None
    value = (abs(la) if m.discrete else la.real) * rate
    scale = max(1.0, abs(value))
    if not (abs(checked[name] - value) <= 1e-8 * scale and value <= measure + 1e-9 * scale):
        return None
    return float(g), float(value), float(gain_error), float(measure_error * rate), checked["stable"]


def affine_loop(model: str, m, gain: str, lo: float, hi: float, params: dict):
    """(D, N, rate) where method ``m`` is a polynomial method whose coefficients are D + g N
    in ``gain`` over [lo, hi] (least squares through five probe gains, every probe within
    :data:`AFFINE_TOL`; the time scale the same at each), else None."""
    if m.kind not in POLYNOMIAL_KINDS:
        return None
    probes = lo + (hi - lo) * np.array([0.0, 0.25, 0.5, 0.75, 1.0])
    try:
        found = [_coefficients(model, m, gain, float(g), params) for g in probes]
    except (ValueError, ArithmeticError, runtime.OutsideAccuracy):
        return None
    coeffs = np.array([c for c, _ in found])
    rates = np.array([r for _, r in found])
    if not (np.all(np.isfinite(coeffs)) and np.all(rates == rates[0]) and np.isfinite(rates[0]) and rates[0] > 0):
        return None
    design = np.column_stack([np.ones_like(probes), probes])
    (D, N), *_ = np.linalg.lstsq(design, coeffs, rcond=None)
    fixed = np.all(coeffs == coeffs[0], axis=0)  # not moved by the gain: exactly so in N
    D, N = np.where(fixed, coeffs[0], D), np.where(fixed, 0.0, N)
    scale = np.abs(coeffs).max(axis=1, keepdims=True)
    if not np.all(np.abs(coeffs - (D + probes[:, None] * N)) <= AFFINE_TOL * scale) or not np.any(N):
        return None
    zero = np.all(coeffs == 0.0, axis=0)
    return D[~zero], N[~zero], float(rates[0])


def _solved(model: str, m, gain: str, lo: float, hi: float, params: dict):
    """(best candidate, rate, solution with the loop's measure) of a polynomial loop affine in
    the gain, confirmed by the method's verdict at the tuned gain; None where the loop is
    not such a loop or the verdict's measure disagrees (then the search of the module)."""
    loop = affine_loop(model, m, gain, lo, hi, params)
    if loop is None:
        return None
    D, N, rate = loop
    try:
        found = tune_poly.optimum(D, N, lo, hi, m.discrete)
    except (ValueError, ArithmeticError, np.linalg.LinAlgError):
        return None
    if found.unresolved or found.best.measure > found.node_minimum + 1e-9 * max(1.0, abs(found.node_minimum)):
        return None
    verdict = verdicts.stability(model, method=m.name, **{**params, gain: float(found.best.gain)})
    checked = verdict["spectral_radius"] if m.discrete else verdict["abscissa"]
    if not abs(checked - found.best.measure * rate) <= AGREEMENT * max(1.0, abs(found.best.measure * rate)):
        return None
    return found.best, rate, _Measured(tune_poly.Loop(D, N, m.discrete), found.candidates, verdict["stable"])


@dataclass(frozen=True)
class _Measured:
    """The solved loop's measure at any gain, its candidates and the verdict at the best gain."""

    loop: tune_poly.Loop
    candidates: tuple
    verdict: bool | None

    def measure(self, g: float) -> float:
        return self.loop.measure(g)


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
