"""Two-DOF and cooperating at τ = 1000 s (issue 23): thousands of roots lie right of the
axis, more than the engine reports, but the rightmost ones converge: the result holds the
leading roots (``spectral.LEADING``), every root right of a line the argument principle
verified, flagged not ``complete``, and decides "unstable" with a converged abscissa.

Checked here independently of the engine, from the DDE matrices it received: the leading
root on det Δ(λ) in 30-digit mpmath, and the number of roots right of the engine's line by
a winding number of the scalar quasi-polynomial det(λI − A0 − A e^{−λτ}) = Σ_j P_j(λ) e^{−jλτ}
(its polynomials interpolated from characteristic polynomials of A0 + zA at r + 1 values of
z), sampled on a uniform grid fine enough for the phase to turn less than π/2 per step."""
from __future__ import annotations

import math

import engine_spy
import mpmath
import numpy as np
import pytest
from engine_spy import received

from derive import spectral

POINTS = {
    "two_dof_delay": {"P": 1.4, "tau": 1000.0},
    "cooperating": {"alpha": 0.5, "mu": 0.5, "f": 0.5, "v": 0.5, "beta": 0.1, "tau": 1000.0, "s": 3.0},
}


def _quasi_polynomial(a0, a):
    """Rows P_j (highest power of λ first) with det(λI − A0 − zA) = Σ_j z^j P_j(λ)."""
    rank = int(np.linalg.matrix_rank(a))
    z = np.arange(rank + 1, dtype=float)
    values = np.array([np.poly(a0 + zk * a) for zk in z])  # characteristic polynomials at each z
    return np.linalg.solve(np.vander(z, increasing=True), values)


def _winding_count(rows, tau, line, step):
    """Roots with Re λ > line by Stépán's formula n/2 − Δ/π (Δ: change of arg D(line + iω),
    ω from 0 to ∞), sampled every ``step`` up to an Ω beyond which |D/λⁿ − 1| < 1/2."""
    n = rows.shape[1] - 1
    magnitude = np.abs(rows)
    omega_end = 1.0
    while True:
        r = abs(complex(line, omega_end))
        powers = r ** np.arange(n, -1, -1)
        head = (magnitude[0] @ powers - r**n) / r**n  # |P_0/λⁿ − 1| (P_0 monic)
        rest = sum(magnitude[j] @ powers * math.exp(-j * line * tau) for j in range(1, rows.shape[0])) / r**n
        if head + rest < 0.5:
            break
        omega_end *= 2.0
    total, biggest, last = 0.0, 0.0, None
    for start in np.arange(0.0, omega_end, 2e6 * step):
        omega = np.arange(start, min(start + 2e6 * step, omega_end) + 0.5 * step, step)
        lam = line + 1j * omega
        value = sum(np.polyval(rows[j], lam) * np.exp(-j * lam * tau) for j in range(rows.shape[0]))
        phase = np.angle(value)
        if last is not None:
            phase = np.concatenate([[last], phase])
        turns = np.diff(phase)
        turns = (turns + np.pi) % (2 * np.pi) - np.pi
        total += float(turns.sum())
        biggest = max(biggest, float(np.abs(turns).max()))
        last, lam_end, value_end = phase[-1], lam[-1], value[-1]
    assert biggest < np.pi / 2, f"the grid is too coarse: a step turned the phase by {biggest:.3g}"
    total += n * (np.pi / 2 - np.angle(lam_end)) - np.angle(value_end / lam_end**n)
    return n / 2 - total / np.pi


@pytest.mark.slow
@pytest.mark.parametrize("model", sorted(POINTS))
def test_the_leading_roots_at_tau_1000_converge_and_are_all_right_of_their_line(model):
    found, (a0, delayed) = received(model, **POINTS[model])
    assert found.stable is False and found.converged and found.complete is False
    assert len(found.roots) >= spectral.LEADING
    roots = np.array([complex(*z) for z in found.roots])
    assert found.abscissa == roots.real.max() > 0

    mpmath.mp.dps = 30
    eye = mpmath.eye(a0.shape[0])
    m0 = mpmath.matrix(a0.tolist())
    mats = [(mpmath.matrix(a.tolist()), t) for a, t in delayed]

    def det(lam):
        return mpmath.det(lam * eye - m0 - sum((a * mpmath.exp(-lam * t) for a, t in mats), mpmath.zeros(*a0.shape)))

    top = complex(mpmath.findroot(det, mpmath.mpc(roots[0]), tol=1e-25))
    assert abs(top - roots[0]) <= 1e-8 * abs(roots[0])

    tau = delayed[0][1]
    spectrum = engine_spy.last["spectrum"]
    rows = _quasi_polynomial(a0, sum(a for a, _ in delayed))
    gap = float(np.min(np.abs(spectrum.roots.real - spectrum.line)))
    counted = _winding_count(rows, tau, spectrum.line, min(1e-5, gap / 2))
    assert abs(counted - spectrum.roots.size) < 0.25
