"""The cooperating manipulators against independent numerics: the state-space model
written from Newton's law (tests/cooperating_physics.py), its generalized eigenvalues,
the exact delay engine and the argument principle on its characteristic function,
bisection of its verdicts, time-domain simulation and the nonlinear equations with
their constants. Points are drawn log-uniformly over the whole domain (seeded), plus
thin bands around every edge of the stable set."""
import math

import cooperating_physics as ph
import numpy as np
import physics
import pytest

from derive import api, decide, models, quasipolynomial, runtime, spectral
from derive.models import cooperating
from derive.symbolic import errata

BACKENDS = ("python", "c", "casadi")
MODEL = "cooperating"
GROUPS = ("alpha", "beta", "mu", "f", "v", "tau", "s")
BAND = 1e-6


def log_uniform(rng, lo, hi, zero=0.0):
    """Log-uniform on [lo, hi]; exactly 0 with probability ``zero``."""
    return 0.0 if rng.uniform() < zero else float(np.exp(rng.uniform(np.log(lo), np.log(hi))))


def random_points(n, seed, beta=True):
    """Dimensionless points over the whole domain (log-uniform, zeros of the
    nonnegative parameters included)."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield dict(alpha=log_uniform(rng, 1e-2, 1e2), beta=log_uniform(rng, 1e-3, 10, 0.3) if beta else 0.0,
                   mu=log_uniform(rng, 1e-3, 1e3), f=log_uniform(rng, 1e-3, 1e2, 0.2),
                   v=log_uniform(rng, 1e-3, 1e3, 0.2), tau=log_uniform(rng, 1e-3, 1e2), s=log_uniform(rng, 1e-3, 1e4))


def unequal_points(n, seed):
    """Two different manipulators: masses, stiffnesses, motor constants and gains over decades."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield dict(M0=log_uniform(rng, 0.1, 100), M1=log_uniform(rng, 1, 200), M2=log_uniform(rng, 1, 200),
                   k1=log_uniform(rng, 1e3, 1e6), k2=log_uniform(rng, 1e3, 1e6), b1=log_uniform(rng, 1, 1e3, 0.3),
                   b2=log_uniform(rng, 1, 1e3, 0.3), d11=log_uniform(rng, 1, 20), d12=log_uniform(rng, 1, 20),
                   d21=log_uniform(rng, 10, 1e3), d22=log_uniform(rng, 10, 1e3), kp1=log_uniform(rng, 1, 1e5),
                   kp2=log_uniform(rng, 1, 1e5), kV1=log_uniform(rng, 0.1, 1e3, 0.2),
                   kV2=log_uniform(rng, 0.1, 1e3, 0.2), kF1=log_uniform(rng, 1e-4, 1, 0.2),
                   kF2=log_uniform(rng, 1e-4, 1, 0.2), T1=log_uniform(rng, 1e-4, 0.1), T2=log_uniform(rng, 1e-4, 0.1))


def without(point, *names):
    return {k: v for k, v in point.items() if k not in names}


def coefficients(name, point, backend="python"):
    return np.array(list(api.evaluate(MODEL, name, backend=backend, **point).values()))


def matrix(out, name, n):
    return np.array([[out[f"{name}[{i},{j}]"] for j in range(n)] for i in range(n)])


def clear(point):
    """The physics' abscissa and whether it decides the verdict clearly (relative to the roots' size)."""
    roots = ph.roots(ph.dimensionless(**point))
    a = float(roots.real.max())
    return a, abs(a) > 1e-9 * max(1.0, float(np.abs(roots).max()))


def assert_same_roots(found, expected, rtol):
    """Every root of ``expected`` has one of ``found`` within rtol of the largest modulus (matched once)."""
    found, scale = list(found), rtol * max(1.0, float(np.abs(expected).max()))
    assert len(found) == len(expected)
    for root in expected:
        i = int(np.argmin([abs(r - root) for r in found]))
        assert abs(found[i] - root) <= scale, (found, expected)
        found.pop(i)


def method_verdict(method, point):
    """The verdict of one polynomial or matrix method at ``point`` (its generated function and
    :func:`derive.decide.decide`), None where undecided or outside the accurate domain; unlike
    api.stability it does not also compute the exact answer an approximation is measured against."""
    entry = runtime.manifest().models[MODEL]
    m = decide.resolve(MODEL, entry.stability, method)
    spec = entry.functions[m.function]
    values = {i.name: point[i.name] for i in spec.inputs}
    try:
        out = runtime.call(MODEL, spec, "python", values, flatten=False)
    except ValueError:
        return None
    return decide.decide(m, [out[o.name] for o in spec.outputs], values, spec.accuracy.rtol).stable


