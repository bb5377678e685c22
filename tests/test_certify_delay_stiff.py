"""The certified exact-delay verdict at stiff points (derive.certify_delay): the stretch of
the imaginary axis where the delayed terms are small next to λI − A0 (a stiff mode of A0 far
out, root bound R up to 1e10) is certified in few pieces by the comparison f = det(λI − A0)·q.
Checked against mpmath: the proven arg changes against densely sampled phases, cooperating
points the double engine leaves undecided (beyond its reach) against roots found by
mpmath.findroot and a sampled winding count, a real root 3.5e-14 from the axis on either side
decided, and a root exactly on the axis left undecided."""
from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

from derive import balls, certify_delay, decide, runtime
from derive.lookup import _function, _method

flint = pytest.importorskip("flint")

UNSTABLE = {"alpha": 0.16594165649063342, "beta": 0.02814117763890501, "mu": 3.389037091497217e-09,
            "f": 1.4467630196919863, "v": 0.007037961319901266, "s": 0.0008648769470065444,
            "tau": 0.9812053649489096}
"""Root bound R = 8e7 (a load mode at −1.7e7): the double engine is beyond reach; two roots right of the axis."""
STABLE = [
    {"alpha": 900.7255194226067, "beta": 24.44833766663432, "mu": 3.9204774524876235e-08, "f": 0.47329807858539963,
     "v": 29.20830831571816, "s": 313.9537217024222, "tau": 1.0702387892434384},  # R = 6e9
    {"alpha": 149.8190825512333, "beta": 0.5359877626914274, "mu": 7.143465222837061e-06, "f": 0.12243003441775786,
     "v": 2.609266926234874, "s": 0.00039621561516039636, "tau": 6.590622383670807},  # R = 7e5, tau = 6.6
    {"alpha": 7.603347890997867, "beta": 0.0015115061363696622, "mu": 1.3613697870350768e-07,
     "f": 2.0276085120547798, "v": 0.175977394548451, "s": 1.6439247956054685e-11,
     "tau": 0.8719717822841443},  # a real root at -2.1e-12
]
NEAR_AXIS = {"alpha": 49.29136916395195, "beta": 0.06837858076416885, "mu": 0.0013620102315282316,
            "f": 2.5269952980456725, "v": 0.011252295920384892, "s": 1.7270506868725455e-12,
            "tau": 5.741647707520981}
"""A real root at about −3.5e-14: within 1e-12 of the axis, decided once the pieces next to 0 are narrower."""


def _cooperating(values):
    method = _method("cooperating", "exact")
    spec = _function("cooperating", method.function)
    inputs = {k: values[k] for k in spec.input_names}
    out = runtime.call("cooperating", spec, "python", inputs, flatten=False)
    return method, [np.array(out[o.name], dtype=float) for o in spec.outputs], balls.evaluator("cooperating", spec,
                                                                                              inputs)


def _mp_det(a0, a1, tau, lam):
    n = len(a0)
    z = mpmath.exp(-lam * tau)
    return mpmath.det(mpmath.matrix([[(lam if i == j else 0) - a0[i][j] - a1[i][j] * z for j in range(n)]
                                     for i in range(n)]))


def _mp_winding(a0, a1, tau, radius, uniform=1500, ratio=1.01) -> int:
    """Stépán's count n/2 + (Arg g(iR) − Δ arg det Δ(iω)|_0^R)/π at 20 digits on the double
    matrices: samples π/(16 n τ) apart up to ``uniform`` of them, then a geometric grid of
    ``ratio`` up to R, each interval halved until its phase step is at most π/8 (sampled,
    independent of the balls)."""
    n = len(a0)
    with mpmath.workdps(20):
        step = math.pi / (16 * n * tau)
        knee = min(radius, step * uniform)
        omega = [knee * k / uniform for k in range(uniform + 1)]
        while omega[-1] < radius:
            omega.append(min(radius, omega[-1] * ratio))
        values = [_mp_det(a0, a1, tau, mpmath.mpc(0, w)) for w in omega]
        total, i = mpmath.mpf(0), 0
        while i < len(omega) - 1:
            change = mpmath.arg(values[i + 1] / values[i])
            if abs(change) > mpmath.pi / 8:
                mid = (omega[i] + omega[i + 1]) / 2
                omega.insert(i + 1, mid)
                values.insert(i + 1, _mp_det(a0, a1, tau, mpmath.mpc(0, mid)))
                continue
            total += change
            i += 1
        g = values[-1] / mpmath.mpc(0, radius) ** n
        return int(mpmath.nint(mpmath.mpf(n) / 2 + (mpmath.arg(g) - total) / mpmath.pi))


