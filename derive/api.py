"""The Python API behind the ``forcestab`` command line, at run time: evaluate a
generated function, decide stability, find stable intervals, critical gains and
delay margins. It reads ``generated/manifest.json`` and the generated evaluators
only (numpy, and scipy or CasADi where a method or backend needs them); deriving and
writing ``generated/`` is the build layer's (:mod:`derive.pipeline.generate`).

Every call takes a model's dimensional parameters as well as its dimensionless ones
(:mod:`derive.units`); the default method is the model's first exact one; an answer
from an approximation (a method that ``approximates`` another) carries its measured
error against the exact answer at that point (:mod:`derive.trust`).

The verdict contract: ``stability`` answers ``stable`` True, False or None
(undecided, with a ``reason``); ``stable_intervals``, ``critical_gain`` and
``delay_margin`` rest on decided verdicts only and raise
:class:`derive.decide.Undecided` (with the decided part in ``partial``) where an
undecided verdict would change the answer. Bad input raises ValueError naming the
parameter. The model, function and gain are positional, the options (``method``,
``backend``, ``samples``, ``lo``, ``hi``) are never taken for model parameters.
"""
from __future__ import annotations

import dataclasses
import functools
import math
import operator

import numpy as np

from . import boundaries, classify, decide, gain_delay, plausible, progress, runtime, search, suggest, trust, units
from .decide import Undecided
from .domains import check_value, domain_text
from .manifest import BACKENDS, Function, Input, Method, Model


class MissingParameter(ValueError):
    """Parameters a generated function needs that the call did not give; the API
    rephrases it in terms of the user's call (:func:`_phrased`)."""

    def __init__(self, function: str, missing: list[str], needs: list[str]):
        super().__init__(f"missing parameter {', '.join(missing)}; {function} needs {', '.join(needs)}")
        self.function, self.missing, self.needs = function, missing, needs


class NotAnInput(ValueError):
    """Parameters of the model that the called function does not take."""

    def __init__(self, function: str, unused: list[str], needs: list[str]):
        super().__init__(f"parameter {', '.join(unused)} is not an input of {function}; inputs: {', '.join(needs)}")
        self.function, self.unused, self.needs = function, unused, needs


class Requirement(ValueError):
    """A requirement between inputs (e.g. Mp > Mn) that the values break."""

    def __init__(self, function: str, text: str):
        super().__init__(f"{function}: requires {text}")
        self.function, self.text = function, text


def models() -> list[str]:
    return sorted(runtime.manifest().models)


def _model(model: str) -> Model:
    entries = runtime.manifest().models
    if model not in entries:
        raise ValueError(suggest.unknown("model", model, sorted(entries)))
    return entries[model]


def _function(model: str, function: str) -> Function:
    functions = _model(model).functions
    if function not in functions:
        raise ValueError(suggest.unknown("function", function, functions, f" of model {model}"))
    return functions[function]


SWEEPS = {"stable_intervals": "intervals", "critical_gain": "critical", "delay_margin": "margin"}
"""API functions whose second argument is a swept parameter, and their commands."""


def _phrased(fn):
    """Run an API call with its parameters checked for plausibility (a
    :class:`~derive.plausible.PlausibilityWarning` per implausible dimensional value)
    and the errors of the generated functions it calls phrased in terms of the call:
    which parameters the call needs, not which internal function does."""
    command = SWEEPS.get(fn.__name__, {"evaluate": "eval"}.get(fn.__name__, fn.__name__))

    @functools.wraps(fn)
    def call(model, *args, **kwargs):
        params = {k: v for k, v in kwargs.items() if k not in ("method", "backend", "sensitivities", "samples")}
        if isinstance(model, str) and model in runtime.manifest().models:
            parameters = _model(model).parameters
            if fn.__name__ == "stable_intervals" and len(args) >= 3:
                params = {**params, args[0]: args[2]} if args[0] not in params else params
            plausible.check(parameters, params)
        try:
            return fn(model, *args, **kwargs)
        except (MissingParameter, NotAnInput, Requirement) as error:
            raise ValueError(_rephrase(error, command, model, args, kwargs)) from None
    return call