def physics_stable(point):
    return ph.abscissa(ph.dimensionless(**point)) < 0


def generated_stable(point, backend="python"):
    """The generated Liénard–Chipart verdict, None where undecided."""
    try:
        return api.evaluate(MODEL, "stable", backend=backend, **point)["stable"] > 0.5
    except decide.Undecided:
        return None


# ---------------------------------------------------------------- the derived polynomials and matrices

@pytest.mark.parametrize("backend", BACKENDS)
def test_charpoly_is_the_characteristic_polynomial_of_the_physics(backend):
    for point in random_points(60, seed=1):
        c = coefficients("charpoly", point, backend)
        expected = np.poly(ph.roots(ph.dimensionless(**point)))
        np.testing.assert_allclose(c / c[0], expected, rtol=1e-7, atol=1e-9 * np.abs(expected).max())


def test_factors_multiply_to_the_charpoly_and_carry_the_symmetric_and_antisymmetric_modes():
    for point in random_points(60, seed=2):
        out = api.evaluate(MODEL, "factors", **point)
        f3 = np.array([out[f"F3_{i}"] for i in range(4)])
        f5 = np.array([out[f"F5_{i}"] for i in range(6)])
        np.testing.assert_allclose(np.polymul(f3, f5), coefficients("charpoly", point), rtol=1e-12, atol=0)
        # The antisymmetric mode x1 = -x2, U1 = -U2 (load at rest) is a root of F3.
        p = ph.dimensionless(**point)
        e, a = ph.descriptor(p)
        for lam in np.roots(f3):
            z = np.linalg.svd(a - lam * e)[2][-1].conj()
            assert abs(z[0]) < 1e-6 * np.abs(z).max() or abs(np.polyval(f5, lam)) < 1e-6 * np.abs(f5).max()


@pytest.mark.parametrize("backend", BACKENDS)
def test_state_matrix_has_the_roots_of_the_physics(backend):
    for point in random_points(40, seed=3):
        a = matrix(api.evaluate(MODEL, "state_matrix", backend=backend, **point), "A", 8)
        np.testing.assert_allclose(np.poly(a), np.poly(ph.roots(ph.dimensionless(**point))), rtol=1e-6,
                                   atol=1e-8 * np.abs(np.poly(a)).max())


@pytest.mark.parametrize("backend", BACKENDS)
def test_dde_matrices_have_the_characteristic_function_of_the_physics(backend):
    rng = np.random.default_rng(4)
    for point in random_points(40, seed=4):
        out = api.evaluate(MODEL, "dde_matrices", backend=backend, **without(point, "tau"))
        a0, a1 = matrix(out, "A0", 6), matrix(out, "A1", 6)
        lam = complex(rng.uniform(-1, 1) / max(1.0, point["tau"]), rng.normal() * max(1.0, point["s"]))
        generated = np.linalg.det(lam * np.eye(6) - a0 - a1 * np.exp(-lam * point["tau"]))
        expected = ph.characteristic(ph.dimensionless(**point), lam)
        assert abs(generated - expected) <= 1e-9 * max(abs(expected), abs(lam) ** 6), point


def test_unequal_manipulators_have_the_characteristic_polynomial_and_delay_system_of_the_physics():
    rng = np.random.default_rng(5)
    for point in unequal_points(40, seed=5):
        c = coefficients("charpoly_unequal", point)
        expected = np.poly(ph.roots(point))
        np.testing.assert_allclose(c / c[0], expected, rtol=1e-6, atol=1e-9 * np.abs(expected).max())
        a = matrix(api.evaluate(MODEL, "state_matrix_unequal", **point), "A", 8)
        assert_same_roots(np.linalg.eigvals(a), ph.roots(point), rtol=1e-6)
        out = api.evaluate(MODEL, "dde_matrices_unequal", **without(point, "T1", "T2"))
        a0, a1, a2 = (matrix(out, f"A{i}", 6) for i in range(3))
        lam = complex(rng.uniform(-1, 1) / max(point["T1"], point["T2"]), 100 * rng.normal())
        generated = np.linalg.det(lam * np.eye(6) - a0 - a1 * np.exp(-lam * point["T1"]) - a2 * np.exp(-lam * point["T2"]))
        exact = ph.characteristic(point, lam)
        assert abs(generated - exact) <= 1e-9 * max(abs(exact), abs(lam) ** 6)


