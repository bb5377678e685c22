"""Generated exact crossing functions are right or refuse (issue 26, issue 20): the drill's
``tau_margin_exact``, ``T_margin_exact``, ``fstar_exact``, ``kF_star_exact`` and the two-DOF
``stable_P_exact`` (generated Python, C double, C float) against an independent crossing
computation in mpmath at 50 digits: the characteristic function from the state matrices of
Newton's laws (tests/physics.py, written again here in mpmath), its D and N by interpolation of
det(λI − A0 − z A1), crossing frequencies as the polynomial roots of |D(iω)|² − f²|N(iω)|² and
crossing gains by a phase scan refined by bisection at 50 digits. Every OK value must be within
the stated accuracy; a refusal (Undecided) is allowed only as the declared checked domain.
The reporter's cases are regression tests."""
from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
from test_crossings_resonance import smallest_gain

from derive import api, arguments, gain_delay, lookup, runtime
from derive.decide import Undecided

mp.mp.dps = 50
RTOL = gain_delay.ACCURACY


def _matrices(alpha, beta, mu, f):
    """x' = A0 x + A1 x(t − τ) of the drill in dimensionless form (M1 = d1 = k = 1, M2 = μ,
    d2 = α, b = β, kF = f), in mpmath (tests/physics.py delay_system)."""
    a, b, m, g = (mp.mpf(v) for v in (alpha, beta, mu, f))
    a0 = mp.matrix([[0, 1, -1], [-1, -a - b, b], [1 / m, b / m, -b / m]])
    a1 = mp.matrix([[0, 0, 0], [-g, -g * b, g * b], [0, 0, 0]])
    return a0, a1


def _polynomial(fn, degree):
    """Ascending coefficients of a polynomial of at most ``degree`` from its values at 0..degree."""
    xs = list(range(degree + 1))
    vander = mp.matrix([[mp.mpf(x) ** k for k in range(degree + 1)] for x in xs])
    return list(mp.lu_solve(vander, mp.matrix([fn(mp.mpf(x)) for x in xs])))


def _forms(alpha, beta, mu, f):
    """D(λ) = det(λI − A0) and f N(λ), N(λ) = det(λI − A0 − A1|f=1) − D(λ) (det(λI − A0 − z A1)
    is affine in z: A1 has one nonzero row), ascending coefficients."""
    a0, a1 = _matrices(alpha, beta, mu, 1.0)
    eye = mp.eye(3)
    d = _polynomial(lambda lam: mp.det(lam * eye - a0), 3)
    full = _polynomial(lambda lam: mp.det(lam * eye - a0 - a1), 3)
    return d, [(u - v) * mp.mpf(f) for u, v in zip(full, d)]


def _at(c, lam):
    return sum(ck * lam**k for k, ck in enumerate(c))


def _hurwitz(c):
    """The cubic c0 + c1 λ + c2 λ² + c3 λ³ is Hurwitz iff every c_i > 0 and c1 c2 > c0 c3."""
    assert len(c) == 4
    return all(ci > 0 for ci in c) and c[1] * c[2] > c[0] * c[3]


def margin_reference(alpha, beta, mu, f):
    """The delay margin at the gain f: None if not stable at τ = 0, else the smallest
    θ/ω over the positive roots x = ω² of |D(iω)|² − |f N(iω)|² (inf if none); at 50 digits
    beyond the gain's magnitude (the interpolated N carries rounding times f)."""
    with mp.workdps(60 + 2 * max(0, int(math.log10(f + 1.0)))):
        value = _margin_reference(alpha, beta, mu, f)
    return None if mp.isnan(value) else +value


