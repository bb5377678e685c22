"""Rightmost characteristic roots of linear retarded delay systems

    x'(t) = A0 x(t) + Σ_i A_i x(t − τ_i),   Δ(λ) = λI − A0 − Σ_i A_i e^{−λτ_i},

by Chebyshev collocation of the infinitesimal generator on [−τ_max, 0] (Breda,
Maset & Vermiglio; the method of TRACE-DDE and DDE-BIFTOOL) and Newton refinement
of every candidate on the exact characteristic equation det Δ(λ) = 0. Knows no model.

A root is reported as converged only if its last Newton step and its relative
residual σ_min(Δ(λ)) / (|λ| + ‖A0‖ + Σ‖A_i‖ |e^{−λτ_i}|) are below the tolerance,
and if the roots right of the reported abscissa agree between two discretization
sizes N and ≈ 1.5 N.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from threadpoolctl import ThreadpoolController

MAX_NODES = 256
NEWTON_STEPS = 40
BLAS = ThreadpoolController()  # eigenvalues of these sizes run several times faster on one BLAS thread
SPARE = 4  # candidates refined beyond the requested count, so that no conjugate partner is cut off


@dataclass(frozen=True)
class Spectrum:
    """Refined roots sorted by decreasing real part, with their accuracy.

    ``steps`` are the sizes of the last Newton steps (the achieved accuracy of each
    root), ``residuals`` the relative residuals; ``converged`` is False if any root
    failed the tolerance or the discretization check, and ``reason`` says why.
    ``excluded`` are the roots at the origin removed on request."""

    roots: np.ndarray
    steps: np.ndarray
    residuals: np.ndarray
    converged: bool
    nodes: int
    reason: str = ""
    excluded: np.ndarray = field(default_factory=lambda: np.zeros(0, complex))

    @property
    def abscissa(self) -> float:
        return float(self.roots.real.max()) if self.roots.size else -math.inf

    @property
    def accuracy(self) -> float:
        return float(max(self.steps.max(initial=0.0), self.residuals.max(initial=0.0)))

    def unstable(self) -> int:
        """Number of roots in the closed right half-plane."""
        return int(np.count_nonzero(self.roots.real >= 0))


def system(a0, delayed) -> tuple[np.ndarray, list[np.ndarray], np.ndarray]:
    """Checked float arrays (A0, [A_i], [τ_i]) from ``a0`` and pairs (A_i, τ_i)."""
    a0 = np.array(a0, dtype=float, ndmin=2)
    if a0.ndim != 2 or a0.shape[0] != a0.shape[1]:
        raise ValueError(f"A0 must be a square matrix, got shape {a0.shape}")
    if not np.all(np.isfinite(a0)):
        raise ValueError("A0 has a NaN or infinite entry")
    mats, taus = [], []
    for i, (a, tau) in enumerate(delayed, start=1):
        a = np.array(a, dtype=float, ndmin=2)
        if a.shape != a0.shape:
            raise ValueError(f"A{i} has shape {a.shape}, A0 has {a0.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"A{i} has a NaN or infinite entry")
        tau = float(tau)
        if not (math.isfinite(tau) and tau > 0):
            raise ValueError(f"delay tau{i} = {tau!r} must be positive and finite")
        mats.append(a)
        taus.append(tau)
    if not mats:
        raise ValueError("a delay system needs at least one delayed term")
    return a0, mats, np.array(taus)


def root_bound(a0, mats, taus, sigma: float = 0.0) -> float:
    """R with |λ| ≤ R for every root with Re λ ≥ σ: λ is an eigenvalue of
    A0 + Σ A_i e^{−λτ_i} and |e^{−λτ_i}| ≤ e^{−στ_i}, so
    |λ| ≤ ‖S⁻¹A0S‖ + Σ e^{−στ_i}‖S⁻¹A_iS‖ for any diagonal S, here the one that
    balances |A0| + Σ e^{−στ_i}|A_i| (Osborne's iteration)."""
    weights = [math.exp(min(-sigma * tau, 700.0)) for tau in taus]
    total = np.abs(a0) + sum(w * np.abs(a) for w, a in zip(weights, mats))
    scale = np.ones(a0.shape[0])
    off = ~np.eye(a0.shape[0], dtype=bool)
    for _ in range(20):
        for i in range(a0.shape[0]):
            b = total * scale[None, :] / scale[:, None]
            row, col = (b[i] * off[i]).sum(), (b[:, i] * off[:, i]).sum()
            if row > 0 and col > 0:
                scale[i] *= math.sqrt(row / col)
    similar = lambda a: a * scale[None, :] / scale[:, None]  # noqa: E731
    return float(np.linalg.norm(similar(a0), 2) + sum(w * np.linalg.norm(similar(a), 2)
                                                      for w, a in zip(weights, mats)))


def chebyshev(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Chebyshev extreme points x_j = cos(πj/n), j = 0…n, and the differentiation
    matrix on them (Trefethen, Spectral Methods in MATLAB, cheb.m)."""
    x = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.ones(n + 1)
    c[0] = c[-1] = 2.0
    c *= (-1.0) ** np.arange(n + 1)
    dx = x[:, None] - x[None, :]
    d = np.outer(c, 1.0 / c) / (dx + np.eye(n + 1))
    return x, d - np.diag(d.sum(axis=1))


def _lagrange(x: np.ndarray, point: float) -> np.ndarray:
    """Values at ``point`` of the Lagrange basis on the Chebyshev points ``x``
    (barycentric formula, weights (−1)^j halved at the ends)."""
    hit = np.isclose(x, point, rtol=0, atol=1e-15)
    if hit.any():
        return hit.astype(float)
    w = (-1.0) ** np.arange(x.size)
    w[0] *= 0.5
    w[-1] *= 0.5
    terms = w / (point - x)
    return terms / terms.sum()


def generator(a0, mats, taus, nodes: int) -> np.ndarray:
    """Collocation matrix of size n(N+1) of the infinitesimal generator: its
    eigenvalues approximate the rightmost characteristic roots."""
    n, tmax = a0.shape[0], float(taus.max())
    x, d = chebyshev(nodes)
    big = np.kron(d * (2.0 / tmax), np.eye(n))
    big[:n, :] = 0.0
    big[:n, :n] = a0
    for a, tau in zip(mats, taus):
        weights = _lagrange(x, 1.0 - 2.0 * tau / tmax)
        big[:n, :] += np.kron(weights[None, :], a)
    return big


def characteristic(a0, mats, taus, lam) -> tuple[np.ndarray, np.ndarray]:
    """Δ(λ) and Δ'(λ) for an array of λ: shapes (..., n, n)."""
    lam = np.asarray(lam, dtype=complex)
    eye = np.eye(a0.shape[0])
    delta = lam[..., None, None] * eye - a0
    slope = np.broadcast_to(eye, delta.shape).astype(complex)
    for a, tau in zip(mats, taus):
        e = np.exp(-lam * tau)[..., None, None]
        delta = delta - a * e
        slope = slope + tau * a * e
    return delta, slope


def residual(a0, mats, taus, lam) -> np.ndarray:
    """Relative residual σ_min(Δ(λ)) / (|λ| + ‖A0‖ + Σ‖A_i‖ |e^{−λτ_i}|)."""
    lam = np.asarray(lam, dtype=complex)
    delta, _ = characteristic(a0, mats, taus, lam)
    scale = np.abs(lam) + np.linalg.norm(a0, 2)
    for a, tau in zip(mats, taus):
        scale = scale + np.linalg.norm(a, 2) * np.abs(np.exp(-lam * tau))
    return np.linalg.svd(delta, compute_uv=False)[..., -1] / scale


def newton(a0, mats, taus, guesses, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Newton's method on det Δ(λ) = 0 for all guesses at once:
    λ ← λ − 1 / tr(Δ(λ)^{-1} Δ'(λ)). Returns the roots and the last step sizes."""
    lam = np.array(guesses, dtype=complex)
    step = np.full(lam.shape, np.inf)
    active = np.ones(lam.shape, bool)
    for _ in range(NEWTON_STEPS):
        if not active.any():
            break
        delta, slope = characteristic(a0, mats, taus, lam[active])
        with np.errstate(all="ignore"):
            try:
                trace = np.trace(np.linalg.solve(delta, slope), axis1=-2, axis2=-1)
            except np.linalg.LinAlgError:
                trace = np.array([_trace(d, s) for d, s in zip(delta, slope)])
            dl = np.where(np.isfinite(trace) & (trace != 0), 1.0 / trace, 0.0)
        lam[active] -= dl
        step[active] = np.abs(dl)
        done = np.abs(dl) <= tol * np.maximum(1.0, np.abs(lam[active]))
        index = np.flatnonzero(active)
        active[index[done]] = False
    return lam, step


def _trace(delta, slope) -> complex:
    try:
        return complex(np.trace(np.linalg.solve(delta, slope)))
    except np.linalg.LinAlgError:
        return complex("inf")


def _radius(nodes: int, taus) -> float:
    """Modulus up to which N collocation nodes resolve e^{λθ} on [−τ_max, 0]
    (Chebyshev coefficients of e^{cx} decay fast beyond degree c = |λ|τ_max/2;
    N − 4 ≥ 2c keeps a margin)."""
    return (nodes - 4.0) / float(taus.max())


def _nodes_for(radius: float, taus) -> int:
    return int(min(MAX_NODES, max(12, math.ceil(radius * float(taus.max())) + 12)))


def _refine(a0, mats, taus, nodes, right_of, count, tol):
    """Refined distinct roots from the discretization with ``nodes``, among the
    candidates it resolves (|λ| within :func:`_radius`): every one right of
    ``right_of`` and at least the ``count`` rightmost."""
    eigs = np.linalg.eigvals(generator(a0, mats, taus, nodes))
    eigs = eigs[np.argsort(-eigs.real)]
    eigs = eigs[np.abs(eigs) <= _radius(nodes, taus)]
    chosen = eigs[:count]
    if right_of is not None:
        chosen = eigs[:max(count, int(np.count_nonzero(eigs.real > right_of)))]
    roots, steps = newton(a0, mats, taus, chosen, tol)
    keep = np.isfinite(roots)
    roots, steps = roots[keep], steps[keep]
    order = np.argsort(-roots.real, kind="stable")
    distinct, dsteps = [], []
    for z, s in zip(roots[order], steps[order]):
        if all(abs(z - w) > 1e-7 * max(1.0, abs(z)) for w in distinct):
            distinct.append(z)
            dsteps.append(s)
    return np.array(distinct, dtype=complex), np.array(dsteps)


def rightmost(a0, delayed, count: int = 3, right_of: float | None = None, tol: float = 1e-10,
              nodes: int | None = None, exclude_origin: int = 0) -> Spectrum:
    """Rightmost characteristic roots of x' = A0 x + Σ A_i x(t − τ_i).

    ``delayed`` is a sequence of pairs (A_i, τ_i). The result holds the ``count``
    rightmost roots and every root right of ``right_of`` (e.g. 0 to count the
    unstable ones). ``nodes`` fixes the first discretization size N (default: one
    that resolves the bound of :func:`root_bound`). N grows until two sizes N and
    ≈ 1.5 N give the same roots and N resolves every modulus that a root right of the
    reported ones can have; otherwise (N = MAX_NODES) the result is flagged not
    converged with the reason. ``exclude_origin`` removes that many roots at λ = 0
    (structural roots of a cyclic coordinate) and fails if they are not there.
    """
    with BLAS.limit(limits=1, user_api="blas"):
        try:
            return _rightmost(a0, delayed, count, right_of, tol, nodes, exclude_origin)
        except np.linalg.LinAlgError as error:
            empty = np.zeros(0)
            return Spectrum(empty.astype(complex), empty, empty, False, 0, f"linear algebra failed: {error}")


def _rightmost(a0, delayed, count, right_of, tol, nodes, exclude_origin) -> Spectrum:
    a0, mats, taus = system(a0, delayed)
    if count < 1:
        raise ValueError("count must be at least 1")
    if not (tol > 0 and math.isfinite(tol)):
        raise ValueError("tol must be positive")
    want = count + exclude_origin
    n1 = nodes or _nodes_for(root_bound(a0, mats, taus, right_of or 0.0), taus)
    while True:
        n2 = min(MAX_NODES, n1 + max(6, n1 // 2))
        r1, s1 = _refine(a0, mats, taus, n1, right_of, want + SPARE, tol)
        if r1.size < want:
            if n1 >= MAX_NODES:
                reason = f"fewer than {want} roots resolved with N = {MAX_NODES}"
                break
            n1 = n2
            continue
        r2, _ = _refine(a0, mats, taus, n2, right_of, want + SPARE, tol)
        agree = _agree(r1, r2, _reported(r1, want, right_of), tol)
        edge = right_of if right_of is not None else r1[want - 1].real
        need = root_bound(a0, mats, taus, edge)
        if agree and need <= _radius(n1, taus):
            reason = ""
            break
        if n1 >= MAX_NODES:
            reason = (f"roots right of Re = {edge:.6g} may reach |lambda| = {need:.6g}, beyond the "
                      f"{_radius(n1, taus):.6g} that N = {MAX_NODES} resolves" if agree else
                      f"the discretization did not converge up to N = {MAX_NODES}")
            break
        n1 = max(n2, _nodes_for(need, taus))
    keep = min(_reported(r1, want, right_of), r1.size)
    if 0 < keep < r1.size and abs(r1[keep].imag) > 0 and abs(r1[keep] - np.conj(r1[keep - 1])) <= 1e-7 * abs(r1[keep]):
        keep += 1
    roots, steps = r1[:keep], s1[:keep]
    excluded = np.zeros(0, complex)
    if exclude_origin:
        at_origin = np.flatnonzero(np.abs(roots) <= 1e3 * tol)
        if at_origin.size < exclude_origin:
            raise ValueError(f"expected {exclude_origin} structural root(s) at the origin, found {at_origin.size}")
        drop = at_origin[:exclude_origin]
        excluded = roots[drop]
        roots, steps = np.delete(roots, drop), np.delete(steps, drop)
    res = residual(a0, mats, taus, roots) if roots.size else np.zeros(0)
    ok = bool(np.all(steps <= tol * np.maximum(1.0, np.abs(roots))) and np.all(res <= max(1e3 * tol, 1e-12)))
    if not ok and not reason:
        reason = "Newton's method did not reach the tolerance for every root"
    return Spectrum(roots, steps, res, ok and not reason, n1, reason, excluded)


def _reported(roots: np.ndarray, want: int, right_of: float | None) -> int:
    """How many of the sorted ``roots`` a result reports: ``want``, or every root
    right of ``right_of`` if there are more."""
    return max(want, int(np.count_nonzero(roots.real > right_of)) if right_of is not None else 0)


def _agree(r1: np.ndarray, r2: np.ndarray, keep: int, tol: float) -> bool:
    """The ``keep`` rightmost roots of the first discretization are roots of the
    second, and the second has no other root right of them."""
    if r1.size < keep:
        return False
    edge = r1[keep - 1].real
    margin = 1e-6 * (1.0 + abs(edge))
    close = lambda z, other: np.any(np.abs(other - z) <= 1e3 * tol * max(1.0, abs(z)))  # noqa: E731
    return all(close(z, r2) for z in r1[r1.real >= edge - margin]) and \
        all(close(z, r1) for z in r2[r2.real >= edge + margin])


def companion(coefs, delays) -> tuple[np.ndarray, list[tuple[np.ndarray, float]]]:
    """A delay system whose characteristic function is the scalar quasi-polynomial
    h(λ) = Σ_i p_i(λ) e^{−λτ_i}, rows of ``coefs`` ascending in powers of λ (QPmR's
    convention). The delay-free row must hold the highest power (retarded)."""
    coefs = np.atleast_2d(np.array(coefs, dtype=float))
    delays = np.array(delays, dtype=float)
    if coefs.shape[0] != delays.size:
        raise ValueError("one row of coefficients per delay")
    if np.any(delays < 0) or not np.all(np.isfinite(delays)):
        raise ValueError("delays must be non-negative and finite")
    degree = max(np.flatnonzero(row).max(initial=-1) for row in coefs)
    free = np.isclose(delays, 0.0, atol=0)
    lead = coefs[free, degree].sum() if degree >= 0 else 0.0
    if degree < 1 or lead == 0 or np.any(coefs[~free, degree] != 0):
        raise ValueError("quasi-polynomial must be retarded: the highest power only without delay")

    def last_row(row):
        a = np.zeros((degree, degree))
        a[-1, :] = -row[:degree] / lead
        return a

    a0 = last_row(coefs[free].sum(axis=0))
    a0[:-1, 1:] = np.eye(degree - 1)
    return a0, [(last_row(coefs[i]), float(tau)) for i, tau in enumerate(delays) if not free[i]]
