"""The generated evaluators against independent numerics: eigenvalues of state
matrices written from Newton's laws (tests/physics.py), polynomial roots,
bisection on eigenvalue verdicts and a time-domain simulation."""
import math

import numpy as np
import physics
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from derive import api, models, polynomials
from derive.models import drill
from derive.symbolic import errata

BACKENDS = ("python", "c", "casadi")
RNG_SEED = 20261214


def random_points(n, seed=RNG_SEED):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield dict(alpha=float(rng.uniform(0.05, 3)), beta=float(rng.uniform(0, 1)), mu=float(rng.uniform(0.05, 3)),
                   f=float(rng.uniform(0, 20)), tau=float(rng.uniform(0.01, 3)))


def lc_verdict(model_backend, point):
    """Liénard–Chipart verdict from the generated charpoly and hurwitz_minors of one backend."""
    coeffs = api.evaluate("drill", "charpoly", backend=model_backend, **point)
    minors = api.evaluate("drill", "hurwitz_minors", backend=model_backend, **point)
    return all(v > 0 for v in coeffs.values()) and minors["Delta3"] > 0 and minors["Delta1"] > 0


def without_f(point):
    return {k: v for k, v in point.items() if k != "f"}


@pytest.mark.parametrize("backend", BACKENDS)
def test_charpoly_is_the_characteristic_polynomial_of_the_physics(backend):
    for point in random_points(100):
        c = api.evaluate("drill", "charpoly", backend=backend, **point)
        monic = np.array([c[f"a{i}"] for i in range(5)]) / c["a0"]
        expected = np.poly(physics.dimensionless(**point))
        np.testing.assert_allclose(monic, expected, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("backend", BACKENDS)
def test_state_matrix_has_the_eigenvalues_of_the_physics(backend):
    for point in random_points(100, seed=2):
        out = api.evaluate("drill", "state_matrix", backend=backend, **point)
        a = np.array([[out[f"A[{i},{j}]"] for j in range(4)] for i in range(4)])
        np.testing.assert_allclose(np.poly(a), np.poly(physics.dimensionless(**point)), rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("backend", BACKENDS)
def test_hurwitz_verdict_equals_eigenvalue_verdict(backend):
    points = list(random_points(150, seed=3))
    for p in list(points[:50]):
        fstar = api.evaluate("drill", "fstar", backend="python", **without_f(p))["fstar"]
        if math.isfinite(fstar):
            points += [{**p, "f": fstar * (1 + s)} for s in (-1e-6, -1e-9, 1e-9, 1e-6) if fstar * (1 + s) >= 0]
    checked = 0
    for p in points:
        a = physics.abscissa(physics.dimensionless(**p))
        if abs(a) < 1e-11:
            continue
        assert lc_verdict(backend, p) == (a < 0), p
        checked += 1
    assert checked > 180


@pytest.mark.parametrize("backend", BACKENDS)
def test_fstar_puts_the_rightmost_root_on_the_imaginary_axis(backend):
    found = 0
    for p in random_points(120, seed=4):
        q = without_f(p)
        fstar = api.evaluate("drill", "fstar", backend=backend, **q)["fstar"]
        if not math.isfinite(fstar):
            continue
        found += 1
        eig = np.linalg.eigvals(physics.dimensionless(**q, f=fstar))
        top = eig[np.argmax(eig.real)]
        assert abs(top.real) < 1e-8 * max(1.0, abs(top)), (q, top)
        assert abs(top.imag) > 1e-6
        assert physics.abscissa(physics.dimensionless(**q, f=fstar * (1 - 1e-7))) < 0
        assert physics.abscissa(physics.dimensionless(**q, f=fstar * (1 + 1e-7))) > 0
    assert found > 20


def test_fstar_is_the_first_eigenvalue_crossing_from_zero():
    """Independent boundary by bisection on eigenvalues, also where f* is +inf."""
    for p in random_points(40, seed=5):
        q = without_f(p)
        fstar = api.evaluate("drill", "fstar", **q)["fstar"]
        stable = lambda f: physics.abscissa(physics.dimensionless(**q, f=f)) < 0  # noqa: E731
        grid = np.linspace(0, 200, 801)
        first_unstable = next((f for f in grid if not stable(f)), None)
        if first_unstable is None:
            assert fstar > 200 or math.isinf(fstar)
            continue
        edge = physics.boundary(stable, float(grid[list(grid).index(first_unstable) - 1]), float(first_unstable))
        assert math.isclose(fstar, edge, rel_tol=1e-9), (q, fstar, edge)


@pytest.mark.parametrize("backend", BACKENDS)
def test_abc_quadratic_sign_is_the_stability_verdict(backend):
    for p in random_points(150, seed=6):
        abc = api.evaluate("drill", "abc", backend=backend, **without_f(p))
        quad = abc["A"] * p["f"] ** 2 + abc["B"] * p["f"] + abc["C"]
        a = physics.abscissa(physics.dimensionless(**p))
        if abs(a) > 1e-9:
            assert (quad < 0) == (a < 0), p


@pytest.mark.build
def test_printed_A_B_give_a_wrong_boundary_where_beta_tau_matter():
    """The erratum of (20) is real: the printed A, B move the boundary; the derived do not."""
    d = models.derivation("drill")
    printed = {p.key: errata.parse(p.text, d.notation) for p in drill.PRINTED if p.key in ("A", "B", "C")}
    q = dict(alpha=0.5, beta=0.1, mu=0.3, tau=0.5)
    subs = {d.notation[k]: v for k, v in q.items()}
    A, B, C = (float(printed[k].subs(subs)) for k in ("A", "B", "C"))
    printed_fstar = (-B + math.sqrt(B * B - 4 * A * C)) / (2 * A)
    stable = lambda f: physics.abscissa(physics.dimensionless(**q, f=f)) < 0  # noqa: E731
    edge = physics.boundary(stable, 0.0, 50.0)
    assert math.isclose(api.evaluate("drill", "fstar", **q)["fstar"], edge, rel_tol=1e-9)
    assert abs(printed_fstar - edge) / edge > 1e-2


def test_small_tau_expansion_approaches_the_boundary():
    alpha, mu = 0.4, 0.7
    errors = []
    for tau in (1e-2, 1e-3):
        stable = lambda f: physics.abscissa(physics.dimensionless(alpha, 0.0, mu, f, tau)) < 0  # noqa: E731
        edge = physics.boundary(stable, 0.0, 10 * alpha / tau)
        asym = api.evaluate("drill", "fstar_asymptotic", alpha=alpha, mu=mu, tau=tau)["fstar_asym"]
        errors.append(abs(asym - edge))
        assert abs(asym - edge) / edge < 1e-2
    assert errors[1] < 0.2 * errors[0]


def dimensional_physics(k, b, T, kF, **table):
    rho, d1, d2, M1 = physics.drive(**table)
    return physics.matrix(M1, table["M2"], d1, d2, k, b, kF, T)


@pytest.mark.parametrize("k", [1e3, 5e3, 1e4])
@pytest.mark.parametrize("T", [0.005, 0.02, 0.05])
def test_kF_star_is_the_dimensional_boundary(k, T):
    for b in (0.0, 3.0):
        kf = api.evaluate("drill", "kF_star", backend="c", k=k, b=b, T=T, **physics.TABLE)["kF_star"]
        stable = lambda g: physics.abscissa(dimensional_physics(k, b, T, g, **physics.TABLE)) < 0  # noqa: E731
        edge = physics.boundary(stable, 0.0, 1e3)
        assert math.isclose(kf, edge, rel_tol=1e-8), (k, b, T, kf, edge)


def test_kF_star_asymptotic_is_the_small_T_limit():
    k = 5e3
    for T in (1e-4, 1e-5):
        asym = api.evaluate("drill", "kF_star_asymptotic", k=k, T=T, **physics.TABLE)["kF_star_asym"]
        exact = api.evaluate("drill", "kF_star", k=k, b=0.0, T=T, **physics.TABLE)["kF_star"]
        assert abs(asym - exact) / exact < 100 * T


def test_dimensionless_scaling_maps_the_eigenvalues():
    rng = np.random.default_rng(7)
    for _ in range(50):
        table = {n: v * float(rng.uniform(0.5, 2)) for n, v in physics.TABLE.items()}
        table["Mp"] = table["Mn"] * float(rng.uniform(1.5, 4))
        k, b, T, kF = (float(rng.uniform(*r)) for r in ((1e3, 1e4), (0, 5), (1e-3, 0.1), (0, 2)))
        g = api.evaluate("drill", "dimensionless", k=k, b=b, T=T, kF=kF, **table)
        _, _, _, M1 = physics.drive(**table)
        omega = math.sqrt(k / M1)
        scaled = np.linalg.eigvals(dimensional_physics(k, b, T, kF, **table)) / omega
        np.testing.assert_allclose(np.poly(scaled), np.poly(physics.dimensionless(**g)), rtol=1e-8, atol=1e-8)


def test_derived_parameters_of_section_3_2():
    motor = {n: v for n, v in physics.TABLE.items() if n != "M2"}
    out = api.evaluate("drill", "derived_parameters", backend="c", **motor)
    rho, d1, d2, M1 = physics.drive(**physics.TABLE)
    assert out == pytest.approx(dict(rho=rho, d1=d1, d2=d2, M1=M1), rel=1e-14)
    # The printed d2 = 6.1e2 and M1 = 45.5 follow from rho rounded to 1.6e-4 first; d1 = 3.38 does not.
    rounded = 1.6e-4
    t = physics.TABLE
    assert round((t["Mp"] - t["Mn"]) / t["phi_n"] / rounded**2, -1) == 610
    assert round(t["m1"] + t["JG"] / rounded**2, 1) == 45.5
    assert abs(t["Mn"] / t["Un"] / rounded - 3.38) > 2


def simulate_stationary(F0, Fp=10.0, k=5e3, b=2.0, kF=0.8, l0=0.01):
    """Integrate (9) with (11) at T = 0 from rest (written here from the forces on each body)."""
    rho, d1, d2, M1 = physics.drive(**physics.TABLE)
    M2 = physics.TABLE["M2"]

    def rhs(_, y):
        x1, x2, v1, v2 = y
        F = k * (x1 - x2 + l0) + b * (v1 - v2)
        U = -kF * (F - Fp)
        return [v1, v2, (-d2 * v1 - F + d1 * U) / M1, (F - F0) / M2]

    y = solve_ivp(rhs, (0, 10), [0, l0, 0, 0], method="LSODA", rtol=1e-10, atol=1e-12).y[:, -1]
    return y[2], y[3], k * (y[0] - y[1] + l0) + b * (y[2] - y[3]), d2


@pytest.mark.build
def test_stationary_motion_by_simulation():
    """The derived stationary mode (F0 = Fp, speed -Fp/d2) is where the simulation goes;
    with the printed F0 = -Fp of (10) the force does not settle at Fp."""
    Fp = 10.0
    d = models.derivation("drill")
    derived_F0 = float(d.formula("F0").expr.subs(d.notation["Fp"], Fp))
    v1, v2, force, d2 = simulate_stationary(derived_F0, Fp)
    derived_v = float(d.formula("velocity").expr.subs({d.notation["Fp"]: Fp, d.notation["d2"]: d2}))
    assert math.isclose(v1, derived_v, rel_tol=1e-6) and math.isclose(v2, derived_v, rel_tol=1e-6)
    assert math.isclose(force, Fp, rel_tol=1e-6)
    _, _, printed_force, _ = simulate_stationary(-Fp, Fp)
    assert abs(printed_force - Fp) > 1.0


@settings(max_examples=200, deadline=None)
@given(st.floats(0.01, 10), st.floats(0.01, 10), st.floats(0.01, 10), st.floats(0.0, 100))
def test_no_delay_is_always_stable(alpha, beta, mu, f):
    """Section 3.1: without delay every positive parameter set is stable (independent eigenvalues)."""
    assert physics.abscissa(physics.dimensionless(alpha, beta, mu, f, 0.0)) < 0
    verdict = api.stability("drill", method="lag", alpha=alpha, beta=beta, mu=mu, f=f, tau=0.0)
    assert verdict.stable


@pytest.mark.slow
def test_stable_intervals_match_eigenvalue_bisection():
    for p in list(random_points(8, seed=8)):
        q = without_f(p)
        for method in ("lag", "eig"):
            found = api.stable_intervals("drill", "f", 0.0, 50.0, method=method, samples=501, **q)
            stable = lambda f: physics.abscissa(physics.dimensionless(**q, f=f)) < 0  # noqa: E731
            grid = np.linspace(0, 50, 5001)
            verdicts = [stable(g) for g in grid]
            edges = [physics.boundary(stable, float(a), float(b)) if va else physics.boundary(
                lambda f: not stable(f), float(a), float(b))
                for a, b, va, vb in zip(grid[:-1], grid[1:], verdicts[:-1], verdicts[1:]) if va != vb]
            flat = [x for interval in found for x in interval]
            expected = ([0.0] if verdicts[0] else []) + edges + ([50.0] if verdicts[-1] else [])
            assert len(flat) == len(expected), (q, method, found, expected)
            for x, y in zip(flat, expected):
                assert math.isclose(x, y, rel_tol=1e-9, abs_tol=1e-12)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.floats(-5, 5), min_size=2, max_size=7).filter(lambda c: abs(c[0]) > 1e-3))
def test_lienard_chipart_agrees_with_polynomial_roots(coeffs):
    roots = np.roots(coeffs)
    if np.min(np.abs(roots.real)) < 1e-6 or np.max(np.abs(roots)) > 1e4:
        return
    stable, details = polynomials.lienard_chipart(coeffs)
    if stable is None:  # a condition within its error bound (e.g. a minor that is exactly 0)
        assert any(abs(v) <= details["bounds"][k] for k, v in details["conditions"].items())
        return
    assert stable == bool(np.all(roots.real < 0))
