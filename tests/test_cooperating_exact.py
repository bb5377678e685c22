"""The exact edge of the cooperating manipulators' position gain (affine gain-delay factors,
derive.gain_delay): the generated sstar_exact / kp_star_exact against the exact delay engine,
the lag edge as tau -> 0, the gain window of an affine form, and critical_gain(method="exact")
on s, whose search from s = 1e-12 is undecided (free translation: a root at 0)."""
import math
import random

import numpy as np
import pytest

from derive import api, gain_delay, runtime, spectral

FUNCTIONS = runtime.manifest().models["cooperating"].functions


def _log_uniform(rng, lo, hi):
    return math.exp(rng.uniform(math.log(lo), math.log(hi)))


def _points(seed, count):
    rng = random.Random(seed)
    return [dict(alpha=_log_uniform(rng, 0.05, 3.0), beta=rng.choice([0.0, _log_uniform(rng, 0.01, 1.0)]),
                 mu=_log_uniform(rng, 0.05, 3.0), f=rng.choice([0.0, _log_uniform(rng, 0.01, 10.0)]),
                 v=rng.choice([0.0, _log_uniform(rng, 0.01, 10.0)]), tau=_log_uniform(rng, 0.01, 3.0))
            for _ in range(count)]


def _rightmost(point, s):
    """Real part of the rightmost root of the exact delay system (None: not converged)."""
    values = {k: v for k, v in dict(point, s=s).items() if k != "tau"}
    out = runtime.call("cooperating", FUNCTIONS["dde_matrices"], "python", values, flatten=False)
    a0, a1 = np.array(out["A0"], float), np.array(out["A1"], float)
    spectrum = spectral.rightmost(a0, [(a1, point["tau"])], count=4)
    return float(spectrum.roots[0].real) if spectrum.converged else None


@pytest.mark.parametrize("seed", range(3))
def test_sstar_exact_is_the_edge_of_the_exact_engine(seed):
    decided = 0
    for point in _points(seed, 5):
        edge = runtime.call("cooperating", FUNCTIONS["sstar_exact"], "python", point)["sstar_exact"]
        c = runtime.call("cooperating", FUNCTIONS["sstar_exact"], "c", point)["sstar_exact"]
        assert c == pytest.approx(edge, rel=1e-12, abs=0.0)
        if edge == 0.0:
            below, above = None, _rightmost(point, 1e-6)
            if above is not None:
                assert above > 0.0, point
                decided += 1
            continue
        below, above = _rightmost(point, edge * (1 - 1e-5)), _rightmost(point, edge * (1 + 1e-5))
        if below is not None and above is not None:
            assert below < 0.0 < above, (point, edge, below, above)
            decided += 1
    assert decided >= 3


def test_sstar_exact_tends_to_the_lag_edge_as_tau_vanishes():
    point = dict(alpha=0.5, mu=0.5, f=0.5, v=0.5)
    for tau in (1e-3, 1e-2):
        exact = runtime.call("cooperating", FUNCTIONS["sstar_exact"], "c", dict(point, beta=0.0, tau=tau))["sstar_exact"]
        lag = runtime.call("cooperating", FUNCTIONS["sstar"], "python", dict(point, tau=tau))["sstar"]
        assert abs(exact / lag - 1.0) < 5.0 * tau, (tau, exact, lag)


def test_kp_star_exact_is_sstar_exact_in_the_table_units():
    table = dict(C1=2.64e-3, C2=6e-5, rho=2.94e-4, J=6.96e-6, k=1e5, M0=10.0, b=0.0, kV=10.0, kF=1e-3, T=0.01)
    groups = runtime.call("cooperating", FUNCTIONS["dimensionless"], "python", dict(table, kp=1.0))
    point = {g: groups[g] for g in ("alpha", "beta", "mu", "f", "v", "tau")}
    s = runtime.call("cooperating", FUNCTIONS["sstar_exact"], "python", point)["sstar_exact"]
    kp = runtime.call("cooperating", FUNCTIONS["kp_star_exact"], "c", table)["kp_star_exact"]
    assert kp * groups["s"] == pytest.approx(s, rel=1e-12)


@pytest.mark.parametrize("seed", range(20))
def test_the_affine_window_holds_every_frequency_with_a_smaller_gain(seed):
    """|D| <= |R| + G |N| on a dense grid only inside the window of level G (the bound of the docstring)."""
    rng = np.random.default_rng(seed)
    d = list(rng.uniform(0.1, 2.0, 5))
    r, n = list(rng.normal(size=4)), list(rng.normal(size=3))

    def squared(c, w):
        return abs(np.polyval(c[::-1], 1j * w))**2

    def in_x(c):
        x = np.polynomial.Polynomial(c)(np.polynomial.Polynomial([0, 1j]))
        sq = (x * np.polynomial.Polynomial(np.conj(x.coef))).coef.real
        return [float(sq[2 * k]) for k in range((len(sq) + 1) // 2)]

    level = float(rng.uniform(0.1, 10.0))
    lo, hi = gain_delay._window(in_x(d), in_x(n), level, in_x(r))
    w = np.geomspace(1e-3, 1e3, 20001)
    inside = np.sqrt(squared(d, w)) <= np.sqrt(squared(r, w)) + level * np.sqrt(squared(n, w))
    assert np.all((w[inside] >= lo) & (w[inside] <= hi))


def test_critical_gain_exact_on_s_uses_the_exact_edge():
    point = dict(alpha=0.5, beta=0.1, mu=0.5, f=0.5, v=0.5, tau=0.2)
    result = api.critical_gain("cooperating", "s", method="exact", **point)
    edge = runtime.call("cooperating", FUNCTIONS["sstar_exact"], "python", point)["sstar_exact"]
    assert abs(result.critical - edge) <= 1e-9 * edge  # the proven crossing (derive.edge_proof); sstar_exact to 1e-9
    assert result.proof.startswith("crossing det Delta")
    assert result.unstable_at > edge > result.confirmed_stable_at
    lag = api.critical_gain("cooperating", "s", method="lag", **point)
    assert lag.exact == edge


def test_stable_intervals_exact_from_next_to_zero_use_the_exact_edge():
    """Down to s = 1e-9 the engine's verdicts are undecided (a root near 0: the free translation);
    the generated exact edge, confirmed by the engine, certifies (0, s*) stable."""
    point = dict(alpha=0.5, beta=0.0, mu=0.5, f=0.5, v=0.5, tau=0.2)
    edge = runtime.call("cooperating", FUNCTIONS["sstar_exact"], "python", point)["sstar_exact"]
    (interval,) = api.stable_intervals("cooperating", "s", 1e-9, 10.0, method="exact", samples=201, **point)
    assert interval[0] == 1e-9 and math.isclose(interval[1], edge, rel_tol=1e-6)


def test_no_stable_s_next_to_zero_is_an_error():
    point = dict(alpha=0.1276, beta=0.7772, mu=0.0567, f=0.0, v=6.5682, tau=0.5018)
    assert runtime.call("cooperating", FUNCTIONS["sstar_exact"], "python", point)["sstar_exact"] == 0.0
    assert _rightmost(point, 1e-6) > 0.0
    with pytest.raises(ValueError, match="unstable at"):
        api.critical_gain("cooperating", "s", method="exact", **point)
