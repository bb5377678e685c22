"""The Python API behind the ``forcestab`` command line, at run time: evaluate a
generated function, decide stability, find stable intervals and critical gains. It
reads ``generated/manifest.json`` and the generated evaluators only (numpy, and
scipy or CasADi where a method or backend needs them); deriving and writing
``generated/`` is the build layer's (:mod:`derive.build.generate`).

The verdict contract: ``stability`` answers ``stable`` True, False or None
(undecided, with a ``reason``); ``stable_intervals`` and ``critical_gain`` rest on
decided verdicts only and raise :class:`derive.decide.Undecided` (with the decided
part in ``partial``) where an undecided verdict would change the answer. Bad input
raises ValueError naming the parameter. The model, function and gain are
positional, the options (``method``, ``backend``, ``samples``, ``lo``, ``hi``) are
never taken for model parameters.
"""
from __future__ import annotations

import math
import operator

import numpy as np

from . import classify, decide, runtime, search
from .decide import Undecided
from .domains import check_value

def models() -> list[str]:
    return sorted(runtime.manifest()["models"])


def _model(model: str) -> dict:
    entries = runtime.manifest()["models"]
    if model not in entries:
        raise ValueError(f"unknown model {model!r}; known models: {', '.join(sorted(entries))}")
    return entries[model]


def _function(model: str, function: str) -> dict:
    functions = _model(model)["functions"]
    if function not in functions:
        raise ValueError(f"unknown function {function!r} of model {model}; known: {', '.join(functions)}")
    return functions[function]


def _inputs(model: str, spec: dict, params: dict) -> dict[str, float]:
    """Checked input values of a function: unknown, missing and out-of-domain
    parameters raise ValueError naming them; a parameter left out takes its
    default (manifest ``default``) if the model declares one."""
    names = [i["name"] for i in spec["inputs"]]
    declared = _model(model)["parameters"]
    known = set(declared)
    unknown = sorted(set(params) - known)
    if unknown:
        raise ValueError(f"unknown parameter {', '.join(unknown)} of model {model}; known: {', '.join(sorted(known))}")
    unused = sorted(set(params) - set(names))
    if unused:
        raise ValueError(f"parameter {', '.join(unused)} is not an input of {spec['name']}; inputs: {', '.join(names)}")
    params = {**{n: declared[n]["default"] for n in names if n not in params and "default" in declared[n]}, **params}
    missing = [n for n in names if n not in params]
    if missing:
        raise ValueError(f"missing parameter {', '.join(missing)}; {spec['name']} needs {', '.join(names)}")
    values = {i["name"]: check_value(i["name"], params[i["name"]], i["domain"]) for i in spec["inputs"]}
    for c in spec["constraints"]:
        if not runtime.holds(c["python"], values):
            raise ValueError(f"{spec['name']}: requires {c['text']}")
    for c in (spec.get("accuracy") or {}).get("conditions", []):
        if not runtime.holds(c["python"], values, model):
            at = ", ".join(f"{k} = {values[k]!r}" for k in values if _names(k, c["text"]))
            raise runtime.OutsideAccuracy(f"{spec['name']}: {at} is outside its accurate domain, which requires "
                                          f"{c['text']}")
    return values


def _names(name: str, text: str) -> bool:
    """Whether the condition ``text`` mentions the parameter ``name`` (as a word)."""
    return name in text.replace("(", " ").replace(")", " ").replace("*", " ").split()


