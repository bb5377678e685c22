"""The act-and-wait model against independent numerics: maps built with scipy's
matrix exponential, numpy eigenvalues over the whole chart grid, products of one-step
maps with the switching, a direct simulation of the sampled loop (22), bisection on
eigenvalue verdicts; plus its API defaults and CLI (the embedded-grade C and Python
of every model: test_c_embedded.py, test_python_module.py)."""
from __future__ import annotations

import ctypes
import functools
import json
import math
import sys

import numpy as np
import pytest
from conftest import ROOT, run_cli
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from derive import api, models, runtime, studies
from derive.studies import act_and_wait as study

EDGE_GAP = 2e-8
"""Relative width of the undecided band at an edge of the Schur–Cohn verdict (measured: <= 1.3e-8)."""
MODEL = "act_and_wait"
GENERATED = ROOT / "generated"
MANIFEST = json.loads((GENERATED / "manifest.json").read_text(encoding="utf-8"))
FUNCTIONS = MANIFEST["models"][MODEL]["functions"]
ZETA = 1.57
GRID_ALPHA = np.linspace(*study.ALPHA_RANGE, study.GRID)
GRID_P = np.linspace(*study.P_RANGE, study.GRID)


@pytest.fixture(autouse=True, scope="module")
def _no_bytecode_in_generated():
    old, sys.dont_write_bytecode = sys.dont_write_bytecode, True
    yield
    sys.dont_write_bytecode = old


# ---------------------------------------------------------------- independent maps

@functools.lru_cache(maxsize=4096)
def ab(alpha, zeta):
    """A, B of the zero-order hold from scipy's expm of the augmented matrix (18)."""
    w = 2 * math.pi * alpha
    big = np.zeros((3, 3))
    big[:2, :2] = [[0, 1], [-w * w, -2 * zeta * w]]
    big[1, 2] = -w * w
    e = expm(big)
    e.setflags(write=False)
    return e[:2, :2], e[:2, 2:]


def one_step(a, b, d, g, delay):
    """One step of (1), (5) on z = (x, u(j-1), ..., u(j-R)) with u(j) = g D x(j)."""
    n = a.shape[0]
    size = n + delay
    z = np.zeros((size, size))
    z[:n, :n] = a
    z[:n, n + delay - 1:] = b
    z[n, :n] = g * d
    for i in range(1, delay):
        z[n + i, n + i - 1] = 1.0
    return z


def monodromy(alpha, zeta, p, period, delay):
    """Product of K one-step maps with the switching g(j) of (6)."""
    a, b = ab(alpha, zeta)
    d = np.array([p, 0.0])
    out = np.eye(2 + delay)
    for j in range(period):
        out = one_step(a, b, d, 1.0 if j % period == 0 else 0.0, delay) @ out
    return out


def spectral_radius(alpha, zeta, p, period, delay=1):
    return float(np.abs(np.linalg.eigvals(monodromy(alpha, zeta, p, period, delay))).max())


def edge(alpha, zeta, period, delay=1):
    """Upper edge of the stable P interval from 0, by eigenvalue bisection."""
    lo, hi = 0.0, 1.0
    while spectral_radius(alpha, zeta, hi, period, delay) < 1:
        lo, hi = hi, 2 * hi
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if spectral_radius(alpha, zeta, mid, period, delay) < 1:
            lo = mid
        else:
            hi = mid
    return lo


def random_points(n, seed):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield float(rng.uniform(0.005, 0.3)), float(rng.choice([rng.uniform(0.05, 3.0), 1.0, 1 + 1e-7, 1 - 1e-7]))


# ---------------------------------------------------------------- maps and polynomials

@pytest.mark.parametrize("backend", ["python", "c", "casadi"])
def test_zoh_equals_scipy_expm_in_every_damping_case(backend):
    for alpha, zeta in random_points(60, seed=1):
        out = api.evaluate(MODEL, "zoh", backend=backend, alpha=alpha, zeta=zeta)
        a, b = ab(alpha, zeta)
        got_a = np.array([[out[f"A[{i},{j}]"] for j in range(2)] for i in range(2)])
        got_b = np.array([[out[f"B[{i},0]"]] for i in range(2)])
        np.testing.assert_allclose(got_a, a, rtol=1e-8, atol=1e-10, err_msg=f"{alpha}, {zeta}")
        np.testing.assert_allclose(got_b, b, rtol=1e-8, atol=1e-10, err_msg=f"{alpha}, {zeta}")


