"""Exact critical gains and delay margins without an eigenvalue solver (the generated
``fstar_exact``, ``kF_star_exact``, ``tau_margin_exact``, ``T_margin_exact`` of the drill,
``stable_P_exact`` of the two-DOF model, and :mod:`derive.gain_delay` under them)
against independent numerics: the exact engine (spectral collocation + Newton) on
state matrices written from Newton's laws (tests/physics.py, tests/two_dof_physics.py),
bisection on its verdicts, a time-domain DDE simulation on both sides of each edge,
brute-force scans of the crossing condition and numpy's polynomial roots. Seeded
random robots and delays over the domain, lobes included (delays where f*(τ) jumps)."""
from __future__ import annotations

import math

import numpy as np
import physics
import pytest
import two_dof_physics as tdp

from derive import api, gain_delay, spectral
from derive.decide import Undecided

RTOL = gain_delay.ACCURACY
PAPER = dict(alpha=1.2546658229829983, beta=0.0, mu=0.011368169126445952)
DRIVE = dict(JG=1.14e-6, r=0.057, j=350.0, Mp=0.0147, Mn=0.0049, phi_n=628.0, Un=27.0, M2=0.5)
ROBOT = dict(m1=2.0, k=8e3, T=0.015, b=0.0, **DRIVE)  # the issue's robot


def _drill_stable(params, f, tau) -> bool:
    a0, a1 = physics.delay_dimensionless(**params, f=f)
    found = spectral.rightmost(a0, [(a1, tau)], count=2, right_of=0.0)
    assert found.converged, found.reason
    return found.abscissa < 0


def _random_drill(n, seed):
    """Log-uniform alpha, mu, tau; beta zero or log-uniform."""
    rng = np.random.default_rng(seed)
    points = []
    for _ in range(n):
        beta = 0.0 if rng.random() < 0.4 else float(10 ** rng.uniform(-2, 0))
        points.append(dict(alpha=float(10 ** rng.uniform(-1.3, 0.7)), beta=beta, mu=float(10 ** rng.uniform(-2.2, 0.5)),
                           tau=float(10 ** rng.uniform(-1.7, 0.5))))
    return points


def _lobe_delays(params, taus):
    """Delays just before and after each jump of f*(tau) on the grid (a lobe opening), by bisection
    to 1e-7 of the delay (the points lie 1e-6 outside the bracket)."""
    values = [api.evaluate("drill", "fstar_exact", tau=t, **params)["fstar_exact"] for t in taus]
    found = []
    for a, b, fa, fb in zip(taus[:-1], taus[1:], values[:-1], values[1:]):
        if abs(fb / fa - 1) > 0.3:
            while b - a > 1e-7 * b:
                mid = 0.5 * (a + b)
                fm = api.evaluate("drill", "fstar_exact", tau=mid, **params)["fstar_exact"]
                if abs(fm / fa - 1) < abs(fm / fb - 1):
                    a, fa = mid, fm
                else:
                    b, fb = mid, fm
            found += [a * (1 - 1e-6), b * (1 + 1e-6)]
    return found


LOBES = _lobe_delays(PAPER, list(np.linspace(0.3, 1.2, 10)))


def test_the_paper_has_lobes_to_test():
    assert len(LOBES) >= 2


def _check_edge(params, tau, backend):
    """The generated f* is an edge of the exact engine: stable on a grid below it, unstable just above."""
    out = api.evaluate("drill", "fstar_exact", backend=backend, tau=tau, **params)
    fstar = out["fstar_exact"]
    assert 0 < fstar < math.inf
    for f in np.linspace(0.0, fstar * (1 - 1e-6), 25)[1:]:
        assert _drill_stable(params, f, tau), (params, tau, f, fstar)
    assert not _drill_stable(params, fstar * (1 + 1e-6), tau), (params, tau, fstar)
    a0, a1 = physics.delay_dimensionless(**params, f=fstar)
    found = spectral.rightmost(a0, [(a1, tau)], count=4, right_of=-1e-6)
    assert np.min(np.abs(found.roots - 1j * out["omega_exact"])) < 1e-6 * out["omega_exact"]
    return fstar


@pytest.mark.parametrize("backend", ["python", "c"])
@pytest.mark.parametrize("point", _random_drill(5, seed=11) + [dict(PAPER, tau=t) for t in LOBES[:2]],
                         ids=lambda p: f"a={p['alpha']:.3g},b={p['beta']:.2g},mu={p['mu']:.3g},tau={p['tau']:.4g}")
