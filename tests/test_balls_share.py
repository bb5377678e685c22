"""The undecided share of the polynomial and matrix methods with the generated function
evaluated in balls (derive.balls), at 200 seeded log-uniform points over each
function's accurate domain (the ranges of its declared accuracy; 10 % of a range that
reaches 0 drawn exactly 0, as benchmarks/undecided.py draws): undecided only on the
proven boundary (an input exactly 0 that puts a root on it: P = 0, kp1 = kp2 = 0), and
the decided matrix verdicts right against the 50-digit eigenvalues of the matrix (the
generated source run in mpmath: a reference for the eigenvalues of this matrix,
independent of Arb and of the rewrite)."""
import functools
import math
import re
import types

import mpmath
import numpy as np
import pytest

from derive import balls, decide, runtime

mpmath.mp.dps = 50
POINTS = 200
CHECKED = 25
"""Decided matrix verdicts checked against the 50-digit eigenvalues, per method."""
METHODS = [("drill", "eig"), ("drill", "lag"), ("cooperating", "eig"), ("cooperating", "eig_unequal"),
           ("cooperating", "lag_unequal"), ("two_dof_sampled", "schur"), ("two_dof_sampled", "map")]


def _ranges(spec) -> dict:
    found = re.findall(r"(-?[0-9.e+-]+) <= (\w+) <= (-?[0-9.e+-]+)", spec.accuracy.statement)
    return {name: (float(lo), float(hi)) for lo, name, hi in found}


def _draw(rng, lo, hi) -> float:
    """Log-uniform in the magnitude over [lo, hi] (down to 1e-6 of the larger end where the range reaches 0)."""
    if lo <= 0 <= hi and rng.random() < 0.1:
        return 0.0
    if lo > 0:
        a, b, sign = lo, hi, 1.0
    else:
        sign = 1.0 if lo == 0 or rng.random() < 0.5 else -1.0
        b = hi if sign > 0 else -lo
        a = 1e-6 * max(abs(lo), abs(hi))
    return sign * math.exp(rng.uniform(math.log(a), math.log(b)))


def _points(model, spec, seed):
    ranges, rng, found = _ranges(spec), np.random.default_rng(seed), []
    while len(found) < POINTS:
        point = {name: _draw(rng, *ranges[name]) for name in spec.input_names}
        try:
            found.append((point, runtime.call(model, spec, "python", point, flatten=False)))
        except ValueError:
            continue  # outside a requirement
    return found


@functools.cache
def _mpmath_module(model):
    """The generated module's own source with math and its guards on 50-digit numbers (its literals are exact in
    double)."""
    space = {}
    exec((runtime.folder(model) / "python" / f"{model}.py").read_text(encoding="utf-8"), space)  # noqa: S102
    space.update(math=types.SimpleNamespace(sin=mpmath.sin, cos=mpmath.cos, sqrt=mpmath.sqrt, exp=mpmath.exp,
                                            pi=mpmath.pi),
                 _sqrt=mpmath.sqrt, _div=lambda a, b: mpmath.mpf(a) / b, _check=lambda n, v, d: mpmath.mpf(v))
    return space


def _mpmath_outputs(model, spec, point):
    return _mpmath_module(model)[spec.name](**{k: mpmath.mpf(v) for k, v in point.items()})


@pytest.mark.slow
@pytest.mark.parametrize("model, name", METHODS)
def test_undecided_only_on_the_boundary(model, name):
    method = runtime.manifest().models[model].stability[name]
    spec = runtime.manifest().models[model].functions[method.function]
    undecided, checked = [], 0
    for point, out in _points(model, spec, 26):
        found = decide.decide(method, [out[o.name] for o in spec.outputs], point, spec.accuracy.rtol,
                              balls.evaluator(model, spec, point))
        if found.stable is None:
            undecided.append((point, found.reason))
            continue
        if method.kind in ("map", "eigenvalues") and checked < CHECKED:
            checked += 1
            matrix = mpmath.matrix([list(row) for row in _mpmath_outputs(model, spec, point)[spec.outputs[0].name]])
            values = mpmath.eig(matrix, left=False, right=False)
            inside = all(abs(z) < 1 for z in values) if method.discrete else all(mpmath.re(z) < 0 for z in values)
            assert found.stable is inside, point
    assert all("on the boundary" in reason for _, reason in undecided), undecided
    away = [p for p, _ in undecided if all(v != 0 for v in p.values())]
    assert len(away) <= POINTS // 200, away  # at most 0.5 % where no input is exactly 0 (measured: none)
    assert len(undecided) <= 0.15 * POINTS