@pytest.mark.parametrize("backend", ["python", "c"])
def test_maps_equal_products_of_one_step_maps(backend):
    rng = np.random.default_rng(2)
    for alpha, zeta in random_points(30, seed=3):
        p = float(rng.uniform(-2, 30))
        out = api.evaluate(MODEL, "continuous_map", backend=backend, alpha=alpha, zeta=zeta, P=p)
        psi = np.array([[out[f"Psi[{i},{j}]"] for j in range(3)] for i in range(3)])
        np.testing.assert_allclose(psi, monodromy(alpha, zeta, p, 1, 1), rtol=1e-8, atol=1e-10)
        for period in range(2, 6):
            for delay in range(1, period):
                out = api.evaluate(MODEL, "act_and_wait_map", backend=backend, alpha=alpha, zeta=zeta, P=p,
                                   K=period, R=delay)
                m = np.array([[out[f"M[{i},{j}]"] for j in range(2)] for i in range(2)])
                phi = monodromy(alpha, zeta, p, period, delay)
                # (7)-(9): Phi's first block row is (M, ...), its other rows vanish.
                np.testing.assert_allclose(phi[:2, :2], m, rtol=1e-8, atol=1e-10)
                assert np.abs(phi[2:]).max() == 0.0


def test_charpoly_is_the_characteristic_polynomial_of_the_maps():
    rng = np.random.default_rng(4)
    for alpha, zeta in random_points(40, seed=5):
        p = float(rng.uniform(-2, 30))
        for period, delay in ((1, 1), (2, 1), (3, 2), (5, 1)):
            c = api.evaluate(MODEL, "charpoly", alpha=alpha, zeta=zeta, P=p, K=period, R=delay)
            coeffs = [c[f"a{i}"] for i in range(4)]
            phi = monodromy(alpha, zeta, p, period, delay)
            expected = np.poly(phi if period == 1 else phi[:2, :2])
            got = coeffs if period == 1 else coeffs[1:]
            assert period == 1 or coeffs[0] == 0.0
            np.testing.assert_allclose(got, expected, rtol=1e-8, atol=1e-10)


# ---------------------------------------------------------------- verdict over the chart grid

def monodromy_stack(alpha, zeta, gains, period, delay):
    """:func:`monodromy` for every gain of an array at once, shape (len(gains), n, n)."""
    a, b = ab(alpha, zeta)
    size = 2 + delay
    out = np.broadcast_to(np.eye(size), (len(gains), size, size)).copy()
    for j in range(period):
        step = np.zeros((len(gains), size, size))
        step[:, :2, :2] = a
        step[:, :2, 1 + delay:] = b
        step[:, 2, 0] = (1.0 if j % period == 0 else 0.0) * gains
        for i in range(1, delay):
            step[:, 2 + i, 1 + i] = 1.0
        out = step @ out
    return out


def _grid_radii(period):
    return np.array([np.abs(np.linalg.eigvals(monodromy_stack(alpha, ZETA, GRID_P, period, 1))).max(axis=-1)
                     for alpha in GRID_ALPHA])


@pytest.fixture(scope="module")
def grid_radii():
    return {period: _grid_radii(period) for period in (1, 2)}


def _c_library():
    return ctypes.CDLL(str(runtime.compile_c(MODEL)))


def _c_function(name):
    spec = FUNCTIONS[name]
    fn = runtime.c_function(_c_library(), spec["backends"]["c"])
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_double] * len(spec["inputs"]) + [ctypes.POINTER(ctypes.c_double)] * len(spec["outputs"])
    return fn