def test_fstar_exact_is_the_edge_of_the_exact_engine(point, backend):
    params = {k: point[k] for k in ("alpha", "beta", "mu")}
    _check_edge(params, point["tau"], backend)


@pytest.mark.slow
@pytest.mark.parametrize("point", _random_drill(24, seed=12) + [dict(PAPER, tau=t) for t in LOBES],
                         ids=lambda p: f"a={p['alpha']:.3g},b={p['beta']:.2g},mu={p['mu']:.3g},tau={p['tau']:.4g}")
def test_fstar_exact_is_the_edge_of_the_exact_engine_over_the_domain(point):
    params = {k: point[k] for k in ("alpha", "beta", "mu")}
    fstar = _check_edge(params, point["tau"], "c")
    assert api.evaluate("drill", "fstar_exact", tau=point["tau"], **params)["fstar_exact"] == pytest.approx(fstar,
                                                                                                           rel=1e-12)


def assert_within_edge(found: api.CriticalGain, gain: str, exact: float) -> None:
    """The generated exact edge lies in the bracket of the engine's search: between the
    last gain decided stable and the first decided unstable (within RTOL), and that
    bracket is narrow."""
    lo, hi = found.to_dict()[gain], found.unstable_at
    assert lo * (1 - RTOL) <= exact <= hi * (1 + RTOL), (lo, exact, hi)
    assert hi - lo <= 1e-4 * hi


@pytest.mark.parametrize("point", _random_drill(3, seed=13) + [dict(PAPER, tau=LOBES[1])],
                         ids=lambda p: f"tau={p['tau']:.4g}")
def test_fstar_exact_equals_the_api_bisection_of_the_exact_method(point):
    found = api.critical_gain("drill", "f", method="exact", **point)
    exact = api.evaluate("drill", "fstar_exact", **point)["fstar_exact"]
    assert_within_edge(found, "f", exact)
    assert found.frequency == pytest.approx(api.evaluate("drill", "fstar_exact", **point)["omega_exact"]
                                               / (2 * math.pi), rel=1e-6)


def _random_robots(n, seed):
    rng = np.random.default_rng(seed)
    return [dict(DRIVE, m1=float(10 ** rng.uniform(-0.5, 1)), k=float(10 ** rng.uniform(3, 4.7)),
                 T=float(10 ** rng.uniform(-3, -1.3)), b=float(rng.choice([0.0, 10 ** rng.uniform(-1, 1)])))
            for _ in range(n)]


@pytest.mark.parametrize("robot", [ROBOT] + _random_robots(2, seed=21), ids=lambda r: f"m1={r['m1']:.3g},k={r['k']:.3g}")
def test_kF_star_exact_equals_the_critical_gain_in_physical_units(robot):
    """`forcestab critical drill kF --method exact m1=... k=... T=...` in V/N equals the generated
    kF_star_exact in C and Python."""
    found = api.critical_gain("drill", "kF", method="exact", **robot)
    assert found.unit == "V/N"
    for backend in ("python", "c"):
        out = api.evaluate("drill", "kF_star_exact", backend=backend, **robot)
        assert_within_edge(found, "kF", out["kF_star_exact"])
        assert out["omega_star"] / (2 * math.pi) == pytest.approx(found.frequency, rel=1e-6)
    assert found.frequency_unit == "Hz"


@pytest.mark.slow
@pytest.mark.parametrize("robot", _random_robots(15, seed=22), ids=lambda r: f"m1={r['m1']:.3g},k={r['k']:.3g}")
def test_kF_star_exact_equals_the_critical_gain_over_random_robots(robot):
    test_kF_star_exact_equals_the_critical_gain_in_physical_units(robot)


def test_the_issue_robot_lag_against_exact():
    """m1 = 2 kg, k = 8e3 N/m, T = 15 ms: the lag formula (25) says 0.237 V/N, the exact delay 0.094 V/N."""
    lag = api.evaluate("drill", "kF_star", **ROBOT)["kF_star"]
    exact = api.evaluate("drill", "kF_star_exact", backend="c", **ROBOT)["kF_star_exact"]
    assert round(lag, 3) == 0.237 and round(exact, 3) == 0.094
    found = api.critical_gain("drill", "kF", method="lag", **ROBOT)
    assert found.critical == pytest.approx(lag, rel=1e-9)
    assert found.exact == pytest.approx(exact, rel=1e-12)
    assert found.error_vs_exact == pytest.approx(lag / exact - 1, rel=1e-9)
    assert found.warning is not None