def test_dimensionless_groups_scale_the_physics():
    """(16): the roots of the table's physics over rho sqrt(k/J) are those of (17) with the generated groups."""
    rng = np.random.default_rng(6)
    for _ in range(40):
        data = {n: v * float(np.exp(rng.uniform(-1, 1))) for n, v in ph.TABLE.items()}
        data.update(b=log_uniform(rng, 1, 1e3, 0.3), kp=log_uniform(rng, 1e3, 1e7), T=log_uniform(rng, 1e-4, 0.1))
        g = api.evaluate(MODEL, "dimensionless", **data)
        scale = data["rho"] * math.sqrt(data["k"] / data["J"])
        dimensional = np.poly(ph.roots(ph.table(**data)) / scale)
        np.testing.assert_allclose(dimensional, np.poly(ph.roots(ph.dimensionless(**g))), rtol=1e-7,
                                   atol=1e-9 * np.abs(dimensional).max())


# ---------------------------------------------------------------- verdicts against the physics

def _edges_of(point, name="s", lo=1e-4, hi=None, n=160):
    """Every edge of the physics' stable set in ``name`` on a log grid."""
    hi = hi or max(1e3, 1e3 * point[name])
    return ph.edges(lambda x: physics_stable({**point, name: x}), np.geomspace(lo, hi, n))


def _band_points(n, seed):
    """Points on both sides of every edge in s and in tau of the physics' stable set."""
    points = []
    for point in random_points(n, seed):
        for name in ("s", "tau"):
            found, _ = _edges_of(point, name, lo=1e-3 if name == "tau" else 1e-4, n=60)
            for edge in found:
                points += [{**point, name: edge * (1 + side * BAND)} for side in (-1, 1)]
    return points


@pytest.fixture(scope="module")
def band_points():
    return _band_points(25, seed=7)


def test_every_method_agrees_with_the_physics_over_the_domain_and_in_bands_around_every_edge(band_points):
    points = list(random_points(300, seed=8)) + band_points
    checked = {"lag": 0, "eig": 0, "stable": 0}
    undecided = dict.fromkeys(checked, 0)
    for point in points:
        a, ok = clear(point)
        if not ok:
            continue
        expected = a < 0
        for name, verdict in (("lag", method_verdict("lag", point)), ("stable", generated_stable(point)),
                              ("eig", method_verdict("eig", point) if point["tau"] > 0 else expected)):
            assert verdict in (expected, None), (name, point)
            checked[name] += 1
            undecided[name] += verdict is None
    assert min(checked.values()) > 300, checked
    # undecided only near edges (the band points are 1e-6 from one): Liénard–Chipart on F8 (lag) has the
    # wider error bound of its Delta7, the generated verdict on F3 and F5 the narrow ones
    assert undecided["stable"] < 0.02 * len(points) and undecided["lag"] < 0.1 * len(points), undecided
    assert len(band_points) > 40


@pytest.mark.parametrize("n", [3, pytest.param(24, marks=pytest.mark.slow)])
def test_the_full_stable_set_of_every_minor_is_the_physics_stable_set(n):
    """All Liénard–Chipart conditions of F3 and F5 (not only the one the paper picks) give the stable set: the
    edges of the generated verdict in s equal those of the physics, also where there are several; so do the
    intervals of the lag method (Liénard–Chipart on F8) where it decides them (its Delta7 of the product is
    ill-conditioned: a narrow undecided band at some edges)."""
    several = decided = 0
    grid = np.linspace(1e-3, 300.0, 301)
    for point in random_points(n, seed=9):
        q = without(point, "s")
        edges, verdicts = ph.edges(lambda s: physics_stable({**q, "s": s}), grid)
        generated, _ = ph.edges(lambda s: generated_stable({**q, "s": s}) is True, grid)
        assert len(generated) == len(edges), (q, generated, edges)
        for x, y in zip(generated, edges):
            assert math.isclose(x, y, rel_tol=1e-9), (q, generated, edges)
        expected = ([1e-3] if verdicts[0] else []) + edges + ([300.0] if verdicts[-1] else [])
        try:
            found = api.stable_intervals(MODEL, "s", 1e-3, 300.0, method="lag", samples=301, **q)
        except decide.Undecided:
            continue
        flat = [x for interval in found for x in interval]
        assert len(flat) == len(expected), (q, found, expected)
        for k, (x, y) in enumerate(zip(flat, expected)):
            # never stable beyond the physics' edge; an undecided band of F8's Delta7 may end it early
            inner = y * (1 + 1e-9) if k % 2 else y * (1 - 1e-9)
            assert (x <= inner if k % 2 else x >= inner) and math.isclose(x, y, rel_tol=1e-2), (q, found, expected)
        decided += 1
        several += len(found) > 1
    assert decided > 0.6 * n
    minors = api.evaluate(MODEL, "minors", **dict(alpha=0.5, beta=0.1, mu=0.5, f=0.5, v=0.5, tau=0.2, s=1.0))
    assert len(minors) == 3 + 5


