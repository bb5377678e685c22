"""What kind of root crosses at a stability edge: for a map, the critical
multiplier μ (largest modulus) is a fold (μ = +1), a flip (μ = −1) or a secondary
Hopf pair (complex); for continuous time, the rightmost root λ is a fold (real) or a
Hopf pair (complex). Also the vibration frequencies (26) of a critical multiplier
(act-and-wait paper, (24)–(26)). Scalar and vectorized; knows no model."""
from __future__ import annotations

import math

import numpy as np

PHASE_TOL = 1e-6
"""A multiplier whose phase is within this of 0 or π is real (fold or flip)."""
IMAG_TOL = 1e-9
"""A continuous-time root with |Im λ| ≤ IMAG_TOL·max(1, |λ|) is real (fold)."""


def multiplier_kind(mu):
    """``fold``, ``flip`` or ``hopf`` for the multiplier(s) ``mu`` (array in, array out)."""
    phase = np.abs(np.angle(mu))
    kind = np.where(phase < PHASE_TOL, "fold", np.where(np.pi - phase < PHASE_TOL, "flip", "hopf"))
    return str(kind) if kind.ndim == 0 else kind


def root_kind(lam) -> str:
    """``hopf`` (complex pair) or ``fold`` (real root) of a continuous-time root."""
    lam = complex(lam)
    return "hopf" if abs(lam.imag) > IMAG_TOL * max(1.0, abs(lam)) else "fold"


def critical_multiplier(multipliers) -> complex:
    """The multiplier of largest modulus (the one with positive imaginary part of a pair)."""
    return complex(max(multipliers, key=lambda z: (abs(z), z.imag)))


def critical_root(roots) -> complex:
    """The rightmost root (the one with positive imaginary part of a pair)."""
    return complex(max(roots, key=lambda z: (z.real, z.imag)))


def base_frequency(mu, period):
    """|arg μ|/(2πT): the lowest vibration frequency of (26) relative to the sampling
    frequency, T the principal period in sampling steps (array in, array out)."""
    return np.abs(np.angle(mu)) / (2 * np.pi * np.asarray(period, dtype=float))


def vibration_frequencies(multiplier: complex, period: float, f_max: float = 2.0) -> list[float]:
    """Frequencies φ/(2πT) ± … of (26) in units of the sampling frequency, every
    non-negative value ±φ/(2πT) + h/T below ``f_max``, sorted: φ = |arg μ1|, T the
    principal period in sampling steps (1 for a one-step map, K for act-and-wait)."""
    base = abs(math.atan2(multiplier.imag, multiplier.real)) / (2 * math.pi * period)
    found = set()
    h = 0
    while h / period - base < f_max:
        for value in (base + h / period, -base + h / period):
            if 0 <= value < f_max:
                found.add(round(value, 12))
        h += 1
    return sorted(found)