def _simulated_growth(a0, a1, tau, rate, x0, dt_max=0.02):
    """Ratio of the late to the early amplitude of a DDE simulation over about 3/|rate|."""
    t_end = min(2000.0, 3.0 / abs(rate))
    dt = tau / math.ceil(tau / dt_max)
    xs = physics.simulate_dde(a0, a1, tau, t_end, dt, x0)
    quarter = len(xs) // 4
    return np.abs(xs[-quarter:]).max() / np.abs(xs[:quarter]).max()


@pytest.mark.slow
@pytest.mark.parametrize("point", [dict(PAPER, tau=0.2), dict(alpha=1.0, beta=0.1, mu=1.0, tau=0.8),
                                   dict(PAPER, tau=LOBES[1])], ids=["paper", "damped", "lobe"])
def test_a_dde_simulation_decays_below_and_grows_above_fstar_exact(point):
    params = {k: point[k] for k in ("alpha", "beta", "mu")}
    tau = point["tau"]
    fstar = api.evaluate("drill", "fstar_exact", backend="c", **point)["fstar_exact"]
    for factor, grows in ((0.7, False), (1.4, True)):
        a0, a1 = physics.delay_dimensionless(**params, f=factor * fstar)
        rate = spectral.rightmost(a0, [(a1, tau)], count=2).abscissa
        assert (rate > 0) == grows
        assert (_simulated_growth(a0, a1, tau, rate, [1e-3, 0.0, 0.0]) > 1) == grows, (factor, rate)


# ---------------------------------------------------------------- the search itself

def _form(alpha, beta, mu):
    out = api.evaluate("drill", "gain_delay_form", alpha=alpha, beta=beta, mu=mu)
    column = lambda name: [v for k, v in out.items() if k.startswith(f"{name}[")]  # noqa: E731
    return column("D"), column("N"), column("p"), column("q")


def _brute_force(d, n, tau, lo, hi, points=400001):
    """The smallest positive crossing gain with ω in [lo, hi]: sign changes of Im z on a dense
    grid, each refined by 60 bisection steps (vectorized)."""
    def z(w):
        dv, nv = np.polyval(d[::-1], 1j * w), np.polyval(n[::-1], 1j * w)
        return dv * np.conj(nv) * np.exp(1j * w * tau), np.abs(dv) / np.abs(nv)

    w = np.linspace(lo, hi, points)
    values, _ = z(w)
    change = np.flatnonzero(np.sign(values.imag[:-1]) * np.sign(values.imag[1:]) < 0)
    a, b = w[change], w[change + 1]
    sign_a = np.sign(values.imag[change])
    for _ in range(60):
        mid = 0.5 * (a + b)
        same = np.sign(z(mid)[0].imag) == sign_a
        a, b = np.where(same, mid, a), np.where(same, b, mid)
    at, gains = z(0.5 * (a + b))
    gains = gains[at.real < 0]
    return gains.min() if gains.size else math.inf


@pytest.mark.parametrize("point", _random_drill(30, seed=31), ids=lambda p: f"tau={p['tau']:.4g}")
def test_no_branch_is_missed_against_a_dense_scan_of_the_window(point):
    """A dense scan of the crossing condition over ω in (0, 3 ω_hi] finds no nearer crossing than
    the search, whose frequency lies in the derived window of its own gain."""
    d, n, p, q = _form(point["alpha"], point["beta"], point["mu"])
    _, _, gplus, wplus = gain_delay.nearest_gains(d, n, p, q, point["tau"])
    lo, hi = gain_delay._window(p, q, gplus)
    assert lo <= wplus <= hi
    dense = _brute_force(np.array(d), np.array(n), point["tau"], 1e-4 * hi, 3 * hi)
    assert dense == pytest.approx(gplus, rel=1e-9)


EXTREMES = [(a, b, m, t) for t in (1e-12, 1e-6, 1e3) for a, b, m in ((1e-6, 0.0, 1e-6), (1e6, 0.0, 1e6),
                                                                        (1.0, 10.0, 1e-3), (1e-3, 1e3, 1e3))]