def test_sstar_is_the_first_edge_of_the_physics_for_elastic_sensors():
    """(19)-(20) at beta = 0: the generated edge is the upper edge of the stable interval from s = 0+; <= 0 means
    no stable s near 0. It is S* of (20), the root of Delta4: the root of Delta2 never lies below it (the paper's
    choice of the binding minor holds), nor where Delta4 < 0 at s = 0+ (S* reported as 0)."""
    found = negative = 0
    for point in random_points(150, seed=10, beta=False):
        q = without(point, "beta", "s")
        out = api.evaluate(MODEL, "sstar", backend="c", **q)
        sstar = out["sstar"]
        stable = lambda s: physics_stable({**q, "beta": 0.0, "s": s})  # noqa: E731
        if sstar <= 0:
            negative += 1
            assert not stable(1e-9 * (1 + q["alpha"] + q["v"]))
            continue
        found += 1
        assert out["s_delta2"] >= out["sstar_delta4"] * (1 - 1e-9), out
        assert stable(sstar * (1 - 1e-5)) and not stable(sstar * (1 + 1e-5)), q
        assert stable(0.5 * sstar)
    assert found > 60 and negative > 5


@pytest.mark.slow
def test_printed_sstar_of_23_misses_the_boundary_the_derived_one_finds():
    """The erratum of (23) is real: the printed alpha (2/mu + 1) for alpha tau (2/mu + 1) moves the boundary."""
    d = models.derivation(MODEL)
    printed = {p.key: errata.parse(p.text, d.notation) for p in cooperating.PRINTED}
    expr = printed["Sstar_kF0"].subs(d.notation["D0"], printed["D_kF0"])
    q = dict(alpha=0.5, mu=0.5, v=0.5, tau=0.3)
    value = float(expr.subs({d.notation[k]: v for k, v in q.items()}))
    edge = ph.bisect(lambda s: physics_stable({**q, "beta": 0.0, "f": 0.0, "s": s}), 1e-6, 100.0)
    derived = api.evaluate(MODEL, "sstar_kF0", **q)["sstar"]
    assert math.isclose(derived, edge, rel_tol=1e-9)
    assert abs(value - edge) / edge > 0.05


def test_no_delay_is_stable_for_every_gain():
    """Conclusions 1-2: without delay, position and force feedback of equal manipulators are stable."""
    for point in random_points(200, seed=11):
        point = {**point, "tau": 0.0}
        assert physics_stable(point), point
        assert method_verdict("lag", point)


def test_section_3_1_position_control_without_delay_is_stable_and_needs_one_position_gain():
    for point in unequal_points(100, seed=12):
        p = {**point, "kF1": 0.0, "kF2": 0.0, "T1": 0.0, "T2": 0.0}
        assert ph.abscissa(p) < 0, p
        zero = ph.roots({**p, "kp1": 0.0, "kp2": 0.0})
        assert np.min(np.abs(zero)) < 1e-9 * np.abs(zero).max()


# ---------------------------------------------------------------- degenerate parameters

def test_tau_zero_and_tiny_load_mass_are_decided_without_division_by_zero():
    for point in random_points(60, seed=13):
        for changes in ({"tau": 0.0}, {"mu": 1e-9}, {"mu": 1e-9, "tau": 1e-9}):
            p = {**point, **changes}
            a, ok = clear(p)
            if ok:
                assert method_verdict("lag", p) in (a < 0, None), p
    with pytest.raises(ValueError, match="T"):
        api.evaluate(MODEL, "kp_star", **{**ph.TABLE, "T": 0.0})
    assert api.evaluate(MODEL, "kp_star", **{**ph.TABLE, "T": 1e-4})["kp_star"] > 1e8


