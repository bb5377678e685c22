"""The compiled scan of the studies (:mod:`derive.studies.compiled`) gives the Python scan's bits (issue 23):
at the coefficient arrays every exact crossing function builds (recorded from its generated Python module)
at seeded log-uniform points over each input's typical range (slow tier: widened 100-fold both ways), with
the nonnegative inputs also at 0, and at the hard corners (each input 1e3 times below and above its typical
middle, slow tier 1e9; zero where allowed; signed zeros, inf and NaN coefficients, a zero, infinite and huge
delay or gain), the C and the Python scan return the same doubles, bit for bit, and the same status. And the scan's source, in either language, computes with IEEE basic operations,
cos, sin and atan2 only, apart from the fractional powers of the root bounds (libm's pow in both)."""
from __future__ import annotations

import ast
import inspect
import math
import re
import struct
import types

import numpy as np
import pytest

from derive import api, gain_delay, locations, lookup, runtime
from derive.studies import compiled

EXACT = [(model, name) for model in lookup.models() for name in api.describe(model).functions if name.endswith("_exact")]
TIERS = [pytest.param(8, 1.0, 1e-3, id="typical"), pytest.param(12, 100.0, 1e-9, id="wide", marks=pytest.mark.slow)]
"""(points, widening of each input's typical range at both ends, the corners' factor)."""

needs_c = pytest.mark.skipif(not compiled.compiled(), reason="no C compiler: the studies keep the Python scan")


def _bits(result) -> tuple:
    """The result's doubles as their bit patterns (a NaN, -0.0 and 0.0 told apart), then the status."""
    return tuple(struct.pack("<d", v) for v in result[:-1]) + (result[-1],)


def _module(model: str):
    """A fresh copy of the generated Python module (its helpers patched below without touching the shared one)."""
    path = runtime.folder(model) / "python" / f"{model}.py"
    module = types.ModuleType(f"forcestab_scan_identity_{model}")
    exec(compile(path.read_text(encoding="utf-8"), str(path), "exec"), module.__dict__)  # noqa: S102
    return module


def _recorded(model: str, name: str, points: list[dict]) -> list[tuple]:
    """The calls (kind, arguments) of the scan that ``name`` makes at ``points``, not run (the function then
    refuses, which is caught)."""
    module = _module(model)
    calls = []
    module._nearest_factors = lambda *a: calls.append(("gain", a)) or (math.nan,) * 4 + (gain_delay.LIMIT,)
    module._delay_margin = lambda *a: calls.append(("delay", a)) or (math.nan, math.nan, gain_delay.LIMIT)
    for point in points:
        try:
            getattr(module, name)(**point)
        except Exception:  # noqa: BLE001, S110 - the recorder's refusal, or an input outside the domain
            pass
    return calls


def _points(model: str, name: str, count: int, seed: int, widen: float = 1.0) -> list[dict]:
    rng = np.random.default_rng(seed)
    parameters = api.describe(model).parameters
    spec = lookup._function(model, name)
    points = []
    for k in range(count):
        point = {}
        for i in spec.inputs:
            lo, hi = parameters[i.name].typical or (1e-3, 1e3)
            lo, hi = sorted((abs(lo), abs(hi)))
            lo = max(lo, 1e-6 * hi) / widen
            point[i.name] = math.exp(rng.uniform(math.log(lo), math.log(hi * widen)))
            if i.domain == "nonnegative" and k % 3 == 1:
                point[i.name] = 0.0
        points.append(point)
    return points


def _corners(model: str, name: str, far: float) -> list[dict]:
    """Every input at ``far`` and 1/``far`` times its typical middle in turn (the rest there), and zero where
    allowed."""
    parameters = api.describe(model).parameters
    spec = lookup._function(model, name)
    middle = {}
    for i in spec.inputs:
        lo, hi = parameters[i.name].typical or (1e-3, 1e3)
        middle[i.name] = math.sqrt(max(abs(lo), 1e-6 * abs(hi)) * abs(hi))
    corners = []
    for i in spec.inputs:
        for factor in (far, 1.0 / far) + ((0.0,) if i.domain == "nonnegative" else ()):
            corners.append({**middle, i.name: middle[i.name] * factor})
    return corners


def _both(kind: str, arguments: tuple, monkeypatch) -> tuple:
    """The compiled scan's result and the Python scan's, as bits."""
    run = compiled.nearest_factors if kind == "gain" else compiled.delay_margin
    c = _bits(run(*arguments))
    with monkeypatch.context() as patch:
        patch.setattr(compiled, "_library", lambda: None)
        python = _bits(run(*arguments))
    return c, python