@pytest.mark.slow
@pytest.mark.parametrize("point", EXTREMES, ids=lambda p: f"a={p[0]:g},b={p[1]:g},mu={p[2]:g},tau={p[3]:g}")
def test_extreme_parameters_give_the_edge_or_a_refusal(point):
    """Far outside the papers' values the search either returns the edge (checked by a dense scan of
    the crossing condition and by the exact engine on both sides) or refuses (C: FORCESTAB_EUNDECIDED
    past its bound of evaluations, Python: Undecided; outside the accurate domain of the form: a
    status or ValueError naming it), never another number; C and Python agree."""
    alpha, beta, mu, tau = point
    results = []
    for backend in ("c", "python"):
        try:
            results.append(api.evaluate("drill", "fstar_exact", backend=backend, alpha=alpha, beta=beta, mu=mu,
                                        tau=tau)["fstar_exact"])
        except (ValueError, Undecided) as error:
            assert "did not resolve" in str(error) or "accurate domain" in str(error), error
            results.append(None)
    assert results[0] == results[1]
    if results[0] is None:
        return
    d, n, p, q = _form(alpha, beta, mu)
    lo, hi = gain_delay._window(p, q, results[0])
    assert _brute_force(np.array(d), np.array(n), tau, lo, 3 * hi, points=1000001) == pytest.approx(results[0],
                                                                                                      rel=1e-9)
    for factor, stable in ((0.999, True), (1.001, False)):
        a0, a1 = physics.delay_dimensionless(alpha=alpha, beta=beta, mu=mu, f=factor * results[0])
        found = spectral.rightmost(a0, [(a1, tau)], count=2, right_of=0.0)
        if found.converged:  # (the engine's discretization does not reach tau = 1e3 at small alpha)
            assert (found.abscissa < 0) == stable, factor


@pytest.mark.parametrize("seed", range(8))
def test_the_gain_window_holds_every_frequency_with_a_smaller_gain(seed):
    """Kioustelidis' bounds: every ω with |D(iω)| <= G |N(iω)| lies in the window (numpy roots of p − G² q)."""
    rng = np.random.default_rng(seed)
    point = _random_drill(1, seed=100 + seed)[0]
    d, n, p, q = _form(point["alpha"], point["beta"], point["mu"])
    for level in 10 ** rng.uniform(-1, 3, 5):
        r = np.array(p, float) - level**2 * np.pad(np.array(q, float), (0, len(p) - len(q)))
        roots = np.roots(r[::-1])
        positive = [x.real for x in roots if abs(x.imag) < 1e-9 * abs(x) and x.real > 0]
        window = gain_delay._window(p, q, level)
        if window is None:
            assert not positive
        else:
            assert all(window[0]**2 * (1 - 1e-12) <= x <= window[1]**2 * (1 + 1e-12) for x in positive)


@pytest.mark.parametrize("seed", range(20))
def test_positive_roots_and_hurwitz_equal_numpy(seed):
    rng = np.random.default_rng(seed)
    coeffs = list(rng.normal(size=rng.integers(2, 6)))
    expected = sorted(x.real for x in np.roots(coeffs[::-1]) if abs(x.imag) < 1e-9 and x.real > 0)
    roots = []
    gain_delay._positive_roots(coeffs, roots)
    np.testing.assert_allclose(roots, expected, rtol=1e-9)
    assert gain_delay.hurwitz(coeffs) == bool(np.all(np.roots(coeffs[::-1]).real < 0))


# ---------------------------------------------------------------- delay margins

def _random_margins(n, seed):
    """(alpha, beta, mu, f) with f above the delay-independent bound (a margin exists)."""
    rng = np.random.default_rng(seed)
    points = []
    while len(points) < n:
        p = _random_drill(1, seed=int(rng.integers(1 << 30)))[0]
        del p["tau"]
        f = float(10 ** rng.uniform(-0.5, 1.5))
        if api.evaluate("drill", "tau_margin_exact", f=f, **p)["tau_margin"] < 20:
            points.append({**p, "f": f})
    return points


@pytest.mark.parametrize("backend", ["python", "c"])
@pytest.mark.parametrize("point", _random_margins(4, seed=41), ids=lambda p: f"f={p['f']:.3g}")
def test_tau_margin_exact_is_the_first_delay_edge_of_the_exact_engine(point, backend):
    params = {k: point[k] for k in ("alpha", "beta", "mu")}
    out = api.evaluate("drill", "tau_margin_exact", backend=backend, **point)
    margin = out["tau_margin"]
    for tau in np.linspace(0.0, margin * (1 - 1e-6), 12)[1:]:
        assert _drill_stable(params, point["f"], tau), (point, tau, margin)
    assert not _drill_stable(params, point["f"], margin * (1 + 1e-6))
    found = api.delay_margin("drill", "tau", **point)
    assert found.margin == pytest.approx(margin, rel=RTOL)
    assert found.intervals[0] == (0.0, found.margin)