def test_massless_load_limit_of_3_2_and_the_fast_load_mode():
    """lim M0 -> 0 of 3.2 (kF -> 0) is the critical gain of the massless load (E singular in the physics);
    with force feedback f > alpha tau the light load's fast mode is unstable for small M0 > 0 although the
    massless model is stable: the limit M0 -> 0 is singular."""
    data = {**ph.TABLE, "kF": 0.0}
    T = 0.05
    limit = api.evaluate(MODEL, "kp_star_limits", **{n: data[n] for n in ("C1", "C2", "rho", "J", "M0", "kV")},
                         T=T)["M0_zero"]
    massless = ph.bisect(lambda kp: ph.abscissa(ph.table(**{**data, "M0": 0.0}, kp=kp, T=T)) < 0, 1.0, 1e9)
    assert math.isclose(limit, massless, rel_tol=1e-9)
    near = api.evaluate(MODEL, "kp_star", **{**data, "M0": 1e-7}, T=T)["kp_star"]
    assert math.isclose(near, limit, rel_tol=1e-5)
    q = dict(alpha=0.5, beta=0.0, f=2.0, v=0.5, tau=0.2, s=0.5)
    assert ph.abscissa(ph.dimensionless(**q, mu=0.0)) < 0
    assert ph.abscissa(ph.dimensionless(**q, mu=1e-4)) > 0
    assert method_verdict("lag", {**q, "mu": 1e-4}) is False


# ---------------------------------------------------------------- critical gains, every method

def _critical_physics(stable, lo=1e-9, hi=1e4):
    """The first edge of ``stable`` above ``lo`` (stable there), on a log grid to ``hi``, bisected."""
    grid = np.geomspace(lo, hi, 200)
    first = next(g for g in grid if not stable(g))
    previous = grid[list(grid).index(first) - 1]
    return ph.bisect(stable, float(previous), float(first))


def test_critical_gain_and_stable_intervals_of_every_method():
    q = dict(alpha=0.5, beta=0.1, mu=0.5, f=0.5, v=0.5, tau=0.2)
    lag = _critical_physics(lambda s: physics_stable({**q, "s": s}))
    for method in ("lag", "eig"):
        found = api.critical_gain(MODEL, "s", method=method, **q)
        assert found.critical <= lag * (1 + 1e-9) and found.unstable_at >= lag * (1 - 1e-9), found
        assert math.isclose(found.critical, lag, rel_tol=1e-5)
        (interval,) = api.stable_intervals(MODEL, "s", 0.01, 2 * lag, method=method, samples=101, **q)
        assert math.isclose(interval[1], lag, rel_tol=1e-5)

    def exact_stable(s):
        a0, delayed = ph.delay_system(ph.dimensionless(**q, s=s))
        found = spectral.rightmost(a0, [(delayed[0][0] + delayed[1][0], q["tau"])], right_of=0.0)
        return found.abscissa < 0 and found.unstable() == 0

    exact = _critical_physics(exact_stable, lo=1e-3)
    (interval,) = api.stable_intervals(MODEL, "s", 0.01, 2 * exact, method="exact", samples=21, **q)
    assert math.isclose(interval[1], exact, rel_tol=1e-7)
    assert exact < lag


@pytest.mark.slow
@pytest.mark.parametrize("n", [2, pytest.param(5, marks=pytest.mark.slow)])
def test_unequal_methods_critical_position_gain_of_one_manipulator(n):
    for point in list(unequal_points(n, seed=14)):
        q = without(point, "kp1")

        def stable(kp):
            return ph.abscissa({**q, "kp1": kp}) < 0

        if not stable(0.0):
            continue
        edge = _critical_physics(stable, lo=1e-6, hi=1e10)
        for method in ("lag_unequal", "eig_unequal"):
            try:
                found = api.critical_gain(MODEL, "kp1", method=method, **q)
            except decide.Undecided as error:  # eigenvalue bounds at large gains; never a wrong edge
                assert "decided stable up to" in str(error)
                continue
            # the bracket holds the edge (the physics' own edge, from numpy eigenvalues, to 1e-7); it is wider
            # than the bisection's 1e-3 where verdicts near the edge are undecided (seed 14, 12 points:
            # [10815.7, 10949.8] around 10882.6)
            assert found.critical <= edge * (1 + 1e-7) and edge <= found.unstable_at * (1 + 1e-7), found
            assert math.isclose(found.critical, edge, rel_tol=2e-2), found
    p = next(unequal_points(1, seed=15))
    a0, delayed = ph.delay_system(p)
    found = spectral.rightmost(a0, delayed, right_of=0.0)
    assert api.stability(MODEL, method="exact_unequal", **p).stable == (found.abscissa < 0)


