"""Edges of exact-delay sweeps proven as values (derive.edge_proof): the enclosure of a
critical gain, a stable interval's edge or a delay margin holds the 50-digit solution
(mpmath findroot) of the crossing pair Re/Im det Δ(iω; g) = 0, the matrices being the
generated Python evaluated in mpmath at 50 digits, and is no wider than 1e-12 relative;
a tangency keeps the verdicts' band and says why."""
import importlib.util
import math
import random

import mpmath
import pytest

from derive import api, duals, edge_proof, runtime

DPS = 50


def _mp_module(model: str):
    """The generated Python module of ``model`` with its helpers in mpmath (every input an
    mpf, every operation at 50 digits; the literals of the matrices are integers or halves)."""
    path = runtime.folder(model) / "python" / f"{model}.py"
    spec = importlib.util.spec_from_file_location(f"_mp_{model}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module._check = lambda name, x, *_: x
    module._sqrt, module._exp, module._div = mpmath.sqrt, mpmath.exp, lambda a, b: a / b
    module._pow, module._sinh, module._cosh = lambda a, b: a ** b, mpmath.sinh, mpmath.cosh
    module.math = mpmath
    return module


def _crossing(model: str, function: str, inputs: dict, swept: str, delays: list[str], omega, t):
    """(ω, t) solving Re/Im det(iωI − A0 − Σ A_i e^{−iωτ_i}) = 0 at 50 digits, from (omega, t)."""
    module = _mp_module(model)
    fn = getattr(module, function)
    with mpmath.workdps(DPS):
        fixed = {k: mpmath.mpf(v) for k, v in inputs.items()}

        def det(w, g):
            given = {**fixed, swept: g}
            names = fn.__code__.co_varnames[:fn.__code__.co_argcount]
            out = fn(**{n: given[n] for n in names})
            mats = [mpmath.matrix([list(r) for r in out[k]]) for k in sorted(out)]
            lam = mpmath.mpc(0, w)
            d = lam * mpmath.eye(mats[0].rows) - mats[0]
            for a, tau in zip(mats[1:], delays):
                d -= a * mpmath.exp(-lam * (g if tau == swept else fixed[tau]))
            return mpmath.det(d)

        w, g = mpmath.findroot(lambda w, g: (mpmath.re(det(w, g)), mpmath.im(det(w, g))),
                               (mpmath.mpf(omega), mpmath.mpf(t)), tol=mpmath.mpf(10) ** (-40))
        assert abs(det(w, g)) < mpmath.mpf(10) ** -30
        return w, g


def _assert_holds(lo: float, hi: float, truth) -> None:
    assert mpmath.mpf(lo) <= truth <= mpmath.mpf(hi)
    assert (hi - lo) / abs(float(truth)) <= 1e-12


def test_the_drill_critical_gain_holds_the_50_digit_crossing():
    params = dict(alpha=0.5, beta=0.1, mu=0.3, tau=1.0)
    found = api.critical_gain("drill", "f", method="exact", **params)
    assert found.proof.startswith("crossing det Delta") and "transversal" in found.proof
    lo, hi = found.enclosure
    assert lo <= found.critical <= hi
    omega, truth = _crossing("drill", "dde_matrices", params, "f", ["tau"], found.critical_root[1], found.critical)
    _assert_holds(lo, hi, truth)
    assert found.confirmed_stable_at < lo <= hi < found.unstable_at


def _tangent(bits, t):
    """A0(t) = [[−(t − 1)², 1], [−1, −(t − 1)²]], no delayed term: the roots −(t − 1)² ± i touch
    the axis at t = 1 and go back (a tangency)."""
    s = (duals.Dual(t, 1) - 1) ** 2
    return [[[-s, duals.Dual(1)], [duals.Dual(-1), -s]], [[duals.Dual(0)] * 2] * 2]


def test_a_tangency_is_not_proven_and_says_why():
    found, why = edge_proof.prove(_tangent, [(1.0, False)], 1.0, 1.0 + 1e-9)
    assert found is None and why


def test_a_transversal_crossing_of_the_same_form_is_proven():
    """A0(t) = [[t − 1, 1], [−1, t − 1]]: the pair t − 1 ± i crosses at t = 1 with speed 1."""
    def crossing(bits, t):
        s = duals.Dual(t, 1) - 1
        return [[[s, duals.Dual(1)], [duals.Dual(-1), s]], [[duals.Dual(0)] * 2] * 2]
    found, _ = edge_proof.prove(crossing, [(1.0, False)], 1.0 + 1e-9, 1.0 - 1e-9)
    assert found.lo <= 1.0 <= found.hi and found.hi - found.lo <= 1e-12
    assert found.transversal and found.rate_lo <= 1.0 <= found.rate_hi


def _log_uniform(rng, lo, hi):
    return math.exp(rng.uniform(math.log(lo), math.log(hi)))


@pytest.mark.slow  # a dozen critical gains by the exact delay engine's search
@pytest.mark.parametrize("seed", range(6))
def test_seeded_drill_critical_gains_hold_the_50_digit_crossing(seed):
    rng = random.Random(seed)
    params = dict(alpha=_log_uniform(rng, 0.05, 5), beta=rng.choice([0.0, _log_uniform(rng, 0.01, 3)]),
                  mu=_log_uniform(rng, 0.05, 5), tau=_log_uniform(rng, 0.05, 5))
    found = api.critical_gain("drill", "f", method="exact", **params)
    assert found.proof.startswith("crossing det Delta"), found.proof
    omega, truth = _crossing("drill", "dde_matrices", params, "f", ["tau"], found.critical_root[1], found.critical)
    _assert_holds(*found.enclosure, truth)


ROBOT = dict(m1=2, k=8e3, T=0.015, b=0, JG=1.14e-6, r=0.057, j=350, Mp=0.0147, Mn=0.0049, phi_n=628, Un=27, M2=0.5)


@pytest.mark.slow  # the README robot by the exact engine's search, the CLI beside it
def test_the_readme_robot_prints_the_proven_edge_and_agrees_with_kF_star_exact():
    from conftest import run_cli
    found = api.critical_gain("drill", "kF", method="exact", **ROBOT)
    exact = api.evaluate("drill", "kF_star_exact", **ROBOT)["kF_star_exact"]
    lo, hi = found.enclosure
    assert (hi - lo) / found.critical <= 1e-12
    assert abs(exact - found.critical) <= 1e-9 * found.critical  # kF_star_exact's declared accuracy
    printed = run_cli("critical", "drill", "kF", "--method", "exact", *(f"{k}={v}" for k, v in ROBOT.items()))
    assert f"kF = {found.critical!r}" in printed.stdout and "proven unique" in printed.stdout


@pytest.mark.slow  # the cooperating exact engine's confirmation at the crossing function's edge
@pytest.mark.parametrize("seed", range(3))
def test_seeded_cooperating_critical_gains_hold_the_50_digit_crossing(seed):
    rng = random.Random(100 + seed)
    lag = dict(alpha=1.356, mu=1.489, f=0.563, v=2.230, tau=0.4296)  # the paper's point, each within a factor 1.3
    params = {"beta": 0.0, **{k: v * _log_uniform(rng, 1 / 1.3, 1.3) for k, v in lag.items()}}
    found = api.critical_gain("cooperating", "s", method="exact", **params)
    assert found.proof.startswith("crossing det Delta"), found.proof
    omega, truth = _crossing("cooperating", "dde_matrices", params, "s", ["tau"], found.critical_root[1],
                             found.critical)
    _assert_holds(*found.enclosure, truth)


@pytest.mark.slow  # stable intervals of P by the exact delay engine
@pytest.mark.parametrize("seed", range(3))
def test_seeded_two_dof_delay_interval_edges_hold_the_50_digit_crossing(seed):
    rng = random.Random(200 + seed)
    params = dict(m=_log_uniform(rng, 1, 2000), M=_log_uniform(rng, 0.5, 100), k=_log_uniform(rng, 1e3, 1e5),
                  ks=_log_uniform(rng, 1e5, 1e8), tau=_log_uniform(rng, 1e-3, 2e-2))
    found = api.stable_intervals("two_dof_delay", "P", -2.0, 20.0, method="exact", samples=201, **params)
    proven = [(e, p) for e, p in zip(found.enclosures or [], found.proofs or []) if p.startswith("crossing")]
    assert proven, found
    for (lo, hi), _ in proven:
        edge = next(x for a, b in found.intervals for x in (a, b) if lo <= x <= hi)
        omega = abs(api.stability("two_dof_delay", method="exact", P=hi, **params).roots[0][1])
        _, truth = _crossing("two_dof_delay", "dde_matrices", params, "P", ["tau"], omega, edge)
        _assert_holds(lo, hi, truth)


def test_the_drill_delay_margin_holds_the_50_digit_crossing():
    params = dict(alpha=0.5, beta=0.1, mu=0.3, f=3.0)
    found = api.delay_margin("drill", "tau", method="exact", **params)
    assert found.proof.startswith("crossing det Delta")
    lo, hi = found.enclosure
    assert lo <= found.margin <= hi and found.intervals[0] == (0.0, found.margin)
    omega = 2 * math.pi * found.frequency
    _, truth = _crossing("drill", "dde_matrices", params, "tau", ["tau"], omega, found.margin)
    _assert_holds(lo, hi, truth)


@pytest.mark.slow  # the cooperating delay margin by the exact engine's search
def test_the_cooperating_delay_margin_by_the_search_holds_the_50_digit_crossing():
    params = dict(alpha=1.356, beta=0.0, mu=1.489, f=0.563, v=2.230, s=5.0)
    found = api.delay_margin("cooperating", "tau", method="exact", **params)
    assert found.proof.startswith("crossing det Delta")
    omega = 2 * math.pi * found.frequency
    _, truth = _crossing("cooperating", "dde_matrices", params, "tau", ["tau"], omega, found.margin)
    _assert_holds(*found.enclosure, truth)


@pytest.mark.slow  # critical kp1 and the delay margin T1 of two different manipulators by the exact engine
def test_cooperating_unequal_edges_hold_the_50_digit_crossing():
    from test_cooperating import unequal_points, without
    point = next(unequal_points(1, seed=15))
    found = api.critical_gain("cooperating", "kp1", method="exact_unequal", **without(point, "kp1"))
    assert found.proof.startswith("crossing det Delta"), found.proof
    _, truth = _crossing("cooperating", "dde_matrices_unequal", without(point, "kp1"), "kp1", ["T1", "T2"],
                         2 * math.pi * found.frequency, found.critical)
    _assert_holds(*found.enclosure, truth)
    margin = api.delay_margin("cooperating", "T1", method="exact_unequal", **without(point, "T1"))
    assert margin.proof.startswith("crossing det Delta"), margin.proof
    _, truth = _crossing("cooperating", "dde_matrices_unequal", without(point, "T1"), "T1", ["T1", "T2"],
                         2 * math.pi * margin.frequency, margin.margin)
    _assert_holds(*margin.enclosure, truth)
