"""Sweep policies at run time: the stable intervals of a swept parameter, the critical
gain (the upper edge of the stable interval from small gains) and the delay margin,
from one-point verdicts (:mod:`derive.verdicts`) by the search policies of
:mod:`derive.search`, or from the exact crossings of a model's gain–delay form
(:mod:`derive.boundaries`) and its generated exact crossing functions. Every answer
rests on decided verdicts only; where an undecided one would change it,
:class:`~derive.decide.Undecided` carries the decided part."""
from __future__ import annotations

import dataclasses
import math
import operator

import numpy as np

from . import boundaries, c_verdicts, classify, edges, gain_delay, progress, runtime, search, suggest, trust, units
from .arguments import _call, _checked, _method_spec
from .decide import Undecided
from .domains import check_value
from .errors import _phrased
from .lookup import _function, _method, _model
from .manifest import Function, Method
from .verdicts import _root_rate, _roots

INTERVAL_POLICY = search.Policy(rtol=5e-10)
"""Edges of stable intervals: bisected to 1e-9 relative width."""


CRITICAL_POLICY = search.Policy(scan=200, rtol=1e-12, limit=1e12)
"""Critical gains: doubling up to 1e12, a 200-point scan, bisection to 1e-12 relative."""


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
    values = _values_at(model, spec, call, gain, domain)

    def roots(g: float):
        return _roots(model, m, values(g), in_sweep=True)
    return roots


def _values_at(model: str, spec: Function, call: units.Call, gain: str, domain: str):
    """``values(g)``: the checked inputs of ``spec`` with the swept parameter at g."""
    return lambda g: _checked(model, spec, call.values(check_value(gain, g, domain)))


USE_C = True
"""Whether a sweep of a polynomial criterion asks the model's generated verdict function in C first
(:class:`_InC`); False only to measure or compare the Python path."""


class _InC:
    """The verdicts of a polynomial criterion at gains of a sweep from the generated verdict function in C
    (:mod:`derive.c_verdicts`): ``prefetch(gains)`` decides a grid in one batch call, ``in_c(g)``
    answers True or False where C decides g, None where it leaves g undecided or g is no valid input (there
    the certified Python decider answers, raising or undecided as before)."""

    def __init__(self, model: str, verdict: Function, values):
        self.model, self.verdict, self.values, self.known = model, verdict, values, {}

    def prefetch(self, gains) -> None:
        rows = {}
        for g in gains:
            g = float(g)
            if g in self.known:
                continue
            try:
                rows[g] = self.values(g)
            except ValueError:
                self.known[g] = None
        if rows:
            columns = {n: np.array([r[n] for r in rows.values()]) for n in self.verdict.input_names}
            found = c_verdicts.decided(self.model, self.verdict, columns)
            self.known.update({g: {1: True, 0: False}.get(int(v)) for g, v in zip(rows, found)})

    def __call__(self, g: float) -> bool | None:
        if g not in self.known:
            self.prefetch([g])
        return self.known[g]


def _in_c(model: str, m: Method, spec: Function, call: units.Call, gain: str, domain: str) -> _InC | None:
    """The C verdicts of ``m`` along the sweep (:class:`_InC`), or None: no generated verdict function
    of the method, no working compiler, or :data:`USE_C` off."""
    verdict = c_verdicts.verdict_function(model, m) if USE_C else None
    if verdict is None or not c_verdicts.compiler_works(model):
        return None
    return _InC(model, verdict, _values_at(model, spec, call, gain, domain))