def test_equal_unequal_manipulators_are_the_symmetric_model():
    for point in random_points(30, seed=16):
        p = ph.dimensionless(**point)
        if p["T1"] == 0:
            continue
        verdict = method_verdict("lag_unequal", p)
        a, ok = clear(point)
        if ok:
            assert verdict in (a < 0, None) and method_verdict("lag", point) in (a < 0, None)


# ---------------------------------------------------------------- the exact delay

def _argument_principle(point) -> int:
    """Roots of the physics' exact characteristic function in the right half-plane (Stépán's formula).
    A root with Re >= 0 has |lambda| <= ||A0|| + sum ||A_i|| = r; beyond 12 r, det(I - B/lambda) stays
    within 0.65 of 1, so the grid ends there; its step resolves the phase of e^(-i omega tau) and, geometric
    near 0, roots close to the axis at low frequencies."""
    p = ph.dimensionless(**point)
    a0, delayed = ph.delay_system(p)
    r = np.abs(a0).sum(axis=1).max() + sum(np.abs(a).sum(axis=1).max() for a, _ in delayed)
    # uniform for the phase of e^(-i omega tau), geometric for roots near the axis at low frequencies
    w = np.union1d(np.linspace(0.0, 12 * r, int(max(20001, 12 * r * point["tau"] * 8))),
                   np.geomspace(1e-6, 12 * r, 40001))[:, None, None]
    lam = 1j * w
    values = np.linalg.det(lam * np.eye(6) - a0 - sum(a * np.exp(-lam * t) for a, t in delayed))
    return int(quasipolynomial.unstable_count(values, 6, 1.0))


@pytest.mark.parametrize("n", [4, pytest.param(20, marks=pytest.mark.slow)])
def test_exact_verdicts_agree_with_the_argument_principle_on_the_physics(n):
    checked = 0
    for point in random_points(n, seed=17):
        point = {**point, "tau": min(point["tau"], 5.0), "mu": max(point["mu"], 1e-2), "v": min(point["v"], 100.0),
                 "s": min(point["s"], 1e3), "alpha": min(point["alpha"], 10.0)}
        result = api.stability(MODEL, method="exact", **point)
        if not result.converged or abs(result.abscissa) < 1e-6:
            continue
        assert result.stable == (_argument_principle(point) == 0), point
        checked += 1
    assert checked > 0.6 * n


@pytest.mark.slow
def test_lag_against_exact_over_the_delay():
    """The first-order model (9) against the exact delay: S* agrees to O(tau) at small tau and is off by more
    than 5 % from tau = 0.1 at the study's point (the exact edges by bisection on the physics)."""
    q = dict(alpha=0.5, beta=0.0, mu=0.5, f=0.5, v=0.5)
    errors = []
    for tau in (0.003, 0.03, 0.1, 0.2):
        lag = api.evaluate(MODEL, "sstar", **without(q, "beta"), tau=tau)["sstar"]
        (interval,) = api.stable_intervals(MODEL, "s", 1e-3 * lag, 1.5 * lag, method="exact", samples=11, **q,
                                           tau=tau)
        exact = interval[1]
        errors.append((lag - exact) / exact)
    assert 0 < errors[0] < 0.01 and errors[2] > 0.05
    assert all(a < b for a, b in zip(errors, errors[1:]))
    assert errors[1] / errors[0] < 30


