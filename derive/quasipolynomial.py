"""Counting the characteristic roots of a retarded quasi-polynomial in the right
half-plane from its values on the imaginary axis, or right of any vertical line.
Knows no model.

For D(λ) = a λⁿ + … with every delayed term of lower degree in λ (retarded), real
coefficients and no root on the imaginary axis, the argument principle gives
Stépán's formula: the number of roots with positive real part is
n/2 − Δ/π, where Δ is the change of arg D(iω) for ω from 0 to ∞. Applied to
D(λ + c) it counts the roots right of Re λ = c (:func:`count_right_of`, with its own
adaptive sampling; the exact delay engine verifies its roots with it).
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
    at most ``batch`` points at a time.

    :func:`unstable_count` of the values, with N(iω) e^{−iωτ} evaluated once per distinct delay and
    the unwrapped phase counted rather than summed (:func:`_phase_change`)."""
    taus, gains = np.broadcast_arrays(np.asarray(taus, float), np.asarray(gains, float))
    out = np.empty(taus.shape, dtype=int)
    lam = 1j * np.asarray(omegas, dtype=float)
    d = np.asarray(d, dtype=complex)
    flat_t, flat_g, flat_o = taus.ravel(), gains.ravel(), out.reshape(-1)
    limit = np.angle(leading) + degree * np.pi / 2
    delays, which = np.unique(flat_t, return_inverse=True)
    for k, tau in enumerate(delays):
        delayed = n * np.exp(-lam * tau)
        at = np.flatnonzero(which == k)
        for points in np.array_split(at, -(-at.size // batch)):
            change, last = _phase_change(d + flat_g[points, None] * delayed)
            tail = np.angle(np.exp(1j * (limit - last)))
            flat_o[points] = np.rint(degree / 2 - (change + tail) / np.pi).astype(int)
    return out


def _phase_change(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(Δ, arg of the last value) along the last axis of ``values``, Δ the change of the unwrapped phase
    (np.unwrap of np.angle) where every step turns by less than π: the principal arguments of the ends
    (a zero imaginary part taken as +0) and 2π for each step that crosses the negative real axis, which
    is a step between the closed upper half-plane (Im ≥ 0) and the open lower one turning through π:
    anticlockwise from above (Im(v_{j+1} conj v_j) > 0) or clockwise from below (< 0)."""
    imag, real = values.imag, values.real
    lower = imag < 0
    first, last = np.arctan2(imag[..., 0] + 0.0, real[..., 0]), np.arctan2(imag[..., -1] + 0.0, real[..., -1])
    down = ~lower[..., :-1] & lower[..., 1:]
    row, step = np.nonzero(down | (lower[..., :-1] & ~lower[..., 1:]))
    turn = imag[row, step + 1] * real[row, step] - real[row, step + 1] * imag[row, step]
    crossings = np.zeros(values.shape[0])
    np.add.at(crossings, row, np.where(down[row, step], 1.0 * (turn > 0), -1.0 * (turn < 0)))
    return last - first + 2 * np.pi * crossings, last


PHASE_STEP = np.pi / 4
"""Largest phase change of D(c + iω) accepted between neighbouring samples."""
SLOPE_MISMATCH = np.pi / 8
"""Largest accepted difference between that change and the trapezoidal integral of
the phase slope Re D'/D at the two samples (a turn hidden between samples shows here)."""
ROUNDS = 60
"""Rounds of splitting at most; an interval that still fails lies on a root."""
MAX_SAMPLES = 1 << 22
"""Samples per line at most: a line with more roots right of it than this resolves is not
counted (about 4 · 10⁶: a one-delay system at τ = 1000 with roots up to |λ| ≈ 600 needs 1.1 · 10⁶)."""


def count_right_of(evaluate, degree: int, lines, omega_max, step) -> np.ndarray:
    """Roots with Re λ > c_b of retarded characteristic functions D_b, b = 0 … B−1,
    by Stépán's formula on the line Re λ = c_b: the count is n/2 − Δ/π with Δ the
    change of arg D_b(c_b + iω) for ω from 0 to ∞ (D_b real on the real axis).

    ``evaluate(b, lam)`` returns D and D'/D at the points ``lam`` of the systems ``b``
    (index and point arrays of equal length). ``omega_max[b]`` must be so large that
    for ω ≥ ω_max every eigenvalue-like factor of D_b(λ)/λ^n keeps the phase of that
    quotient in (−π, π) and lets it go to 0 (for a matrix system: the eigenvalues of
    M(λ)/λ, M = Σ A_i e^{−λτ_i}, below sin(π/n) in modulus); the change beyond ω_max is
    then n(π/2 − arg(c + iω_max)) − Arg(D/λ^n) at ω_max, exactly.

    The samples start equidistant at most ``step[b]`` apart; an interval is split
    (into as many pieces as its phase change or slope suggests, two at least) until
    the wrapped phase change across every piece is at most :data:`PHASE_STEP` and
    agrees with the trapezoidal integral of the slope to :data:`SLOPE_MISMATCH`, in at
    most :data:`ROUNDS` rounds. Returns the counts, −1 where the line passes through or too
    near a root (an interval did not resolve, or D or its slope is not finite) or
    where more than :data:`MAX_SAMPLES` samples would be needed.
    """
    lines = np.asarray(lines, dtype=float)
    omega_max = np.broadcast_to(np.asarray(omega_max, dtype=float), lines.shape)
    step = np.broadcast_to(np.asarray(step, dtype=float), lines.shape)
    with np.errstate(all="ignore"):
        wanted = np.ceil(omega_max / step) + 1
    failed = ~(wanted <= MAX_SAMPLES)
    omega_max = np.where(failed, 1.0, omega_max)  # a failed system (e.g. an infinite bound) samples harmless points
    sizes = np.where(failed, 16, np.maximum(16, np.nan_to_num(wanted))).astype(int)
    system = np.repeat(np.arange(lines.size), sizes)
    start = np.concatenate([[0], np.cumsum(sizes)[:-1]])
    fraction = (np.arange(system.size) - start[system]) / (sizes[system] - 1)
    omega = omega_max[system] * fraction
    value, slope = evaluate(system, lines[system] + 1j * omega)
    for _ in range(ROUNDS):
        same = system[1:] == system[:-1]
        change, bad = _increments(omega, value, slope, same)
        width = omega[1:] - omega[:-1]
        stuck = bad & (width <= 1e-12 * np.maximum(1.0, np.abs(omega[1:])))
        failed[system[:-1][stuck]] = True
        split = np.flatnonzero(bad & ~stuck & ~failed[system[:-1]])
        if split.size == 0:
            break
        expected = np.maximum(np.abs(change[split]), 0.5 * width[split] * np.maximum(
            np.abs(slope[split].real), np.abs(slope[split + 1].real)))
        with np.errstate(invalid="ignore"):
            pieces = np.where(np.isfinite(expected), np.clip(np.ceil(2 * expected / PHASE_STEP), 2, 64), 2).astype(int)
        cut = np.repeat(split, pieces - 1)
        offset = np.arange(cut.size) - np.repeat(np.cumsum(pieces - 1) - (pieces - 1), pieces - 1) + 1
        mid_system = system[cut]
        mid = omega[cut] + width[cut] * offset / np.repeat(pieces, pieces - 1)
        mid_value, mid_slope = evaluate(mid_system, lines[mid_system] + 1j * mid)
        at = cut + 1  # the new samples go in order right after the left end of their interval
        system, omega = np.insert(system, at, mid_system), np.insert(omega, at, mid)
        value, slope = np.insert(value, at, mid_value), np.insert(slope, at, mid_slope)
    same = system[1:] == system[:-1]
    change, bad = _increments(omega, value, slope, same)
    failed[system[:-1][bad]] = True
    total = np.bincount(system[:-1][same], weights=change[same], minlength=lines.size)
    ends = np.flatnonzero(np.concatenate([system[1:] != system[:-1], [True]]))
    lam_end = lines + 1j * omega[ends]
    with np.errstate(all="ignore"):
        total += degree * (np.pi / 2 - np.angle(lam_end)) - np.angle(value[ends] / lam_end**degree)
    counts = degree / 2 - total / np.pi
    rounded = np.rint(counts)
    failed |= ~np.isfinite(counts) | (np.abs(counts - rounded) > 0.25)
    return np.where(failed, -1, np.where(np.isfinite(rounded), rounded, -1)).astype(int)


def _increments(omega, value, slope, same):
    """Wrapped phase changes between neighbouring samples and which intervals fail
    the resolution test (only intervals within one system, ``same``)."""
    with np.errstate(all="ignore"):
        unit = value / np.abs(value)
        change = np.angle(unit[1:] * np.conj(unit[:-1]))
        predicted = 0.5 * (omega[1:] - omega[:-1]) * (slope[1:].real + slope[:-1].real)
        bad = ~(np.abs(change) <= PHASE_STEP) | ~(np.abs(predicted - change) <= SLOPE_MISMATCH)
    return change, same & bad
