"""50-digit references for the generated functions, and the differential comparison
of every backend against them over the declared accurate domain.

A reference evaluates the same SymPy expressions as the generated code (its
definitions in order, then its outputs) in mpmath at :data:`DIGITS` digits; a
verdict is referred to the 50-digit eigenvalues of the matrix that a model's
``map`` or ``eigenvalues`` method builds from the equations (a verdict function's
inputs equal that matrix function's), or to the 50-digit roots of a polynomial
method's coefficients, never to the formula under test. Points are drawn seeded
and log-uniform over every input's accurate range (:class:`~.model.Accuracy`),
inside the requirements and the accurate-domain bounds. Knows no model; used by
tests/test_differential.py and benchmarks/accuracy.py, whose figures go into
REPORT.md (:data:`MEASURED`).
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import mpmath
import numpy as np
import sympy as sp

from .. import manifest
from ..codegen import records
from ..domains import domain
from ..manifest import KINDS
from ..symbolic.declarations import Derivation, Function
from ..symbolic.scalar import double_values, real_values

DIGITS = 50
BAND = 1e-6
"""Where a verdict may be undecided: the reference's deciding quantity (ρ − 1 of a map,
the largest Re λ over max(1, |λ|) in continuous time) within ±BAND, or ..."""
DATA_BAND = 1e-6
"""... the problem is that close to the boundary in the data the verdict rests on: a
perturbation of the coefficients (or the matrix) by DATA_BAND, relative, puts a root on
the boundary (:func:`ambiguity`)."""
MEASURED = records.ACCURACY
"""The figures of the last full differential run (benchmarks/accuracy.py), shown in REPORT.md."""


# ---------------------------------------------------------------- sampling

def _draw(rng: np.random.Generator, name: str, dom: str, lo: float, hi: float) -> float:
    """One value in [lo, hi] of the domain ``dom``: log-uniform in the magnitude over the
    whole range (down to 1e-6 of the larger end where the range reaches 0), 10 % exactly
    0 where 0 is allowed, integers rounded (30 % at the lower end)."""
    integer = dom == "positive_integer"
    if integer:
        if rng.random() < 0.3:
            return float(max(1.0, math.ceil(lo)))
        return float(min(hi, max(max(1.0, lo), round(math.exp(rng.uniform(math.log(max(lo, 1.0)), math.log(hi)))))))
    if lo <= 0 <= hi and rng.random() < 0.1 and domain(dom).holds(0.0):
        return 0.0
    top = max(abs(lo), abs(hi))
    if lo > 0:
        a, b, sign = lo, hi, 1.0
    elif hi < 0:
        a, b, sign = -hi, -lo, -1.0
    else:
        sign = -1.0 if (lo < 0 and (hi <= 0 or rng.random() < 0.5)) else 1.0
        a, b = 1e-6 * top, (abs(lo) if sign < 0 else hi)
        a = min(a, b)
    value = sign * math.exp(rng.uniform(math.log(a), math.log(b)))
    return value if domain(dom).holds(value) else (lo if domain(dom).holds(lo) else hi)


@functools.cache
def _relation(relation: sp.Basic, real: str):
    relation = real_values(relation, real)
    names = sorted(relation.free_symbols, key=str)
    return names, sp.lambdify(names, relation, "math")


def _holds(relation: sp.Basic, point: dict, real: str = "double") -> bool:
    names, test = _relation(relation, real)
    return bool(test(*[point[s.name] for s in names]))


def sample(derivation: Derivation, fn: Function, n: int, seed: int, real: str = "double",
           corner: bool = False) -> list[dict[str, float]]:
    """``n`` seeded points in the accurate domain of ``fn`` for the scalar type ``real``
    (in float the narrower one where declared, :class:`~.model.Accuracy`) that meet its
    requirements; with ``corner`` every positive range that is not of integers narrowed to its
    lowest decade [lo, 10 lo] (the corner of small arguments, where closed forms cancel)."""
    rng = np.random.default_rng(seed)
    parameters = {p.name: p for p in derivation.spec.parameters}
    acc = fn.accuracy
    bounds = acc.bounds + (acc.float_bounds if real == "float" else ())
    checks = [c.relation for c in fn.constraints] + [c.relation for c in bounds]
    points = []
    for _ in range(200 * n):
        point = {}
        for name in fn.inputs:
            dom = fn.domains.get(name, parameters[name].domain)
            r = acc.range(name, real)
            lo = r.lo if r else (0.0 if dom in ("nonnegative", "real") else 1e-3)
            hi = r.hi if r else 1e3
            hi = min(hi, 10 * lo) if corner and lo > 0 and dom != "positive_integer" else hi
            lo = -1e3 if (r is None and dom == "real") else lo
            point[name] = _draw(rng, name, dom, lo, hi)
        if all(_holds(c, point, real) for c in checks):
            points.append(point)
            if len(points) == n:
                return points
    raise ValueError(f"{fn.name}: the accurate domain and the requirements rarely meet; {len(points)} of {n} points")


# ---------------------------------------------------------------- references

class Reference:
    """The outputs of ``fn`` at :data:`DIGITS` digits: its definitions in order, then
    every scalar of every output (flattened row-major), as mpmath numbers."""

    def __init__(self, derivation: Derivation, fn: Function):
        parameters = {p.name: p.symbol for p in derivation.spec.parameters}
        known = [parameters[n] for n in fn.inputs]
        self.inputs = list(fn.inputs)
        self.steps = []
        for symbol, expr in fn.definitions:
            self.steps.append((symbol.name, sp.lambdify(known, double_values(expr), "mpmath")))
            known = known + [symbol]
        self.args = [s.name for s in known]
        flat = [double_values(e) for o in fn.outputs for e in (list(o.expr) if o.shape else [o.expr])]
        self.outputs = sp.lambdify(known, flat, "mpmath", cse=True)
        self.sizes = [(o.name, int(np.prod(o.shape)) if o.shape else 1) for o in fn.outputs]

    def __call__(self, point: dict[str, float]) -> dict[str, list] | None:
        """The outputs at ``point``; None where the expressions are singular there (a
        division by an exact zero)."""
        try:
            return self._evaluate(point)
        except ZeroDivisionError:
            return None

    def _evaluate(self, point: dict[str, float]) -> dict[str, list]:
        with mpmath.workdps(DIGITS):
            env = {n: mpmath.mpf(point[n]) for n in self.inputs}
            for name, step in self.steps:
                env[name] = step(*[env[a] for a in self.args[:len(env)]])
            flat = self.outputs(*[env[a] for a in self.args])
            flat = flat if isinstance(flat, (list, tuple)) else [flat]
            out, i = {}, 0
            for name, size in self.sizes:
                out[name] = [mpmath.mpf(x) if not isinstance(x, mpmath.mpc) else x for x in flat[i:i + size]]
                i += size
            return out


def reference_roots(kind: str, values: list) -> list:
    """50-digit roots of a polynomial [c0, …, cn] (kinds ``hurwitz``, ``schur``) or
    eigenvalues of a square matrix given row-major (``eigenvalues``, ``map``)."""
    with mpmath.workdps(DIGITS):
        if KINDS[kind].polynomial:
            coeffs = list(values)
            while coeffs and coeffs[0] == 0:
                coeffs.pop(0)
            try:
                return list(mpmath.polyroots(coeffs, maxsteps=400, extraprec=4 * DIGITS))
            except mpmath.libmp.NoConvergence:
                n = len(coeffs) - 1
                companion = mpmath.matrix(n, n)
                for j in range(n):
                    companion[0, j] = -coeffs[j + 1] / coeffs[0]
                for i in range(1, n):
                    companion[i, i - 1] = 1
                return list(mpmath.eig(companion, left=False, right=False))
        n = math.isqrt(len(values))
        rows = [list(values[i * n:(i + 1) * n]) for i in range(n)]
        return list(mpmath.eig(mpmath.matrix(rows), left=False, right=False))


def ambiguity(kind: str, values: list[float], joint: bool = True) -> float:
    """The smallest relative perturbation of the data that puts a root on the stability
    boundary (structured backward error, minimized over a grid of the boundary and
    refined): for coefficients c (kinds ``schur``, ``hurwitz``) |p(z)| / w(z) with
    w(z) = Σ|c_k||z|^(n−k) (``joint``: max|c|·Σ|z|^(n−k)); for a matrix A (``map``,
    ``eigenvalues``) σ_min(zI − A)/‖A‖_F; z on the unit circle (discrete) or the
    imaginary axis (continuous, ω over the scales of the roots)."""
    values = np.array([float(v) for v in values])
    discrete = KINDS[kind].discrete
    if KINDS[kind].polynomial:
        c = np.trim_zeros(values, "f")
        n = len(c) - 1
        weight = np.abs(c) if not joint else np.full(n + 1, np.abs(c).max())
        roots = np.roots(c)

        def measure(z):
            return np.abs(np.polyval(c, z)) / np.polyval(weight, np.abs(z))
    else:
        n = math.isqrt(values.size)
        a = values.reshape(n, n)
        norm = np.linalg.norm(a, "fro")
        roots = np.linalg.eigvals(a)

        def measure(z):
            shifted = z[:, None, None] * np.eye(n) - a
            return np.linalg.svd(shifted, compute_uv=False)[:, -1] / norm
    if discrete:
        grid = np.exp(1j * np.linspace(0, np.pi, 4097))
    else:
        sizes = np.abs(roots[np.isfinite(roots)])
        lo, hi = (max(sizes.min(), 1e-300) / 1e3, sizes.max() * 1e3) if sizes.size and sizes.max() > 0 else (1e-3, 1e3)
        grid = 1j * np.concatenate([[0.0], np.geomspace(lo, hi, 4096)])
    found = measure(grid)
    best = int(np.argmin(found))
    value = float(found[best])
    # refine around the best grid point by golden-section search on the parameter
    t = np.angle(grid) if discrete else grid.imag
    a, b = t[max(best - 1, 0)], t[min(best + 1, t.size - 1)]
    to_z = (lambda x: np.exp(1j * np.asarray(x))) if discrete else (lambda x: 1j * np.asarray(x))
    ratio = (math.sqrt(5) - 1) / 2
    for _ in range(60):
        x1, x2 = b - ratio * (b - a), a + ratio * (b - a)
        f1, f2 = measure(to_z(np.array([x1, x2])))
        if f1 < f2:
            b = x2
        else:
            a = x1
        value = min(value, float(f1), float(f2))
    return value


def margin(kind: str, roots: list) -> float:
    """The reference's deciding quantity, negative where stable: ρ − 1 (discrete) or the
    largest Re λ over max(1, |λ|) (continuous), computed at :data:`DIGITS` digits (at
    mpmath's default 15, a multiplier 5e-17 inside the circle gave ρ − 1 = 0)."""
    with mpmath.workdps(DIGITS):
        if KINDS[kind].discrete:
            return float(max(abs(z) for z in roots) - 1)
        worst = max(roots, key=lambda z: mpmath.re(z))
        return float(mpmath.re(worst) / max(1, abs(worst)))


# ---------------------------------------------------------------- comparison

def relative_error(values: dict[str, list[float]], ref: dict[str, list], accuracy) -> float:
    """Largest error of ``values`` against ``ref`` in the measure of ``accuracy``
    (:class:`~.model.Accuracy`): per output, relative to its largest reference entry
    (``joint``: to the largest entry of all outputs; at least ``scale``). An infinite
    reference must be matched exactly, one beyond ``beyond`` only in exceeding
    beyond/10; a NaN value is an infinite error."""
    def size(entries):
        finite = [abs(x) for x in entries if mpmath.isfinite(x) and abs(x) <= accuracy.beyond]
        return max(finite + [mpmath.mpf(accuracy.scale)])

    overall = size([x for r in ref.values() for x in r])
    worst = 0.0
    for name, r in ref.items():
        s = overall if accuracy.joint else size(r)
        for v, x in zip(values[name], r):
            if not mpmath.isfinite(x) or abs(x) > accuracy.beyond:
                far = not mpmath.isfinite(x) and v == float(x) or abs(v) > accuracy.beyond / 10
                worst = max(worst, 0.0 if far else math.inf)
            elif math.isnan(v) or math.isinf(v):
                worst = max(worst, math.inf)
            else:
                err = abs(mpmath.mpf(v) - x)
                worst = max(worst, float(err / s) if s else float(err))
    return worst


@dataclass
class Figures:
    """What a differential run measured for one function and backend."""

    function: str
    backend: str
    points: int = 0
    worst: float = 0.0
    undecided: int = 0
    wrong: int = 0
    outside_band: int = 0
    failures: list = None
    edge: float | None = None  # a search with an edge: its worst error relative to the 50-digit edge

    def row(self) -> dict:
        """The figures as a row of the record (``edge`` only where measured)."""
        found = {"function": self.function, "backend": self.backend, "points": self.points, "worst": self.worst,
                 "undecided": self.undecided, "wrong": self.wrong, "outside_band": self.outside_band}
        return found if self.edge is None else {**found, "edge": self.edge}

    def note(self, message: str) -> None:
        if self.failures is None:
            self.failures = []
        if len(self.failures) < 5:
            self.failures.append(message)


def read_measured() -> dict:
    """The checked-in figures of the last full run ({} if there are none)."""
    return records.read(MEASURED)


# ---------------------------------------------------------------- differential runs

BACKENDS = ("python", *(b for b in manifest.BACKENDS if b != "python"))
"""Every backend of :data:`derive.manifest.BACKENDS`, the Python first: the order of a differential run."""
FLOAT = "c_float"
"""The generated C compiled with -DFORCESTAB_REAL=float: measured alone, at points rounded
to float (:func:`run_function` with ``backends=(FLOAT,)``)."""


def _flat(value) -> list[float]:
    if isinstance(value, (list, tuple)):
        return [float(x) for row in value for x in (row if isinstance(row, (list, tuple)) else [row])]
    return [float(value)]


def _call(model: str, spec: manifest.Function, backend: str, point: dict):
    """Outputs (flattened per output) of one backend, or None where it is undecided."""
    from .. import runtime
    from ..decide import Undecided
    try:
        if backend == FLOAT:
            flat = runtime.call_c(model, spec, point, "float")
            out, values = {}, iter(flat.values())
            for o in spec.outputs:
                out[o.name] = [next(values) for _ in range(o.size)]
            return out
        out = runtime.call(model, spec, backend, point, flatten=False)
    except Undecided:
        return None
    return {name: _flat(v) for name, v in out.items()}


def _rounded(points: list[dict], backends) -> list[dict]:
    """The points as the float build receives them (every input rounded to float) when
    the run is of :data:`FLOAT` alone."""
    if FLOAT not in backends:
        return points
    if tuple(backends) != (FLOAT,):
        raise ValueError(f"{FLOAT} is measured alone (at points rounded to float)")
    return [{k: float(np.float32(v)) for k, v in p.items()} for p in points]


def _real(backends) -> str:
    return "float" if FLOAT in backends else "double"


def _has(spec: manifest.Function, backend: str) -> bool:
    return (backend == FLOAT and "c" in spec.backends) or backend in spec.backends


def _polynomial_method(derivation: Derivation, fn: Function):
    """The polynomial method (kind ``schur`` or ``hurwitz``) whose function has the inputs
    of ``fn``, as (kind, function), or None."""
    for m in derivation.stability:
        poly = derivation.function(m.function)
        if KINDS[m.kind].polynomial and poly.inputs == fn.inputs:
            return m.kind, poly
    return None


def _matrix_method(derivation: Derivation, fn: Function):
    """The matrix method (kind ``map`` or ``eigenvalues``) whose function has the
    inputs of the verdict function ``fn``: its kind and function."""
    for m in derivation.stability:
        matrix = derivation.function(m.function)
        if KINDS[m.kind].data == manifest.MATRIX and matrix.inputs == fn.inputs:
            return m.kind, matrix
    raise ValueError(f"{fn.name}: no matrix method with the same inputs to refer its verdict to")


class Truth:
    """The reference verdict at a point of the inputs of ``data`` (the function a verdict
    rests on, of kind ``kind``): the sign of :func:`margin` from the 50-digit roots of its
    coefficients (a polynomial kind) or, for a matrix, of the coefficients of the model's
    polynomial method with the same inputs where it has one (the same roots, by the
    model's certificates), else from the 50-digit eigenvalues of the matrix;
    either way evaluated at 50 digits from the SymPy expressions, never from the double
    formula under test."""

    def __init__(self, derivation: Derivation, kind: str, data: Function):
        polynomial = KINDS[kind].polynomial
        source = ((kind, data) if polynomial
                  else _polynomial_method(derivation, data) or _matrix_method(derivation, data))
        self.kind, self.ref = source[0], Reference(derivation, source[1])
        self.data_kind, self.joint = kind, data.accuracy.joint
        self.data = self.ref if source[1] is data else Reference(derivation, data)

    def allowed(self, point: dict, reference: float) -> bool:
        """Whether an undecided verdict is allowed at ``point``: within :data:`BAND` of the
        boundary, or within DATA_BAND of it in the data (:func:`ambiguity`)."""
        if abs(reference) <= BAND:
            return True
        values = self.data(point)
        flat = [float(x) for v in values.values() for x in v]
        return ambiguity(self.data_kind, flat, self.joint) <= DATA_BAND

    def margin(self, point: dict) -> float | None:
        values = self.ref(point)
        if values is None:
            return None
        return margin(self.kind, reference_roots(self.kind, [x for v in values.values() for x in v]))


def run_function(derivation: Derivation, fn: Function, points: int, seed: int,
                 backends=BACKENDS) -> list[Figures]:
    """The differential comparison of one generated function in each backend."""
    from .. import runtime
    model = derivation.spec.name
    spec = runtime.manifest().models[model].functions[fn.name]
    figures = {b: Figures(fn.name, b) for b in backends if _has(spec, b)}
    sample_points = _rounded(sample(derivation, fn, points, seed, _real(backends)), backends)
    if fn.verdict:
        kind, data = _polynomial_method(derivation, fn) or _matrix_method(derivation, fn)
        truth = Truth(derivation, kind, data)
        for point in sample_points:
            reference = truth.margin(point)
            if reference is None:
                continue
            allowed = functools.lru_cache(maxsize=None)(lambda: truth.allowed(point, reference))
            for backend, fig in figures.items():
                try:
                    out = _call(model, spec, backend, point)
                except ValueError:
                    continue  # a float-rounded point outside the accurate domain
                fig.points += 1
                verdict = None if out is None or math.isnan(out[fn.verdict][0]) else out[fn.verdict][0] > 0.5
                if verdict is None:
                    fig.undecided += 1
                    if not allowed():
                        fig.outside_band += 1
                        fig.note(f"undecided at {point}, reference margin {reference:.3g}")
                elif verdict != (reference < 0):
                    fig.wrong += 1
                    fig.note(f"{'stable' if verdict else 'unstable'} at {point}, reference margin {reference:.3g}")
        return list(figures.values())
    ref = Reference(derivation, fn)
    for point in sample_points:
        exact = ref(point)
        if exact is None:
            continue
        for backend, fig in figures.items():
            try:
                values = _call(model, spec, backend, point)
            except ValueError:
                continue  # a float-rounded point outside the accurate domain
            fig.points += 1
            error = relative_error(values, exact, fn.accuracy)
            if error > fig.worst:
                fig.worst = error
                if error > fn.accuracy.rtol:
                    fig.note(f"error {error:.3g} at {point}")
    return list(figures.values())


def run_method(derivation: Derivation, method, points: int, seed: int) -> Figures | None:
    """The run-time decider of a polynomial or matrix method (:mod:`derive.decide`) on the
    generated Python outputs against 50-digit roots or eigenvalues."""
    from .. import balls, decide, runtime
    if KINDS[method.kind].data not in (manifest.POLYNOMIAL, manifest.MATRIX):
        return None
    model = derivation.spec.name
    fn = derivation.function(method.function)
    spec = runtime.manifest().models[model].functions[fn.name]
    entry = runtime.manifest().models[model].stability[method.name]
    truth = Truth(derivation, method.kind, fn)
    fig = Figures(f"method {method.name}", "decide")
    for point in sample(derivation, fn, points, seed):
        reference = truth.margin(point)
        if reference is None:
            continue
        out = runtime.call(model, spec, "python", point, flatten=False)
        found = decide.decide(entry, [out[o.name] for o in spec.outputs], point, fn.accuracy.rtol,
                              balls.evaluator(model, spec, point))
        fig.points += 1
        if found.stable is None:
            fig.undecided += 1
            if not truth.allowed(point, reference):
                fig.outside_band += 1
                fig.note(f"undecided at {point}, reference margin {reference:.3g} ({found.reason})")
        elif found.stable != (reference < 0):
            fig.wrong += 1
            fig.note(f"{'stable' if found.stable else 'unstable'} at {point}, reference margin {reference:.3g}")
    return fig


EDGE_STEPS = 60
"""Illinois steps at most on the 50-digit margin inside a search's decided bracket: the reference edge."""


def reference_edge(truth: Truth, point: dict, gain: str, stable: float, unstable: float):
    """The edge between a ``stable`` and an ``unstable`` gain (by the 50-digit verdict of
    ``truth``) at :data:`DIGITS` digits: the zero of the reference margin in the bracket by
    the Illinois method (at most :data:`EDGE_STEPS` steps, to 1e-30 relative); None where
    the bracket's ends are not on those sides."""
    with mpmath.workdps(DIGITS):
        a, b = mpmath.mpf(stable), mpmath.mpf(unstable)
        fa, fb = truth.margin({**point, gain: a}), truth.margin({**point, gain: b})
        if not fa < 0 < fb:
            return None
        for _ in range(EDGE_STEPS):
            c = b - fb * (b - a) / (fb - fa)
            fc = truth.margin({**point, gain: c})
            if fc == 0 or abs(b - a) <= 1e-30 * abs(c):
                return c
            if (fc > 0) == (fb > 0):
                fa *= 0.5
            else:
                a, fa = b, fb
            b, fb = c, fc
        return b


def run_search(derivation: Derivation, search, points: int, seed: int, backends=("python", "c"),
               corner: bool = False) -> list[Figures]:
    """A generated search: the last decided-stable and the first decided-unstable gain
    it returns must be stable and unstable by the 50-digit verdict of the matrix method;
    where the search solves the edge too (``search.edge``), its error relative to the
    50-digit edge (:func:`reference_edge`) is measured; ``corner``: at the points of
    :func:`sample`'s corner."""
    from .. import runtime
    from ..decide import Undecided
    model = derivation.spec.name
    test = derivation.function(search.test)
    spec = runtime.manifest().models[model].functions[search.name]
    kind, data = _polynomial_method(derivation, test) or _matrix_method(derivation, test)
    truth = Truth(derivation, kind, data)
    shell = [n for n in test.inputs if n != search.gain]
    figures = {b: Figures(search.name, b, edge=0.0 if search.edge else None) for b in backends}
    lo_name, hi_name = search.outputs[:2]
    for point in _rounded(sample(derivation, test, points, seed, _real(backends), corner), backends):
        values = {n: point[n] for n in shell}
        exact = {}
        for backend, fig in figures.items():
            try:
                out = (runtime.call_c(model, spec, values, "float") if backend == FLOAT
                       else runtime.call(model, spec, backend, values))
            except Undecided:
                fig.points += 1
                fig.undecided += 1
                continue
            except ValueError:
                continue  # unstable at the lower end
            fig.points += 1
            for name, should_be_stable in ((lo_name, True), (hi_name, False)):
                gain = out[name]
                if not math.isfinite(gain):
                    continue
                reference = truth.margin({**point, search.gain: gain})
                if reference is not None and (reference < 0) != should_be_stable and abs(reference) > 0:
                    fig.wrong += 1
                    fig.note(f"{name} = {gain!r} at {values}: reference margin {reference:.3g}")
            if math.isfinite(out[lo_name]) and math.isfinite(out[hi_name]):
                gap = (out[hi_name] - out[lo_name]) / max(1.0, abs(out[hi_name]))
                fig.worst = max(fig.worst, gap)
                if search.edge:
                    key = (out[lo_name], out[hi_name])
                    if key not in exact:
                        exact[key] = reference_edge(truth, values, search.gain, *key)
                    if exact[key] is not None:
                        error = float(abs(out[search.outputs[2]] - exact[key]) / abs(exact[key]))
                        fig.edge = max(fig.edge, error) if error == error else math.inf
    return list(figures.values())


def run_model(model: str, points: int, seed: int = 0, real: str = "double") -> list[Figures]:
    """Every generated function, search and polynomial or matrix method of ``model``,
    ``points`` points each; with ``real="float"`` the float build of the C alone
    (functions and searches)."""
    from .. import models
    derivation = models.derivation(model)
    single = real == "float"
    found = []
    for i, fn in enumerate(derivation.functions):
        found += run_function(derivation, fn, points, seed + i, *([(FLOAT,)] if single else []))
    for i, method in enumerate([] if single else derivation.stability):
        fig = run_method(derivation, method, points, seed + 100 + i)
        if fig is not None:
            found.append(fig)
    for i, search in enumerate(derivation.searches):
        found += run_search(derivation, search, points, seed + 200 + i, *([(FLOAT,)] if single else []))
    return found