def evaluate(model: str, function: str, /, *, backend: str = "python", sensitivities: bool = False,
             **params) -> dict[str, float]:
    """Evaluate a generated function; matrix outputs appear as ``name[i,j]``.

    With ``backend="casadi"`` and ``sensitivities=True`` the derivatives of every
    output with respect to every input are added as ``d<output>_d<input>`` (by AD).
    """
    spec = _function(model, function)
    if backend not in runtime.BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; known: {', '.join(runtime.BACKENDS)}")
    if backend not in spec["backends"]:
        raise ValueError(f"{function} has no {backend} backend; it has: {', '.join(spec['backends'])}")
    if sensitivities and backend != "casadi":
        raise ValueError("sensitivities need backend casadi")
    values = _inputs(model, spec, params)
    result = runtime.call(model, spec, backend, values)
    if sensitivities:
        result.update(runtime.sensitivities(model, spec, values))
    return result


def _method(model: str, method: str | None) -> dict:
    """A stability method of the model (``None``: the first one it declares), or
    ``padeMN`` (digits m <= n) realized numerically from its exact delay method."""
    return decide.resolve(model, _model(model)["stability"], method)


def _method_spec(model: str, method: dict) -> dict:
    """The function spec of a method, its inputs extended by the delays of a
    ``delay`` method (which must be positive)."""
    spec = _function(model, method["function"])
    if not decide.delayed(method):
        return spec
    parameters = _model(model)["parameters"]
    delays = [{"name": d, "domain": "positive", "unit": parameters[d]["unit"]} for d in method["delays"]]
    return {**spec, "inputs": spec["inputs"] + delays}


def _roots(model: str, method: dict, values: dict) -> tuple[np.ndarray, dict]:
    """Roots (or multipliers) of ``method`` at ``values`` and the details of the
    decision, ``stable`` (True, False or None) and ``reason`` among them. A point
    outside the accurate domain of the method's function is undecided."""
    spec = _function(model, method["function"])
    names = {i["name"] for i in spec["inputs"]}
    inputs = {k: v for k, v in values.items() if k in names}
    try:
        _inputs(model, spec, inputs)
    except runtime.OutsideAccuracy as error:
        return np.zeros(0, complex), {"stable": None, "reason": str(error)}
    out = runtime.call(model, spec, "python", inputs, flatten=False)
    rtol = (spec.get("accuracy") or {}).get("rtol", 0.0)
    try:
        found = decide.decide(method, [out[o["name"]] for o in spec["outputs"]], values, rtol)
    except (ArithmeticError, np.linalg.LinAlgError, ValueError) as error:
        return np.zeros(0, complex), {"stable": None, "reason": f"the decider failed: {error}"}
    return found.roots, {"stable": found.stable, **found.details, **({"reason": found.reason} if found.reason else {})}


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
    method = m["name"]
    values = _checked(model, _method_spec(model, m), params)
    roots, result = _roots(model, m, values)
    discrete = decide.discrete(m)
    order = sorted(roots, key=(lambda z: (-abs(z), -z.imag)) if discrete else (lambda z: (-z.real, -z.imag)))
    measure = ({"spectral_radius": float(np.abs(roots).max()) if roots.size else math.nan} if discrete else
               {"abscissa": float(max(r.real for r in roots)) if roots.size else math.nan})
    stable = result.pop("stable")
    reason = result.pop("reason", "")
    return {"model": model, "method": method, "stable": stable, **({"reason": reason} if stable is None else {}),
            **measure, "roots": [[float(z.real), float(z.imag)] for z in order],
            "excluded_roots_at_origin": m["excluded_roots"], **result}


def _checked(model: str, spec: dict, params: dict) -> dict[str, float]:
    """The input values of ``spec`` checked for domains and requirements; the accurate
    domain is left to the decision (outside it the verdict is undecided)."""
    return _inputs(model, {**spec, "accuracy": None}, params)


INTERVAL_POLICY = search.Policy(rtol=5e-10)
"""Edges of stable intervals: bisected to 1e-9 relative width."""
CRITICAL_POLICY = search.Policy(scan=200, rtol=1e-12, limit=1e12)
"""Critical gains: doubling up to 1e12, a 200-point scan, bisection to 1e-12 relative."""