def _rephrase(error: ValueError, command: str, model: str, args: tuple, kwargs: dict) -> str:
    """The message of ``error`` for the user's call ``command model ...``."""
    sweep = args[0] if command in SWEEPS.values() and args else None
    where = f"{command} {model}" + (f" {args[0]}" if args and command != "stability" else "")
    if command != "eval":
        try:
            where += f" (method {_method(model, kwargs.get('method')).name})"
        except ValueError:
            pass
    if isinstance(error, Requirement):
        return f"{where}: the parameters must satisfy {error.text}"
    scaling = _model(model).scaling
    physical = scaling is not None and error.function == scaling.function and command != "eval"
    needs = [n for n in error.needs if n != sweep]
    text = f"in physical units it needs {', '.join(needs)}" if physical else f"it needs {', '.join(needs) or 'nothing'}"
    if not physical and scaling is not None and command != "eval":
        dimensional = sorted(units.scaling_inputs(model) - {sweep}, key=str.lower)
        text += f", or in physical units {', '.join(dimensional)}"
    if sweep:
        text += f" ({sweep} is swept)"
    if isinstance(error, MissingParameter):
        return f"{where}: missing parameter {', '.join(error.missing)}; {text}"
    return f"{where}: {', '.join(error.unused)} is not a parameter of this call; {text}"


def _inputs(model: str, spec: Function, params: dict) -> dict[str, float]:
    """Checked input values of a function: unknown, missing and out-of-domain
    parameters raise ValueError naming them; a parameter left out takes its
    default (manifest ``default``) if the model declares one."""
    names = spec.input_names
    declared = _model(model).parameters
    known = set(declared)
    unknown = sorted(set(params) - known)
    if unknown:
        raise ValueError(suggest.unknown("parameter", unknown[0], sorted(known, key=str.lower), f" of model {model}"))
    unused = sorted(set(params) - set(names))
    if unused:
        raise NotAnInput(spec.name, unused, names)
    params = {**{n: declared[n].default for n in names if n not in params and declared[n].default is not None},
              **params}
    missing = [n for n in names if n not in params]
    if missing:
        raise MissingParameter(spec.name, missing, names)
    values = {i.name: check_value(i.name, params[i.name], i.domain) for i in spec.inputs}
    for c in spec.constraints:
        if not runtime.holds(c.python, values):
            raise Requirement(spec.name, c.text)
    for c in (spec.accuracy.conditions if spec.accuracy else ()):
        if not runtime.holds(c.python, values, model):
            at = ", ".join(f"{k} = {values[k]!r}" for k in values if _names(k, c.text))
            raise runtime.OutsideAccuracy(f"{spec.name}: {at} is outside its accurate domain, which requires "
                                          f"{c.text}")
    return values


def _names(name: str, text: str) -> bool:
    """Whether the condition ``text`` mentions the parameter ``name`` (as a word)."""
    return name in text.replace("(", " ").replace(")", " ").replace("*", " ").split()


@_phrased
def evaluate(model: str, function: str, /, *, backend: str = "python", sensitivities: bool = False,
             **params) -> dict[str, float]:
    """Evaluate a generated function; matrix outputs appear as ``name[i,j]``.

    With ``backend="casadi"`` and ``sensitivities=True`` the derivatives of every
    output with respect to every input are added as ``d<output>_d<input>`` (by AD).
    """
    spec = _function(model, function)
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; known: {', '.join(BACKENDS)}")
    if backend not in spec.backends:
        raise ValueError(f"{function} has no {backend} backend; it has: {', '.join(spec.backends)}")
    if sensitivities and backend != "casadi":
        raise ValueError("sensitivities need backend casadi")
    values = _inputs(model, spec, params)
    result = runtime.call(model, spec, backend, values)
    if sensitivities:
        result.update(runtime.sensitivities(model, spec, values))
    return result


def _method(model: str, method: str | None) -> Method:
    """A stability method of the model (``None``: the first exact one it declares, i.e.
    the first that ``approximates`` nothing), or ``padeMN`` (digits m <= n) realized
    numerically from its exact delay method."""
    methods = _model(model).stability
    if method is None:
        method = next((name for name, m in methods.items() if not m.approximates), None)
    return decide.resolve(model, methods, method)


def _call(model: str, spec: Function, params: dict, sweep: str | None = None) -> units.Call:
    """The parameters of a call on their way to the inputs of ``spec`` (dimensional ones
    through the model's scaling)."""
    return units.prepare(model, spec.input_names, params,
                         lambda fn, p: _inputs(model, fn, p), sweep)


def _scaled_roots(result: dict, rate: float) -> dict:
    """Roots and abscissa of a continuous-time result in 1/s (times the time scale)."""
    return {**result, "abscissa": result["abscissa"] * rate,
            "roots": [[re * rate, im * rate] for re, im in result["roots"]], "root_unit": "1/s"}


def _method_spec(model: str, method: Method) -> Function:
    """The function spec of a method, its inputs extended by the delays of a
    ``delay`` method (which must be positive)."""
    spec = _function(model, method.function)
    if not method.delayed:
        return spec
    parameters = _model(model).parameters
    delays = tuple(Input(d, parameters[d].unit, parameters[d].description, "positive", domain_text(d, "positive"))
                   for d in method.delays)
    return dataclasses.replace(spec, inputs=spec.inputs + delays)


