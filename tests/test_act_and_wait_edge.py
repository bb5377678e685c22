"""The act-and-wait search max_stable_P returns its edge as a value: P_star, solved on the
unit circle inside the decided bracket [P_max, P_unstable] from the pencil of the monodromy,
lies within 1e-12 relative of the true edge at seeded log-uniform points of the accurate
domain (generated Python and C), also at its corner of small alpha and zeta, where Phi0 is near I
(the pencil gives D0 = Phi0 - I, its entries to a few ulps of the 50-digit ones), and
critical_gain's enclosure is as narrow. The edge near the
multiplier closest to the circle takes a few dozen evaluations of w, not the scan's 1100, and
the C search skips it where P_star is NULL. The reference
is independent of the generated code: the monodromy as the product of the K one-step maps
(1), (5), (6) from mpmath's 50-digit matrix exponential of (18), its spectral radius by
mpmath's eigenvalues."""
import ctypes
import functools
import math

import mpmath
import numpy as np
import pytest

from derive import api, runtime, unit_circle
from derive.lookup import _function

MODEL = "act_and_wait"
DIGITS = 50
REL = 1e-12


@functools.lru_cache(maxsize=64)
def _hold(alpha: float, zeta: float):
    """A, B of the exact zero-order hold of (18), 50 digits."""
    with mpmath.workdps(DIGITS):
        w = 2 * mpmath.pi * mpmath.mpf(alpha)
        big = mpmath.matrix([[0, 1, 0], [-w * w, -2 * mpmath.mpf(zeta) * w, -w * w], [0, 0, 0]])
        e = mpmath.expm(big)
        return e[0:2, 0:2], e[0:2, 2]


def _radius(alpha: float, zeta: float, p, period: int, delay: int):
    """The spectral radius of the product of the K one-step maps on (x, x', u(j-1), ..., u(j-R))."""
    with mpmath.workdps(DIGITS):
        a, b = _hold(alpha, zeta)
        size = 2 + delay
        out = mpmath.eye(size)
        for j in range(period):
            step = mpmath.zeros(size, size)
            step[0:2, 0:2] = a
            step[0, size - 1], step[1, size - 1] = b[0], b[1]
            if j % period == 0:
                step[2, 0] = mpmath.mpf(p)
            for i in range(1, delay):
                step[2 + i, 1 + i] = 1
            out = step * out
        return max(abs(z) for z in mpmath.eig(out, left=False, right=False))


SMALL = ((-3, math.log10(0.011)), (-3, math.log10(0.03)))
"""log10 ranges of alpha and zeta of the corner where Phi0 is near I and the hold's closed forms cancel."""
D0_REL = 1e-14
"""The pencil's entries against the 50-digit ones there, relative to the largest entry of their row."""


def _points(n: int, seed: int, ranges=((-3, 1), (-3, 2))) -> list[dict]:
    """Seeded log-uniform points of the search's accurate domain (K small enough for the product)."""
    rng = np.random.default_rng(seed)
    found = []
    while len(found) < n:
        alpha, zeta = 10 ** rng.uniform(*ranges[0]), 10 ** rng.uniform(*ranges[1])
        period = int(rng.choice([1, 2, 3, 5, 10]))
        delay = 1 if period == 1 else int(rng.integers(1, period))
        if 2 * math.pi * alpha * period * zeta < 350 and (period > 1 or 2 * math.pi * alpha * zeta < 80):
            found.append(dict(alpha=alpha, zeta=zeta, K=float(period), R=float(delay)))
    return found


def _is_edge(point: dict, lo: float, hi: float) -> bool:
    """Stable at lo, unstable at hi, by the 50-digit reference."""
    k, r = int(point["K"]), int(point["R"])
    return _radius(point["alpha"], point["zeta"], lo, k, r) < 1 < _radius(point["alpha"], point["zeta"], hi, k, r)


def _solved(backend: str, points: list[dict], rel: float = REL) -> int:
    """How many of the points have a decided bracket; each one's P_star within rel of the edge."""
    solved = 0
    for point in points:
        try:
            out = api.evaluate(MODEL, "max_stable_P", backend=backend, **point)
        except api.Undecided:
            continue  # the edge beyond P's accurate domain: no decided-unstable P
        star, lo, hi = out["P_star"], out["P_max"], out["P_unstable"]
        if not math.isfinite(hi):
            continue
        assert lo <= star <= hi, point
        assert _is_edge(point, star * (1 - rel), star * (1 + rel)), point
        solved += 1
    return solved


@pytest.mark.parametrize("backend", ["python", "c"])
def test_the_generated_search_returns_the_edge_to_1e_12(backend):
    assert _solved(backend, _points(14, 26)) >= 8