@pytest.mark.slow
@pytest.mark.parametrize("period", [1, 2])
def test_schur_cohn_verdict_equals_eigenvalues_over_the_chart_grid(grid_radii, period):
    python = runtime._module("python", MODEL)
    c_stable = _c_function("stable")
    out = ctypes.c_double()
    radii = grid_radii[period]
    checked = disagree = 0
    for i, alpha in enumerate(GRID_ALPHA):
        for j, p in enumerate(GRID_P):
            if abs(radii[i, j] - 1) < 1e-9:
                continue
            expected = radii[i, j] < 1
            py = python.stable(float(alpha), ZETA, float(p), float(period), 1.0)["stable"] == 1.0
            assert c_stable(float(alpha), ZETA, float(p), float(period), 1.0, ctypes.byref(out)) == 0
            disagree += (py != expected) + ((out.value == 1.0) != expected)
            checked += 1
    assert checked > 0.99 * study.GRID**2
    assert disagree == 0
    assert 0.1 < (radii < 1).mean() < 0.9, "both verdicts occur on the grid"


@pytest.mark.parametrize("period", [1, 2])
def test_max_stable_p_equals_eigenvalue_bisection_over_the_grid(period):
    c_search = _c_function("max_stable_P")
    python = runtime._module("python", MODEL)
    p_max, p_unstable, p_star = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
    for alpha in GRID_ALPHA[::5]:
        expected = edge(float(alpha), ZETA, period)
        assert c_search(float(alpha), ZETA, float(period), 1.0, ctypes.byref(p_max), ctypes.byref(p_unstable),
                        ctypes.byref(p_star)) == 0
        py = python.max_stable_P(float(alpha), ZETA, float(period), 1.0)
        for lo, hi in ((p_max.value, p_unstable.value), (py["P_max"], py["P_unstable"])):
            # decided stable and decided unstable; between them the rounding band of the edge
            assert lo < hi <= lo * (1 + EDGE_GAP)
            assert math.isclose(lo, expected, rel_tol=EDGE_GAP), (alpha, lo, expected)
            assert spectral_radius(float(alpha), ZETA, lo * (1 - 1e-7), period) < 1
            assert spectral_radius(float(alpha), ZETA, hi * (1 + 1e-7), period) > 1


def test_max_stable_p_for_longer_delays_and_periods():
    for alpha, period, delay in ((0.05, 3, 1), (0.05, 3, 2), (0.1, 4, 2), (0.02, 5, 4)):
        got = api.evaluate(MODEL, "max_stable_P", backend="c", alpha=alpha, zeta=ZETA, K=period, R=delay)
        assert math.isclose(got["P_max"], edge(alpha, ZETA, period, delay), rel_tol=EDGE_GAP)
        py = api.evaluate(MODEL, "max_stable_P", backend="python", alpha=alpha, zeta=ZETA, K=period, R=delay)
        assert math.isclose(py["P_max"], got["P_max"], rel_tol=1e-12)


# ---------------------------------------------------------------- simulation of (22)

def simulate(alpha, zeta, p, period, steps):
    """Direct integration of (22): x'' + 4 pi zeta alpha x' + 4 pi^2 alpha^2 x = -g(j) 4 pi^2 alpha^2 P x(j-1)
    on [j, j+1), the sampled position held over each step; returns |x| at the sampling instants."""
    w2, c = (2 * math.pi * alpha)**2, 4 * math.pi * zeta * alpha
    state, previous, samples = np.array([1.0, 0.0]), 0.0, []
    for j in range(steps):
        force = -(1.0 if j % period == 0 else 0.0) * w2 * p * previous
        previous = state[0]
        sol = solve_ivp(lambda t, y: [y[1], -c * y[1] - w2 * y[0] + force], (0.0, 1.0), state, rtol=1e-10,
                        atol=1e-13, method="DOP853")
        state = sol.y[:, -1]
        samples.append(abs(state[0]))
    return np.array(samples)


@pytest.mark.slow
@pytest.mark.parametrize("alpha,period", [(0.05, 1), (0.2, 1), (0.05, 2), (0.2, 2)])
def test_simulation_decays_below_and_grows_above_the_critical_gain(alpha, period):
    critical = api.critical_gain(MODEL, "P", alpha=alpha, zeta=ZETA, K=period).critical
    steps = 600
    for factor, grows in ((0.97, False), (1.03, True)):
        x = simulate(alpha, ZETA, factor * critical, period, steps)
        early, late = x[50:150].max(), x[-100:].max()
        assert (late > 10 * early) if grows else (late < 0.1 * early), (alpha, period, factor, early, late)


