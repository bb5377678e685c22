"""The last step of ``tune`` on an exact-delay method, a state matrix or a map, at run time:
where the grid and golden-section search stop at a gain whose two top root branches of the
characteristic function Δ(λ; g) = det(λI − A0(g) − Σ A_i(g) e^{−λτ_i}) (no delayed term for
a state matrix or a map) have nearly the same real part (modulus, for a map), the optimum is
that level point, solved as a value by the Newton of :func:`derive.tune_poly.level` on
Δ(λ_a) = 0, Δ(λ_b) = 0, v(λ_a) = v(λ_b) in (g, λ_a, λ_b). Knows no model."""
from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .tune_poly import EPS, Branches, level

LEVEL_GAP = 1e-3
"""The two top branches are taken for a level point when their real parts (moduli) at the
searched optimum are within this share of max(1, |v|) (the search's bracket is 1e-7 of
the range, so a level point leaves them far closer; a smooth minimum, farther)."""


class Quasipolynomial(Branches):
    """Δ(λ; g) from ``matrices`` (g → (A0, [(A_i, τ_i), …])), its derivatives (∂/∂λ by
    Jacobi's formula, ∂/∂g by a central difference: only Newton's steps use it, not its
    residual) and the size of its terms for the rounding estimate."""

    def __init__(self, matrices: Callable[[float], tuple], scale: float, discrete: bool = False):
        self._matrices, self._cache, self.discrete = matrices, {}, discrete
        self._step = 1e-6 * max(1.0, scale)

    def _at(self, g: float):
        if g not in self._cache:
            self._cache[g] = self._matrices(g)
        return self._cache[g]

    def _m(self, lam, g):
        a0, delayed = self._at(float(g))
        return lam * np.eye(a0.shape[0]) - a0 - sum(a * np.exp(-lam * tau) for a, tau in delayed)

    def p(self, lam, g):
        return complex(np.linalg.det(self._m(lam, g)))

    def dp(self, lam, g):
        a0, delayed = self._at(float(g))
        m = self._m(lam, g)
        d_m = np.eye(a0.shape[0]) + sum(tau * a * np.exp(-lam * tau) for a, tau in delayed)
        return complex(np.linalg.det(m) * np.trace(np.linalg.solve(m, d_m)))

    def dg(self, lam, g):
        return (self.p(lam, g + self._step) - self.p(lam, g - self._step)) / (2 * self._step)

    def scale(self, lam, g) -> float:
        """Hadamard's bound of |Δ| from the rows of λI − A0 − Σ A_i e^{−λτ_i} taken apart."""
        a0, delayed = self._at(float(g))
        rows = np.abs(lam) * np.eye(a0.shape[0]) + np.abs(a0) + sum(
            np.abs(a) * abs(np.exp(-lam * tau)) for a, tau in delayed)
        return float(np.prod(np.linalg.norm(rows, axis=1)))


def refined(matrices: Callable[[float], tuple], roots, g0: float, lo: float, hi: float, discrete: bool = False):
    """(g, λ_a, λ_b, gain error, measure error) of the level point of the two top branches
    next to the searched optimum g0 whose ``roots`` are given, or None where they are not
    nearly level there or Newton leaves [lo, hi] or does not converge."""
    value = abs if discrete else (lambda z: z.real)
    modes = sorted((complex(z) for z in roots if complex(z).imag >= 0), key=lambda z: -value(z))
    if len(modes) < 2:
        return None
    a, b = modes[0], modes[1]
    if abs(value(a) - value(b)) > LEVEL_GAP * max(1.0, abs(value(a))):
        return None
    if abs(a.imag) <= 1e-12 * max(1.0, abs(a)):
        a = complex(a.real, 0.0)
    if abs(b.imag) <= 1e-12 * max(1.0, abs(b)):
        b = complex(b.real, 0.0)
    solved = level(Quasipolynomial(matrices, abs(g0), discrete), a, b, g0)
    if solved is None or not lo <= solved[0] <= hi:
        return None
    g, la, lb, gain_error, measure_error = solved
    return g, la, lb, gain_error + 1e3 * EPS * abs(g), measure_error