def _margin_reference(alpha, beta, mu, f):
    d, fn = _forms(alpha, beta, mu, f)
    if not _hurwitz([u + v for u, v in zip(d, fn)]):
        return mp.nan

    def square(c):  # |c(iω)|² in x = ω²
        out = [mp.mpf(0)] * len(c)
        for i, ci in enumerate(c):
            for j, cj in enumerate(c):
                if (i + j) % 2 == 0:
                    out[(i + j) // 2] += ci * cj * (1 if ((i - j) // 2) % 2 == 0 else -1)
        return out

    p, q = square(d), square(fn)
    r = [u - v for u, v in zip(p, q)]
    while r and r[-1] == 0:
        r.pop()
    scale = max(abs(c) for c in r)
    best = mp.inf
    with mp.workdps(4 * mp.mp.dps):
        roots = mp.polyroots([c / scale for c in r[::-1]], maxsteps=2000, extraprec=4000)
    for x in roots:
        if abs(mp.im(x)) > mp.mpf(10) ** -30 * abs(x) or mp.re(x) <= 0:
            continue
        w = mp.sqrt(mp.re(x))
        e = -_at(d, 1j * w) / _at(fn, 1j * w)
        theta = -mp.arg(e)
        best = min(best, (theta + 2 * mp.pi if theta < 0 else theta) / w)
    return best


def fstar_reference(alpha, beta, mu, tau, level):
    """The smallest gain f in (0, level] at which D + f e^{−λτ} N has a root iω, ω > 0 (None if
    none): sign changes of Im(D(iω) e^{iωτ} conj N(iω)) on a log grid over the ω where
    |D| <= level |N| (numpy), each refined by bisection at 50 digits."""
    d, n = _forms(alpha, beta, mu, 1.0)
    dd, nn = (np.array([float(c) for c in x]) for x in (d, n))

    def z(w):
        lam = 1j * w
        return np.polyval(dd[::-1], lam) * np.exp(1j * w * tau) * np.conj(np.polyval(nn[::-1], lam))

    grid = np.geomspace(1e-8, 1e8, 400001)
    values = z(grid)
    gains = -values.real / np.abs(np.polyval(nn[::-1], 1j * grid)) ** 2
    best = None
    for i in np.flatnonzero(np.sign(values.imag[:-1]) != np.sign(values.imag[1:])):
        if not (0 < min(gains[i], gains[i + 1]) <= 2 * level):
            continue
        lo, hi = mp.mpf(grid[i]), mp.mpf(grid[i + 1])

        def im(w):
            return mp.im(_at(d, 1j * w) * mp.expj(w * tau) * mp.conj(_at(n, 1j * w)))

        flo = im(lo)
        for _ in range(90):
            mid = (lo + hi) / 2
            if (im(mid) > 0) == (flo > 0):
                lo = mid
            else:
                hi = mid
        w = (lo + hi) / 2
        g = -mp.re(_at(d, 1j * w) * mp.expj(w * tau) * mp.conj(_at(n, 1j * w))) / abs(_at(n, 1j * w)) ** 2
        if 0 < g and (best is None or g < best):
            best = g
    return best


def _call(model, function, backend, real="double", **point):
    """A generated function's outputs; backend "c" with real "float" is the float build."""
    if real == "float":
        spec = lookup._function(model, function)
        return runtime.call_c(model, spec, arguments._inputs(model, spec, point), real="float")
    return api.evaluate(model, function, backend=backend, **point)


def _margin(backend, real="double", **point):
    if real == "float":
        return _call("drill", "tau_margin_exact", "c", real, **point)["tau_margin"]
    return api.evaluate("drill", "tau_margin_exact", backend=backend, **point)["tau_margin"]


def _right_or_refused(call, truth, rtol):
    """The call's value within rtol of truth, or a refusal; returns whether it answered."""
    try:
        value = call()
    except Undecided:
        return False
    if truth == mp.inf:
        assert value == math.inf
    else:
        assert value < math.inf and abs(value - float(truth)) <= rtol * float(truth), (value, float(truth))
    return True


# ------------------------------------------------------------------ the reporter's cases

@pytest.mark.parametrize("backend", ["python", "c"])
def test_tau_margin_at_a_sharp_resonance_is_right_or_refused(backend):
    """b = 0, α ≈ 3e-8, μ ≈ 8e-4, f ≈ 9e-6: today +inf ("stable for every delay")."""
    point = dict(alpha=3e-8, beta=0.0, mu=8e-4, f=9e-6)
    truth = margin_reference(**point)
    assert truth < 1e-5
    _right_or_refused(lambda: _margin(backend, **point), truth, RTOL)


@pytest.mark.parametrize("backend", ["python", "c"])
@pytest.mark.parametrize("f", [1e20, 1e82, 3e88])
def test_tau_margin_at_huge_gains_is_right_or_refused(backend, f):
    """α = 0.5, β = 0.1, μ = 0.3: today 1.17e-71 at f = 1e82 (truth 1.57e-81) and +inf from 2.85e88."""
    point = dict(alpha=0.5, beta=0.1, mu=0.3, f=f)
    truth = margin_reference(**point)
    assert truth is not None and truth < 200 / f
    _right_or_refused(lambda: _margin(backend, **point), truth, RTOL)


def test_tau_margin_float_overflow_is_refused_or_right():
    """Float at (616.0, 868.8, 114.7, 871622): today OK with 45.97 where the truth is 2.07e-9."""
    point = dict(alpha=616.0, beta=868.8, mu=114.7, f=871622.0)
    truth = margin_reference(**point)
    _right_or_refused(lambda: _margin("c", "float", **point), truth, gain_delay.ACCURACY_FLOAT)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_zero_delay_is_answered_as_documented(backend):
    """fstar_exact(τ = 0, β = 0) and kF_star_exact(T = 0, b = 0): +inf (no positive crossing of
    the polynomial D + f N; its crossings are the real points of Im(D conj N)), today undecided
    after 262,144 evaluations."""
    out = api.evaluate("drill", "fstar_exact", backend=backend, alpha=1.2, beta=0.0, mu=0.5, tau=0.0)
    assert out["fstar_exact"] == math.inf
    robot = dict(m1=2.0, k=8e3, T=0.0, b=0.0, JG=1.14e-6, r=0.057, j=350.0, Mp=0.0147, Mn=0.0049, phi_n=628.0,
                 Un=27.0, M2=0.5)
    assert api.evaluate("drill", "kF_star_exact", backend=backend, **robot)["kF_star_exact"] == math.inf


@pytest.mark.filterwarnings("ignore::derive.plausible.PlausibilityWarning")
@pytest.mark.parametrize("backend", ["python", "c"])
def test_overflowed_scaled_delay_is_refused(backend):
    """kF_star_exact at T = 1e307: the scaled delay overflows; today OK with 0.0."""
    robot = dict(m1=2.0, k=8e3, T=1e307, b=0.0, JG=1.14e-6, r=0.057, j=350.0, Mp=0.0147, Mn=0.0049, phi_n=628.0,
                 Un=27.0, M2=0.5)
    with pytest.raises(Undecided):
        api.evaluate("drill", "kF_star_exact", backend=backend, **robot)


def test_stable_P_float_is_refused_or_right():
    """Float at (τ, m, M, k, ks) = (0.01152, 1759.5, 0.3813, 28931.8, 7.6308e8): once OK with
    P_lo = 0.0051 where double gives 0.9993 (the coefficients of D and N cancelled in float);
    the float build now computes them in double."""
    point = dict(tau=0.01152, m=1759.5, M=0.3813, k=28931.8, ks=7.6308e8)
    double = _call("two_dof_delay", "stable_P_exact", "c", **point)
    try:
        single = _call("two_dof_delay", "stable_P_exact", "c", "float", **point)
    except Undecided:
        return
    for name in ("P_lo", "P_hi"):
        assert abs(single[name] - double[name]) <= gain_delay.ACCURACY_FLOAT * abs(double[name]), (single, double)


# ------------------------------------------------------------------ differential tests

def _points(n, seed):
    """Log-uniform α, μ in [1e-9, 1e3], β zero or in [1e-3, 1e2], f in [1e-6, 1e6] and some huge."""
    rng = np.random.default_rng(seed)
    points = []
    for i in range(n):
        beta = 0.0 if rng.random() < 0.3 else float(10 ** rng.uniform(-3, 2))
        f = float(10 ** rng.uniform(-6, 6)) if i % 5 else float(10 ** rng.uniform(6, 90))
        points.append(dict(alpha=float(10 ** rng.uniform(-9, 3)), beta=beta, mu=float(10 ** rng.uniform(-9, 3)), f=f))
    return points


def _differential_margin(points, backends):
    answered = 0
    for point in points:
        truth = margin_reference(**point)
        for backend in backends:
            if truth is None:
                with pytest.raises(ValueError):
                    _margin(backend, **point)
                continue
            answered += _right_or_refused(lambda: _margin(backend, **point), truth, RTOL)
    return answered


def test_tau_margin_differential_small():
    points = _points(5, 20261220)
    _differential_margin(points, ("python", "c"))


@pytest.mark.slow
def test_tau_margin_differential_big():
    points = _points(400, 7)
    answered = _differential_margin(points, ("python", "c"))
    assert answered >= 0.5 * 2 * len(points)


def _fstar(backend, **point):
    return api.evaluate("drill", "fstar_exact", backend=backend, **point)["fstar_exact"]


@pytest.mark.parametrize("point", [dict(alpha=1.2546658229829983, beta=0.0, mu=0.011368169126445952, tau=0.7),
                                   pytest.param(dict(alpha=0.05, beta=0.3, mu=2.0, tau=0.2), marks=pytest.mark.slow),
                                   pytest.param(dict(alpha=1e-4, beta=0.0, mu=1e-2, tau=1.5), marks=pytest.mark.slow)])
def test_fstar_against_a_50_digit_phase_scan(point):
    for backend in ("python", "c"):
        try:
            value = _fstar(backend, **point)
        except Undecided:
            continue
        # The log grid (9e-5 relative) steps over a resonance narrower than that (α = 1e-4, β = 0, μ = 1e-2:
        # answered since the compensated evaluation, refused before); the level-set scan resolves it.
        found = [g for g in (fstar_reference(**point, level=value), smallest_gain(**point, level=1.01 * value))
                 if g is not None]
        truth = min(found) if found else None
        assert truth is not None and abs(value - float(truth)) <= RTOL * float(truth), (backend, value, truth)