@pytest.mark.slow
def test_exact_delay_at_the_table_data_has_no_stable_position_gain():
    """At the printed velocity gain the delayed velocity feedback alone is unstable from T ~ 0.2 ms: at the
    delays of Figs. 2-3 no k_p is stable, where the first-order model promises k_p* ~ 5e6 V/m."""
    for T in (0.001, 0.01, 0.1):
        g = api.evaluate(MODEL, "dimensionless", **ph.TABLE, b=0.0, kp=1.0, T=T)
        for s in (1e-6, 1e-3, 1.0):
            assert not api.stability(MODEL, method="exact", **without(g, "s"), s=s).stable
        assert api.evaluate(MODEL, "kp_star", **ph.TABLE, T=T)["kp_star"] > 1e5
    g = api.evaluate(MODEL, "dimensionless", **ph.TABLE, b=0.0, kp=1.0, T=1e-5)
    assert api.stability(MODEL, method="exact", **without(g, "s"), s=1e6 * g["s"]).stable


@pytest.mark.parametrize("branch", ["plus", "minus"])
@pytest.mark.parametrize("factor", ["antisymmetric", "symmetric"])
def test_dsubdivision_curves_are_roots_of_the_exact_characteristic_function(factor, branch):
    rng = np.random.default_rng(18)
    found = 0
    for point in random_points(60, seed=18):
        omega = log_uniform(rng, 1e-2, 1e2)
        inputs = api.describe(MODEL).functions[f"dsubdivision_{factor}"].inputs
        out = api.evaluate(MODEL, f"dsubdivision_{factor}", **{i.name: point.get(i.name, omega) for i in inputs})
        s, tau = out[f"s_{branch}"], out[f"tau0_{branch}"]
        if not (math.isfinite(s) and point["mu"] > 1e-2):
            continue
        p = ph.dimensionless(**{**point, "s": s, "tau": tau})
        lam = 1j * omega
        a0, delayed = ph.delay_system(p)
        m = lam * np.eye(6) - a0 - sum(a * np.exp(-lam * t) for a, t in delayed)
        sv = np.linalg.svd(m, compute_uv=False)
        assert sv[-1] <= 1e-8 * sv[0], (point, omega, s, tau)
        found += 1
    assert found > 10


# ---------------------------------------------------------------- dimensional gains, small-T bounds, limits

def test_kp_star_is_the_dimensional_boundary_of_the_physics():
    rng = np.random.default_rng(19)
    for _ in range(25):
        data = {n: v * float(np.exp(rng.uniform(-0.7, 0.7))) for n, v in ph.TABLE.items()}
        data["kF"] = log_uniform(rng, 1e-3, 1.0, 0.3)
        T = log_uniform(rng, 1e-3, 0.3)
        kp = api.evaluate(MODEL, "kp_star", backend="c", **data, T=T)["kp_star"]

        def stable(g):
            return ph.abscissa(ph.table(**data, kp=g, T=T)) < 0

        if kp <= 0:
            assert not stable(1e-6)
            continue
        assert stable(kp * (1 - 1e-5)) and not stable(kp * (1 + 1e-5)), (data, T, kp)


def test_small_T_bounds_21_22():
    """(21) derived is the small-T limit of k_p* at fixed kF > 0 (its error vanishes like T); the printed (21)
    misses the term C2 (C2 + rho C1 kV)/(rho C1 J); (22) lies below (20) (the paper's curve 2 below 1)."""
    data = dict(ph.TABLE)
    inputs = {n: data[n] for n in ("C1", "C2", "rho", "J", "k", "kV", "kF")}
    errors = []
    for T in (1e-3, 1e-4):
        kp = api.evaluate(MODEL, "kp_star", **data, T=T)["kp_star"]
        small = api.evaluate(MODEL, "kp_star_small_T", **inputs, T=T)
        errors.append(abs(small["kp_small_T"] - kp))
        assert small["kp_large_kV"] < kp
        printed = (data["C2"] / (data["rho"] * data["C1"]) + data["kV"]) / T - data["k"] * data["kF"]
        missing = data["C2"] * (data["C2"] + data["rho"] * data["C1"] * data["kV"]) / (data["rho"] * data["C1"] * data["J"])
        assert math.isclose(kp - printed, missing, rel_tol=0.05)
    assert errors[1] < 0.2 * errors[0]


def test_limits_of_3_2():
    data = {**ph.TABLE, "kF": 0.0}
    limits = api.evaluate(MODEL, "kp_star_limits", **{n: data[n] for n in ("C1", "C2", "rho", "J", "M0", "kV")},
                          T=0.05)
    assert math.isclose(api.evaluate(MODEL, "kp_star", **data, T=1e5)["kp_star"], limits["asymptote"], rel_tol=1e-4)
    heavy = api.evaluate(MODEL, "kp_star", **{**data, "M0": 1e9}, T=0.05)["kp_star"]
    assert math.isclose(heavy, limits["M0_infinite"], rel_tol=1e-5)
    # The printed asymptote has tau for rho: at T -> oo it goes to 0, not to the level of Fig. 3.
    assert limits["asymptote"] > 4e5


