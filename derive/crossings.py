"""Crossings of characteristic roots over the imaginary axis, numerically, on the
D-subdivision curves (τ_k(ω), g(ω)), τ_k = (θ(ω) + 2πk)/ω, of a quasi-polynomial
D(λ) + g e^{−λτ} N(λ) (derived by :mod:`derive.symbolic.dsubdivision`): the number of
unstable roots per region of a chart, and numeric continuation of a curve where no
closed form exists. The nearest crossing gain at a delay, with its derived bounds,
is :mod:`derive.gain_delay`'s. Knows no model."""
from __future__ import annotations

import numpy as np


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


def first_crossing(gain_of, theta_of, taus, omegas, static_gain=np.inf) -> np.ndarray:
    """For each delay in ``taus``, the smallest positive gain on a crossing curve:
    the upper edge of the stable gain interval that starts at g = 0 (when g = 0 is
    stable), for curves that :mod:`derive.gain_delay` does not cover (a gain that is
    not a factor of the whole delayed term). ``gain_of`` and ``theta_of`` are
    vectorized callables of ω; crossings are located on the increasing grid ``omegas``
    and refined by regula falsi, the branches stopping once no gain beyond them can
    beat the best crossing found. The static crossing ``static_gain`` (λ = 0) counts
    when positive."""
    sampled = _sampled(gain_of, theta_of, omegas)
    best = np.full(len(taus), static_gain if static_gain > 0 else np.inf, dtype=float)
    for idx, tau in enumerate(taus):
        for g, _ in _crossings(gain_of, theta_of, sampled, tau, lambda: best[idx]):
            best[idx] = min(best[idx], g)
    return best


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
