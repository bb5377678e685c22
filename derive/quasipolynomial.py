"""Counting the characteristic roots of a retarded quasi-polynomial in the right
half-plane from its values on the imaginary axis. Knows no model.

For D(λ) = a λⁿ + … with every delayed term of lower degree in λ (retarded), real
coefficients and no root on the imaginary axis, the argument principle gives
Stépán's formula: the number of roots with positive real part is
n/2 − Δ/π, where Δ is the change of arg D(iω) for ω from 0 to ∞.
"""
from __future__ import annotations

import numpy as np


def unstable_count(values: np.ndarray, degree: int, leading: complex = 1.0) -> np.ndarray:
    """Roots in the open right half-plane, from ``values[..., j]`` = D(iω_j) on an
    increasing grid ω_0 = 0 < … < ω_max (last axis).

    The grid must resolve the phase (a change below π between neighbours) and reach
    far enough that |D(iω)/(leading·(iω)^degree) − 1| < 1 beyond ω_max: the phase
    then goes to its limit arg(leading) + degree·π/2 without another turn.
    Returns integers (rounded); a result is meaningless where D has a root on or
    very near the imaginary axis.
    """
    values = np.asarray(values, dtype=complex)
    phase = np.unwrap(np.angle(values), axis=-1)
    limit = np.angle(leading) + degree * np.pi / 2
    tail = np.angle(np.exp(1j * (limit - phase[..., -1])))
    change = phase[..., -1] + tail - phase[..., 0]
    return np.rint(degree / 2 - change / np.pi).astype(int)


def unstable_counts_gain_delay(d, n, taus, gains, omegas, degree: int, leading: complex = 1.0,
                               batch: int = 256) -> np.ndarray:
    """Roots in the open right half-plane of D(λ) + g N(λ) e^{−λτ} at the points
    (τ, g) (broadcast arrays), from ``d`` = D(iω) and ``n`` = N(iω) on the grid
    ``omegas`` (see :func:`unstable_count` for what the grid must resolve); evaluated
    ``batch`` points at a time."""
    taus, gains = np.broadcast_arrays(np.asarray(taus, float), np.asarray(gains, float))
    out = np.empty(taus.shape, dtype=int)
    lam = 1j * np.asarray(omegas, dtype=float)
    flat_t, flat_g, flat_o = taus.ravel(), gains.ravel(), out.reshape(-1)
    for start in range(0, flat_t.size, batch):
        tt, gg = flat_t[start:start + batch, None], flat_g[start:start + batch, None]
        flat_o[start:start + batch] = unstable_count(d + gg * n * np.exp(-lam * tt), degree, leading)
    return out