def _stiff_system(rng):
    """A 3 × 3 system with a stiff mode −10^k (k in 5…9) coupled to two slow states and a
    rank-one delayed term on the slow ones, as exact balls."""
    stiff = 10.0 ** rng.uniform(5, 9)
    a0 = np.array([[-stiff, stiff * rng.uniform(0.1, 1), 0.0],
                   [rng.uniform(-1, 1), rng.uniform(-2, -0.1), 1.0],
                   [0.0, rng.uniform(-3, -0.5), rng.uniform(-1, -0.1)]])
    a1 = np.zeros((3, 3))
    a1[2, 1:] = rng.uniform(-1, 1, 2)
    return a0, a1, float(rng.uniform(0.2, 3.0))


def test_tail_changes_match_the_sampled_phase(monkeypatch):
    """Every arg change over a piece [a, b] that the comparison with det(λI − A0) proves
    equals the change of arg det Δ(iω) sampled densely (4000 points, numpy, unwrapped), at
    seeded stiff systems; the comparison proves most of [10, R]."""
    rng = np.random.default_rng(26)
    monkeypatch.setattr(flint.ctx, "prec", 53)
    for _ in range(4):
        a0, a1, tau = _stiff_system(rng)
        b0, b1 = ([[flint.arb(float(x)) for x in row] for row in m] for m in (a0, a1))
        system = certify_delay._System(flint, b0, [b1], [tau])
        free = certify_delay._rank_bound([b1])
        assert free == 1

        def split(omega, system=system):
            lam = flint.acb(0, omega)
            return system.value(lam), (system.eye * lam - system.a0).det()

        radius = certify_delay.root_radius(flint, b0, [b1])
        ends = [radius / 2.0 ** k for k in range(int(math.log2(radius / 10.0)) + 1)]
        proven = 0.0
        for a, b in zip(ends[1:], ends[:-1]):
            change = certify_delay._tail_change(system, a, b, split, free)
            if change is None:
                continue
            proven += b - a
            lam = 1j * np.linspace(a, b, 4000)
            values = np.linalg.det(lam[:, None, None] * np.eye(3) - a0 - a1 * np.exp(-lam * tau)[:, None, None])
            sampled = np.unwrap(np.angle(values))
            assert abs(float(change.mid()) - (sampled[-1] - sampled[0])) < 1e-6 + float(change.rad())
        assert proven > 0.9 * (ends[0] - ends[-1])


def test_stiff_point_beyond_the_engine_is_decided_unstable():
    """Cooperating at μ = 3.4e-9 (R = 8e7): the double engine is beyond reach and undecided;
    the balls decide unstable, and mpmath.findroot (30 digits, from 0.01 + 1.2i) finds a root
    right of the axis of det Δ on the same matrices."""
    method, outputs, enclose = _cooperating(UNSTABLE)
    assert decide.decide(method, outputs, UNSTABLE, 0.0).stable is None
    assert decide.decide(method, outputs, UNSTABLE, 0.0, enclose).stable is False
    a0, a1 = outputs
    with mpmath.workdps(30):
        root = mpmath.findroot(lambda z: _mp_det(a0, a1, UNSTABLE["tau"], z), mpmath.mpc(0.01, 1.2))
    assert root.real > 0.1


