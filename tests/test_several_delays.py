"""Systems with several long delays (issue 23: the rightmost roots without all roots right
of a far line, where no root chains serve): the collocation within its cap resolves too
few roots, and Newton from the sign-change cells of a grid (``spectral.grid_guesses``)
finds the rest; the result converges only where the argument principle counts exactly the
roots reported right of the verifying line.

Checked independently of the engine on the scalar quasi-polynomial
h(λ) = λ + a + b e^{−λτ1} + c e^{−λτ2}: the number of roots right of the engine's line by a
winding number of h sampled on a uniform grid (the phase turning less than π/2 per step),
and the rightmost root refined on h in 30-digit mpmath."""
from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

from derive import spectral

CASES = {"1770 right of the line": (20.0, 30.0, 6.0, 60.0, 100.0), "148 right of the line": (20.0, 25.0, 4.0, 30.0, 50.0)}


def _h(lam, a, b, c, t1, t2):
    return lam + a + b * np.exp(-lam * t1) + c * np.exp(-lam * t2)


def _turns(f, omega):
    """The change of arg f over each step of ``omega``, each step that turns more than π/4
    resampled 64 times finer (a root near the line turns the phase fast), recursively."""
    value = f(omega)
    turns = np.diff(np.angle(value))
    turns = (turns + np.pi) % (2 * np.pi) - np.pi
    fast = np.flatnonzero(np.abs(turns) > np.pi / 4)
    assert omega[1] - omega[0] > 1e-14 or fast.size == 0, "the phase turns too fast: a root on the line"
    for k in fast:
        turns[k] = _turns(f, np.linspace(omega[k], omega[k + 1], 65)).sum()
    return turns


def _winding_count(a, b, c, t1, t2, line):
    """Roots with Re λ > line: 1/2 − Δ/π, Δ the change of arg h(line + iω) for ω from 0 to
    Ω, where |h/λ − 1| < 1/2 beyond Ω, plus the turn of arg λ from line + iΩ to i∞."""
    weight = abs(a) + abs(b) * math.exp(-line * t1) + abs(c) * math.exp(-line * t2)
    omega_end = 4.0 * weight + 1.0
    omega = np.arange(0.0, omega_end + 0.1 / max(t1, t2), 0.1 / max(t1, t2))
    h = lambda w: _h(line + 1j * w, a, b, c, t1, t2)  # noqa: E731
    end = complex(line, omega[-1])
    total = float(_turns(h, omega).sum()) + (np.pi / 2 - np.angle(end)) - np.angle(h(omega[-1]) / end)
    return round(0.5 - total / np.pi)


@pytest.mark.parametrize("case", [pytest.param(name, marks=[pytest.mark.slow] if "1770" in name else [])
                                  for name in sorted(CASES)])
def test_grid_roots_converge_and_match_an_independent_count(case):
    a, b, c, t1, t2 = CASES[case]
    a0, delayed = spectral.companion(np.array([[a, 1.0], [b, 0.0], [c, 0.0]]), [0.0, t1, t2])
    found = spectral.rightmost(a0, delayed, right_of=0.0)
    assert found.converged and found.complete, found.reason
    assert np.count_nonzero(found.roots.real > found.line) == _winding_count(a, b, c, t1, t2, found.line)
    assert np.count_nonzero(found.roots.real > 0) == _winding_count(a, b, c, t1, t2, 0.0)
    mpmath.mp.dps = 30
    lead = found.roots[np.argmax(found.roots.real)]
    exact = mpmath.findroot(lambda z: z + a + b * mpmath.exp(-z * t1) + c * mpmath.exp(-z * t2), mpmath.mpc(lead))
    assert abs(complex(exact) - lead) <= 1e-9 * max(1.0, abs(lead))
    assert found.abscissa == pytest.approx(float(mpmath.re(exact)), abs=1e-9)


def test_without_the_grid_the_same_systems_stay_unconverged(monkeypatch):
    """The grid is what converges them: within the collocation's cap alone they do not."""
    monkeypatch.setattr(spectral, "GRID_LIMIT", 0)
    a, b, c, t1, t2 = CASES["148 right of the line"]
    a0, delayed = spectral.companion(np.array([[a, 1.0], [b, 0.0], [c, 0.0]]), [0.0, t1, t2])
    assert not spectral.rightmost(a0, delayed, right_of=0.0).converged


UNEQUAL = dict(M0=10, M1=10, M2=10, b1=10, b2=10, d11=100, d12=100, d21=1000, d22=1000, kp1=10, kp2=10, kV1=1, kV2=1,
               kF1=0.001, kF2=0.001, k1=1e6, k2=1e6)
"""Two different manipulators (cooperating ``exact_unequal``) with T1 = 3 s, T2 = 5 s: 78 roots
right of Re = −0.3, the collocation at its cap resolving 4."""


@pytest.mark.slow
def test_cooperating_unequal_delays_converge_and_match_a_determinant_winding():
    from derive import runtime
    function = runtime.manifest().models["cooperating"].functions["dde_matrices_unequal"]
    out = runtime.call("cooperating", function, "python", UNEQUAL, flatten=False)
    a0, a1, a2 = (np.array(out[k], float) for k in ("A0", "A1", "A2"))
    taus = (3.0, 5.0)
    found = spectral.rightmost(a0, [(a1, taus[0]), (a2, taus[1])], right_of=0.0)
    assert found.converged and found.complete and found.abscissa > 0
    n, line = a0.shape[0], found.line
    shift = line - 1.0 - float(np.abs(np.linalg.eigvals(a0)).max())

    def scaled(w):
        lam = line + 1j * np.asarray(w)
        m = lam[..., None, None] * np.eye(n) - a0 - sum(np.exp(-lam * t)[..., None, None] * a for a, t in zip((a1, a2), taus))
        return np.linalg.det(m / (lam - shift)[..., None, None])

    bound = float(spectral.root_bound(a0, [a1, a2], np.array(taus), line))
    omega = np.arange(0.0, 8.0 * bound, 0.1 / max(taus))
    # g = Δ/(λ − c)ⁿ has the zeros of Δ right of the line (c lies left of it) and tends to 1 there
    # (retarded): the count is −Δ arg g/π over ω from 0 to ∞, the rest past 8 R within |g − 1| < 1
    assert abs(scaled(omega[-1]) - 1.0) < 1.0
    total = float(_turns(scaled, omega).sum()) - np.angle(scaled(omega[-1]))
    assert np.count_nonzero(found.roots.real > line) == round(-total / np.pi)
