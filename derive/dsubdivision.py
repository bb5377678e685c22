"""D-subdivision of a characteristic quasi-polynomial in the plane of a gain g and
a delay τ: the curves on which a root crosses the imaginary axis. Knows no model.

For Q(λ) = D(λ) + g e^{−λτ} N(λ), a root λ = iω (ω > 0) needs
e^{−iωτ} = −D(iω) / (g N(iω)); splitting into real and imaginary parts gives

    g(ω) = |D(iω)| / |N(iω)|,
    cos ωτ = −Re(D N̄) / (g |N|²),   sin ωτ = Im(D N̄) / (g |N|²),

so the boundary is the family of curves (τ_k(ω), g(ω)), τ_k = (θ(ω) + 2πk)/ω with
θ ∈ (0, 2π], k = 0, 1, 2, …; a real root crosses at λ = 0 where g = −D(0)/N(0).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from .charpoly import LAMBDA, delays_in


@dataclass(frozen=True)
class GainDelayForm:
    """Q(λ) = λ^zero_roots (D(λ) + g e^{−λτ} N(λ)), D and N polynomials in λ."""

    gain: sp.Symbol
    delay: sp.Expr
    D: sp.Expr
    N: sp.Expr
    zero_roots: int


@dataclass(frozen=True)
class Curves:
    """Symbolic crossing curves in the real frequency ``omega``."""

    omega: sp.Symbol
    gain: sp.Expr
    cos: sp.Expr
    sin: sp.Expr
    theta: sp.Expr
    tau0: sp.Expr
    static_gain: sp.Expr


def gain_delay_form(quasi, gain: sp.Symbol, lam=LAMBDA) -> GainDelayForm:
    """Split ``quasi`` as D(λ) + g e^{−λτ} N(λ) with one delay τ and the gain g only
    in the delayed term; common structural factors λ are removed. ValueError if the
    quasi-polynomial does not have this form."""
    quasi = sp.expand(quasi)
    delays = delays_in(quasi, lam)
    if len(delays) != 1:
        raise ValueError(f"need exactly one delay, found {len(delays)}")
    tau = delays[0]
    e = sp.exp(-lam * tau)
    delayed = sp.expand(quasi.coeff(e))
    d = sp.expand(quasi - delayed * e)
    n = sp.expand(delayed / gain)
    if d.has(gain) or n.has(gain) or d.has(sp.exp) or n.has(sp.exp) or sp.expand(n * gain - delayed) != 0:
        raise ValueError(f"the quasi-polynomial is not D(λ) + {gain} e^(-λ{tau}) N(λ)")
    zeros = 0
    while sp.expand(d.subs(lam, 0)) == 0 and sp.expand(n.subs(lam, 0)) == 0 and (d != 0 or n != 0):
        d, n = sp.expand(sp.cancel(d / lam)), sp.expand(sp.cancel(n / lam))
        zeros += 1
    return GainDelayForm(gain, tau, d, n, zeros)


def crossing_curves(form: GainDelayForm, lam=LAMBDA, omega: sp.Symbol | None = None) -> Curves:
    """The curves g(ω), θ(ω) and τ_0(ω) = θ/ω by the real/imaginary split."""
    w = omega if omega is not None else sp.Symbol("omega", positive=True)
    dr, di = (sp.expand(x) for x in sp.expand_complex(form.D.subs(lam, sp.I * w)).as_real_imag())
    nr, ni = (sp.expand(x) for x in sp.expand_complex(form.N.subs(lam, sp.I * w)).as_real_imag())
    n2 = nr**2 + ni**2
    g = sp.sqrt((dr**2 + di**2) / n2)
    cos = -(dr * nr + di * ni) / (g * n2)
    sin = (di * nr - dr * ni) / (g * n2)
    theta = sp.atan2(-sin, -cos) + sp.pi
    static = sp.cancel(-form.D.subs(lam, 0) / form.N.subs(lam, 0)) if form.N.subs(lam, 0) != 0 else sp.oo
    return Curves(w, g, cos, sin, theta, theta / w, static)


def crossing_speed(form: GainDelayForm, lam=LAMBDA) -> sp.Expr:
    """E(λ) with dλ/dg = E(λ)/g at a root on a crossing curve: from
    Q = D + g e^{−λτ} N = 0, dλ/dg = D N / (g (D′N − D N′ + τ D N)). A pair of roots
    enters the right half-plane with growing g where Re E(iω) > 0."""
    d, n = form.D, form.N
    return d * n / (sp.diff(d, lam) * n - d * sp.diff(n, lam) + form.delay * d * n)


def _sampled(gain_of, theta_of, omegas):
    """The grid, g and θ on it, and the smallest gain at or beyond each grid point."""
    omegas = np.asarray(omegas, dtype=float)
    g = gain_of(omegas)
    tail = np.minimum.accumulate(np.where(np.isfinite(g), g, np.inf)[::-1])[::-1]
    return omegas, theta_of(omegas), tail


def _crossings(gain_of, theta_of, sampled, tau: float, limit):
    """Crossings (g, ω) at the delay ``tau``, branch k = 0, 1, … of τ_k(ω) = τ after
    branch: the roots on the grid refined by regula falsi. A branch k needs
    ω ≥ 2πk/τ, so the branches stop once every gain beyond that ω exceeds
    ``limit()`` (re-read after each branch, so that a caller may lower it)."""
    omegas, th, tail = sampled
    k = 0
    while True:
        start = np.searchsorted(omegas, 2 * np.pi * k / tau)
        if start >= omegas.size or tail[start] > limit():
            return
        h = (th + 2 * np.pi * k) / omegas - tau
        sign = np.flatnonzero(np.sign(h[:-1]) * np.sign(h[1:]) < 0)
        for i in sign[np.abs(np.diff(th))[sign] < np.pi]:
            w = _secant(lambda x, k=k: (theta_of(x) + 2 * np.pi * k) / x - tau, omegas[i], omegas[i + 1])
            yield float(gain_of(w)), float(w)
        k += 1


def unstable_counts(gain_of, theta_of, speed_of, taus, gains, omegas) -> np.ndarray:
    """Number of roots in the right half-plane on the grid gains × taus (rows:
    gains), counted from g = 0 (assumed stable) upward: each crossing adds 2 or
    removes 2 by the sign of Re E(iω) (:func:`crossing_speed`, ``speed_of(ω, τ)``)."""
    counts = np.zeros((len(gains), len(taus)), int)
    gains = np.asarray(gains, dtype=float)
    limit = gains.max()
    sampled = _sampled(gain_of, theta_of, omegas)
    for j, tau in enumerate(taus):
        for g, w in _crossings(gain_of, theta_of, sampled, tau, lambda: limit):
            if g <= limit:
                counts[gains > g, j] += 2 if speed_of(w, tau) > 0 else -2
    return counts


def first_crossing(gain_of, theta_of, taus, omegas, static_gain=np.inf) -> np.ndarray:
    """For each delay in ``taus``, the smallest positive gain on a crossing curve:
    the upper edge of the stable gain interval that starts at g = 0 (when g = 0 is
    stable). ``gain_of`` and ``theta_of`` are vectorized callables of ω; crossings
    are located on the increasing grid ``omegas`` and refined by regula falsi, the
    branches stopping once no gain beyond them can beat the best crossing found.
    The static crossing ``static_gain`` (λ = 0) counts when positive."""
    sampled = _sampled(gain_of, theta_of, omegas)
    best = np.full(len(taus), static_gain if static_gain > 0 else np.inf, dtype=float)
    for idx, tau in enumerate(taus):
        for g, _ in _crossings(gain_of, theta_of, sampled, tau, lambda: best[idx]):
            best[idx] = min(best[idx], g)
    return best


def _secant(fn, a: float, b: float, steps: int = 80) -> float:
    """A root of ``fn`` in the bracket [a, b] (Illinois regula falsi)."""
    fa, fb = float(fn(a)), float(fn(b))
    for _ in range(steps):
        c = b - fb * (b - a) / (fb - fa)
        fc = float(fn(c))
        if fc == 0 or abs(c - b) <= 1e-15 * abs(c):
            return c
        if fc * fb < 0:
            a, fa = b, fb
        else:
            fa *= 0.5
        b, fb = c, fc
    return b


def continue_curve(q, omegas, gain0: float, tau0: float, tol: float = 1e-12, steps: int = 30):
    """A crossing curve of a characteristic function with no closed form, by numeric
    continuation in ω: for each ω of ``omegas`` (in order) Newton's method solves
    Re q(iω, g, τ) = Im q(iω, g, τ) = 0 for (g, τ), started from the previous point
    (the first from ``gain0``, ``tau0``), with a finite-difference Jacobian.

    ``q(lam, gain, tau)`` is the characteristic function (complex). Returns arrays
    g(ω), τ(ω) and the residual |q| at each point; NaN from the first ω at which
    Newton fails (a fold of the curve in ω or a singular Jacobian)."""
    omegas = np.asarray(omegas, dtype=float)
    gains, taus, residuals = (np.full(omegas.size, np.nan) for _ in range(3))
    x = np.array([gain0, tau0], dtype=float)
    for i, w in enumerate(omegas):
        for _ in range(steps):
            r = _split(q(1j * w, *x))
            jac = np.empty((2, 2))
            for j in range(2):
                h = 1e-7 * max(1.0, abs(x[j]))
                dx = np.zeros(2)
                dx[j] = h
                jac[:, j] = (_split(q(1j * w, *(x + dx))) - r) / h
            try:
                step = np.linalg.solve(jac, -r)
            except np.linalg.LinAlgError:
                return gains, taus, residuals
            x = x + step
            if np.all(np.abs(step) <= tol * np.maximum(1.0, np.abs(x))):
                break
        else:
            return gains, taus, residuals
        gains[i], taus[i], residuals[i] = x[0], x[1], abs(q(1j * w, *x))
    return gains, taus, residuals


def _split(z: complex) -> np.ndarray:
    return np.array([z.real, z.imag])