# ---------------------------------------------------------------- critical gain, types, frequencies

@pytest.mark.parametrize("alpha,period,kind", [(0.02474, 1, "hopf"),
                                                pytest.param(0.2474, 1, "hopf", marks=pytest.mark.slow),
                                                pytest.param(0.02474, 2, "hopf", marks=pytest.mark.slow),
                                                (0.12, 2, "hopf"), (0.16, 2, "flip"),
                                                pytest.param(0.2474, 2, "flip", marks=pytest.mark.slow),
                                                pytest.param(0.05, 3, None, marks=pytest.mark.slow), (0.01, 4, None)])
def test_critical_gain_equals_eigenvalue_bisection(alpha, period, kind):
    for method in ("jury", "eig"):
        out = api.critical_gain(MODEL, "P", method=method, alpha=alpha, zeta=ZETA, K=period)
        expected = edge(alpha, ZETA, period)
        # decided stable below, decided unstable above; the gap is the undecided band of the edge
        assert out.critical <= expected * (1 + 1e-9) and out.unstable_at >= expected * (1 - 1e-9)
        assert out.accuracy <= (1e-5 if method == "eig" else EDGE_GAP) * expected
        mu = np.linalg.eigvals(monodromy(alpha, ZETA, expected * (1 + 1e-9), period, 1))
        critical = mu[np.abs(mu).argmax()]
        independent = "hopf" if abs(critical.imag) > 1e-6 else ("flip" if critical.real < 0 else "fold")
        assert out.type == independent == (kind or independent)
        base = abs(np.angle(critical)) / (2 * math.pi * period)
        assert math.isclose(out.f_vib_over_fs[0], min(base, 1 / period - base), abs_tol=1e-7)
        assert all(0 <= f < 2 for f in out.f_vib_over_fs)
        assert out.f_vib_over_fs == sorted(out.f_vib_over_fs)


def test_frequencies_at_test_point_a():
    """(26) with the phase angle of the critical multiplier over the period: the continuous
    controller at test a gives the paper's 8.4, 91.6, 108.4, 191.6 Hz (f_s = 100 Hz)."""
    alpha = 0.024738034583200393  # test a, alpha = f_n dt with f_n from k and m_b
    cont = api.critical_gain(MODEL, "P", alpha=alpha, zeta=ZETA, K=1)
    assert [round(100 * f, 1) for f in cont.f_vib_over_fs] == [8.4, 91.6, 108.4, 191.6]
    aw = api.critical_gain(MODEL, "P", alpha=alpha, zeta=ZETA, K=2)
    hz = [100 * f for f in aw.f_vib_over_fs]
    assert len(hz) == 8 and all(math.isclose(h + low, 100 * k, abs_tol=1e-6) for h, low, k in
                                ((hz[0], hz[1], 0.5), (hz[2], hz[3], 1.5)))


@pytest.mark.build
def test_transition_from_secondary_hopf_to_flip():
    derivation = models.derivation("act_and_wait")
    (transition,) = [f.expr for f in derivation.formulas if f.key == "transition"]
    t = float(transition)
    assert 0.14 < t < 0.141
    below = api.critical_gain(MODEL, "P", alpha=t - 1e-4, zeta=ZETA, K=2)
    above = api.critical_gain(MODEL, "P", alpha=t + 1e-4, zeta=ZETA, K=2)
    assert (below.type, above.type) == ("hopf", "flip")
    table = studies.study("act_and_wait").table("table1")
    for row in table.rows:
        alpha, p_c, p_w = row[3], row[4], row[8]
        assert math.isclose(p_c, edge(alpha, ZETA, 1), rel_tol=1e-8)
        assert math.isclose(p_w, edge(alpha, ZETA, 2), rel_tol=1e-8)
        assert 1.5 < p_w / p_c < 4.0  # "about double/triple" (section V); 1.82 ... 3.54 here