def test_kp_star_has_no_minimum_at_the_table_data():
    """3.2 reports a flat minimum 3.94e5 V/m at T = 0.6 s; the derived k_p*(T) decreases monotonically to the
    asymptote 4.065e5 V/m (physics bisection at a few delays)."""
    data = {**ph.TABLE, "kF": 0.0}
    values = []
    for T in (0.1, 0.3, 0.6, 1.0, 3.0):
        kp = api.evaluate(MODEL, "kp_star", **data, T=T)["kp_star"]
        edge = ph.bisect(lambda g: ph.abscissa(ph.table(**data, kp=g, T=T)) < 0, 1.0, 1e8)
        assert math.isclose(kp, edge, rel_tol=1e-8)
        values.append(kp)
    assert all(a > b for a, b in zip(values, values[1:]))
    assert min(values) > 4.06e5 > 3.94e5 * 1.03


# ---------------------------------------------------------------- time domain

@pytest.mark.slow
def test_simulation_on_both_sides_of_kp_star():
    """First-order model at the table data (T = 20 ms): decaying below k_p*, growing above."""
    data, T = dict(ph.TABLE), 0.02
    kp = api.evaluate(MODEL, "kp_star", **data, T=T)["kp_star"]
    z0 = np.array([0, 1e-3, -1e-3, 0, 0, 0, 0, 0.1])
    growth = []
    for factor in (0.97, 1.03):
        p = ph.table(**data, kp=factor * kp, T=T)
        times, z = ph.simulate(p, 8.0 / abs(ph.abscissa(p)), z0)
        n = len(times)
        growth.append(np.abs(z[-n // 4:, 1]).max() / np.abs(z[n // 4:n // 2, 1]).max())
    assert growth[0] < 0.1 and growth[1] > 10


@pytest.mark.slow
def test_exact_delay_simulation_on_both_sides_of_the_exact_gain():
    q = dict(alpha=0.5, beta=0.0, mu=0.5, f=0.5, v=0.5, tau=0.2)
    ((_, edge),) = api.stable_intervals(MODEL, "s", 0.01, 10.0, method="exact", samples=21, **q)
    growth = []
    for factor in (0.9, 1.1):
        a0, delayed = ph.delay_system(ph.dimensionless(**q, s=factor * edge))
        xs = physics.simulate_dde(a0, delayed[0][0] + delayed[1][0], q["tau"], 200.0, 0.01,
                                  [0, 0.01, -0.005, 0, 0, 0])
        n = len(xs)
        growth.append(np.abs(xs[-n // 4:, 1]).max() / np.abs(xs[n // 4:n // 2, 1]).max())
    assert growth[0] < 0.5 and growth[1] > 2


@pytest.mark.slow
def test_stationary_regime_by_simulation():
    """The derived x_p2 - x_p1 brings the forces to F1 = -F2 = F_p; the printed relation (without the
    position errors F_p/(d1 kp) the motors need) does not."""
    p = ph.table(**{**ph.TABLE, "kV": 500.0}, kp=2e4, T=1e-3, b=50.0)
    l1 = l2 = 0.05
    Fp, xp1 = 20.0, 0.1
    d = models.derivation(MODEL)
    relation = d.formula("xp_relation").expr
    n = d.notation
    derived = float(relation.subs({n["Fp"]: Fp, n["l1"]: l1, n["l2"]: l2, **{d.spec.parameter(k).symbol: v
                                   for k, v in p.items() if k in ("k1", "k2", "d11", "d12", "kp1", "kp2")}}))
    assert ph.abscissa(p) < 0
    f1, f2 = ph.stationary(p, l1, l2, Fp, xp1, xp1 + derived, t_end=40.0)
    assert math.isclose(f1, Fp, rel_tol=1e-6) and math.isclose(f2, -Fp, rel_tol=1e-6)
    printed = l1 + l2 - (Fp / p["k1"] + Fp / p["k2"])
    f1, _ = ph.stationary(p, l1, l2, Fp, xp1, xp1 + printed, t_end=40.0)
    assert abs(f1 - Fp) > 1.0