def _samples(samples) -> int:
    try:
        count = operator.index(samples)
    except TypeError:
        raise ValueError(f"samples must be an integer, got {samples!r}") from None
    if count < 2:
        raise ValueError(f"samples must be at least 2, got {count}")
    return count


def stable_intervals(model: str, gain: str, lo: float, hi: float, /, *, method: str | None = None,
                     samples: int = 2001, **params) -> list[tuple[float, float]]:
    """Maximal sub-intervals of [lo, hi] of the parameter ``gain`` in which the model
    is decided stable, edges located by bisection to 1e-9 relative. The verdict is
    sampled at ``samples`` equidistant points first: an interval shorter than
    (hi − lo)/samples can be missed. A change of verdict whose undecided band is no
    wider than the bisection's tolerance is an edge; a band up to :data:`EDGE_BAND`
    between a stable and an unstable run is the uncertainty of its edge (the interval
    ends where the band begins); any other undecided part raises
    :class:`~derive.decide.Undecided` whose ``partial`` holds ``intervals`` (the
    decided-stable ones) and ``undecided`` (the ranges of undecided verdicts)."""
    samples = _samples(samples)
    m, spec, domain = _gain_setup(model, gain, method, params)
    lo = check_value(gain, lo, domain)
    hi = check_value(gain, hi, domain)
    if not lo < hi:
        raise ValueError(f"range of {gain}: need lo < hi, got {lo}:{hi}")
    fixed = _checked(model, spec, {**params, gain: lo})
    reasons = []

    def verdict(g: float) -> bool | None:
        result = _roots(model, m, {**fixed, gain: g})[1]
        if result["stable"] is None and not reasons:
            reasons.append(f"at {gain} = {g!r}: {result.get('reason', 'undecided')}")
        return result["stable"]

    runs = search.segments(verdict, np.linspace(lo, hi, samples), INTERVAL_POLICY)
    intervals = [(float(r.start), float(r.stop)) for r in runs if r.verdict is True]
    undecided = [(float(r.start), float(r.stop)) for i, r in enumerate(runs)
                 if r.verdict is None and not _edge_band(runs, i)]
    if undecided:
        where = ", ".join(f"[{a!r}, {b!r}]" for a, b in undecided)
        raise Undecided(f"{m['name']}: the verdict is undecided for {gain} in {where} ({reasons[0]})",
                        {"intervals": intervals, "undecided": undecided})
    return intervals


EDGE_BAND = 1e-3
"""An undecided run between a stable and an unstable one, no wider than this relative to
the gain (or to the range searched, near 0), is the rounding band of an edge: the stable interval ends where it begins (so
that every reported interval is decided stable; only the edge is less sharp)."""


def _edge_band(runs: list, i: int) -> bool:
    """Whether the undecided run ``i`` is the narrow band of an edge: no wider than
    :data:`EDGE_BAND` times the larger of the edge's modulus and the range searched."""
    if not 0 < i < len(runs) - 1 or {runs[i - 1].verdict, runs[i + 1].verdict} != {True, False}:
        return False
    r = runs[i]
    return r.stop - r.start <= EDGE_BAND * max(abs(r.start), abs(r.stop), runs[-1].stop - runs[0].start)


def _gain_setup(model: str, gain: str, method: str | None, params: dict) -> tuple[dict, dict, str]:
    """The method, its input spec and the domain of the gain ``gain``; ValueError if
    the method has no such input or ``params`` gives the gain a value."""
    m = _method(model, method)
    spec = _method_spec(model, m)
    names = [i["name"] for i in spec["inputs"]]
    if gain not in names:
        raise ValueError(f"unknown gain {gain!r} for method {m['name']}; parameters: {', '.join(names)}")
    if gain in params:
        raise ValueError(f"parameter {gain} is the gain: do not give it a value")
    return m, spec, next(i["domain"] for i in spec["inputs"] if i["name"] == gain)


