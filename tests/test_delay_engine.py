"""The exact delay engine (derive.spectral, derive.dsubdivision) against cases with
exact answers (Hayes equation and Lambert W, the delayed oscillator), against the
independent root finder QPmR, and the drill model's exact boundary against
independent physics, bisection and a time-domain DDE simulation."""
import math

import numpy as np
import physics
import pytest
from scipy.optimize import brentq
from scipy.special import lambertw

from derive import api, spectral

PAPER = dict(alpha=1.2546658229829983, beta=0.0, mu=0.011368169126445952)


def hayes_roots(a, b, branches=8):
    roots = [a + lambertw(b * np.exp(-a), k) for k in range(-branches, branches + 1)]
    return sorted(roots, key=lambda z: -z.real)


def hayes_stable(a, b):
    """Hayes (1950): every root of λ = a + b e^{-λ} has Re λ < 0 iff a < 1 and
    a < -b < sqrt(η² + a²), η the root of η = a tan η in (0, π) (π/2 if a = 0)."""
    if a >= 1:
        return False
    if a == 0:
        eta = math.pi / 2
    else:
        eta = brentq(lambda x: x * math.cos(x) - a * math.sin(x), 1e-12, math.pi - 1e-12)
    return a < -b < math.sqrt(eta**2 + a**2)


@pytest.mark.parametrize("a,b", [(0.5, -1.0), (-1.0, 0.5), (0.2, -2.0), (-0.3, -1.7), (-2.0, -3.0), (0.9, -0.95)])
def test_hayes_roots_equal_lambert_w(a, b):
    found = spectral.rightmost([[a]], [([[b]], 1.0)], count=6)
    assert found.converged
    exact = hayes_roots(a, b)
    for z in found.roots:
        assert min(abs(z - w) for w in exact) < 1e-9 * max(1, abs(z))
    assert abs(found.abscissa - exact[0].real) < 1e-9
    assert found.accuracy < 1e-9


def test_hayes_stability_region_equals_its_closed_form():
    rng = np.random.default_rng(7)
    for a, b in rng.uniform([-3, -4], [1.5, 2], size=(150, 2)):
        verdict = spectral.rightmost([[a]], [([[b]], 1.0)], count=2).abscissa < 0
        if abs(spectral.rightmost([[a]], [([[b]], 1.0)]).abscissa) > 1e-6:
            assert verdict == hayes_stable(a, b), (a, b)


def oscillator(zeta, gain):
    return np.array([[0.0, 1.0], [-1.0, -2 * zeta]]), np.array([[0.0, 0.0], [-gain, 0.0]])


@pytest.mark.parametrize("zeta", [0.05, 0.2, 0.7])
def test_delayed_oscillator_crossings_lie_on_the_closed_form_curves(zeta):
    """x'' + 2ζx' + x = -P x(t - τ): on λ = iω, P(ω) = |1 - ω² + 2iζω| and
    e^{-iωτ} = -(1 - ω² + 2iζω)/P, so ωτ = -arg(-(1 - ω² + 2iζω)) (mod 2π)."""
    for w in (0.4, 0.9, 1.3, 2.5):
        d = 1 - w**2 + 2j * zeta * w
        gain = abs(d)
        theta = -np.angle(-d) % (2 * np.pi)
        for k in range(2):
            tau = (theta + 2 * np.pi * k) / w
            a0, a1 = oscillator(zeta, gain)
            found = spectral.rightmost(a0, [(a1, tau)], count=4, right_of=-1e-6)
            assert np.min(np.abs(found.roots - 1j * w)) < 1e-8


def test_companion_realizes_a_scalar_quasi_polynomial():
    coefs = np.array([[2.0, 1.5, 1.0], [0.7, 0.3, 0.0]])
    delays = np.array([0.0, 0.8])
    a0, delayed = spectral.companion(coefs, delays)
    found = spectral.rightmost(a0, delayed, count=5)
    for z in found.roots:
        h = np.polyval(coefs[0][::-1], z) + np.polyval(coefs[1][::-1], z) * np.exp(-0.8 * z)
        assert abs(h) < 1e-8 * max(1, abs(z) ** 2)