@pytest.mark.slow
@pytest.mark.parametrize("point", _random_margins(12, seed=42), ids=lambda p: f"f={p['f']:.3g}")
def test_tau_margin_exact_over_the_domain(point):
    test_tau_margin_exact_is_the_first_delay_edge_of_the_exact_engine(point, "c")


def test_delay_intervals_are_the_stable_set_of_the_exact_engine():
    """Stability switches: at alpha = 0.5, beta = 0.1, mu = 0.3, f = 2 the loop is stable for small
    delays, unstable, stable again, and unstable for good; sampled verdicts agree."""
    point = dict(alpha=0.5, beta=0.1, mu=0.3, f=2.0)
    found = api.delay_margin("drill", "tau", **point)
    assert found.checked_up_to == math.inf and len(found.intervals) == 2 and all(found.verified)
    params = {k: point[k] for k in ("alpha", "beta", "mu")}
    for tau in np.linspace(0.05, 6.0, 40):
        inside = any(a < tau < b for a, b in found.intervals)
        assert _drill_stable(params, 2.0, tau) == inside, tau


def test_T_margin_in_physical_units():
    """`forcestab margin drill T kF=...`: seconds, equal to the generated T_margin_exact."""
    robot = {k: v for k, v in ROBOT.items() if k != "T"}
    found = api.delay_margin("drill", "T", kF=0.2, **robot)
    assert found.unit == "s"
    for backend in ("python", "c"):
        assert api.evaluate("drill", "T_margin_exact", backend=backend, kF=0.2, **robot)["T_margin"] == \
            pytest.approx(found.margin, rel=RTOL)
    below = api.stability("drill", method="exact", kF=0.2, T=0.99 * found.margin, **robot)
    above = api.stability("drill", method="exact", kF=0.2, T=1.01 * found.margin, **robot)
    assert below.stable and not above.stable


def test_a_dde_simulation_decays_below_and_grows_above_the_delay_margin():
    params, f = dict(alpha=0.5, beta=0.1, mu=0.3), 2.0
    margin = api.evaluate("drill", "tau_margin_exact", f=f, **params)["tau_margin"]
    a0, a1 = physics.delay_dimensionless(**params, f=f)
    for factor, grows in ((0.8, False), (1.2, True)):
        tau = factor * margin
        rate = spectral.rightmost(a0, [(a1, tau)], count=2).abscissa
        assert (_simulated_growth(a0, a1, tau, rate, [1e-3, 0.0, 0.0]) > 1) == grows


def test_below_the_smallest_crossing_gain_every_delay_is_stable():
    point = dict(alpha=0.5, beta=0.1, mu=0.3, f=0.3)
    assert api.evaluate("drill", "tau_margin_exact", **point)["tau_margin"] == math.inf
    found = api.delay_margin("drill", "tau", **point)
    assert found.margin == math.inf and found.intervals == [(0.0, math.inf)]


# ---------------------------------------------------------------- two-DOF

def _two_dof_stable(P, tau, **phys) -> bool:
    a0, a1 = tdp.first_order(P, **phys)
    found = spectral.rightmost(a0, [(a1, tau)], count=2, right_of=0.0)
    assert found.converged, found.reason
    return found.abscissa < 0


def _random_two_dof(n, seed, longest=0.1):
    rng = np.random.default_rng(seed)
    return [dict(tau=float(10 ** rng.uniform(-3, math.log10(longest))), m=float(5 * 10 ** rng.uniform(-0.3, 0.3)),
                 M=float(100 * 10 ** rng.uniform(-0.3, 0.3)), k=float(5e5 * 10 ** rng.uniform(-0.3, 0.3)),
                 ks=float(1e6 * 10 ** rng.uniform(-0.3, 0.3))) for _ in range(n)]