def _roots(model: str, method: Method, values: dict) -> tuple[np.ndarray, dict]:
    """Roots (or multipliers) of ``method`` at ``values`` and the details of the
    decision, ``stable`` (True, False or None) and ``reason`` among them. A point
    outside the accurate domain of the method's function is undecided."""
    spec = _function(model, method.function)
    names = set(spec.input_names)
    inputs = {k: v for k, v in values.items() if k in names}
    try:
        _inputs(model, spec, inputs)
    except runtime.OutsideAccuracy as error:
        return np.zeros(0, complex), {"stable": None, "reason": str(error)}
    out = runtime.call(model, spec, "python", inputs, flatten=False)
    rtol = spec.accuracy.rtol if spec.accuracy else 0.0
    try:
        found = decide.decide(method, [out[o.name] for o in spec.outputs], values, rtol)
    except (ArithmeticError, np.linalg.LinAlgError, ValueError) as error:
        return np.zeros(0, complex), {"stable": None, "reason": f"the decider failed: {error}"}
    return found.roots, {"stable": found.stable, **found.details, **({"reason": found.reason} if found.reason else {})}


@_phrased
def stability(model: str, /, *, method: str | None = None, **params) -> dict:
    """Stability verdict of ``model`` at one parameter point: ``stable`` is True,
    False or None (undecided: a deciding quantity within its error bound, the exact
    engine not converged, or the point outside the accurate domain of the method's
    generated function), and an undecided verdict says why in ``reason``.

    Returns ``stable`` and the ``roots`` as [re, im]: for a continuous-time method the
    characteristic roots by decreasing real part and their ``abscissa`` (largest real
    part; structural roots at the origin excluded), for a discrete-time method the
    multipliers by decreasing modulus and their ``spectral_radius``. Polynomial
    methods add the coefficients and the ``conditions`` that decided
    (Liénard–Chipart or Schur–Cohn). The exact delay method (kind ``delay``) returns
    every root right of the imaginary axis and at least six rightmost ones, with
    ``converged``, the achieved ``accuracy`` (largest last Newton step or relative
    residual) and the collocation size ``nodes``; a result that did not converge
    says why in ``reason``.
    """
    m = _method(model, method)
    spec = _method_spec(model, m)
    call = _call(model, spec, params)
    values = _checked(model, spec, call.values())
    result = _decided(model, m, values)
    scale = call.rate if call.dimensional is not None and call.rate is not None and not m.discrete else None
    if m.approximates:
        try:
            exact = _decided(model, _method(model, m.approximates), values)
        except (ValueError, Undecided) as error:
            result.update(trust.unavailable(error))
        else:
            if scale is not None:
                exact = _scaled_roots(exact, scale)
            result.update(trust.verdict(result, exact))
    if call.dimensional is not None:
        result["dimensionless"] = values
    return _scaled_roots(result, scale) if scale is not None else result


def _decided(model: str, m: Method, values: dict) -> dict:
    """The stability result of the method ``m`` at the method's own ``values``."""
    roots, result = _roots(model, m, values)
    discrete = m.discrete
    order = sorted(roots, key=(lambda z: (-abs(z), -z.imag)) if discrete else (lambda z: (-z.real, -z.imag)))
    measure = ({"spectral_radius": float(np.abs(roots).max()) if roots.size else math.nan} if discrete else
               {"abscissa": float(max(r.real for r in roots)) if roots.size else math.nan})
    stable = result.pop("stable")
    reason = result.pop("reason", "")
    return {"model": model, "method": m.name, "stable": stable, **({"reason": reason} if stable is None else {}),
            **measure, "roots": [[float(z.real), float(z.imag)] for z in order],
            "excluded_roots_at_origin": m.excluded_roots, **result}


def _checked(model: str, spec: Function, params: dict) -> dict[str, float]:
    """The input values of ``spec`` checked for domains and requirements; the accurate
    domain is left to the decision (outside it the verdict is undecided)."""
    return _inputs(model, dataclasses.replace(spec, accuracy=None), params)


INTERVAL_POLICY = search.Policy(rtol=5e-10)
"""Edges of stable intervals: bisected to 1e-9 relative width."""
CRITICAL_POLICY = search.Policy(scan=200, rtol=1e-12, limit=1e12)
"""Critical gains: doubling up to 1e12, a 200-point scan, bisection to 1e-12 relative."""


class Intervals(list):
    """Stable intervals: a list of (lo, hi) pairs; ``details`` says how they were found
    and, for an approximation, their measured error against the exact ones."""

    details: dict

    def __init__(self, intervals, details: dict | None = None):
        super().__init__(intervals)
        self.details = details or {}