def _full_collocation(a0, mats, taus, nodes):
    """The collocation of the whole state x on the Chebyshev nodes (size n(N+1)),
    written out here as Breda, Maset & Vermiglio give it."""
    n, tmax = a0.shape[0], max(taus)
    x = np.cos(np.pi * np.arange(nodes + 1) / nodes)
    c = np.r_[2.0, np.ones(nodes - 1), 2.0] * (-1.0) ** np.arange(nodes + 1)
    d = np.outer(c, 1 / c) / (x[:, None] - x[None, :] + np.eye(nodes + 1))
    d -= np.diag(d.sum(axis=1))
    big = np.kron(d * 2 / tmax, np.eye(n))
    big[:n] = 0
    big[:n, :n] = a0
    for a, tau in zip(mats, taus):
        theta = 1 - 2 * tau / tmax
        ell = np.array([np.prod([(theta - x[m]) / (x[j] - x[m]) for m in range(nodes + 1) if m != j])
                        for j in range(nodes + 1)])
        big[:n] += np.kron(ell[None, :], a)
    return big


def test_collocation_of_the_delayed_outputs_has_the_eigenvalues_of_the_full_collocation():
    rng = np.random.default_rng(3)
    a0 = rng.standard_normal((4, 4))
    mats = [np.outer(rng.standard_normal(4), rng.standard_normal(4)),
            rng.standard_normal((4, 2)) @ rng.standard_normal((2, 4))]
    taus = np.array([0.7, 1.3])
    reduced = np.linalg.eigvals(spectral.generator(a0, mats, taus, 24))
    full = np.linalg.eigvals(_full_collocation(a0, mats, taus, 24))
    assert reduced.size == 4 + 3 * 24 < full.size
    near = reduced[np.abs(reduced) < 10]
    assert near.size > 8
    for z in near:
        assert np.min(np.abs(full - z)) < 1e-8 * max(1, abs(z))


def _hayes_count(a, b, line, branches=400):
    return sum(1 for z in hayes_roots(a, b, branches) if z.real > line)


def test_argument_principle_counts_equal_lambert_w():
    rng = np.random.default_rng(11)
    for a, b, line in rng.uniform([-3, -4, -2.5], [1.5, 2, 1.0], size=(60, 3)):
        roots = hayes_roots(a, b, 400)
        if min(abs(z.real - line) for z in roots) < 1e-6:
            continue
        assert spectral.count_right_of([[a]], [([[b]], 1.0)], line) == _hayes_count(a, b, line), (a, b, line)


def test_batched_counts_equal_one_by_one_counts():
    rng = np.random.default_rng(5)
    a0 = rng.standard_normal((7, 3, 3))
    a1 = rng.standard_normal((7, 3, 3))
    taus = rng.uniform(0.1, 3.0, 7)
    lines = rng.uniform(-1.0, 0.5, 7)
    batched = spectral.counts_right_of(a0, [a1], [taus], lines)
    for i in range(7):
        assert batched[i] == spectral.count_right_of(a0[i], [(a1[i], taus[i])], lines[i])


def test_a_line_through_a_root_is_not_counted():
    root = hayes_roots(-1.0, 0.5)[0]
    assert abs(root.imag) < 1e-12
    assert spectral.count_right_of([[-1.0]], [([[0.5]], 1.0)], root.real) is None


