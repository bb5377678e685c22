"""The drill's exact crossing gain next to sharp resonances of D (issue 26: the gain is
|D(iω)/N(iω)| where Im D cancels): ``fstar_exact`` (generated Python and C double) at seeded
points with β = 0 and small α (the resonance at ω² = (1 + μ)/μ has width about α) is right to
the stated accuracy or refuses (Undecided, the checked accurate domain), against an independent
50-digit computation: the coefficients of D and N from the state matrices of Newton's laws
(written here in mpmath), the level set {ω : |D(iω)| <= 1.01 g |N(iω)|} of the answered gain g
from the 50-digit roots of |D|² − (1.01 g)² |N|² in ω² (every crossing of a gain up to 1.01 g lies
in it), scanned for sign changes of Im(D(iω) e^{iωτ} conj N(iω)) at 50 digits and each refined by
bisection: the smallest positive crossing gain must be the answer."""
from __future__ import annotations

import mpmath as mp
import numpy as np
import pytest

from derive import api, gain_delay
from derive.decide import Undecided


def _forms(alpha, beta, mu):
    """D(λ) = det(λI − A0) and N(λ) (f = 1) of the drill's x' = A0 x + f A1 x(t − τ), ascending."""
    a, b, m = (mp.mpf(v) for v in (alpha, beta, mu))
    a0 = mp.matrix([[0, 1, -1], [-1, -a - b, b], [1 / m, b / m, -b / m]])
    a1 = mp.matrix([[0, 0, 0], [-1, -b, b], [0, 0, 0]])
    eye = mp.eye(3)
    vander = mp.matrix([[mp.mpf(x) ** k for k in range(4)] for x in range(4)])

    def poly(fn):
        return list(mp.lu_solve(vander, mp.matrix([fn(mp.mpf(x)) for x in range(4)])))

    d = poly(lambda lam: mp.det(lam * eye - a0))
    full = poly(lambda lam: mp.det(lam * eye - a0 - a1))
    return d, [u - v for u, v in zip(full, d)]


def _at(c, w):
    return mp.polyval(c[::-1], mp.mpc(0, w))


def _square(c):
    """|c(iω)|² as a polynomial in x = ω², ascending."""
    out = [mp.mpf(0)] * len(c)
    for i, ci in enumerate(c):
        for j, cj in enumerate(c):
            if (i + j) % 2 == 0:
                out[(i + j) // 2] += ci * cj * (1 if ((i - j) // 2) % 2 == 0 else -1)
    return out


def smallest_gain(alpha, beta, mu, tau, level):
    """The smallest positive crossing gain up to ``level`` at the delay tau (None if none), at 50 digits."""
    with mp.workdps(50):
        d, n = _forms(alpha, beta, mu)
        tau = mp.mpf(tau)
        r = [u - level**2 * v for u, v in zip(_square(d), _square(n))]
        while r and r[-1] == 0:
            r.pop()
        roots = sorted(mp.re(x) for x in mp.polyroots(r[::-1], maxsteps=400, extraprec=400)
                       if abs(mp.im(x)) <= mp.mpf(10) ** -30 * (1 + abs(x)) and mp.re(x) > 0)
        edges = [mp.mpf(0)] + roots + [mp.mpf(2) * (roots[-1] if roots else 1) + 10]
        best = None

        def im(w):
            return mp.im(_at(d, w) * mp.expj(w * tau) * mp.conj(_at(n, w)))

        for lo, hi in zip(edges[:-1], edges[1:]):
            mid = (lo + hi) / 2
            if mid <= 0 or abs(_at(d, mp.sqrt(mid))) > level * abs(_at(n, mp.sqrt(mid))):
                continue
            a, b = mp.sqrt(lo), mp.sqrt(hi)
            count = int(min(20000, max(400, 40 * float(tau * (b - a)))))
            grid = [a + (b - a) * k / count for k in range(1, count + 1)]
            values = [im(w) for w in grid]
            for w0, w1, f0, f1 in zip(grid[:-1], grid[1:], values[:-1], values[1:]):
                if (f0 > 0) == (f1 > 0):
                    continue
                for _ in range(200):
                    wm = (w0 + w1) / 2
                    if (im(wm) > 0) == (f0 > 0):
                        w0 = wm
                    else:
                        w1 = wm
                w = (w0 + w1) / 2
                g = -mp.re(_at(d, w) * mp.expj(w * tau) * mp.conj(_at(n, w))) / abs(_at(n, w)) ** 2
                if g > 0 and (best is None or g < best):
                    best = g
        return best


def _points(count: int, seed: int):
    rng = np.random.default_rng(seed)
    return [dict(alpha=float(10 ** rng.uniform(-9, -1)), beta=0.0, mu=float(10 ** rng.uniform(-1, 1)),
                 tau=float(10 ** rng.uniform(-1, 0.5))) for _ in range(count)]


def _right_or_refused(point) -> bool:
    answered = False
    for backend in ("python", "c"):
        try:
            value = api.evaluate("drill", "fstar_exact", backend=backend, **point)["fstar_exact"]
        except Undecided:
            continue
        truth = smallest_gain(**point, level=1.01 * value)
        assert truth is not None, (backend, point, value)
        assert abs(value - float(truth)) <= gain_delay.ACCURACY * float(truth), (backend, point, value, truth)
        answered = True
    return answered


def test_a_gain_at_a_moderate_resonance_is_right():
    """α = 1e-3: the resonance is 1e-3 wide and the gain is answered."""
    assert _right_or_refused(dict(alpha=1e-3, beta=0.0, mu=0.5, tau=0.7))


@pytest.mark.slow
def test_gains_next_to_sharp_resonances_are_right_or_refused():
    answered = sum(_right_or_refused(p) for p in _points(8, 20261221))
    assert answered >= 2


@pytest.mark.slow
def test_a_gain_of_a_well_damped_drill_at_a_tiny_delay_is_right():
    """α = 1.2, μ = 0.5, τ = 1e-3 (D + f N is Hurwitz for every f > 0: the gain is large)."""
    point = dict(alpha=1.2, beta=0.0, mu=0.5, tau=1e-3)
    assert _right_or_refused(point)