def critical_gain(model: str, gain: str, /, *, method: str | None = None, **params) -> dict:
    """Upper edge of the stable interval of ``gain`` that contains small positive gains.

    From gain 0 (or 1e-12 for a positive gain) the step doubles until the model is
    not decided stable (up to 1e12; beyond it the edge is +inf); the range up to that
    probe is then scanned at 200 points, so that an unstable gap wider than 1/200 of it
    is not jumped over, and the first change is bisected to 1e-12 relative
    (:data:`CRITICAL_POLICY` of :mod:`derive.search`).

    Returns ``{gain: edge, "unstable_at", "accuracy", "type", "critical_root", "method"}``:
    ``edge`` is the largest probed gain decided stable, ``unstable_at`` the smallest
    decided unstable above it and ``accuracy`` their distance (the true edge lies between;
    ``undecided_from`` is the first undecided gain above ``edge`` where the verdicts
    between could not be decided); for a discrete method ``type`` is ``hopf`` (complex pair:
    secondary Hopf), ``flip`` (real −1) or ``fold`` (real +1) of the largest multiplier
    at ``unstable_at``, and ``f_vib_over_fs`` the vibration frequencies (26) below twice
    the sampling frequency, lowest first, with the period of the method (``period``
    parameter, else 1); for a continuous-time method ``type`` is ``hopf`` or ``fold`` of
    the rightmost root and ``frequency`` its imaginary part over 2π. ValueError if small
    positive gains are unstable; :class:`~derive.decide.Undecided` if the verdict at
    small gains is undecided or no decided-unstable gain follows an undecided one
    (``partial`` holds what was decided).
    """
    m, spec, domain = _gain_setup(model, gain, method, params)
    start = 0.0 if domain in ("real", "nonnegative") else 1e-12
    fixed = _checked(model, spec, {**params, gain: start})
    reasons = []

    def verdict(g: float) -> bool | None:
        result = _roots(model, m, {**fixed, gain: g})[1]
        if result["stable"] is None:
            reasons.append(f"at {gain} = {g!r}: {result.get('reason', 'undecided')}")
        return result["stable"]

    edge = search.first_edge(verdict, start, 1.0, CRITICAL_POLICY)
    result = {"model": model, "method": m["name"]}
    if edge.start_unstable:
        raise ValueError(f"{model} is unstable at {gain} = {start:g}: no stable interval starts at small gains")
    if edge.start is None:
        raise Undecided(f"{m['name']}: the verdict at {gain} = {start:g} is undecided ({reasons[0]})", result)
    if edge.stable == math.inf:
        return {gain: math.inf, "unstable_at": math.inf, **result, "type": None}
    partial = {gain: edge.stable, "unstable_at": edge.unstable, **result}
    if math.isnan(edge.unstable):
        raise Undecided(f"{m['name']}: no decided-unstable {gain} above the undecided {gain} = {edge.undecided!r} "
                        f"({reasons[0]}); decided stable up to {edge.stable!r}", partial)
    partial["accuracy"] = edge.unstable - edge.stable
    if not math.isnan(edge.undecided):
        partial["undecided_from"] = edge.undecided
    values, _ = _roots(model, m, {**fixed, gain: edge.unstable})
    if decide.discrete(m):
        critical = classify.critical_multiplier(values)
        period = fixed[m["period"]] if m["period"] else 1.0
        kind = classify.multiplier_kind(critical)
        extra = {"f_vib_over_fs": classify.vibration_frequencies(critical, period),
                 "multiplier_modulus": float(abs(critical))}
    else:
        critical = classify.critical_root(values)
        kind = classify.root_kind(critical)
        extra = {"frequency": float(abs(critical.imag)) / (2 * math.pi)}
    return {**partial, "type": kind, "critical_root": [float(critical.real), float(critical.imag)], **extra}


def describe(model: str) -> dict:
    """The manifest entry of a model (parameters, functions, stability methods)."""
    return _model(model)
