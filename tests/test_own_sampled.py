"""A sampled own loop (issue 22): the PI force loop of examples/force_pi_sampled.py on a
digital controller with zero-order hold and a one-step computation delay, generated from
its model file; its critical gain (the bracket and the edge kp_star solved in it) against an
independent reference: the map of one period
written out here (state x, x', the sum of past errors, u(j−1)), the hold by mpmath.expm of
the augmented matrix, the spectral radius at 50 digits, bisection on it. Compared with the
continuous loop of examples/force_pi.py (how much gain the sampling costs)."""
from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp
from conftest import ROOT

from derive import api, runtime
from derive.symbolic.declarations import ModelSpec, Parameter
from derive.symbolic.sampled import sampled_model
from derive.symbolic.transfer import tf

EXAMPLES = ROOT / "examples"


def reference_map(m, c, k, Ti, kp, h):
    """The sampled PI loop on (x, x', sum of past errors, u(j−1)): x(j+1) = A_d x + B_d u(j−1),
    u(j) = kp (e(j) + h/Ti (sigma(j) + e(j))), e = −k x, A_d, B_d from e^{[[A, B], [0, 0]] h}."""
    hold = mp.expm(mp.matrix([[0, 1, 0], [-k / m, -c / m, 1 / m], [0, 0, 0]]) * h)
    phi = mp.zeros(4, 4)
    for i in range(2):
        for j in range(2):
            phi[i, j] = hold[i, j]
        phi[i, 3] = hold[i, 2]
    phi[2, 0], phi[2, 2] = -k, 1
    phi[3, 0], phi[3, 2] = -kp * (1 + h / Ti) * k, kp * h / Ti
    return phi


def reference_critical_gain(m, c, k, Ti, h, lo=1e-4, top=10.0, grid=40):
    """The first kp > lo at which the 50-digit spectral radius reaches 1 (log grid, then bisection)."""
    with mp.workdps(50):
        args = [mp.mpf(x) for x in (m, c, k, Ti)]

        def excess(kp):
            return max(abs(v) for v in mp.eig(reference_map(*args, kp, mp.mpf(h)))[0]) - 1

        assert excess(mp.mpf(lo)) < 0
        previous = mp.mpf(lo)
        for i in range(1, grid + 1):
            kp = mp.mpf(lo) * (mp.mpf(top) / lo) ** (mp.mpf(i) / grid)
            if excess(kp) >= 0:
                a, b = previous, kp
                for _ in range(60):
                    mid = (a + b) / 2
                    a, b = (mid, b) if excess(mid) < 0 else (a, mid)
                return float(a)
            previous = kp
    return math.inf


# ---------------------------------------------------------------- the front door's refusals (fast)

def _spec(*names):
    return ModelSpec("loop", "x", "x", tuple(Parameter(n, n, domain="nonnegative" if n == "g" else "positive")
                                            for n in names))


def test_the_sampled_front_door_refuses_what_it_cannot_do_with_the_reason():
    spec = _spec("a", "g", "h")
    a, g = spec.symbols("a", "g")
    with pytest.raises(ValueError, match="order 1 and 2; this plant has 3 states"):
        sampled_model(spec, tf([1], [1, a, a, a]), tf([g], [1]), "g", "h")
    with pytest.raises(ValueError, match="must be proper"):
        sampled_model(spec, tf([1], [1, a]), tf([g, g], [1]), "g", "h")
    with pytest.raises(ValueError, match="integer >= 0"):
        sampled_model(spec, tf([1], [1, a]), tf([g], [1]), "g", "h", steps=-1)
    with pytest.raises(ValueError, match="times a polynomial free of g"):
        sampled_model(spec, tf([1], [1, a]), tf([g**2], [1]), "g", "h")


def test_a_first_order_sampled_loop_matches_its_closed_form():
    """y' = −a y + u under u(j) = −g y(j) with no delay: the one multiplier is
    e^{−ah} − g (1 − e^{−ah})/a (the hold by hand)."""
    spec = _spec("a", "g", "h")
    a, g, h = spec.symbols("a", "g", "h")
    derivation = sampled_model(spec, tf([1], [1, a]), tf([g], [1]), "g", "h", steps=0)
    assert all(c.holds for c in derivation.certificates)
    phi = derivation.function("map_matrix").outputs[0].expr
    subs = dict(derivation.function("map_matrix").definitions)
    value = phi[0, 0].subs(subs).subs({a: 2, g: 3, h: sp.Rational(1, 10)})
    expected = sp.exp(-sp.Rational(1, 5)) - 3 * (1 - sp.exp(-sp.Rational(1, 5))) / 2
    assert abs(float(value - expected)) < 1e-15


