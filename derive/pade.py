"""Padé approximants of the delay factor e^{−s} (s = λτ), numerically: their exact
coefficients, the method names ``padeMN`` and the state-space realization of a delay
system with every delay replaced by its approximant. Knows no model; the symbolic
approximant is :func:`derive.symbolic.delay.pade`."""
from __future__ import annotations

from fractions import Fraction
from math import factorial

import numpy as np


def coefficients(m: int, n: int) -> tuple[list[Fraction], list[Fraction]]:
    """Numerator and denominator coefficients of the [m/n] approximant of e^{−s},
    ascending in powers of s (exact rationals; the denominator's constant is 1):
    p_k = (−1)^k (m+n−k)! m! / ((m+n)! k! (m−k)!), q_k = (m+n−k)! n! / ((m+n)! k! (n−k)!).
    [0/1] is the lag 1/(1 + s)."""
    if m < 0 or n < 0 or m + n == 0:
        raise ValueError("Padé orders must be non-negative and not both zero")

    def term(k: int, order: int) -> Fraction:
        return Fraction(factorial(m + n - k) * factorial(order), factorial(m + n) * factorial(k) * factorial(order - k))

    return [(-1) ** k * term(k, m) for k in range(m + 1)], [term(k, n) for k in range(n + 1)]


def pade_order(name: str) -> tuple[int, int] | None:
    """(m, n) of a method name ``padeMN`` (one digit each), else None."""
    if len(name) == 6 and name.startswith("pade") and name[4:].isdigit():
        return int(name[4]), int(name[5])
    return None


def pade_realization(a0, delayed, m: int, n: int) -> np.ndarray:
    """State matrix of x' = A0 x + Σ A_i x(t − τ_i) with every delay replaced by its
    Padé [m/n] approximant (m ≤ n): its eigenvalues are the roots of
    det(λI − A0 − Σ A_i R_mn(λτ_i)) = 0. With A_i = U_i V_iᵀ of rank r_i (SVD), the
    signal V_iᵀ x passes through a controllable canonical realization of R_mn(λτ_i),
    n states per component, so that no uncoupled filter poles are added."""
    if not 0 <= m <= n or n < 1:
        raise ValueError(f"Padé [{m}/{n}]: need 0 <= m <= n and n >= 1 for a state-space realization")
    num_c, den_c = (list(map(float, c)) for c in coefficients(m, n))
    a0 = np.asarray(a0, dtype=float)
    size = a0.shape[0]
    blocks, inputs, outputs, direct = [], [], [], np.zeros_like(a0)
    for a, tau in delayed:
        a = np.asarray(a, dtype=float)
        den_l = [c * tau**k for k, c in enumerate(den_c)]
        num_l = [c * tau**k for k, c in enumerate(num_c)] + [0.0] * (n - m)
        lead = den_l[n]
        alpha = [c / lead for c in den_l]
        beta = [c / lead for c in num_l]
        d = beta[n]
        comp = np.zeros((n, n))
        comp[:-1, 1:] = np.eye(n - 1)
        comp[-1, :] = [-x for x in alpha[:n]]
        c = np.array([beta[k] - d * alpha[k] for k in range(n)])
        e_n = np.zeros((n, 1))
        e_n[-1, 0] = 1.0
        u, sv, vt = np.linalg.svd(a)
        rank = int(np.count_nonzero(sv > 1e-13 * max(1.0, sv.max(initial=0.0))))
        left, right = u[:, :rank] * sv[:rank], vt[:rank]
        blocks.append(np.kron(comp, np.eye(rank)))
        inputs.append(np.kron(e_n, right))
        outputs.append(left @ np.kron(c[None, :], np.eye(rank)))
        direct = direct + d * a
    lag = sum(b.shape[0] for b in blocks)
    big = np.zeros((size + lag, size + lag))
    big[:size, :size] = a0 + direct
    start = size
    for block, b_in, c_out in zip(blocks, inputs, outputs):
        stop = start + block.shape[0]
        big[:size, start:stop] = c_out
        big[start:stop, :size] = b_in
        big[start:stop, start:stop] = block
        start = stop
    return big


def _rational(coefficients: list[float], s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A polynomial with ascending ``coefficients`` and its derivative at ``s``."""
    value = np.zeros_like(s)
    slope = np.zeros_like(s)
    for k in range(len(coefficients) - 1, -1, -1):
        slope = slope * s + value
        value = value * s + coefficients[k]
    return value, slope


def refine_roots(a0, delayed, m: int, n: int, guesses, tol: float, steps: int = 30) -> tuple[np.ndarray, np.ndarray]:
    """Newton's method on det(λI − A0 − Σ A_i R_mn(λτ_i)) = 0 from every guess:
    λ ← λ − 1/tr(Δ(λ)⁻¹Δ'(λ)), R_mn = N/D the [m/n] approximant of e^{−s}. Returns the
    roots and the last step sizes (inf where a step failed)."""
    num, den = (list(map(float, c)) for c in coefficients(m, n))
    a0 = np.asarray(a0, dtype=float)
    mats = [(np.asarray(a, dtype=float), float(tau)) for a, tau in delayed]
    eye = np.eye(a0.shape[0])
    lam = np.array(guesses, dtype=complex)
    last = np.full(lam.shape, np.inf)
    for _ in range(steps):
        delta = lam[:, None, None] * eye - a0
        slope = np.broadcast_to(eye, delta.shape).astype(complex)
        for a, tau in mats:
            s = lam * tau
            p, dp = _rational(num, s)
            q, dq = _rational(den, s)
            with np.errstate(all="ignore"):
                r, dr = p / q, (dp * q - p * dq) / (q * q)
            delta = delta - a * r[:, None, None]
            slope = slope - a * (tau * dr)[:, None, None]
        with np.errstate(all="ignore"):
            try:
                trace = np.trace(np.linalg.solve(delta, slope), axis1=-2, axis2=-1)
            except np.linalg.LinAlgError:
                return lam, np.full(lam.shape, np.inf)
            step = np.where(np.isfinite(trace) & (trace != 0), 1.0 / trace, np.inf)
        lam = np.where(np.isfinite(step), lam - step, lam)
        last = np.abs(step)
        if np.all(last <= tol * np.maximum(1.0, np.abs(lam))):
            break
    return lam, last