def _sweep(model: str, gain: str, method: str | None, params: dict):
    """The method, its input spec, the call and the domain of the swept ``gain``;
    ValueError if the method has no such parameter or ``params`` gives it a value."""
    m = _method(model, method)
    spec = _method_spec(model, m)
    names = spec.input_names
    scaled = units.scaling_inputs(model)
    if gain not in names and gain not in scaled:
        raise ValueError(f"unknown gain {gain!r} for method {m.name}{suggest.hint(gain, [*names, *scaled])}; "
                         f"parameters: {', '.join(names)}"
                         + (f" or the dimensional {', '.join(sorted(scaled))}" if scaled else ""))
    if gain in params:
        raise ValueError(f"parameter {gain} is the gain: do not give it a value")
    call = _call(model, spec, params, sweep=gain)
    if call.dimensional is not None and gain in scaled:
        domain = _model(model).parameters[gain].domain
    else:
        domain = next(i.domain for i in spec.inputs if i.name == gain)
    return m, spec, call, domain


def _verdict(model: str, m: Method, spec: Function, call: units.Call, gain: str, domain: str):
    """``roots(g)``: roots and details of ``m`` with the swept parameter at g (checked;
    outside the accurate domain the verdict is undecided)."""
    def roots(g: float):
        values = _checked(model, spec, call.values(check_value(gain, g, domain)))
        return _roots(model, m, values)
    return roots


def _labels(gain: str, roots, reasons: list):
    """``verdict(g)`` (True, False or None) from ``roots(g)``, the reasons of undecided
    verdicts collected in ``reasons``."""
    def verdict(g: float) -> bool | None:
        result = roots(g)[1]
        if result["stable"] is None:
            reasons.append(f"at {gain} = {g!r}: {result.get('reason', 'undecided')}")
        return result["stable"]
    return verdict


class _progress:
    """``with _progress(verdict, total, label) as counted``: ``verdict`` counted on a
    progress bar (stderr, a terminal only, :mod:`derive.progress`)."""

    def __init__(self, verdict, total: int, label: str):
        self.verdict, self.advance = verdict, progress.bar(total, label, unit="verdicts")

    def __enter__(self):
        def counted(g):
            self.advance(1)
            return self.verdict(g)
        return counted

    def __exit__(self, *_):
        self.advance(None)


def _samples(samples) -> int:
    try:
        count = operator.index(samples)
    except TypeError:
        raise ValueError(f"samples must be an integer, got {samples!r}") from None
    if count < 2:
        raise ValueError(f"samples must be at least 2, got {count}")
    return count


def _form(model: str, values: dict) -> boundaries.Form | None:
    """The numbers of the model's gain–delay form at the method's ``values``, or None."""
    entry = _model(model).gain_delay
    if entry is None:
        return None
    spec = _function(model, entry.function)
    names = spec.input_names
    if not set(names) <= set(values):
        return None
    out = runtime.call(model, spec, "python", {n: values[n] for n in names}, flatten=False)
    column = lambda name: tuple(float(row[0]) for row in out[name])  # noqa: E731
    return boundaries.Form(column("D"), column("N"), column("p"), column("q"), entry.real, entry.offset)