@pytest.mark.parametrize("tau", [10.0, 30.0])
def test_large_delays_converge_and_every_root_is_a_root(tau):
    a0, a1 = physics.delay_dimensionless(**PAPER, f=5.0)
    found = spectral.rightmost(a0, [(a1, tau)], count=4, right_of=0.0)
    assert found.converged and found.accuracy < 1e-10 * np.abs(found.roots).max()
    assert found.unstable() == spectral.count_right_of(a0, [(a1, tau)], 0.0) > 0
    assert spectral.count_right_of(a0, [(a1, tau)], found.line) == found.roots.size
    for z in found.roots:
        assert abs(np.linalg.det(z * np.eye(3) - a0 - a1 * np.exp(-z * tau))) < 1e-9 * max(1, abs(z)) ** 3


def test_most_caps_the_report_at_the_rightmost_roots():
    a0, a1 = physics.delay_dimensionless(**PAPER, f=5.0)
    found = spectral.rightmost(a0, [(a1, 10.0)], count=1, right_of=-1.0, most=20)
    assert found.converged and 20 <= found.roots.size <= 21
    assert found.line > -1.0
    everything = spectral.rightmost(a0, [(a1, 10.0)], count=30)
    np.testing.assert_allclose(np.sort_complex(found.roots),
                               np.sort_complex(everything.roots[:found.roots.size]), atol=1e-9)
    with pytest.raises(ValueError, match="most"):
        spectral.rightmost(a0, [(a1, 10.0)], count=5, most=3)


qpmr = pytest.importorskip("qpmr")


def _qpmr_roots(coefs, delays, region):
    roots, _ = qpmr.qpmr(np.array(coefs, float), np.array(delays, float), region=region, e=1e-10)
    return np.asarray(roots)


def _drill_quasi(alpha, beta, mu, f, tau):
    """Coefficients (ascending) of det(λI - A0 - A1 e^{-λτ}) from the independent physics."""
    a0, a1 = physics.delay_dimensionless(alpha, beta, mu, f)
    # det(λI - A0 - A1 e) is linear in e (A1 has rank one): det = P0(λ) + e P1(λ).
    p0 = np.poly(a0)
    p1 = np.poly(a0 + a1) - p0  # det with e = 1 minus det with e = 0, as polynomials
    return np.array([p0[::-1], np.concatenate([p1[::-1][:-1], [0.0]])]), np.array([0.0, tau])


@pytest.mark.parametrize("point", [dict(f=0.89, tau=0.107), dict(f=0.89, tau=0.533), dict(f=46.0, tau=0.533),
                                   pytest.param(dict(f=5.0, tau=3.0), marks=pytest.mark.slow)])
def test_drill_roots_equal_qpmr_roots(point):
    coefs, delays = _drill_quasi(**PAPER, **point)
    theirs = _qpmr_roots(coefs, delays, (-1, 1, 0, 15))
    ours = spectral.rightmost(*spectral.companion(coefs, delays), count=3, right_of=-0.5)
    assert ours.converged
    ours_in = ours.roots[(ours.roots.imag > 0) & (ours.roots.imag < 15) & (ours.roots.real > -0.45)]
    assert ours_in.size > 0
    for z in ours_in:
        assert np.min(np.abs(theirs - z)) < 1e-8 * max(1, abs(z))
    for z in theirs[(theirs.real > -0.45)]:
        assert np.min(np.abs(ours.roots - z)) < 1e-8 * max(1, abs(z))


@pytest.mark.slow
def test_qpmr_published_example_rightmost_roots():
    """Vyhlídal & Zítek (2009), the retarded example with nine delays."""
    coefs, delays = qpmr.examples.vyhlidal2014qpmr_02()
    theirs = _qpmr_roots(coefs, delays, (-1, 3, 0, 3))
    ours = spectral.rightmost(*spectral.companion(coefs, delays), count=3)
    assert ours.roots[0].real == pytest.approx(2.4252369321, abs=1e-8)
    for z in ours.roots[ours.roots.imag >= 0]:
        assert np.min(np.abs(theirs - z)) < 1e-8 * max(1, abs(z))