def test_table_one_measured_gains_lie_below_the_predictions():
    """Measured at test a: continuous 13 stable / 13.5 unstable, act-and-wait 27 / 27.5; the
    model predicts larger edges (15.17 and 30.69), so every measured gain is stable in the model."""
    alpha = 0.024738034583200393
    for period, gains in ((1, (13, 13.5)), (2, (27, 27.5))):
        for p in gains:
            assert api.stability(MODEL, alpha=alpha, zeta=ZETA, P=p, K=period).stable
        assert math.isclose(api.critical_gain(MODEL, "P", alpha=alpha, zeta=ZETA, K=period).critical,
                            (15.16999, 30.68749)[period - 1], rel_tol=1e-5)


def test_force_error_ratio_and_dimensionless():
    assert api.evaluate(MODEL, "force_error_ratio", P=13.0)["ratio"] == pytest.approx(1 / 14)
    out = api.evaluate(MODEL, "dimensionless", backend="c", mb=29.57, k=7144.0, b=1447.0, dt=0.01)
    assert out["alpha"] == pytest.approx(math.sqrt(7144 / 29.57) / (2 * math.pi) * 0.01, rel=1e-14)
    assert out["zeta"] == pytest.approx(1447 / (2 * math.sqrt(7144 * 29.57)), rel=1e-14)


def test_errata_verdicts():
    entries = {e["equation"] + " " + e["quantity"]: e for e in
               json.loads((GENERATED / "errata.json").read_text(encoding="utf-8"))["entries"] if e["model"] == MODEL}
    by_eq = {}
    for e in entries.values():
        by_eq.setdefault(e["equation"], []).append(e["verdict"])
    assert by_eq["(4)"] == ["matches"] * 2
    assert by_eq["(15)"] == ["matches"]
    assert by_eq["(17)"] == ["matches"]
    assert by_eq["(9)"] == ["matches"]
    assert by_eq["(8)"] == ["erratum"]
    assert by_eq["(12)"] == ["matches"]
    assert by_eq["(19)"] == ["matches"] * 3
    assert by_eq["(26)"] == ["erratum"]
    assert by_eq["III.C"] == ["matches"]


# ---------------------------------------------------------------- API, defaults, CLI

def test_r_defaults_to_one_and_bad_structures_are_refused():
    assert MANIFEST["models"][MODEL]["parameters"]["R"]["default"] == 1
    a = api.stability(MODEL, alpha=0.05, zeta=ZETA, P=3.0, K=2)
    b = api.stability(MODEL, alpha=0.05, zeta=ZETA, P=3.0, K=2, R=1)
    assert a == b
    with pytest.raises(ValueError, match="K >= R"):
        api.stability(MODEL, alpha=0.05, zeta=ZETA, P=3.0, K=2, R=2)
    with pytest.raises(ValueError, match="K"):
        api.stability(MODEL, alpha=0.05, zeta=ZETA, P=3.0, K=1.5)
    with pytest.raises(ValueError, match="casadi"):
        api.evaluate(MODEL, "max_stable_P", backend="casadi", alpha=0.05, zeta=ZETA, K=2)


def _cli(*args):
    return run_cli(*args, cwd=ROOT)


def test_cli_critical_json():
    done = _cli("critical", MODEL, "P", "alpha=0.2", "zeta=1.57", "K=2", "--json")
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert out["type"] == "flip" and out["f_vib_over_fs"] == [0.25, 0.75, 1.25, 1.75]
    assert math.isclose(out["P"], edge(0.2, ZETA, 2), rel_tol=1e-9)
    bad = _cli("critical", MODEL, "P", "alpha=0.2", "zeta=1.57", "K=0")
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "K" in bad.stderr


def test_critical_gain_of_a_continuous_time_model():
    """critical_gain is generic: for the drill (lag method) it is the paper's f* (25), a Hopf
    crossing, at the frequency of the root on the imaginary axis."""
    point = dict(alpha=0.5, beta=0.0, mu=0.3, tau=0.1)
    fstar = api.evaluate("drill", "fstar", **point)["fstar"]
    out = api.critical_gain("drill", "f", method="lag", **point)
    assert math.isclose(out.critical, fstar, rel_tol=1e-10)
    assert out.type == "hopf" and out.method == "lag"
    roots = api.stability("drill", method="lag", f=fstar * (1 + 1e-9), **point).roots
    assert math.isclose(out.frequency, abs(roots[0][1]) / (2 * math.pi), rel_tol=1e-6)