@_phrased
def stable_intervals(model: str, gain: str, lo: float, hi: float, /, *, method: str | None = None,
                     samples: int = 2001, **params) -> Intervals:
    """Maximal sub-intervals of [lo, hi] of the parameter ``gain`` (dimensional or not)
    in which the model is stable.

    With the exact method, where ``gain`` is the gain of the model's gain–delay form
    (or its dimensional partner), the edges are the exact crossing gains at the delay
    (:mod:`derive.boundaries`) and one exact verdict labels each piece between them.
    Otherwise the verdict is sampled at ``samples`` equidistant points and every change
    is bisected to 1e-9 relative: an interval shorter than (hi − lo)/samples can be
    missed. An approximate method's answer carries its error against the exact edges
    in ``details`` (also when those come from the form).

    Only decided verdicts make an interval: a change of verdict whose undecided band is
    no wider than the bisection's tolerance is an edge; a band up to :data:`EDGE_BAND`
    between a stable and an unstable run is the uncertainty of its edge (the interval
    ends where the band begins); any other undecided part raises
    :class:`~derive.decide.Undecided` whose ``partial`` holds ``intervals`` (the
    decided-stable ones) and ``undecided`` (the ranges of undecided verdicts)."""
    samples = _samples(samples)
    m, spec, call, domain = _sweep(model, gain, method, params)
    lo = check_value(gain, lo, domain)
    hi = check_value(gain, hi, domain)
    if not lo < hi:
        raise ValueError(f"range of {gain}: need lo < hi, got {lo}:{hi}")
    reasons = []
    verdict = _labels(gain, _verdict(model, m, spec, call, gain, domain), reasons)
    found = _crossing_intervals(model, m, call, gain, lo, hi, verdict)
    if found is not None:
        return Intervals(found, {"method": m.name, "edges": "exact crossings of the gain-delay form"})
    with _progress(verdict, samples, f"{model} {gain}") as counted:
        runs = search.segments(counted, np.linspace(lo, hi, samples), INTERVAL_POLICY)
    result = [(float(r.start), float(r.stop)) for r in runs if r.verdict is True]
    undecided = [(float(r.start), float(r.stop)) for i, r in enumerate(runs)
                 if r.verdict is None and not _edge_band(runs, i)]
    certified = _certified_from_zero(model, m, spec, call, gain, domain) if undecided else None
    if certified is not None:  # undecided verdicts inside (0, edge) of a generated crossing function are stable
        result = _merged(result + [(max(a, 0.0), min(b, certified)) for a, b in undecided if a < certified and b > 0])
        undecided = [piece for a, b in undecided
                     for piece in ((a, min(b, 0.0)), (max(a, certified), b)) if piece[0] < piece[1]]
    if undecided:
        where = ", ".join(f"[{a!r}, {b!r}]" for a, b in undecided)
        raise Undecided(f"{m.name}: the verdict is undecided for {gain} in {where} ({reasons[0]})",
                        {"intervals": result, "undecided": undecided})
    details = {"method": m.name, "edges": f"verdict sampled at {samples} points, changes bisected",
               **({"certified": f"({gain} = 0, {certified!r}) stable by the generated exact crossing function, "
                                "confirmed by the exact engine"} if certified is not None else {})}
    if m.approximates:
        exact = _method(model, m.approximates)
        try:
            reference = _first_exact_edge(model, exact, call, gain, lo, hi, domain)
        except (ValueError, Undecided) as error:
            details.update(trust.unavailable(error))
        else:
            details.update(trust.intervals(result, lo, reference))
    return Intervals(result, details)


def _certified_from_zero(model: str, m: Method, spec: Function, call: units.Call, gain: str,
                         domain: str) -> float | None:
    """The edge e of the stable interval (0, e) of ``gain`` that the model's generated exact
    crossing function gives and the exact engine confirms (:func:`_crossing_critical`), or None."""
    try:
        found = _crossing_critical(model, m, spec, call, gain, domain)
    except (ValueError, Undecided):
        return None
    return None if found is None else found[gain]