@pytest.mark.parametrize("point", [dict(alpha=0.7, beta=0.2, mu=0.5, f=3.0), dict(**PAPER, f=0.89),
                                   dict(alpha=1.0, beta=0.1, mu=1.0, f=6.0)])
@pytest.mark.parametrize("tau", [0.05, 0.5, 2.0])
def test_generated_delay_system_has_the_roots_of_the_physics(point, tau):
    out = api.evaluate("drill", "dde_matrices", **point)
    a0 = np.array([[out[f"A0[{i},{j}]"] for j in range(3)] for i in range(3)])
    a1 = np.array([[out[f"A1[{i},{j}]"] for j in range(3)] for i in range(3)])
    ours = spectral.rightmost(a0, [(a1, tau)], count=5)
    p0, p1 = physics.delay_dimensionless(**point)
    theirs = spectral.rightmost(p0, [(p1, tau)], count=5)
    np.testing.assert_allclose(np.sort_complex(ours.roots), np.sort_complex(theirs.roots), atol=1e-8)


@pytest.mark.parametrize("omega", [0.8, 2.0, 9.4, 15.0])
@pytest.mark.parametrize("params", [PAPER, dict(alpha=1.0, beta=0.1, mu=1.0)])
@pytest.mark.parametrize("backend", ["python", "c"])
def test_dsubdivision_curves_carry_a_root_on_the_imaginary_axis(omega, params, backend):
    out = api.evaluate("drill", "dsubdivision", backend=backend, omega=omega, **params)
    for k in range(2):
        tau = out["tau0"] + 2 * np.pi * k / omega
        a0, a1 = physics.delay_dimensionless(**params, f=out["f"])
        found = spectral.rightmost(a0, [(a1, tau)], count=6, right_of=-1e-7)
        assert np.min(np.abs(found.roots - 1j * omega)) < 1e-7 * max(1, omega)


def _first_unstable(params, tau, hi=200.0, scan=40):
    """Bisection on the first instability above f = 1e-4 along a scan, on the
    independent physics."""
    def stable(f):
        a0, a1 = physics.delay_dimensionless(**params, f=f)
        return spectral.rightmost(a0, [(a1, tau)], count=2, right_of=0.0).abscissa < 0
    grid = np.geomspace(1e-4, hi, scan)
    for lo, up in zip(grid[:-1], grid[1:]):
        if not stable(up):
            return physics.boundary(stable, lo, up, rel=1e-9)
    return math.inf


@pytest.fixture(scope="module")
def fstar_table():
    from derive import studies
    return studies.study("drill").table("fstar_paper")


@pytest.mark.parametrize("tau", [pytest.param(0.01, marks=pytest.mark.build), pytest.param(0.1, marks=pytest.mark.build),
                                 pytest.param(3.0, marks=pytest.mark.slow)])
def test_exact_fstar_in_the_report_equals_root_finder_bisection(tau, fstar_table):
    row = next(r for r in fstar_table.rows if abs(r[0] - tau) < 1e-12)
    expected = _first_unstable(PAPER, tau)
    assert row[fstar_table.columns.index("f* exact")] == pytest.approx(expected, rel=1e-7)


def test_exact_method_bisection_finds_the_upper_stable_lobe():
    """At T = 50 ms of the experiment (tau = 0.533) the exact stable interval reaches f = 50.75."""
    found = api.stable_intervals("drill", "f", 1e-3, 60.0, method="exact", samples=31, tau=0.533, **PAPER)
    assert len(found) == 1
    assert found[0][1] == pytest.approx(_first_unstable(PAPER, 0.533, hi=60.0, scan=31), rel=1e-7)


def test_pade_boundaries_converge_to_the_exact_one_for_small_delays():
    errors = {}
    for method in ("lag", "pade11", "pade22"):
        edges = api.stable_intervals("drill", "f", 1e-4, 80.0, method=method, samples=401, tau=0.03, **PAPER)
        errors[method] = abs(edges[0][1] / _first_unstable(PAPER, 0.03) - 1)
    assert errors["pade22"] < errors["pade11"] < errors["lag"]
    assert errors["pade22"] < 1e-4