def _check_stable_P(point):
    phys = {k: point[k] for k in ("m", "M", "k", "ks")}
    out = {b: api.evaluate("two_dof_delay", "stable_P_exact", backend=b, **point) for b in ("python", "c")}
    assert out["python"] == pytest.approx(out["c"], rel=1e-12)
    lo, hi = out["c"]["P_lo"], out["c"]["P_hi"]
    tau = point["tau"]
    if lo == hi:
        assert lo == 1.0
        assert not _two_dof_stable(1 - 1e-3, tau, **phys) and not _two_dof_stable(1 + 1e-3, tau, **phys)
        return
    assert lo == 1.0 or hi == 1.0
    for P in np.linspace(lo, hi, 9)[1:-1]:
        assert _two_dof_stable(P, tau, **phys), (point, P)
    edge = hi if lo == 1.0 else lo
    outside = edge * (1 + 1e-6) if lo == 1.0 else edge - 1e-6 * max(1.0, abs(edge))
    assert not _two_dof_stable(outside, tau, **phys)
    intervals = api.stable_intervals("two_dof_delay", "P", -1.0, 3.0, **point)
    assert intervals.intervals == [pytest.approx((lo, hi), rel=1e-9)]


@pytest.mark.parametrize("point", _random_two_dof(6, seed=51) + [dict(tdp.PAPER, tau=0.0482), dict(tdp.PAPER, tau=0.0878)],
                         ids=lambda p: f"tau={p['tau']:.4g}")
def test_stable_P_exact_is_the_stable_interval_of_the_exact_engine(point):
    """At the delay, P_lo < P < P_hi is stable (exact engine on the physics), just outside is
    not, and there is no other stable interval of P in (-1, 3)."""
    _check_stable_P(point)


@pytest.mark.slow
@pytest.mark.parametrize("point", _random_two_dof(18, seed=52, longest=0.3), ids=lambda p: f"tau={p['tau']:.4g}")
def test_stable_P_exact_over_the_domain(point):
    _check_stable_P(point)


@pytest.mark.slow
def test_a_dde_simulation_decays_inside_and_grows_outside_stable_P_exact():
    """tau = 87.8 ms: stable for 1 < P < P_hi = 1.5916; simulated inside (P = 1.45) and beyond (1.75)."""
    edge = api.evaluate("two_dof_delay", "stable_P_exact", backend="c", tau=0.0878)["P_hi"]
    for P, grows in ((0.9 * edge, False), (1.1 * edge, True)):
        a0, a1 = tdp.first_order(P, **tdp.PAPER)
        rate = spectral.rightmost(a0, [(a1, 0.0878)], count=2).abscissa
        assert (rate > 0) == grows
        assert (_simulated_growth(a0, a1, 0.0878, rate, [1e-6, 0.0, 0.0, 0.0], dt_max=5e-5) > 1) == grows, P


def test_two_dof_delay_margin_bands():
    """At P = 0.5 the loop is stable in bands of the delay (3.2), the first from 0; a DDE simulation agrees."""
    found = api.delay_margin("two_dof_delay", "tau", P=0.5)
    assert found.margin == pytest.approx(0.005641, rel=1e-3)
    assert found.checked_up_to == math.inf
    for a, b in found.intervals:
        assert _two_dof_stable(0.5, 0.5 * (a + b), **tdp.PAPER)
    a0, a1 = tdp.first_order(0.5, **tdp.PAPER)
    for tau, grows in ((0.7 * found.margin, False), (1.3 * found.margin, True)):
        rate = spectral.rightmost(a0, [(a1, tau)], count=2).abscissa
        assert (rate > 0) == grows
        assert (_simulated_growth(a0, a1, tau, rate, [1e-6, 0.0, 0.0, 0.0], dt_max=5e-5) > 1) == grows


# ---------------------------------------------------------------- CasADi: the implicit function

FD_STEP = 1e-6


def _fd(model, function, output, name, point):
    h = FD_STEP * max(1.0, abs(point[name]))
    up = api.evaluate(model, function, backend="c", **{**point, name: point[name] + h})[output]
    down = api.evaluate(model, function, backend="c", **{**point, name: point[name] - h})[output]
    return (up - down) / (2 * h)