@pytest.mark.build
@pytest.mark.parametrize("a_c,b_c,sign", [([[0, 1], [-2, -3]], [[0], [1]], 1),      # eigenvalues -1, -2
                                          ([[-1, 4], [-1, -1]], [[1], [2]], -1)])    # -1 +- 2i
def test_generic_zoh_2x2_equals_scipy_expm(a_c, b_c, sign):
    import sympy as sp

    from derive.symbolic import discrete
    ac, bc = sp.Matrix(a_c), sp.Matrix(b_c)
    ad, bd = discrete.zoh_2x2(ac, bc, sign, sp.Rational(7, 10))
    big = np.zeros((3, 3))
    big[:2, :2], big[:2, 2:] = a_c, b_c
    e = expm(big * 0.7)
    np.testing.assert_allclose(np.array(ad.evalf(), dtype=float), e[:2, :2], rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(np.array(bd.evalf(), dtype=float), e[:2, 2:], rtol=1e-12, atol=1e-14)


@pytest.mark.build
def test_modes_2x2_derives_each_matrix_once():
    """The hold (19) and the input column of the act-and-wait map ask for the modes of the
    same Ahat: the second call is served by the per-matrix cache (equal matrices, not the
    same object) and gives the same Piecewise scalars."""
    import sympy as sp

    from derive.symbolic import discrete
    discrete._matrix_modes.cache_clear()
    first = discrete.modes_2x2(sp.Matrix([[0, 1], [-2, -3]]), 1)(sp.Rational(7, 10))
    second = discrete.modes_2x2(sp.Matrix([[0, 1], [-2, -3]]), 1)(sp.Rational(7, 10))
    info = discrete._matrix_modes.cache_info()
    assert (info.misses, info.hits) == (1, 1)
    assert first == second


@pytest.mark.parametrize("backend", ["python", "c", "casadi"])
def test_closed_form_critical_gain_equals_the_search_and_eigenvalues(backend):
    """boundary_gains: the Schur–Cohn conditions of M are affine in P, so the edge is the
    smallest positive root of hopf/flip/fold; it equals the search and eigenvalue bisection."""
    for alpha in GRID_ALPHA[::10]:
        for period, delay in ((2, 1), (3, 1), (3, 2)):
            closed = api.evaluate(MODEL, "boundary_gains", backend=backend, alpha=float(alpha), zeta=ZETA,
                                  K=period, R=delay)
            search = api.evaluate(MODEL, "max_stable_P", backend="c", alpha=float(alpha), zeta=ZETA, K=period,
                                  R=delay)
            assert search["P_max"] * (1 - 1e-12) <= closed["P_crit"] <= search["P_unstable"] * (1 + 1e-12), \
                (alpha, period, delay, closed, search)
    assert math.isclose(api.evaluate(MODEL, "boundary_gains", backend=backend, alpha=0.2, zeta=ZETA, K=2)["P_crit"],
                        edge(0.2, ZETA, 2), rel_tol=1e-10)


def test_the_report_margins_are_factor_of_one_less_the_square():
    """``maps.margins`` (1 − k² from the factors of d − n, d + n and d; the middle coefficient as
    p_j d/(d + n)) gives what ``factor(1 − k²)`` and the plain recursion with ``cancel`` give, in
    ``srepr``, on a cubic and a quadratic with polynomial coefficients."""
    import sympy as sp

    from derive.models.act_and_wait.maps import margins

    a, b, c, P = sp.symbols("a b c P", real=True)

    def reference(coeffs):
        p, found = list(coeffs), []
        while len(p) > 1:
            n, k = len(p) - 1, p[-1]
            found.append(sp.factor(1 - k**2))
            p = [1] + [sp.cancel((p[j] - k * p[n - j]) / (1 - k**2)) for j in range(1, n)]
        return found
    for coeffs in ([1, -a - P * b, a * c - 2 * P, -P * c + b], [1, -a - 1 + P * c, a - P * b * c]):
        assert [sp.srepr(m) for m in margins(coeffs)] == [sp.srepr(m) for m in reference(coeffs)]