@pytest.mark.parametrize("backend", ["python", "c"])
def test_the_edge_is_as_accurate_at_small_alpha_and_zeta(backend):
    """Phi0 is near I there: the solve on (z - 1)I - D0 with D0 from the pencil (with Phi0 itself, one ulp
    of its entries moved the edge by 6e-12)."""
    assert _solved(backend, _points(4, 11, SMALL)) >= 3


@pytest.mark.slow
@pytest.mark.parametrize("backend", ["python", "c"])
def test_the_edge_is_as_accurate_at_more_points_of_the_small_corner(backend):
    assert _solved(backend, _points(30, 12, SMALL)) >= 20


@pytest.mark.parametrize("backend", ["python", "c"])
def test_the_pencil_gives_phi0_less_the_identity_to_a_few_ulps_at_small_alpha_and_zeta(backend):
    """D0 = Phi0 - I and c against the 50-digit monodromy at P = 0 and its column (the hold's closed forms
    rewritten into Taylor tails, A^h - I as Ahat times the integral of e^(Ahat s))."""
    for point in _points(6, 13, SMALL):
        k, r = int(point["K"]), int(point["R"])
        pencil = runtime.call(MODEL, _function(MODEL, "pencil"), backend, point, flatten=False)
        with mpmath.workdps(DIGITS):
            a, b = _hold(point["alpha"], point["zeta"])
            d0 = mpmath.zeros(3, 3)
            if k == 1:
                d0[0:2, 0:2], d0[0:2, 2], col = a, b, [0, 0, 1]
            else:
                g = a ** (k - r - 1) * b
                d0[0:2, 0:2], col = a ** k, [g[0], g[1], 0]
            d0 -= mpmath.eye(3)
            for i in range(3):
                size = max(abs(d0[i, j]) for j in range(3))
                assert all(abs(pencil["D0"][i][j] - d0[i, j]) <= D0_REL * size for j in range(3)), (point, i)
            assert all(abs(pencil["col"][0][i] - col[i]) <= D0_REL * max(map(abs, col)) for i in range(3)), point


def test_the_edge_takes_a_few_dozen_evaluations_of_w(monkeypatch):
    """The refinement near the multiplier closest to the circle decides at every seeded point with a
    decided bracket, the full scan (1100 evaluations) nowhere."""
    calls = []
    inner = unit_circle._edge_w
    monkeypatch.setattr(unit_circle, "_edge_w", lambda *a: calls.append(1) or inner(*a))
    checked = 0
    for point in _points(20, 5) + _points(5, 6, SMALL):
        try:
            out = api.evaluate(MODEL, "max_stable_P", **point)
        except api.Undecided:
            continue
        if not math.isfinite(out["P_unstable"]):
            continue
        pencil = runtime.call(MODEL, _function(MODEL, "pencil"), "python", point, flatten=False)
        calls.clear()
        star, found = unit_circle._unit_circle_edge(pencil["D0"], pencil["col"][0], pencil["row"][0],
                                                    out["P_max"], out["P_unstable"])
        assert found and star == out["P_star"] and len(calls) <= 60, (point, len(calls))
        checked += 1
    assert checked >= 12


def test_the_c_search_skips_the_edge_where_p_star_is_null():
    search = runtime.c_function(runtime._library(MODEL), "forcestab_act_and_wait_max_stable_P")
    search.restype = ctypes.c_int
    search.argtypes = [ctypes.c_double] * 4 + [ctypes.POINTER(ctypes.c_double)] * 3
    point = _points(1, 26)[0]
    lo, hi, star = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
    args = [point[n] for n in ("alpha", "zeta", "K", "R")]
    assert search(*args, ctypes.byref(lo), ctypes.byref(hi), ctypes.byref(star)) == 0
    bracket = (lo.value, hi.value)
    assert search(*args, ctypes.byref(lo), ctypes.byref(hi), None) == 0
    assert (lo.value, hi.value) == bracket and bracket[0] <= star.value <= bracket[1]
    assert search(*args, None, ctypes.byref(hi), None) != 0


def test_critical_gain_prints_the_edge_with_an_enclosure_of_1e_12():
    checked = 0
    for point in _points(5, 7):
        try:
            found = api.critical_gain(MODEL, "P", **point)
        except api.Undecided:
            continue  # the edge beyond P's accurate domain
        lo, hi = found.enclosure
        assert lo <= found.critical <= hi and hi - lo <= REL * found.critical
        assert _is_edge(point, lo, hi)
        star = api.evaluate(MODEL, "max_stable_P", **point)["P_star"]
        assert abs(star - found.critical) <= REL * found.critical
        checked += 1
    assert checked >= 2