# ---------------------------------------------------------------- generated (build tier)

PLANTS = [dict(m=2.0, c=40.0, k=1e5, Ti=0.02), dict(m=0.5, c=5.0, k=2e6, Ti=0.005),
          dict(m=1.0, c=3000.0, k=1e6, Ti=0.01)]  # the last overdamped
PERIODS = (2.5e-4, 1e-3)


@pytest.fixture(scope="module")
def folders(own_models):
    out = own_models.folders("force_pi_sampled", "force_pi")
    runtime.use(*out.values())
    yield out
    runtime._EXTRA.clear()
    runtime.clear()


@pytest.mark.build
@pytest.mark.parametrize("plant", PLANTS)
def test_the_sampled_critical_gain_brackets_the_50_digit_reference(folders, plant):
    for h in PERIODS:
        reference = reference_critical_gain(**plant, h=h)
        for backend in ("python", "c"):
            got = api.evaluate("force_pi_sampled", "kp_max_sampled", backend=backend, **plant, h=h)
            assert got["kp_max"] <= reference <= got["kp_unstable"], (backend, h, got, reference)
            assert got["kp_unstable"] - got["kp_max"] <= 1e-4 * reference
            assert got["kp_max"] <= got["kp_star"] <= got["kp_unstable"]
            assert abs(got["kp_star"] / reference - 1) < 1e-12, (backend, h, got["kp_star"], reference)
        assert api.stability("force_pi_sampled", **plant, h=h, kp=0.95 * reference).stable is True
        assert api.stability("force_pi_sampled", **plant, h=h, kp=1.05 * reference).stable is False


@pytest.mark.build
def test_the_sampled_edge_at_the_longest_period_is_the_50_digit_reference(folders):
    """The solved edge kp_star at the longest period of the accurate domain, h = 1e-2 (the verdict
    at the search's lower end kp = 1e-4 is undecided at h = 1e-4 and below for this plant: no bracket)."""
    plant, h = PLANTS[0], 1e-2
    reference = reference_critical_gain(**plant, h=h)
    for backend in ("python", "c"):
        got = api.evaluate("force_pi_sampled", "kp_max_sampled", backend=backend, **plant, h=h)
        assert abs(got["kp_star"] / reference - 1) < 1e-11, (backend, got["kp_star"], reference)


@pytest.mark.build
def test_the_map_in_every_backend_is_the_reference_map(folders):
    plant, h, kp = PLANTS[0], 1e-3, 0.1
    with mp.workdps(50):
        expected = np.array(reference_map(*[mp.mpf(plant[n]) for n in ("m", "c", "k", "Ti")], mp.mpf(kp),
                                          mp.mpf(h)).tolist(), float)
    for backend in ("python", "c", "casadi"):
        got = api.evaluate("force_pi_sampled", "map_matrix", backend=backend, **plant, kp=kp, h=h)
        phi = np.array([[got[f"Phi[{i},{j}]"] for j in range(4)] for i in range(4)])
        # the state order differs (the generated map holds the PI state as c(j) of its realization);
        # the multipliers do not
        assert np.allclose(np.sort_complex(np.linalg.eigvals(phi)), np.sort_complex(np.linalg.eigvals(expected)),
                           rtol=1e-9, atol=1e-12), backend


@pytest.mark.build
def test_sampling_costs_gain_against_the_continuous_loop(folders):
    """The sampled loop with a one-step delay sits close to the continuous loop with the
    delay 1.5 h (the hold's half period plus the computation step), well below the one with h."""
    plant, h = PLANTS[0], 1e-3
    sampled = api.evaluate("force_pi_sampled", "kp_max_sampled", **plant, h=h)["kp_max"]
    same = api.evaluate("force_pi", "kp_star_exact", **plant, T=h)["kp_star"]
    shifted = api.evaluate("force_pi", "kp_star_exact", **plant, T=1.5 * h)["kp_star"]
    assert sampled < shifted < same and abs(sampled / shifted - 1) < 0.05 and sampled / same < 0.85


@pytest.mark.build
def test_the_report_certifies_the_map_is_the_loop(folders):
    report = (folders["force_pi_sampled"] / "report" / "force_pi_sampled.md").read_text()
    assert "det(z I - Phi) is z^d det(z I - A_d) Kd(z)" in report