def _labels(gain: str, roots, reasons: list, in_c: _InC | None = None):
    """``verdict(g)`` (True, False or None): the C verdict ``in_c(g)`` where it decides, else from
    ``roots(g)``, the reasons of undecided verdicts collected in ``reasons``."""
    def verdict(g: float) -> bool | None:
        if in_c is not None:
            found = in_c(g)
            if found is not None:
                return found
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
                     samples: int = 2001, **params) -> dict:
    """The intervals of :func:`derive.api.stable_intervals` as a dict: ``intervals`` and how
    they were found (the keys of :class:`derive.results.StableIntervals`), phrased for the call."""
    samples = _samples(samples)
    m, spec, call, domain = _sweep(model, gain, method, params)
    lo = check_value(gain, lo, domain)
    hi = check_value(gain, hi, domain)
    if not lo < hi:
        raise ValueError(f"range of {gain}: need lo < hi, got {lo}:{hi}")
    reasons = []
    in_c = _in_c(model, m, spec, call, gain, domain)
    verdict = _labels(gain, _verdict(model, m, spec, call, gain, domain), reasons, in_c)
    found = _crossing_intervals(model, m, call, gain, lo, hi, verdict)
    if found is not None:
        found, enclosures, proofs, confirmations = _form_edges(model, m, call, gain, domain, found, lo, hi)
        return {"intervals": found, "method": m.name, "edges": "exact crossings of the gain-delay form",
                **({"enclosures": enclosures, "proofs": proofs, "confirmations": confirmations}
                   if enclosures else {})}
    grid = np.linspace(lo, hi, samples)
    if in_c is not None:
        in_c.prefetch(grid)  # the grid stage in one C call; bisection and undecided points per point
    with _progress(verdict, samples, f"{model} {gain}") as counted:
        runs = search.segments(counted, grid, INTERVAL_POLICY)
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
    result, enclosures, proofs, confirmations = _interval_edges(model, m, call, gain, domain, runs, result, in_c)
    details = {"method": m.name, "edges": f"verdict sampled at {samples} points, changes bisected"
                                          + (", each edge solved and proved (enclosures)" if enclosures else ""),
               **({"enclosures": enclosures} if enclosures else {}),
               **({"proofs": proofs, "confirmations": confirmations} if proofs else {}),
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
    return {"intervals": result, **details}


EDGE_BRACKET = 1e-8
"""Relative half-width of the bracket around a bisected interval edge in which the edge
is solved as a value (the bisection's tolerance is 5e-10)."""


def _interval_edges(model: str, m: Method, call: units.Call, gain: str, domain: str, runs: list,
                    intervals: list[tuple[float, float]],
                    in_c: _InC | None = None) -> tuple[list[tuple[float, float]], list, list]:
    """The stable ``intervals`` with every edge between a decided-stable and a
    decided-unstable run solved as a value (proven on its crossing condition,
    :func:`_proven`, else :func:`derive.edges.refine`), the enclosures [lo, hi] of the
    edges solved and, for an exact delay method, how each was proven; edges at the
    range's ends stay."""
    spec = _method_spec(model, m)
    roots = _verdict(model, m, spec, call, gain, domain)
    solved, enclosures, proofs, confirmations = {}, [], [], []
    crossing = _crossing_edge(model, m, call, gain, domain) if m.exact_delay else None
    for left, right in zip(runs[:-1], runs[1:]):
        if {left.verdict, right.verdict} != {True, False}:
            continue
        edge = left.stop
        width = EDGE_BRACKET * abs(edge) + 1e-300
        stable, unstable = (edge - width, edge + width) if left.verdict else (edge + width, edge - width)
        proven, why = _proven(model, m, call, gain, roots, stable, unstable, crossing)
        found = proven or _refined(model, m, call, gain, domain, roots, stable, unstable, in_c, crossing)
        if found is not None:
            solved[edge] = found.value
            enclosures.append([found.lo, found.hi])
            if m.exact_delay:
                proofs.append(why)
                confirmations.append(_confirmed_entry(proven, stable, unstable))
    return [(solved.get(a, a), solved.get(b, b)) for a, b in intervals], enclosures, proofs, confirmations


def _form_edges(model: str, m: Method, call: units.Call, gain: str, domain: str, intervals: list, lo: float,
                hi: float) -> tuple[list, list, list]:
    """The stable ``intervals`` from the form's exact crossings with every edge inside the
    range proven on its crossing condition (:func:`_proven`, started from the form's value,
    the stable side the interval that an exact verdict labelled), the enclosures and the
    proofs of the edges that were; an edge not proven keeps the form's value."""
    roots = _verdict(model, m, _method_spec(model, m), call, gain, domain)
    solved, enclosures, proofs, confirmations = {}, [], [], []
    for a, b in intervals:
        for edge, inward in ((a, 1.0), (b, -1.0)):
            if edge in (lo, hi) or edge in solved:
                continue
            width = EDGE_BRACKET * abs(edge) + 1e-300
            proven, why = _proven(model, m, call, gain, roots, edge + inward * width, edge - inward * width,
                                  ("form", edge), sides="the stable side labelled by an exact verdict inside "
                                                        f"the interval [{a!r}, {b!r}]")
            if proven is not None:
                solved[edge] = proven.value
                enclosures.append([proven.lo, proven.hi])
                proofs.append(why)
                confirmations.append(_confirmed_entry(proven, None, None))
    return [(solved.get(a, a), solved.get(b, b)) for a, b in intervals], enclosures, proofs, confirmations


def _confirmed_entry(proven: edges.Edge | None, stable: float | None, unstable: float | None) -> dict | None:
    """An entry of a sweep's ``confirmations``: the decided verdicts beside the proven edge
    (:func:`_beside`; ``stable``, ``unstable`` the bracket's ends where decided verdicts hold
    them) as ``stable_at``, ``unstable_at`` and ``by``, or None for an edge not proven."""
    if proven is None:
        return None
    stable_at, unstable_at, by = _beside(proven, stable, unstable)
    return {"stable_at": stable_at, "unstable_at": unstable_at, "by": by}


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
def critical_gain(model: str, gain: str, /, *, method: str | None = None, certify_interval: bool = False,
                  **params) -> dict:
    """The critical gain of :func:`derive.api.critical_gain` as a dict (``{gain: edge, ...}``,
    the keys of :class:`derive.results.CriticalGain`), phrased for the call; ``certify_interval``:
    with ``first_change``, the certificate that every gain below the edge is stable
    (:func:`_first_change`)."""
    m, spec, call, domain = _sweep(model, gain, method, params)
    try:
        result = _critical(model, m, spec, call, gain, domain)
    except Undecided:
        result = _crossing_critical(model, m, spec, call, gain, domain)
        if result is None:
            raise
    if certify_interval:
        top = result.get("confirmed_stable_at", result[gain])
        result["first_change"] = _first_change(model, m, call, gain, _start(domain), top).to_dict()
    if m.approximates:
        try:
            exact = _exact_edge(model, m, call, gain, domain, params)
        except (ValueError, Undecided) as error:
            result.update(trust.unavailable(error))
        else:
            result.update(trust.edge(result[gain], exact))
    return result


def _start(domain: str) -> float:
    """The small gain a search from small gains starts at: 0 where the domain holds it, else 1e-12."""
    return 0.0 if domain in ("real", "nonnegative") else 1e-12


def _first_change(model: str, m: Method, call: units.Call, gain: str, lower: float, top: float):
    """The certificate that every ``gain`` in [``lower``, ``top``] is stable for ``m``
    (:func:`derive.certify_interval.cover`, the generated function in balls with the gain
    an interval; for a dimensional call the method's inputs made by the scaling function in
    balls from the caller's parameters), or why it is not attempted."""
    from . import certify_interval
    if m.kind not in certify_interval.KINDS:
        return certify_interval.not_proven(lower, top, f"the kind {m.kind} has no interval certificate")
    if not (math.isfinite(top) and lower < top):
        return certify_interval.not_proven(lower, top, f"no finite interval [{lower!r}, {top!r}] to cover")
    if call.target in m.delays:
        return certify_interval.not_proven(lower, top, "the swept parameter is a delay of the method")
    spec = _method_spec(model, m)
    try:  # the domains are intervals: both ends valid, every gain between is
        fixed, _ = (_checked(model, spec, call.values(g)) for g in (lower, top))
    except ValueError as error:
        return certify_interval.not_proven(lower, top, f"an end is no valid input: {error}")
    taus = [fixed[d] for d in m.delays]
    function = _function(model, m.function)
    return certify_interval.cover(_over_gain(model, function, call, fixed), m.kind, lower, top,
                                  (*m.order, taus) if m.kind == "pade" else None, taus,
                                  slopes=_slopes_over_gain(model, function, call, fixed))


def _over_gain(model: str, function: Function, call: units.Call, fixed: dict):
    """``evaluate(gain, bits)``: the outputs of ``function`` in balls with the swept parameter
    the ball ``gain``: the method's input times its factor, or, where the swept parameter is
    an input of the scaling function, every input the scaling function makes, evaluated in
    balls from the caller's (exact) parameters and ``gain``."""
    from . import balls
    names = function.input_names
    scaling = _sweeping_scaling(model, call)

    def evaluate(g, bits: int) -> list:
        if scaling is None:
            inputs = {**fixed, call.target: g * call.factor}
        else:
            made = balls.evaluator(model, scaling, {**call.dimensional, call.sweep: g})(bits)
            inputs = {**fixed, **{o.name: v for o, v in zip(scaling.outputs, made) if o.name in names}}
        return balls.evaluator(model, function, {n: inputs[n] for n in names})(bits)
    return evaluate


def _sweeping_scaling(model: str, call: units.Call) -> Function | None:
    """The model's scaling function where a dimensional call's swept parameter is one of its
    inputs (the method's inputs then come from it), else None."""
    entry = _model(model).scaling if call.dimensional is not None else None
    scaling = _function(model, entry.function) if entry else None
    return scaling if scaling is not None and call.sweep in scaling.input_names else None


def _slopes_over_gain(model: str, function: Function, call: units.Call, fixed: dict):
    """``slopes(gain, bits)``: the outputs of ``function`` over the ball ``gain`` as duals with their
    derivative in the swept parameter (:func:`derive.balls.slope_evaluator`, times the call's
    factor); None where the swept parameter reaches the method through the scaling function."""
    from . import balls
    if call.factor is None or _sweeping_scaling(model, call) is not None:
        return None
    evaluate = balls.slope_evaluator(model, function, {n: fixed[n] for n in function.input_names if n != call.target},
                                     call.target)

    def slopes(g, bits: int) -> list:
        return _per_gain(evaluate(bits, g * call.factor), call.factor)
    return slopes


def _per_gain(values, factor: float):
    """Nested duals with their slopes times ``factor`` (d/d gain = factor · d/d target)."""
    from . import duals
    if isinstance(values, list):
        return [_per_gain(v, factor) for v in values]
    return duals.Dual(values.value, values.slope * factor)


def _critical(model: str, m: Method, spec: Function, call: units.Call, gain: str, domain: str) -> dict:
    """:func:`critical_gain` by the search policy on the verdicts of ``m``."""
    start = _start(domain)
    roots = _verdict(model, m, spec, call, gain, domain)
    reasons = []
    in_c = _in_c(model, m, spec, call, gain, domain)
    with _progress(_labels(gain, roots, reasons, in_c), CRITICAL_POLICY.scan, f"{model} {gain}") as counted:
        edge = search.first_edge(counted, start, 1.0, CRITICAL_POLICY, in_c.prefetch if in_c else None)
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
    crossing = _crossing_edge(model, m, call, gain, domain) if m.exact_delay else None
    proven, why = _proven(model, m, call, gain, roots, edge.stable, edge.unstable, crossing)
    found = proven or _refined(model, m, call, gain, domain, roots, edge.stable, edge.unstable, in_c, crossing)
    if found is not None:
        by = {"edge": crossing[0]} if crossing and found.value == crossing[1] else {}
        below, above, paths = _beside(found, edge.stable, edge.unstable)
        partial = {gain: found.value, "unstable_at": above, **result, "accuracy": found.hi - found.lo,
                   "enclosure": [found.lo, found.hi], "confirmed_stable_at": below, **by,
                   **({"confirmed_by": paths} if paths else {})}
    if found is not None or why:
        partial["proof"] = why
    values, _ = roots(partial["unstable_at"])
    if m.discrete:
        critical = classify.critical_multiplier(values)
        fixed = _checked(model, spec, call.values(partial["unstable_at"]))
        period = fixed[m.period] if m.period else 1.0
        kind = classify.multiplier_kind(critical)
        extra = {"f_vib_over_fs": classify.vibration_frequencies(critical, period),
                 "multiplier_modulus": float(abs(critical))}
    else:
        critical = classify.critical_root(values)
        rate = _root_rate(call)
        critical = critical * rate
        kind = classify.root_kind(critical)
        extra = {"frequency": float(abs(critical.imag)) / (2 * math.pi)}
        if rate != 1.0:
            extra["frequency_unit"] = "Hz"
    return {**partial, "type": kind, "critical_root": [float(critical.real), float(critical.imag)], **extra}


SEARCHED = "double (the bracket's verdict)"
"""How a side that the certified verdicts beside a proven edge did not confirm was decided."""


def _beside(found: edges.Edge, stable: float | None, unstable: float | None) -> tuple:
    """(decided stable at, decided unstable at, how each was decided or None) beside the edge
    ``found`` between ``stable`` and ``unstable``: for a proven edge the certified verdicts
    that confirmed it (:func:`_confirmation`), on a side they did not the bracket's end
    (None: no decided verdict there); for an edge of the verdicts (:func:`derive.edges.refine`)
    its enclosure's ends."""
    c = found.confirmed
    if c is None:
        return (found.lo, found.hi, None) if unstable > stable else (found.hi, found.lo, None)
    fallback = [SEARCHED if end is not None else "not confirmed" for end in (stable, unstable)]
    return (c.stable_at if c.stable_at is not None else stable,
            c.unstable_at if c.unstable_at is not None else unstable,
            [path or otherwise for path, otherwise in zip(c.by, fallback)])


def _refined(model: str, m: Method, call: units.Call, gain: str, domain: str, roots, stable: float,
             unstable: float, in_c: _InC | None = None, crossing: tuple[str, float] | None = None) -> edges.Edge | None:
    """The edge between the decided-``stable`` and decided-``unstable`` gains as a value
    with its enclosure (:func:`derive.edges.refine`): the generated exact crossing
    function's edge ``crossing`` (:func:`_crossing_edge`) where the caller has one, else
    the zero of the rightmost root's margin; None where no value is confirmed."""
    labels = _labels(gain, roots, [], in_c)

    def verdict(g: float) -> bool | None:
        try:
            return labels(g)
        except ValueError:
            return None

    def margin(g: float) -> float:
        try:
            return edges.margin_of(roots(g)[0], m.discrete)
        except ValueError:
            return math.nan

    return edges.refine(verdict, margin, stable, unstable,
                        crossing[1] if crossing else None)


def _crossing_edge(model: str, m: Method, call: units.Call, gain: str, domain: str) -> tuple[str, float] | None:
    """(function, edge): the upper edge of the stable interval of ``gain`` from small gains
    by the model's generated exact crossing function of ``gain``, if it has one whose
    inputs the call gives and it answers; else None (the search decides: a crossing
    function that refuses, e.g. past its budget at a huge delay, leaves the edge to it)."""
    start = _start(domain)
    available = call.dimensional if call.dimensional is not None else \
        _checked(model, _method_spec(model, m), call.values(start))
    for spec in _model(model).functions.values():
        crossing = spec.crossing
        if not crossing or crossing.edges.parameter != gain or crossing.edges.lower is not None:
            continue
        names = [n for n in spec.input_names if n != gain]
        if set(names) <= set(available) and crossing.edges.upper is not None:
            try:
                out = runtime.call(model, spec, "python", {n: available[n] for n in names})
            except Undecided:
                return None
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
    rate = _root_rate(call)
    critical = critical * rate
    extra = {"frequency": float(abs(critical.imag)) / (2 * math.pi),
             **({"frequency_unit": "Hz"} if rate != 1.0 else {})}
    proven, why = _proven(model, m, call, gain, roots, below, above, found)
    below, above, paths = _beside(proven, below, above) if proven else (below, above, None)
    value = {gain: proven.value, "unstable_at": above, "accuracy": proven.hi - proven.lo,
             "enclosure": [proven.lo, proven.hi]} if proven else {gain: edge, "unstable_at": above,
                                                                    "accuracy": above - edge}
    return {**value, **result, **({"edge": name} if value[gain] == edge else {}),
            "confirmed_stable_at": below, **({"confirmed_by": paths} if paths else {}),
            "type": classify.root_kind(critical),
            "critical_root": [float(critical.real), float(critical.imag)], **extra,
            "proof": why}


def _proven(model: str, m: Method, call: units.Call, gain: str, roots, stable: float, unstable: float,
            crossing: tuple[str, float] | None = None, sides: str = "") -> tuple[edges.Edge | None, str]:
    """The edge between the decided-``stable`` and decided-``unstable`` gains of an exact
    delay method solved on its crossing condition and proven (:func:`derive.edge_proof.prove`:
    a unique crossing in a Krawczyk box, transversal in the direction of the verdict change),
    started from the crossing function's value (where it lies in the bracket) or the bracket's
    middle and the engine's rightmost root there, then confirmed by certified verdicts beside the
    enclosure (:func:`_confirmation`, in the edge's ``confirmed``): (the edge, how it was proven),
    or (None, why not), also where a confirming verdict is decided the other way; (None, "") for a
    method that is not an exact delay one. The value is the crossing function's where the proven
    enclosure holds it, else the proven crossing's middle.
    ``sides``: what decided the two sides (default: the verdicts at ``stable`` and ``unstable``)."""
    if not m.exact_delay:
        return None, ""
    if not call.factor:
        return None, ("edge not proven: the swept parameter reaches the method's inputs through the scaling "
                      "function (the enclosure is the verdicts')")
    from . import balls, edge_proof
    low, high = min(stable, unstable), max(stable, unstable)
    if high - low > edges.LAST * max(abs(low), abs(high)):
        return None, (f"edge not proven: the decided bracket [{low!r}, {high!r}] is wider than {edges.LAST:g} "
                      "relative (a crossing inside it need not be the edge)")
    value = crossing[1] if crossing and low <= crossing[1] <= high else 0.5 * (low + high)
    target, scale = call.target or gain, call.factor
    try:
        found, _ = roots(value)
        inputs = _checked(model, _method_spec(model, m), call.values(value))
    except ValueError as error:
        return None, f"edge not proven: {error}"
    found = [complex(z) for z in found if math.isfinite(abs(complex(z)))]
    if not found:
        return None, "edge not proven: the engine found no root at the edge"
    omega = abs(max(found, key=lambda z: (z.real, abs(z.imag))).imag)
    spec = _function(model, m.function)
    if not set(spec.input_names) - {target} <= set(inputs) or not set(m.delays) - {target} <= set(inputs):
        return None, "edge not proven: the method's inputs do not give every input of its matrices"
    exact, factor = _scaled_in_balls(model, call)
    inputs = {**inputs, **{k: v for k, v in exact.items() if k in inputs and k != target}}
    delays = [(None, True) if d == target else (inputs[d], False) for d in m.delays]
    evaluate = balls.slope_evaluator(model, spec, inputs, target)
    proof, why = edge_proof.prove(evaluate, delays, omega, scale * value)
    if proof is None:
        return None, f"edge not proven ({why}): the enclosure is the verdicts'"
    lo, hi = _per_factor(proof.lo, proof.hi, factor if factor is not None else scale)
    toward = (1.0 if unstable > stable else -1.0) * (1.0 if scale > 0 else -1.0)
    if not low <= lo <= hi <= high:
        return None, (f"edge not proven: the proven crossing [{lo!r}, {hi!r}] lies outside the bracket "
                      f"[{low!r}, {high!r}] (another crossing): the enclosure is the verdicts'")
    if not proof.transversal or (proof.rate_lo > 0) != (toward > 0):
        return None, ("edge not proven: the crossing is not proven transversal in the direction of the verdict change "
                      "(a tangency or a double crossing): the enclosure is the verdicts'")
    confirmed, said = _confirmation(model, m, call, gain, lo, hi, 1.0 if unstable > stable else -1.0)
    if confirmed is None:
        return None, f"edge not proven: the crossing [{lo!r}, {hi!r}] is proven, but {said}"
    edge_value = value if crossing and lo <= crossing[1] <= hi else 0.5 * (lo + hi)
    text = (f"crossing det Delta(i omega; {target}) = 0 proven unique in a box (Krawczyk, {proof.bits} bits), "
            f"omega in [{proof.omega_lo!r}, {proof.omega_hi!r}]; transversal, d Re lambda/d{target} in "
            f"[{proof.rate_lo:.6g}, {proof.rate_hi:.6g}]; "
            + (sides or f"decided stable at {stable!r} and unstable at {unstable!r}") + f"; {said}")
    return edges.Edge(edge_value, lo, hi, confirmed), text


def _confirmation(model: str, m: Method, call: units.Call, gain: str, lo: float, hi: float,
                  up: float) -> tuple[edges.Confirmed | None, str]:
    """The certified verdicts beside the proven enclosure [``lo``, ``hi``] of an edge stable
    below and unstable above it for ``up`` > 0 (:func:`derive.edges.confirm`): each by the
    double engine, in balls (:mod:`derive.certify_delay`, escalating in precision) where it is
    undecided so close to the edge. (the confirmation with the path of each side's verdict in
    ``by``, what it says), or (None, why) where a verdict beside the enclosure is decided the
    other way (another root is involved there)."""
    spec = _method_spec(model, m)
    asked = {}

    def verdict(g: float) -> bool | None:
        try:
            _, result = _roots(model, m, _checked(model, spec, call.values(g)))
        except ValueError as error:
            result = {"stable": None, "reason": str(error)}
        certified = result.get("certified")
        asked[g] = (result["stable"], f"balls, {certified['bits']} bits" if certified else "double",
                    result.get("reason", "undecided"))
        return result["stable"]

    found = edges.confirm(verdict, lo, hi, up)
    sides = (("stable", found.stable_at, True), ("unstable", found.unstable_at, False))
    on_side = {want: [g for g in asked if (g < lo) == ((up > 0) == want)] for want in (True, False)}
    for (_, _, want), contradicted in zip(sides, found.contradicted):
        if contradicted:
            g = next(g for g in on_side[want] if asked[g][0] is (not want))
            return None, (f"the verdict beside it at {gain} = {g!r} is {'unstable' if want else 'stable'} "
                          f"({asked[g][1]}): another root is involved there (the enclosure is the verdicts')")
    by = tuple(asked[at][1] if at is not None else "" for _, at, _ in sides)
    said = [f"{name} at {at!r} ({path})" if at is not None else
            f"{name} side not confirmed within {edges.CONFIRM_LAST:g} relative ({asked[on_side[want][-1]][2]})"
            for (name, at, want), path in zip(sides, by)]
    return dataclasses.replace(found, by=by), "confirmed by certified verdicts: " + ", ".join(said)


def _scaled_in_balls(model: str, call: units.Call) -> tuple[dict, object]:
    """For a call in dimensional parameters: the method's inputs made by the model's scaling
    function from the caller's own (exact) doubles, as balls (212 bits), and the ball of the
    swept parameter's linear factor (None where the sweep is the method's own parameter), so
    that a proven edge encloses the crossing of the parameters the caller gave, not of their
    scaled doubles; ({}, None) for a call in the method's own parameters."""
    if call.dimensional is None or call.sweep is None:
        return {}, None
    from . import balls, edge_proof
    scaling = runtime.manifest().models[model].scaling
    spec = _function(model, scaling.function)
    dimensional = {**call.dimensional, **({call.sweep: 1.0} if call.sweep in spec.input_names else {})}
    if not set(spec.input_names) <= set(dimensional):
        return {}, None
    made = balls.evaluator(model, spec, dimensional)(max(edge_proof.PRECISIONS))
    out = dict(zip((o.name for o in spec.outputs), made))
    factor = out.get(call.target) if call.sweep in spec.input_names else None
    return out, factor


def _per_factor(lo: float, hi: float, factor) -> tuple[float, float]:
    """The swept parameter's enclosure from the method input's [lo, hi] and the linear factor
    (a double, or a ball of the scaling), rounded outward."""
    from . import balls, edge_proof
    if balls.is_ball(factor):
        import flint  # noqa: PLC0415 -- only where an edge was proven in balls
        with balls.precision(max(edge_proof.PRECISIONS)):
            ends = [flint.arb(x) / factor for x in (lo, hi)]
            low, high = min(float(e.lower()) for e in ends), max(float(e.upper()) for e in ends)
    else:
        low, high = sorted((lo / factor, hi / factor))
    return math.nextafter(low, -math.inf), math.nextafter(high, math.inf)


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
    """The margin of :func:`derive.api.delay_margin` as a dict (``{delay: margin, ...}``,
    the keys of :class:`derive.results.DelayMargin`), phrased for the call."""
    m, spec, call, domain = _sweep(model, delay, method, params)
    delays = _delays(model)
    if call.target not in delays:
        raise ValueError(f"{delay} is not a delay of {model}"
                         + (f" (its delays: {', '.join(delays)})" if delays else " (it declares no delay)"))
    entry = _model(model).gain_delay
    values = _checked(model, spec, call.values(1.0)) if entry else {}
    form = _form(model, values) if entry else None
    if m.exact_delay and form is not None and call.target == entry.delay and call.factor:
        result = _exact_margin(model, m, spec, call, delay, domain, form, values[entry.gain])
    else:
        found = _critical(model, m, spec, call, delay, domain)
        result = {delay: found[delay], "model": model, "method": m.name,
                  **({"unit": units.unit(model, delay)} if call.dimensional else {}),
                  "frequency": found.get("frequency"),
                  **{key: found[key] for key in ("enclosure", "confirmed_stable_at", "unstable_at", "confirmed_by")
                     if key in found and "enclosure" in found},
                  **({"proof": found["proof"]} if "proof" in found else {}),
                  "edges": "critical value of the delay by the search policy"
                  + (", solved as a value and proved (enclosure)" if "enclosure" in found else "")}
    if m.approximates:
        try:
            reference = delay_margin(model, delay, method=m.approximates, **params)[delay]
        except (ValueError, Undecided) as error:
            result.update(trust.unavailable(error))
        else:
            result.update(trust.edge(result[delay], reference))
    return result


def _delays(model: str) -> list[str]:
    """The delays a model declares: those of its exact delay methods and of its gain–delay form."""
    entry = _model(model)
    found = [d for method in entry.stability.values() for d in method.delays]
    found += [entry.gain_delay.delay] if entry.gain_delay else []
    return sorted(set(found))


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
    rate = _root_rate(call)
    at = [w for w, tau0, _ in found.frequencies if math.isclose(tau0 / scale, margin, rel_tol=1e-12)]
    proven, why = (None, "")
    if 0.0 < margin < math.inf:
        width = EDGE_BRACKET * margin
        proven, why = _proven(model, m, call, delay, roots, margin - width, margin + width, ("form", margin),
                              sides=f"the stable side labelled by an exact verdict inside (0, {margin!r})")
    proof = {"enclosure": [proven.lo, proven.hi]} if proven else {}
    if proven:
        margin = proven.value
        intervals[0] = (0.0, margin)
        stable_at, unstable_at, paths = _beside(proven, None, None)
        proof.update({"confirmed_stable_at": stable_at, "unstable_at": unstable_at, "confirmed_by": paths})
    return {delay: margin, "model": model, "method": m.name, **proof, **({"proof": why} if why else {}),
            **({"unit": units.unit(model, delay)} if call.dimensional else {}),
            "intervals": intervals, "verified": found.verified, "checked_up_to": found.checked_up_to / scale,
            "frequency": at[0] * rate / (2 * math.pi) if at else None,
            "crossing_frequencies": [{"omega": w * rate, "first_delay": tau0 / scale,
                                      "direction": "destabilizing" if s > 0 else "stabilizing" if s < 0 else "tangent"}
                                     for w, tau0, s in found.frequencies],
            "edges": "exact crossing delays of the gain-delay form, each interval labelled by an exact verdict"}