@pytest.mark.slow
@pytest.mark.parametrize("f,tau,grows", [(0.89, 0.107, True), (0.89, 0.533, False), (3.0, 0.533, False)])
def test_exact_verdict_agrees_with_a_dde_simulation(f, tau, grows):
    result = api.stability("drill", method="exact", f=f, tau=tau, **PAPER)
    assert result.converged
    assert (not result.stable) == grows
    a0, a1 = physics.delay_dimensionless(**PAPER, f=f)
    dt = tau / math.ceil(tau / 0.005)
    xs = physics.simulate_dde(a0, a1, tau, 160.0, dt, [1e-3, 0.0, 0.0])
    early, late = np.abs(xs[: len(xs) // 4]).max(), np.abs(xs[-len(xs) // 4:]).max()
    expected_ratio = math.exp(result.abscissa * 120.0)
    assert (late > early) == grows
    assert late / early == pytest.approx(expected_ratio, rel=0.5) or expected_ratio < 1e-3


@pytest.mark.parametrize("bad", [0.0, -1.0, math.inf, math.nan])
def test_bad_delays_raise(bad):
    with pytest.raises(ValueError, match="tau1"):
        spectral.rightmost([[0.1]], [([[1.0]], bad)])
    if bad == 0.0:  # the engine needs a delay; the exact method answers the delay-free system there
        assert api.stability("drill", method="exact", f=1.0, tau=bad, **PAPER).stable is not None
    else:
        with pytest.raises(ValueError, match="tau"):
            api.stability("drill", method="exact", f=1.0, tau=bad, **PAPER)


def test_nan_in_a_matrix_raises():
    with pytest.raises(ValueError, match="A1"):
        spectral.rightmost([[0.1]], [([[math.nan]], 1.0)])
    with pytest.raises(ValueError, match="A0"):
        spectral.rightmost([[math.nan]], [([[1.0]], 1.0)])


def test_a_discretization_that_cannot_converge_is_flagged(monkeypatch):
    monkeypatch.setattr(spectral, "MAX_NODES", 14)
    monkeypatch.setattr(spectral, "CHAIN_ROUNDS", 0)  # nor the root chains of a large delay
    coefs, delays = np.array([[3.0, 0.0, 1.0], [0.0, 40.0, 0.0]]), np.array([0.0, 5.0])
    found = spectral.rightmost(*spectral.companion(coefs, delays), count=3)
    assert not found.converged and found.reason


def test_exact_result_reports_its_accuracy():
    result = api.stability("drill", method="exact", f=0.89, tau=0.533, **PAPER)
    assert result.converged and result.accuracy < 1e-10
    assert result.excluded_roots_at_origin == 1
    assert all(abs(complex(*r)) > 1e-6 for r in result.roots)


@pytest.mark.parametrize("order", [(1, 1), (2, 2)])
@pytest.mark.parametrize("tau", [0.05, 0.5, 2.0])
def test_numeric_pade_realization_has_the_roots_of_the_symbolic_pade_polynomial(order, tau):
    from derive import pade
    point = dict(alpha=0.7, beta=0.2, mu=0.5, f=3.0)
    coeffs = api.evaluate("drill", f"charpoly_pade{order[0]}{order[1]}", tau=tau, **point)
    expected = np.roots([coeffs[f"a{i}"] for i in range(len(coeffs))])
    a0, a1 = physics.delay_dimensionless(**point)
    found = np.linalg.eigvals(pade.pade_realization(a0, [(a1, tau)], *order))
    np.testing.assert_allclose(np.sort_complex(found), np.sort_complex(expected), rtol=1e-7, atol=1e-9)


def test_any_pade_order_converges_to_the_exact_boundary():
    edges = [api.stable_intervals("drill", "f", 1e-4, 2.0, method=m, samples=201, tau=0.3, **PAPER)[0][1]
             for m in ("pade01", "pade22", "pade33", "pade44", "exact")]
    errors = [abs(e / edges[-1] - 1) for e in edges[:-1]]
    assert errors == sorted(errors, reverse=True)
    assert errors[-1] < 1e-3
    lag = api.stable_intervals("drill", "f", 1e-4, 2.0, method="lag", samples=201, tau=0.3, **PAPER)[0][1]
    assert edges[0] == pytest.approx(lag, rel=1e-4)  # Padé [0/1] is the lag; its edge ends where the undecided band of its roots begins


def test_unknown_or_improper_pade_order_is_refused():
    with pytest.raises(ValueError, match="padeMN"):
        api.stability("drill", method="pade21", f=1.0, tau=0.3, **PAPER)


@pytest.mark.build
def test_chart_labels_from_crossing_directions_equal_root_counts():
    from derive import crossings, models
    from derive.studies.drill import Numerics
    speed = Numerics(models.derivation("drill")).speed
    params = dict(alpha=1.0, beta=0.1, mu=1.0)

    def curve(name):
        return np.vectorize(lambda w: api.evaluate("drill", "dsubdivision", omega=float(w), **params)[name])

    taus, fs = np.linspace(0.1, 3.0, 7), np.linspace(0.3, 12.0, 7)
    counts = crossings.unstable_counts(
        curve("f"), curve("theta"), lambda w, t: float(np.real(speed(1.0, 0.1, 1.0, 1j * w, t))), taus, fs,
        np.geomspace(1e-2, 60, 3000))
    assert counts.max() >= 4
    for i, f in enumerate(fs):
        a0, a1 = physics.delay_dimensionless(**params, f=f)
        for j, t in enumerate(taus):
            assert spectral.rightmost(a0, [(a1, t)], right_of=0.0).unstable() == counts[i, j], (f, t)


def test_symbolic_dsubdivision_of_the_delayed_oscillator_is_the_closed_form():
    import sympy as sp

    from derive.symbolic import dsubdivision
    from derive.symbolic.charpoly import LAMBDA
    zeta, gain, tau = sp.symbols("zeta P tau", positive=True)
    form = dsubdivision.gain_delay_form(LAMBDA**2 + 2 * zeta * LAMBDA + 1 + gain * sp.exp(-LAMBDA * tau), gain)
    curves = dsubdivision.crossing_curves(form)
    g = sp.lambdify((zeta, curves.omega), curves.gain)
    t0 = sp.lambdify((zeta, curves.omega), curves.tau0)
    for z in (0.05, 0.7):
        for w in (0.3, 0.9, 2.5):
            d = 1 - w**2 + 2j * z * w
            assert g(z, w) == pytest.approx(abs(d), rel=1e-12)
            assert t0(z, w) == pytest.approx((-np.angle(-d)) % (2 * np.pi) / w, rel=1e-12)


def test_numeric_continuation_follows_the_closed_form_curve_of_the_drill():
    from derive import crossings
    params = dict(alpha=1.0, beta=0.1, mu=1.0)

    def q(lam, f, tau):
        a0, a1 = physics.delay_dimensionless(**params, f=f)
        return np.linalg.det(lam * np.eye(3) - a0 - a1 * np.exp(-lam * tau))

    omegas = np.linspace(0.8, 3.0, 45)
    closed = [api.evaluate("drill", "dsubdivision", omega=float(w), **params) for w in omegas]
    gains, taus, residuals = crossings.continue_curve(q, omegas, 1.1 * closed[0]["f"], 0.9 * closed[0]["tau0"])
    np.testing.assert_allclose(gains, [c["f"] for c in closed], rtol=1e-9)
    np.testing.assert_allclose(taus, [c["tau0"] for c in closed], rtol=1e-9)
    assert np.max(residuals) < 1e-10