def _merged(pieces: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Intervals that touch or overlap joined, in order."""
    joined: list[tuple[float, float]] = []
    for a, b in sorted(pieces):
        if joined and a <= joined[-1][1]:
            joined[-1] = (joined[-1][0], max(joined[-1][1], b))
        else:
            joined.append((a, b))
    return joined


def _first_exact_edge(model: str, exact: Method, call: units.Call, gain: str, lo: float, hi: float, domain: str):
    """(stable at lo, upper edge of the exact stable interval from lo) by the exact method:
    from lo (if stable) the first crossing gain of the form above it ends the interval
    (no eigenvalue solver beyond the verdict at lo); None without a form for ``gain``."""
    entry = _model(model).gain_delay
    if entry is None or call.target != entry.gain or not call.factor:
        return None
    spec = _method_spec(model, exact)
    values = _checked(model, spec, call.values(lo))
    form = _form(model, values)
    if form is None:
        return None
    stable = _labels(gain, _verdict(model, exact, spec, call, gain, domain), [])(lo)
    if stable is None:
        raise ValueError(f"the exact method {exact.name} is undecided at {gain} = {lo!r}")
    scale = call.factor
    level = max(abs(scale * lo - form.offset), abs(scale * hi - form.offset))
    found = gain_delay.crossing_gains(form.d, form.n, form.p, form.q, values[entry.delay], level, form.real)
    above = sorted(g + form.offset for g, _ in found if g + form.offset > scale * lo)
    return stable, (above[0] / scale if above and above[0] <= scale * hi else hi)


def _crossing_intervals(model: str, m: Method, call: units.Call, gain: str, lo: float, hi: float, stable):
    """Stable intervals of ``gain`` from the exact crossings of the form, if ``m`` is the
    exact delay method and ``gain`` moves the form's gain linearly; else None."""
    entry = _model(model).gain_delay
    if not m.exact_delay or entry is None or call.target != entry.gain or not call.factor:
        return None
    values = _checked(model, _method_spec(model, m), call.values(lo))
    form = _form(model, values)
    if form is None or entry.delay not in values:
        return None
    scale = call.factor

    def back(pieces):
        return [(lo if a == scale * lo else a / scale, hi if b == scale * hi else b / scale) for a, b in pieces]

    try:
        pieces = boundaries.gain_intervals(form, values[entry.delay], scale * lo, scale * hi,
                                           lambda g: stable(g / scale))
    except Undecided as error:
        raise Undecided(f"{m.name}: {error}", {"intervals": back(error.partial["intervals"]),
                                                   "undecided": back(error.partial["undecided"])}) from None
    return back(pieces)


EDGE_BAND = 1e-3
"""An undecided run between a stable and an unstable one, no wider than this relative to
the gain (or to the range searched, near 0), is the rounding band of an edge: the stable
interval ends where it begins (so that every reported interval is decided stable; only
the edge is less sharp)."""


def _edge_band(runs: list, i: int) -> bool:
    """Whether the undecided run ``i`` is the narrow band of an edge: no wider than
    :data:`EDGE_BAND` times the larger of the edge's modulus and the range searched."""
    if not 0 < i < len(runs) - 1 or {runs[i - 1].verdict, runs[i + 1].verdict} != {True, False}:
        return False
    r = runs[i]
    return r.stop - r.start <= EDGE_BAND * max(abs(r.start), abs(r.stop), runs[-1].stop - runs[0].start)


@_phrased
def critical_gain(model: str, gain: str, /, *, method: str | None = None, **params) -> dict:
    """Upper edge of the stable interval of ``gain`` that contains small positive gains.

    ``gain`` and the parameters may be dimensional (e.g. ``kF`` in V/N with ``m1``, ``k``,
    ``T``, …): the edge is in the unit of ``gain`` (``unit``), roots in 1/s. From gain 0
    (or 1e-12 for a positive gain) the step doubles until the model is unstable (up to
    1e12; beyond it the edge is +inf); the range up to that first probe not decided
    stable is then scanned at 200 points, so that an unstable gap wider than 1/200 of it
    is not jumped over, and the first change is bisected to 1e-12 relative
    (:data:`CRITICAL_POLICY` of :mod:`derive.search`).

    Returns ``{gain: edge, "unstable_at", "accuracy", "type", "critical_root", "method"}``:
    ``edge`` is the largest probed gain decided stable, ``unstable_at`` the smallest
    decided unstable above it and ``accuracy`` their distance (the true edge lies between;
    ``undecided_from`` is the first undecided gain above ``edge`` where the verdicts
    between could not be decided); for a discrete method ``type`` is ``hopf`` (complex
    pair: secondary Hopf), ``flip`` (real −1) or ``fold`` (real +1) of the largest
    multiplier at ``unstable_at``, and ``f_vib_over_fs`` the vibration frequencies (26)
    below twice the sampling frequency, lowest first, with the period of the method
    (``period`` parameter, else 1); for a continuous-time method ``type`` is ``hopf`` or
    ``fold`` of the rightmost root and ``frequency`` its imaginary part over 2π (in Hz
    for a dimensional call). An approximate method adds ``exact``, ``error_vs_exact``
    and, beyond 5 %, a ``warning``. ValueError if small positive gains are unstable;
    :class:`~derive.decide.Undecided` if the verdict at small gains is undecided or no
    decided-unstable gain follows an undecided one (``partial`` holds what was decided).
    """
    m, spec, call, domain = _sweep(model, gain, method, params)
    try:
        result = _critical(model, m, spec, call, gain, domain)
    except Undecided:
        result = _crossing_critical(model, m, spec, call, gain, domain)
        if result is None:
            raise
    if m.approximates:
        try:
            exact = _exact_edge(model, m, call, gain, domain, params)
        except (ValueError, Undecided) as error:
            result.update(trust.unavailable(error))
        else:
            result.update(trust.edge(result[gain], exact))
    return result


def _critical(model: str, m: Method, spec: Function, call: units.Call, gain: str, domain: str) -> dict:
    """:func:`critical_gain` by the search policy on the verdicts of ``m``."""
    start = 0.0 if domain in ("real", "nonnegative") else 1e-12
    roots = _verdict(model, m, spec, call, gain, domain)
    reasons = []
    with _progress(_labels(gain, roots, reasons), CRITICAL_POLICY.scan, f"{model} {gain}") as counted:
        edge = search.first_edge(counted, start, 1.0, CRITICAL_POLICY)
    result = {"model": model, "method": m.name, **({"unit": units.unit(model, gain)} if call.dimensional else {})}
    if edge.start_unstable:
        raise ValueError(f"{model} is unstable at {gain} = {start:g}: no stable interval starts at small gains")
    if edge.start is None:
        raise Undecided(f"{m.name}: the verdict at {gain} = {start:g} is undecided ({reasons[0]})", result)
    if edge.stable == math.inf:
        return {gain: math.inf, "unstable_at": math.inf, **result, "type": None}
    partial = {gain: edge.stable, "unstable_at": edge.unstable, **result}
    if math.isnan(edge.unstable):
        raise Undecided(f"{m.name}: no decided-unstable {gain} above the undecided {gain} = {edge.undecided!r} "
                        f"({reasons[0]}); decided stable up to {edge.stable!r}", partial)
    partial["accuracy"] = edge.unstable - edge.stable
    if not math.isnan(edge.undecided):
        partial["undecided_from"] = edge.undecided
    values, _ = roots(edge.unstable)
    if m.discrete:
        critical = classify.critical_multiplier(values)
        fixed = _checked(model, spec, call.values(edge.unstable))
        period = fixed[m.period] if m.period else 1.0
        kind = classify.multiplier_kind(critical)
        extra = {"f_vib_over_fs": classify.vibration_frequencies(critical, period),
                 "multiplier_modulus": float(abs(critical))}
    else:
        critical = classify.critical_root(values)
        rate = call.rate if call.dimensional is not None and call.rate is not None else 1.0
        critical = critical * rate
        kind = classify.root_kind(critical)
        extra = {"frequency": float(abs(critical.imag)) / (2 * math.pi)}
        if rate != 1.0:
            extra["frequency_unit"] = "Hz"
    return {**partial, "type": kind, "critical_root": [float(critical.real), float(critical.imag)], **extra}


def _crossing_edge(model: str, m: Method, call: units.Call, gain: str, domain: str) -> tuple[str, float] | None:
    """(function, edge): the upper edge of the stable interval of ``gain`` from small gains
    by the model's generated exact crossing function of ``gain``, if it has one whose
    inputs the call gives; else None."""
    start = 0.0 if domain in ("real", "nonnegative") else 1e-12
    available = call.dimensional if call.dimensional is not None else \
        _checked(model, _method_spec(model, m), call.values(start))
    for spec in _model(model).functions.values():
        crossing = spec.crossing
        if not crossing or crossing.edges.parameter != gain or crossing.edges.lower is not None:
            continue
        names = [n for n in spec.input_names if n != gain]
        if set(names) <= set(available) and crossing.edges.upper is not None:
            out = runtime.call(model, spec, "python", {n: available[n] for n in names})
            return spec.name, out[crossing.edges.upper]
    return None


CONFIRM = (1e-6, 1e-4)
"""Relative distances from a generated exact edge at which the exact engine confirms it
(stable below, unstable above) when the search from small gains is undecided: the first
at which both verdicts are decided."""


def _crossing_critical(model: str, m: Method, spec: Function, call: units.Call, gain: str, domain: str) -> dict | None:
    """:func:`critical_gain` by the generated exact crossing function where the search's
    first probe is undecided (e.g. a free translation puts a root at 0 as the gain → 0+):
    the edge, confirmed by the exact method's verdicts at (1 ∓ δ) times it, δ of :data:`CONFIRM`.
    None for a method other than the exact delay one or without such a function; ValueError
    if no stable interval starts at small gains; :class:`~derive.decide.Undecided` if a
    confirmation is undecided or contradicts."""
    found = _crossing_edge(model, m, call, gain, domain) if m.exact_delay else None
    if found is None:
        return None
    name, edge = found
    result = {"model": model, "method": m.name, **({"unit": units.unit(model, gain)} if call.dimensional else {})}
    if not edge > 0.0:
        raise ValueError(f"{model} is unstable at small {gain} > 0 ({name}): no stable interval starts there")
    if math.isinf(edge):
        return {gain: math.inf, "unstable_at": math.inf, **result, "type": None, "edge": name}
    roots = _verdict(model, m, spec, call, gain, domain)
    reasons = []
    labels = _labels(gain, roots, reasons)
    for band in CONFIRM:
        below, above = edge * (1.0 - band), edge * (1.0 + band)
        verdicts = labels(below), labels(above)
        if None not in verdicts:
            break
    if verdicts != (True, False):
        raise Undecided(f"{m.name}: the exact engine does not confirm the edge {edge!r} of {name} within "
                        f"{CONFIRM[-1]:g} relative (verdicts {verdicts})", {gain: edge, **result})
    values, _ = roots(above)
    critical = classify.critical_root(values)
    rate = call.rate if call.dimensional is not None and call.rate is not None else 1.0
    critical = critical * rate
    extra = {"frequency": float(abs(critical.imag)) / (2 * math.pi), **({"frequency_unit": "Hz"} if rate != 1.0 else {})}
    return {gain: edge, "unstable_at": above, "accuracy": above - edge, **result, "edge": name,
            "confirmed_stable_at": below, "type": classify.root_kind(critical),
            "critical_root": [float(critical.real), float(critical.imag)], **extra}


def _exact_edge(model: str, m: Method, call: units.Call, gain: str, domain: str, params: dict) -> float:
    """The exact counterpart of an approximate critical gain: the generated exact crossing
    function of ``gain`` where the model has one (no eigenvalue solver), else the
    critical gain by the exact method's verdicts."""
    found = _crossing_edge(model, m, call, gain, domain)
    if found is not None:
        return found[1]
    exact = _method(model, m.approximates)
    return _critical(model, exact, _method_spec(model, exact), _call(model, _method_spec(model, exact), params,
                                                                      sweep=gain), gain, domain)[gain]


@_phrased
def delay_margin(model: str, delay: str, /, *, method: str | None = None, **params) -> dict:
    """The delay margin at a given gain, and the stable delay intervals: ``critical_gain``'s
    twin over the delay ``delay`` (the method's delay, e.g. ``tau``, or its dimensional
    partner, e.g. ``T`` in s with the dimensional parameters).

    With the exact method and a gain–delay form (:mod:`derive.boundaries`): the exact
    crossing delays τ0 + 2πk/ω at the gain split the delay axis, one exact verdict
    labels each piece, and the walk ends where no stable interval can follow
    (``checked_up_to`` = inf) or after a bound. Returns ``{delay: margin}`` (stable for
    0 < delay < margin; 0 if small delays are unstable; inf if every delay is stable),
    ``intervals``, ``frequency`` of the root crossing at the margin (Hz for a dimensional
    call, else ω/2π), ``crossing_frequencies`` and ``unit``. Without a form, or for an
    approximate method, the margin is the critical value of the delay by the search
    policy (:func:`critical_gain` with the delay as the gain); an approximation adds its
    error against the exact margin.
    """
    m, spec, call, domain = _sweep(model, delay, method, params)
    entry = _model(model).gain_delay
    values = _checked(model, spec, call.values(1.0)) if entry else {}
    form = _form(model, values) if entry else None
    if m.exact_delay and form is not None and call.target == entry.delay and call.factor:
        result = _exact_margin(model, m, spec, call, delay, domain, form, values[entry.gain])
    else:
        found = _critical(model, m, spec, call, delay, domain)
        result = {delay: found[delay], "model": model, "method": m.name,
                  **({"unit": units.unit(model, delay)} if call.dimensional else {}),
                  "frequency": found.get("frequency"), "edges": "critical value of the delay by the search policy"}
    if m.approximates:
        try:
            reference = delay_margin(model, delay, method=m.approximates, **params)[delay]
        except (ValueError, Undecided) as error:
            result.update(trust.unavailable(error))
        else:
            result.update(trust.edge(result[delay], reference))
    return result


def _exact_margin(model, m, spec, call, delay, domain, form, gain) -> dict:
    """:func:`delay_margin` from the exact crossing delays of the form at the model's ``gain``."""
    scale = call.factor
    roots = _verdict(model, m, spec, call, delay, domain)

    def unstable(tau: float) -> int | None:
        found, result = roots(tau / scale)
        return int(np.sum(np.real(found) > 0)) if result.get("converged", True) else None

    found = boundaries.delay_intervals(form, gain, unstable)
    intervals = [(a / scale, b / scale) for a, b in found.intervals]
    margin = intervals[0][1] if intervals and intervals[0][0] == 0.0 else 0.0
    rate = call.rate if call.dimensional is not None and call.rate is not None else 1.0
    at = [w for w, tau0, _ in found.frequencies if math.isclose(tau0 / scale, margin, rel_tol=1e-12)]
    return {delay: margin, "model": model, "method": m.name,
            **({"unit": units.unit(model, delay)} if call.dimensional else {}),
            "intervals": intervals, "verified": found.verified, "checked_up_to": found.checked_up_to / scale,
            "frequency": at[0] * rate / (2 * math.pi) if at else None,
            "crossing_frequencies": [{"omega": w * rate, "first_delay": tau0 / scale,
                                      "direction": "destabilizing" if s > 0 else "stabilizing" if s < 0 else "tangent"}
                                     for w, tau0, s in found.frequencies],
            "edges": "exact crossing delays of the gain-delay form, each interval labelled by an exact verdict"}


def describe(model: str) -> Model:
    """The manifest entry of a model (parameters, functions, stability methods)."""
    return _model(model)


def summary(model: str) -> dict:
    """What a user needs to know about a model: parameters (meaning, unit, domain,
    default, typical range), functions (inputs, outputs, units, equation, exact or
    approximation) and stability methods (what each needs, exact or approximation);
    see :mod:`derive.describe`."""
    from . import describe as describing
    return describing.summary(model, _model(model))