def _unpacked(kind: str, arguments: tuple) -> tuple:
    if kind == "gain":
        factors, tau, sides, lower = arguments
        return factors, tau, sides, lower
    return arguments


@needs_c
@pytest.mark.parametrize(("points", "widen", "far"), TIERS)
@pytest.mark.parametrize(("model", "name"), EXACT)
def test_compiled_scan_is_the_python_scan(model, name, points, widen, far, monkeypatch):
    calls = _recorded(model, name, _points(model, name, points, 23, widen) + _corners(model, name, far))
    assert len(calls) >= 4
    for kind, arguments in calls:
        c, python = _both(kind, _unpacked(kind, arguments), monkeypatch)
        assert c == python, (kind, arguments)


def _mutated(kind: str, arguments: tuple) -> list[tuple]:
    """Signed zeros for every zero coefficient and a zero delay or gain, an inf and a NaN coefficient, an infinite
    and a huge delay or gain."""
    if kind == "gain":
        factors, tau, sides, lower = arguments

        def each(change):
            return tuple((*(change(a) for a in f[:3]), f[3], *(change(a) for a in f[4:7]), f[7]) for f in factors)
        signed = each(lambda a: tuple(-0.0 if v == 0 else v for v in a))
        infinite = each(lambda a: (math.inf, *a[1:]))
        nan = each(lambda a: (*a[:-1], math.nan))
        return [(signed, tau, sides, lower), (signed, -0.0, sides, lower), (factors, 0.0, sides, lower),
                (infinite, tau, sides, lower), (nan, tau, sides, lower), (factors, math.inf, sides, lower),
                (factors, 1e300, sides, lower)]
    d, n, p, q, g = arguments
    zero = [tuple(-0.0 if v == 0 else v for v in a) for a in (d, n, p, q)]
    return [(*zero, g), (d, n, p, q, -0.0), (d, n, p, q, 0.0), ((math.inf, *d[1:]), n, p, q, g),
            (d, n, p, (*q[:-1], math.nan), g), (d, n, p, q, math.inf), (d, n, p, q, 1e300)]


@needs_c
@pytest.mark.parametrize(("model", "name"), EXACT)
def test_compiled_scan_at_the_corners(model, name, monkeypatch):
    kind, arguments = _recorded(model, name, _points(model, name, 8, seed=5))[0]
    for mutated in _mutated(kind, _unpacked(kind, arguments)):
        c, python = _both(kind, mutated, monkeypatch)
        assert c == python, (kind, mutated)


def test_scan_has_no_pow_hypot_fmax_fmin():
    """Only IEEE basic operations (and cos, sin, atan2, floor, ceil, fmod) in the scan of either language:
    integer powers as products, hypot written out, max/min as comparisons; a fractional power (the root bounds'
    k-th roots) is libm's pow in both, which Python's float ** calls."""
    tree = ast.parse(inspect.getsource(gain_delay))
    roots = {"_root_bound", "_still_bounds"}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name in gain_delay.GENERATED:
            for sub in ast.walk(node):
                if isinstance(sub, ast.BinOp) and isinstance(sub.op, ast.Pow):
                    literal = all(isinstance(getattr(x, "operand", x), ast.Constant) for x in (sub.left, sub.right))
                    assert literal or (node.name in roots and isinstance(sub.right, ast.BinOp)), \
                        (node.name, ast.unparse(sub))
                if isinstance(sub, ast.Attribute) and sub.attr in ("hypot", "pow", "fmax", "fmin", "fsum"):
                    raise AssertionError((node.name, ast.unparse(sub)))
    code = re.sub(r"/\*.*?\*/|^#define [^\n]*", "", compiled.source(), flags=re.S | re.M)
    assert "forcestab_study_scan_lower_stable(" in code and "forcestab_study_scan_delay_margin(" in code
    assert not re.search(r"_(HYPOT|FMAX|FMIN)\b|(?<!\w)(hypot|fmax|fmin)\(", code)
    pows = [line for line in code.splitlines() if re.search(r"POW\b|(?<!\w)pow\(", line)]
    assert len(pows) == 3 and all("POW(" in line and "FORCESTAB_WORK_R(1.0) / (forcestab_work)" in line for line in pows)


def test_the_study_build_has_no_contraction():
    """The compiled scan is built without fused multiply-adds and without sincos (runtime.C_FLAGS and the study's
    own flags), as are the generated Makefile and CMake builds."""
    assert "-ffp-contract=off" in runtime.C_FLAGS
    assert "-fno-builtin-sin" in compiled.FLAGS and "-fno-builtin-cos" in compiled.FLAGS
    for build in ("Makefile", "CMakeLists.txt"):
        assert "-ffp-contract=off" in (locations.generated() / "c" / build).read_text(encoding="utf-8")