@pytest.mark.parametrize("function, output, point, names", [
    ("fstar_exact", "fstar_exact", dict(PAPER, tau=0.2), ("tau", "alpha", "mu")),
    ("fstar_exact", "fstar_exact", dict(alpha=1.0, beta=0.1, mu=1.0, tau=0.8), ("tau", "alpha", "beta")),
    ("tau_margin_exact", "tau_margin", dict(alpha=0.5, beta=0.1, mu=0.3, f=2.0), ("f", "alpha")),
    ("kF_star_exact", "kF_star_exact", ROBOT, ("T", "k", "m1")),
])
def test_casadi_sensitivities_of_the_exact_boundary_equal_finite_differences_of_the_c(function, output, point, names):
    ad = api.evaluate("drill", function, backend="casadi", sensitivities=True, **point)
    py = api.evaluate("drill", function, **point)
    assert ad[output] == pytest.approx(py[output], rel=1e-12)
    for name in names:
        assert ad[f"d{output}_d{name}"] == pytest.approx(_fd("drill", function, output, name, point), rel=1e-5,
                                                         abs=1e-9), name


# ---------------------------------------------------------------- defaults, units, trust

def test_the_default_method_is_the_exact_one():
    assert api.stability("drill", **dict(PAPER, f=0.89, tau=0.533)).method == "exact"
    assert api.stability("two_dof_delay", tau=0.087, P=1.4).method == "exact"
    assert api.stability("act_and_wait", alpha=0.05, zeta=1.57, P=3.0, K=2).method == "jury"


def test_stability_in_physical_units_equals_the_dimensionless_call():
    dimensional = api.stability("drill", kF=0.09, **ROBOT)
    dimensionless = api.stability("drill", **dimensional.dimensionless)
    assert dimensional.stable == dimensionless.stable is True
    rate = dimensional.dimensionless["tau"] / ROBOT["T"]
    assert dimensional.abscissa == pytest.approx(dimensionless.abscissa * rate, rel=1e-9)
    assert dimensional.root_unit == "1/s"


def test_stable_intervals_in_physical_units_end_at_kF_star_exact():
    found = api.stable_intervals("drill", "kF", 0.0, 0.5, **ROBOT)
    exact = api.evaluate("drill", "kF_star_exact", **ROBOT)["kF_star_exact"]
    assert found[0][0] == 0.0 and found[0][1] == pytest.approx(exact, rel=RTOL)
    lag = api.stable_intervals("drill", "kF", 0.0, 0.5, method="lag", samples=201, **ROBOT)
    assert lag.error_vs_exact == pytest.approx(lag[0][1] / exact - 1, rel=1e-6)
    assert lag.warning is not None


def test_an_approximate_verdict_carries_the_exact_one():
    result = api.stability("drill", method="lag", kF=0.15, **ROBOT)
    assert result.stable is True and result.exact["stable"] is False
    assert result.agrees_with_exact is False and result.warning is not None


def test_mixed_and_incomplete_physical_calls_are_refused():
    with pytest.raises(ValueError, match="alpha"):
        api.stability("drill", alpha=0.5, kF=0.1, **ROBOT)
    with pytest.raises(ValueError, match="M2"):
        api.stability("drill", kF=0.1, **{k: v for k, v in ROBOT.items() if k != "M2"})
    with pytest.raises(ValueError, match="kF"):
        api.critical_gain("drill", "kF", kF=0.1, **ROBOT)


def _cli(*args):
    from conftest import ROOT, run_cli
    return run_cli(*args, cwd=ROOT)


def test_cli_critical_and_margin_in_physical_units():
    """`forcestab critical drill kF --method exact m1=2 k=8e3 T=0.015 ...` prints the gain in V/N;
    `forcestab margin drill T kF=0.1 ...` the delay margin in s; a bad pairing exits 2 naming it."""
    pairs = [f"{k}={v!r}" for k, v in ROBOT.items()]
    done = _cli("critical", "drill", "kF", "--method", "exact", *pairs)
    assert done.returncode == 0, done.stderr
    lines = dict(line.split(" = ", 1) for line in done.stdout.splitlines())
    edge = 0.09439415539675  # the crossing condition solved independently (issue 26), right to 1e-10
    assert lines["unit"] == "V/N" and float(lines["kF"]) <= edge * (1 + 1e-9) <= float(lines["unstable_at"]) * (1 + 2e-9)
    import json
    done = _cli("margin", "drill", "T", "kF=0.1", *[p for p in pairs if not p.startswith("T=")], "--json")
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert out["unit"] == "s" and out["T"] == pytest.approx(0.00994395, rel=1e-6)
    bad = _cli("critical", "drill", "kF", "alpha=1", *pairs)
    assert bad.returncode == 2 and "alpha" in bad.stderr and bad.stderr.count("\n") == 1