def test_root_exactly_at_zero_behind_a_stiff_mode_stays_undecided():
    """det Δ = (λ + 1e9)(λ + 1 − e^{−λ}): a root exactly at 0 and a stiff mode; the comparison
    covers the long stretch, the root at 0 leaves the verdict undecided on the boundary."""
    evaluate = lambda bits: [[[flint.arb(x) for x in row] for row in m]  # noqa: E731
                             for m in ([[-1e9, 1.0], [0.0, -1.0]], [[0.0, 0.0], [0.0, 1.0]])]
    result = certify_delay.exact_delay(evaluate, [1.0], [], 1)
    assert result.stable is None and result.boundary
    assert "imaginary axis" in result.reason


def test_cooperating_root_3e_14_left_of_the_axis_is_decided_stable():
    """s = 1.7e-12: a real root at −3.5e-14 (the free translation nearly free). The pieces of
    the axis next to 0 narrow with the precision (certify_delay.axis_width) below the root's
    distance, so the balls decide stable (undecided before: the pieces stopped at 1e-12). The
    50-digit reference on the same matrices: mpmath.findroot from 0 lands on a real root in
    (−1e-13, 0) (the winding count to R: the slow test below)."""
    method, outputs, enclose = _cooperating(NEAR_AXIS)
    assert decide.decide(method, outputs, NEAR_AXIS, 0.0).stable is None
    assert decide.decide(method, outputs, NEAR_AXIS, 0.0, enclose).stable is True
    a0, a1 = outputs
    with mpmath.workdps(50):
        root = mpmath.findroot(lambda z: _mp_det(a0, a1, NEAR_AXIS["tau"], z), mpmath.mpf(0))
    assert -1e-13 < root.real < 0 and root.imag == 0


@pytest.mark.slow
def test_cooperating_root_3e_14_left_of_the_axis_has_no_root_right_of_it():
    """The sampled mpmath winding count to the root bound R of the stable verdict above is 0
    (about a minute: 3.5e-14 from the origin the samples halve about 45 times)."""
    method, outputs, enclose = _cooperating(NEAR_AXIS)
    result = decide.decide(method, outputs, NEAR_AXIS, 0.0, enclose)
    radius = result.details["certified"]["enclosures"]["root bound R"][0]
    assert _mp_winding(*outputs, NEAR_AXIS["tau"], radius) == 0


def test_real_root_3e_14_right_of_the_axis_is_counted():
    """The same matrices with the sign of s turned (the entry −f − s of A1 made −f + s, in
    double): a real root at +3.5e-14. The certified count alone (no engine root to enclose)
    finds 1 root in the right half-disk (undecided before), and mpmath.findroot (50 digits)
    from 0 lands on a real root in (0, 1e-13)."""
    _, outputs, _ = _cooperating(NEAR_AXIS)
    a0, a1 = (np.array(m) for m in outputs)
    a1[3][2] = a1[5][4] = -NEAR_AXIS["f"] + NEAR_AXIS["s"]
    evaluate = lambda bits: [[[flint.arb(float(x)) for x in row] for row in m] for m in (a0, a1)]  # noqa: E731
    result = certify_delay.exact_delay(evaluate, [NEAR_AXIS["tau"]], [], 2)
    assert result.stable is False
    assert result.enclosures["roots in the closed right half-disk"][0] == 1
    with mpmath.workdps(50):
        root = mpmath.findroot(lambda z: _mp_det(a0, a1, NEAR_AXIS["tau"], z), mpmath.mpf(0))
    assert 0 < root.real < 1e-13 and root.imag == 0


@pytest.mark.slow
@pytest.mark.parametrize("values", STABLE)
def test_stiff_points_decided_stable_against_the_mpmath_winding(values):
    """Cooperating points the double engine leaves undecided (beyond reach, or a root within
    1e-8 of the axis) are decided stable in balls; the sampled mpmath winding count up to
    the matrices' root bound is 0."""
    method, outputs, enclose = _cooperating(values)
    assert decide.decide(method, outputs, values, 0.0).stable is None
    result = decide.decide(method, outputs, values, 0.0, enclose)
    assert result.stable is True
    a0, a1 = outputs
    radius = result.details["certified"]["enclosures"]["root bound R"][0]
    assert _mp_winding(a0, a1, values["tau"], radius) == 0
