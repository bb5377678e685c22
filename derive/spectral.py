"""Rightmost characteristic roots of linear retarded delay systems

    x'(t) = A0 x(t) + Σ_i A_i x(t − τ_i),   Δ(λ) = λI − A0 − Σ_i A_i e^{−λτ_i},

by Chebyshev collocation of the infinitesimal generator on [−τ_max, 0] (Breda,
Maset & Vermiglio; the method of TRACE-DDE and DDE-BIFTOOL), Newton refinement of
every candidate on the exact characteristic equation det Δ(λ) = 0, and an a
posteriori proof that no root was missed: the argument principle (Stépán's formula,
:func:`derive.quasipolynomial.count_right_of`) counts the roots right of a line
Re λ = c drawn between the reported roots and the rest, and the count must equal the
number of reported roots. Knows no model.

Only the history of the delayed outputs y = Vᵀx is discretized (V spans the row
spaces of the A_i, rank r), so the collocation matrix has size n + rN instead of
n(N + 1), with the same characteristic roots (:func:`generator`). N is chosen to
resolve the roots that are asked for, not twice as many; when the count says that a
root is missing, N grows.

A root is reported as converged only if its last Newton step and its relative
residual σ_min(Δ(λ)) / (|λ| + ‖A0‖ + Σ‖A_i‖ |e^{−λτ_i}|) are below the tolerance,
and the argument principle confirms that every root right of the line is reported.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np
from threadpoolctl import ThreadpoolController

from . import quasipolynomial

MAX_NODES = 400
NEWTON_STEPS = 40
BLAS = ThreadpoolController()  # eigenvalues of these sizes run several times faster on one BLAS thread
SPARE = 4  # candidates refined beyond the reported ones: conjugate partners and the gap below them
RESOLUTION = 0.5
"""N − 12 ≥ RESOLUTION · |λ| τ_max: the collocation eigenvalue near a root of modulus |λ| lies
well inside Newton's basin (measured on the drill and two-DOF systems, τ_max from 0.09 to 30:
relative error 3e-5 or better at this ratio, 1e-12 at 0.6 of it); a root missed for want of
resolution shows in the count, and N grows."""
SMALL_NODES = 40
"""Discretizations this small are cheaper than a sharper estimate of their size."""
CHUNK = 1 << 15
"""Points of a count evaluated at a time (the characteristic matrices of a chunk and their
solves take a few MB for small n)."""
GAP = 1e-5
"""The verifying line keeps this relative distance (1 + |c|) from the nearest root on either side."""
TAIL = 0.9
"""ω_max = R_c / (TAIL · sin(π/n)): beyond it the eigenvalues of M(λ)/λ stay below TAIL · sin(π/n)."""


@dataclass(frozen=True)
class Spectrum:
    """Refined roots sorted by decreasing real part, with their accuracy.

    ``steps`` are the sizes of the last Newton steps (the achieved accuracy of each
    root), ``residuals`` the relative residuals; ``converged`` is False if any root
    failed the tolerance or the argument principle counts another number of roots right
    of the verifying line, and ``reason`` says why. ``excluded`` are the roots at the
    origin removed on request; ``line`` is the abscissa c of the verifying line (every
    root with Re λ > c is in ``roots`` or ``excluded`` when converged). ``complete`` is
    False where the line lies right of the ``right_of`` asked for: more roots lie there than
    the result holds (at most ``most``, or :data:`LEADING` where the root chains could resolve
    only the rightmost ones), so the roots are the rightmost ones, not all of them."""

    roots: np.ndarray
    steps: np.ndarray
    residuals: np.ndarray
    converged: bool
    nodes: int
    reason: str = ""
    excluded: np.ndarray = field(default_factory=lambda: np.zeros(0, complex))
    line: float = math.nan
    complete: bool = True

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


BALANCING = 4


def balancing(total) -> np.ndarray:
    """The diagonal S (its entries, shape (..., n)) that about balances the row and column
    sums of the non-negative matrices ``total`` off the diagonal: :data:`BALANCING` damped
    simultaneous steps s_i ← s_i (row_i/col_i)^{1/4} from S = I. Any positive S serves a
    bound ‖S⁻¹AS‖; this one makes it small (:func:`root_bound`, :mod:`derive.certify_delay`)."""
    total = np.asarray(total, dtype=float)
    off = total * (1.0 - np.eye(total.shape[-1]))
    scale = np.ones(total.shape[:-1])
    with np.errstate(all="ignore"):
        for _ in range(BALANCING):
            b = off * scale[..., None, :] / scale[..., :, None]
            row, col = b.sum(axis=-1), b.sum(axis=-2)
            ok = (row > 0) & (col > 0)
            scale = scale * (np.where(ok, row, 1.0) / np.where(ok, col, 1.0)) ** 0.25
    return scale


def root_bound(a0, mats, taus, sigma=0.0):
    """R with |λ| ≤ R for every root with Re λ ≥ σ: λ is an eigenvalue of
    A0 + Σ A_i e^{−λτ_i} and |e^{−λτ_i}| ≤ e^{−στ_i}, so
    |λ| ≤ ‖S⁻¹A0S‖ + Σ e^{−στ_i}‖S⁻¹A_iS‖ for any diagonal S, here one that about
    balances the row and column sums of |A0| + Σ e^{−στ_i}|A_i| (:data:`BALANCING`
    damped simultaneous steps s_i ← s_i (row_i/col_i)^{1/4}; within 20 % of Osborne's
    balancing on the drill and two-DOF systems), each norm bounded by
    ‖·‖₂ ≤ (‖·‖₁‖·‖∞)^{1/2}.

    Batched: ``a0`` and each of ``mats`` of shape (..., n, n), each of ``taus`` and
    ``sigma`` broadcastable to (...); a float for a single system."""
    a0 = np.asarray(a0, dtype=float)
    sigma = np.asarray(sigma, dtype=float)
    with np.errstate(all="ignore"):  # a line far left at a long delay: the weights overflow, the bound is inf
        weights = [np.exp(np.minimum(-sigma * np.asarray(tau, dtype=float), 700.0)) for tau in taus]
        total = np.abs(a0) + sum(w[..., None, None] * np.abs(a) for w, a in zip(weights, mats))
        scale = balancing(total)

        def norm(a):
            similar = np.abs(a * scale[..., None, :] / scale[..., :, None])
            return np.sqrt(similar.sum(axis=-2).max(axis=-1) * similar.sum(axis=-1).max(axis=-1))

        bound = norm(a0) + sum(w * norm(a) for w, a in zip(weights, mats))
    bound = np.where(np.isfinite(bound), bound, np.inf)
    return float(bound) if np.ndim(bound) == 0 else bound


def modulus_estimate(a0, mats, taus, sigma, samples: int = 16):
    """The largest spectral radius of A0 + Σ A_i z_i over sampled |z_i| = e^{−στ_i}
    (deterministic samples of the torus): every root with Re λ ≥ σ has |λ| ≤ the
    maximum over the whole torus (λ is an eigenvalue of A0 + Σ A_i e^{−λτ_i}, and the
    spectral radius is subharmonic in z, so the maximum over |z_i| ≤ e^{−στ_i} lies on
    the torus). Sampled, so not a bound: it sizes the discretization, the argument
    principle verifies. ``sigma`` may be a sequence (one estimate each)."""
    sigmas = np.atleast_1d(np.asarray(sigma, dtype=float))
    radii = np.exp(np.minimum(-sigmas[:, None] * np.asarray(taus, dtype=float)[None, :], 700.0))
    primes = [p for p in range(2, 8 * len(mats) + 8) if all(p % q for q in range(2, int(p**0.5) + 1))]
    steps = np.sqrt(np.array(primes[:len(mats)], dtype=float)) % 1.0  # a Kronecker sequence on the torus
    turns = (np.arange(samples)[:, None] * (1.0 / samples if len(mats) == 1 else steps[None, :])) % 1.0
    z = radii[:, None, :] * np.exp(2j * np.pi * turns)[None, :, :]
    stack = a0 + sum(z[:, :, i, None, None] * a for i, a in enumerate(mats))
    with np.errstate(all="ignore"):
        value = np.abs(np.linalg.eigvals(stack)).max(axis=(1, 2))
    value = np.where(np.isfinite(value), value, np.inf)
    return float(value[0]) if np.ndim(sigma) == 0 else value


@functools.lru_cache(maxsize=64)
def chebyshev(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Chebyshev extreme points x_j = cos(πj/n), j = 0…n, and the differentiation
    matrix on them (Trefethen, Spectral Methods in MATLAB, cheb.m); cached, read-only."""
    x = np.cos(np.pi * np.arange(n + 1) / n)
    c = np.ones(n + 1)
    c[0] = c[-1] = 2.0
    c *= (-1.0) ** np.arange(n + 1)
    dx = x[:, None] - x[None, :]
    d = np.outer(c, 1.0 / c) / (dx + np.eye(n + 1))
    d = d - np.diag(d.sum(axis=1))
    x.flags.writeable = d.flags.writeable = False
    return x, d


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


def history_basis(mats) -> np.ndarray:
    """An orthonormal basis V (n × r) of the joint row space of the A_i: every
    A_i = A_i V Vᵀ, so only y = Vᵀx enters the delayed terms."""
    _, s, vt = np.linalg.svd(np.vstack(mats))
    rank = int(np.count_nonzero(s > 1e-13 * s[0])) if s.size and s[0] > 0 else 0
    return vt[:rank].T


def generator(a0, mats, taus, nodes: int, basis: np.ndarray | None = None) -> np.ndarray:
    """Collocation matrix of the infinitesimal generator on (x(0), y(θ_1), …, y(θ_N)),
    y = Vᵀx (:func:`history_basis`, rank r) at the Chebyshev nodes θ_j of
    [−τ_max, 0] (θ_0 = 0, where y = Vᵀx(0)); size n + rN.

    An eigenvector is x(0) = v, y(θ_j) = s_j(λ) Vᵀv with the collocation's rational
    approximant s_j of e^{λθ_j}, so its eigenvalues are the zeros of
    det(λI − A0 − Σ A_i s(λ, −τ_i)): those of the full collocation of x on the same
    nodes (Breda, Maset & Vermiglio) without its n − r spurious copies of the
    differentiation matrix's eigenvalues. ``basis`` is V if already at hand."""
    n, tmax = a0.shape[0], float(taus.max())
    basis = history_basis(mats) if basis is None else basis
    r = basis.shape[1]
    x, d = chebyshev(nodes)
    d = d * (2.0 / tmax)
    big = np.zeros((n + r * nodes, n + r * nodes))
    big[:n, :n] = a0
    top = big[:n, n:].reshape(n, nodes, r)
    for a, tau in zip(mats, taus):
        weights = _lagrange(x, 1.0 - 2.0 * tau / tmax)
        big[:n, :n] += weights[0] * a
        top += weights[None, 1:, None] * (a @ basis)[:, None, :]
    big[n:, :n] = (d[1:, :1, None] * basis.T[None]).reshape(r * nodes, n)
    history = big[n:, n:].reshape(nodes, r, nodes, r)
    for k in range(r):
        history[:, k, :, k] = d[1:, 1:]
    return big


def characteristic(a0, mats, taus, lam) -> tuple[np.ndarray, np.ndarray]:
    """Δ(λ) and Δ'(λ) for an array of λ: shapes (..., n, n). Also batched: ``a0`` and
    each of ``mats`` of shape (..., n, n), each of ``taus`` of shape (...)."""
    lam = np.asarray(lam, dtype=complex)
    eye = np.eye(a0.shape[-1])
    delta = lam[..., None, None] * eye - a0
    slope = np.broadcast_to(eye, delta.shape).astype(complex)
    with np.errstate(over="ignore", invalid="ignore"):
        for a, tau in zip(mats, taus):
            term = a * np.exp(-lam * tau)[..., None, None]
            delta -= term
            slope += np.asarray(tau)[..., None, None] * term
    return delta, slope


def residual(a0, mats, taus, lam) -> np.ndarray:
    """Relative residual σ_min(Δ(λ)) / (|λ| + ‖A0‖ + Σ‖A_i‖ |e^{−λτ_i}|)."""
    lam = np.asarray(lam, dtype=complex)
    delta, _ = characteristic(a0, mats, taus, lam)
    scale = np.abs(lam) + np.linalg.norm(a0, 2, axis=(-2, -1))
    for a, tau in zip(mats, taus):
        scale = scale + np.linalg.norm(a, 2, axis=(-2, -1)) * np.abs(np.exp(-lam * tau))
    return np.linalg.svd(delta, compute_uv=False)[..., -1] / scale


def _log_derivative(delta, slope) -> np.ndarray:
    """tr(Δ⁻¹Δ') = (det Δ)'/det Δ for stacks of matrices; inf where Δ is singular."""
    with np.errstate(all="ignore"):
        try:
            return np.trace(np.linalg.solve(delta, slope), axis1=-2, axis2=-1)
        except np.linalg.LinAlgError:
            return np.array([_trace(d, s) for d, s in zip(delta, slope)], dtype=complex)


def _trace(delta, slope) -> complex:
    try:
        return complex(np.trace(np.linalg.solve(delta, slope)))
    except np.linalg.LinAlgError:
        return complex("inf")


def newton(a0, mats, taus, guesses, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Newton's method on det Δ(λ) = 0 for all guesses at once:
    λ ← λ − 1 / tr(Δ(λ)^{-1} Δ'(λ)). Returns the roots and the last step sizes.
    Batched like :func:`characteristic`: then ``guesses`` has the batch shape."""
    lam = np.array(guesses, dtype=complex)
    step = np.full(lam.shape, np.inf)
    active = np.ones(lam.shape, bool)
    batched = np.ndim(a0) > 2
    for _ in range(NEWTON_STEPS):
        if not active.any():
            break
        if batched:
            pick = (lambda m: m[active])  # noqa: E731
            delta, slope = characteristic(pick(a0), [pick(a) for a in mats], [pick(np.asarray(t)) for t in taus],
                                          lam[active])
        else:
            delta, slope = characteristic(a0, mats, taus, lam[active])
        trace = _log_derivative(delta, slope)
        with np.errstate(all="ignore"):
            dl = np.where(np.isfinite(trace) & (trace != 0), 1.0 / trace, 0.0)
        lam[active] -= dl
        step[active] = np.abs(dl)
        done = np.abs(dl) <= tol * np.maximum(1.0, np.abs(lam[active]))
        index = np.flatnonzero(active)
        active.flat[index[done]] = False
    return lam, step


def counts_right_of(a0, mats, taus, lines, ranks=None, bound=None) -> np.ndarray:
    """Number of characteristic roots with Re λ > c for each line c of ``lines``, by
    the argument principle (:func:`derive.quasipolynomial.count_right_of`); −1 where
    a root lies on or too near the line. Batched: ``a0`` and each of ``mats`` of shape
    (..., n, n), each of ``taus`` and ``lines`` broadcastable to (...); ``ranks`` of the
    A_i (they set the first sampling step) and ``bound`` (:func:`root_bound` at the
    lines) if known."""
    a0 = np.asarray(a0, dtype=float)
    shape = np.broadcast_shapes(a0.shape[:-2], *(np.shape(t) for t in taus), np.shape(lines))
    n = a0.shape[-1]
    flat = lambda m, tail=(n, n): np.broadcast_to(m, shape + tail).reshape((-1,) + tail)  # noqa: E731
    a0f, matf = flat(a0), [flat(np.asarray(a, float)) for a in mats]
    tauf = [flat(np.asarray(t, float), ()) for t in taus]
    linef = flat(np.asarray(lines, float), ())
    tail = TAIL * math.sin(math.pi / max(n, 2))
    omega_max = (root_bound(a0f, matf, tauf, linef) if bound is None else np.ravel(bound)) / tail
    ranks = [np.linalg.matrix_rank(a) for a in matf] if ranks is None else ranks
    rate = sum(k * t for k, t in zip(ranks, tauf))
    step = np.pi / (4.0 * np.maximum(rate, 1e-300))

    def evaluate(index, lam):
        value, slope = np.empty(lam.shape, complex), np.empty(lam.shape, complex)
        for at in range(0, lam.size, CHUNK):  # a long line in chunks: the n × n stacks stay small
            part = slice(at, at + CHUNK)
            delta, change = characteristic(a0f[index[part]], [a[index[part]] for a in matf],
                                           [t[index[part]] for t in tauf], lam[part])
            with np.errstate(all="ignore"):
                value[part], slope[part] = np.linalg.det(delta), _log_derivative(delta, change)
        return value, slope

    counts = quasipolynomial.count_right_of(evaluate, n, linef, omega_max, step)
    return counts.reshape(shape)


def count_right_of(a0, delayed, line: float = 0.0) -> int | None:
    """Number of characteristic roots of x' = A0 x + Σ A_i x(t − τ_i) with Re λ > ``line``,
    by the argument principle, without computing them; None if a root lies on or too
    near the line. ``delayed`` is a sequence of pairs (A_i, τ_i)."""
    a0, mats, taus = system(a0, delayed)
    if not math.isfinite(line):
        raise ValueError("line must be finite")
    with BLAS.limit(limits=1, user_api="blas"):
        found = int(counts_right_of(a0, mats, list(taus), line))
    return None if found < 0 else found


def _radius(nodes: int, taus) -> float:
    """Modulus up to which N collocation nodes give candidates inside Newton's basin
    (:data:`RESOLUTION`)."""
    return max(0.0, nodes - 12.0) / (RESOLUTION * float(taus.max()))


def _nodes_for(radius: float, taus) -> int:
    """Nodes that resolve moduli up to ``radius`` (at most :data:`MAX_NODES`, also where
    the product overflows, e.g. at a delay near the largest double)."""
    need = RESOLUTION * radius * float(taus.max())
    if not need < MAX_NODES:
        return MAX_NODES
    return int(max(16, math.ceil(need) + 12))


FUTILE = 64
"""A half-plane whose roots need more than FUTILE · :data:`MAX_NODES` collocation nodes
(:func:`modulus_estimate`) is out of reach: at the cap the collocation resolves moduli
below 1/FUTILE of those the roots right of the line can have."""


def _beyond_reach(a0, mats, taus, edge: float, bound: float) -> str:
    """Why neither the collocation (within :data:`MAX_NODES`) nor the root chains (within
    :data:`CHAIN_SCAN_LIMIT`) can resolve the roots right of Re λ = ``edge`` (e.g. a drill
    loop at τ = 10⁶: about 10⁶ roots near the axis), else "". Decided before any
    collocation, so that such a result costs one estimate instead of a discretization at the
    cap (0.6 s); the verdict then comes from the count alone."""
    if _nodes_for(bound, taus) < MAX_NODES:
        return ""
    need = RESOLUTION * modulus_estimate(a0, mats, taus, edge) * float(taus.max())
    if not need > FUTILE * MAX_NODES:
        return ""
    if np.all(taus == taus[0]) and _chain_indices(a0, mats, taus, edge - 1.0 / float(taus[0])) <= CHAIN_SCAN_LIMIT:
        return ""
    if not np.all(taus == taus[0]) and _grid(a0, mats, taus, edge - 1.0 / float(taus.max())) is not None:
        return ""
    return (f"the delay times the roots' moduli is beyond the engine's reach (about {need:.3g} collocation nodes "
            f"needed, at most {MAX_NODES}; more root chains than {CHAIN_SCAN_LIMIT} or grid points than {GRID_LIMIT})")


FAR_LEFT = 600.0
"""Roots with Re λ · τ_max below −FAR_LEFT (e^{−λτ} beyond about 1e260) are left out of a
result beyond reach: they decide nothing, and their characteristic matrix overflows."""
NEAR_ORIGIN = 128
"""Chain indices m = 0 … NEAR_ORIGIN that :func:`_near_origin` follows: about the moduli
the collocation at :data:`MAX_NODES` resolves ((MAX_NODES − 12)/(RESOLUTION τ), i.e. m up to
(MAX_NODES − 12)/(2π RESOLUTION) ≈ 124)."""


def _near_origin(a0, mats, taus, tol: float, reason: str) -> Spectrum:
    """An unconverged result beyond reach (:func:`_beyond_reach`) holding the roots
    nearest the origin that are cheap to refine: Newton from the first
    :data:`NEAR_ORIGIN` chain guesses (one delay) and the eigenvalues of A0, each
    reported only if it refined (:func:`_refined_pairs`), so that a root found right of the axis still decides
    "unstable"."""
    chains = chain_guesses(a0, mats, taus, 0.0, top=NEAR_ORIGIN) if np.all(taus == taus[0]) else None
    guesses = np.concatenate([chains if chains is not None else np.zeros(0, complex), np.linalg.eigvals(a0)])
    reachable = lambda z: np.isfinite(z) & (z.real * float(taus.max()) > -FAR_LEFT)  # noqa: E731
    with np.errstate(all="ignore"):
        roots, steps = _refined_pairs(a0, mats, taus, guesses[reachable(guesses)], tol)
    keep = reachable(roots)
    roots, steps = roots[keep], steps[keep]
    return Spectrum(roots, steps, residual(a0, mats, taus, roots) if roots.size else np.zeros(0), False, 0, reason)


def _first_nodes(a0, mats, taus, right_of, most, rank: int, bound: float) -> int:
    """The first discretization size: one that resolves every root right of
    ``right_of`` (or of the imaginary axis) by :func:`modulus_estimate`; with ``most``,
    at most one that holds about that many roots besides those right of the axis
    (retarded roots thin out along chains, about rank · τ/π per unit of modulus).
    When ``bound`` (:func:`root_bound` at ``right_of``) asks for at most
    :data:`SMALL_NODES`, it is taken as it is (the estimate would cost more than it saves)."""
    edge = 0.0 if right_of is None else right_of
    cheap = _nodes_for(bound, taus)
    if cheap <= SMALL_NODES:
        return cheap
    if most is None:
        return _nodes_for(modulus_estimate(a0, mats, taus, edge), taus)
    reach, axis = modulus_estimate(a0, mats, taus, [edge, max(0.0, edge)])
    return _nodes_for(min(reach, axis + most * math.pi / (max(rank, 1) * float(taus.max()))), taus)


def _refine(a0, mats, taus, nodes, right_of, count, tol, basis, most):
    """Refined distinct roots (sorted by decreasing real part), their last Newton
    steps, and whether every candidate was refined, from the candidates that the
    discretization with ``nodes`` resolves (|λ| within :func:`_radius`): every one
    right of ``right_of`` (and :data:`SPARE` more), but no more than ``most`` +
    ``count`` if ``most`` is given, and at least the ``count`` rightmost."""
    eigs = np.linalg.eigvals(generator(a0, mats, taus, nodes, basis))
    eigs = eigs[np.abs(eigs) <= _radius(nodes, taus)]
    eigs = eigs[np.argsort(-eigs.real, kind="stable")]
    take = count if right_of is None else max(count, int(np.count_nonzero(eigs.real > right_of)) + SPARE)
    if most is not None:
        take = min(take, most + count)
    roots, steps = newton(a0, mats, taus, eigs[:take], tol)
    keep = np.isfinite(roots) & (steps <= tol * np.maximum(1.0, np.abs(roots)))
    order = np.flatnonzero(keep)[np.argsort(-roots[keep].real, kind="stable")]
    roots, steps = roots[order], steps[order]
    close = np.abs(roots[:, None] - roots[None, :]) <= 1e-7 * np.maximum(1.0, np.abs(roots))[None, :]
    repeated = np.triu(close, 1).any(axis=0)  # a root within 1e-7 of one before it (in that order)
    return roots[~repeated], steps[~repeated], take >= eigs.size


def _reported(roots: np.ndarray, want: int, right_of: float | None) -> int:
    """How many of the sorted ``roots`` a result reports: ``want``, or every root
    right of ``right_of`` if there are more."""
    return max(want, int(np.count_nonzero(roots.real > right_of)) if right_of is not None else 0)


def verifying_line(roots: np.ndarray, want: int, right_of: float | None, most: int | None) -> tuple[int, float] | None:
    """The number k of leading ``roots`` (sorted by decreasing real part) to report
    and the abscissa c of a line between them and the rest: midway, but no further
    than max(1, |Re|/10) below the last reported root (a deeper line costs samples,
    e^{−cτ} grows), :data:`GAP` away from every root and at most ``right_of`` unless
    ``most`` cut the report short; k grows past conjugate partners and roots too close
    to the line. None if fewer than the requested roots are at hand."""
    k = _reported(roots, want, right_of)
    limit = math.inf if right_of is None else right_of
    if most is not None and k > most:
        k, limit = most, math.inf
    if roots.size < k or k == 0:
        return None
    while k < roots.size:
        hi, lo = roots[k - 1].real, roots[k].real
        c = min(max(0.5 * (hi + lo), hi - max(1.0, 0.1 * abs(hi))), limit)
        gap = GAP * (1.0 + abs(c))
        if hi - c >= gap and c - lo >= gap:
            return k, c
        k += 1
    hi = roots[-1].real
    below = hi - GAP * (1.0 + abs(hi))
    return k, limit if limit <= below else hi - max(1.0, 0.1 * abs(hi))


def rightmost(a0, delayed, count: int = 3, right_of: float | None = None, tol: float = 1e-10,
              nodes: int | None = None, exclude_origin: int = 0, most: int | None = None) -> Spectrum:
    """Rightmost characteristic roots of x' = A0 x + Σ A_i x(t − τ_i).

    ``delayed`` is a sequence of pairs (A_i, τ_i). The result holds the ``count``
    rightmost roots and every root right of ``right_of`` (e.g. 0 to count the
    unstable ones), but at most ``most`` roots if given (the rightmost; more only to
    keep a conjugate pair together or a root closer than :data:`GAP` to the next).
    ``nodes`` fixes the first discretization size N (default: one that resolves the
    moduli that roots right of ``right_of``, or of the imaginary axis, can have:
    :func:`root_bound` when that is small, else :func:`modulus_estimate`; with ``most``
    no more than that many roots need). The result is converged when every reported
    root met the tolerance and the argument principle counts exactly the reported
    roots right of a line just left of them (``line``); otherwise N grows (by half, or
    to resolve the moduli at that line) up to :data:`MAX_NODES`, and the result is
    flagged not converged with the reason. Where neither the collocation within
    :data:`MAX_NODES` nor the root chains can resolve that half-plane (:func:`_beyond_reach`,
    e.g. τ = 10⁶), the result is unconverged at once, with the roots nearest the origin
    (:func:`_near_origin`). Where the chains (one delay) resolve the rightmost roots but
    not every root right of ``right_of`` (thousands), the result holds the :data:`LEADING`
    rightmost, converged but not ``complete``.
    ``exclude_origin`` removes that many roots at λ = 0 (structural roots of a cyclic
    coordinate) and fails if they are not there.
    """
    with BLAS.limit(limits=1, user_api="blas"):
        try:
            return _rightmost(a0, delayed, count, right_of, tol, nodes, exclude_origin, most)
        except np.linalg.LinAlgError as error:
            empty = np.zeros(0)
            return Spectrum(empty.astype(complex), empty, empty, False, 0, f"linear algebra failed: {error}")


def _undelayed(a0, exclude_origin: int, tol: float) -> Spectrum:
    """Every root of x' = A0 x where every delayed matrix vanishes (e.g. a loop at gain
    0): the n eigenvalues of A0, all of them, so the line left of them verifies."""
    roots = np.linalg.eigvals(a0)
    roots = roots[np.lexsort((-roots.imag, -roots.real))]
    excluded = np.zeros(0, complex)
    if exclude_origin:
        at_origin = np.flatnonzero(np.abs(roots) <= 1e3 * tol * max(1.0, float(np.abs(a0).max())))
        if at_origin.size < exclude_origin:
            raise ValueError(f"expected {exclude_origin} structural root(s) at the origin, found {at_origin.size}")
        excluded = roots[at_origin[:exclude_origin]]
        roots = np.delete(roots, at_origin[:exclude_origin])
    res = residual(a0, [], [], roots) if roots.size else np.zeros(0)
    line = float(roots.real.min()) - 1.0 if roots.size else -1.0
    return Spectrum(roots, np.zeros(roots.size), res, bool(np.all(res <= max(1e3 * tol, 1e-12))), 0,
                    "" if np.all(res <= max(1e3 * tol, 1e-12)) else "eigenvalues of A0 inaccurate", excluded, line)


def _rightmost(a0, delayed, count, right_of, tol, nodes, exclude_origin, most) -> Spectrum:
    a0, mats, taus = system(a0, delayed)
    if count < 1:
        raise ValueError("count must be at least 1")
    if not (tol > 0 and math.isfinite(tol)):
        raise ValueError("tol must be positive")
    if right_of is not None and not math.isfinite(right_of):
        raise ValueError("right_of must be finite")
    want = count + exclude_origin
    if most is not None and most < want:
        raise ValueError(f"most = {most} is less than the {want} roots asked for")
    basis = history_basis(mats)
    if basis.shape[1] == 0:
        return _undelayed(a0, exclude_origin, tol)
    ranks = [int(np.linalg.matrix_rank(a)) for a in mats] if len(mats) > 1 else [basis.shape[1]]
    edge = 0.0 if right_of is None else right_of
    bounds = {edge: root_bound(a0, mats, taus, edge)}
    if nodes is None and most is None:
        beyond = _beyond_reach(a0, mats, taus, edge, bounds[edge])
        if beyond:
            return _near_origin(a0, mats, taus, tol, beyond)
    n1 = nodes or _first_nodes(a0, mats, taus, right_of, most, basis.shape[1], bounds[edge])
    extra = SPARE
    while True:
        roots, steps, exhausted = _refine(a0, mats, taus, n1, right_of, want + extra, tol, basis, most)
        split = verifying_line(roots, want, right_of, most)
        if split is not None and split[0] == roots.size and not exhausted:
            extra *= 2  # every refined root is needed for the gap: refine more candidates
            continue
        if split is None:
            reason = f"fewer than {want} roots resolved with N = {n1}"
            line = math.nan
        else:
            keep, line = split
            known = bounds.get(line)
            found = int(counts_right_of(a0, mats, list(taus), line, ranks, known))
            if found == keep:
                reason = ""
                break
            reason = (f"a root lies on or near the line Re = {line:.6g}, or too many lie right of it to count"
                      if found < 0 else f"the argument principle counts {found} roots right of Re = {line:.6g}, "
                      f"N = {n1} resolved {keep}")
        if n1 >= MAX_NODES:
            break
        reach = modulus_estimate(a0, mats, taus, line if math.isfinite(line) else 0.0)
        n1 = max(min(MAX_NODES, n1 + max(8, n1 // 2)), _nodes_for(reach, taus))
        extra = SPARE
    if reason and not np.all(taus == taus[0]):
        gridded = _grid_roots(a0, mats, taus, edge - 1.0 / float(taus.max()), roots, want, right_of, most, tol, ranks)
        roots, steps, split, reason = _adopted(gridded, roots, steps, split, reason, want, right_of, most)
    if reason and np.all(taus == taus[0]):
        guesses = chain_guesses(a0, mats, taus, edge - 1.0 / float(taus[0]))
        crowded = most is None and guesses is not None and np.count_nonzero(guesses.real > edge) > CROWDED
        chained = _chain_roots(a0, mats, taus, guesses, roots, want, right_of, LEADING if crowded else most, tol,
                               ranks)
        if chained is not None and chained[2] is None and most is None and not crowded:
            leading = _chain_roots(a0, mats, taus, guesses, chained[0], want, right_of, LEADING, tol, ranks)
            chained = leading if leading is not None and leading[2] is not None else chained
        roots, steps, split, reason = _adopted(chained, roots, steps, split, reason, want, right_of, most)
    if split is None:
        return Spectrum(roots[:0], steps[:0], np.zeros(0), False, n1, reason)
    keep, line = split
    roots, steps = roots[:keep], steps[:keep]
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
    return Spectrum(roots, steps, res, ok and not reason, n1, reason, excluded, line,
                    right_of is None or not line > right_of)


def _adopted(found, roots, steps, split, reason: str, want, right_of, most):
    """(roots, steps, split, reason) after a second search (:func:`_chain_roots`,
    :func:`_grid_roots`) that ``found`` (roots, steps, split or None), or None: its
    verified roots where it converged; its roots, unconverged, where it refined more (a
    verdict may use them); else the collocation's as they were."""
    if found is None:
        return roots, steps, split, reason
    if found[2] is not None:
        return found[0], found[1], found[2], ""
    if found[0].size > roots.size:
        return found[0], found[1], verifying_line(found[0], want, right_of, most), reason
    return roots, steps, split, reason


CHAIN_FIXED_POINT = 8
"""Fixed-point steps λ ← (Log μ(λ) + 2πim)/τ that start Newton on a root chain."""
CHAIN_ROUNDS = 4
"""Times the chain candidates double before a large-delay result stays unconverged."""
CHAIN_LIMIT = 20_000
"""At most this many Newton starts on the chains; beyond (thousands of roots right of the
line), the result stays unconverged and a verdict comes from the count alone."""
CROWDED = 1024
"""Chain guesses right of the line asked for beyond which the chains go for the
:data:`LEADING` rightmost roots at once (a count of thousands of roots costs seconds and
cannot match what the chains refine)."""
LEADING = 32
"""Where more roots lie right of the line asked for than the chains resolve (thousands right
of the axis at τ = 1000), the result holds the LEADING rightmost (every root right of a line
the count verifies), flagged not ``complete``."""
CHAIN_DIGITS = 8
"""Refined roots that agree to this many decimals are one root."""
CHAIN_SCAN_LIMIT = 200_000
"""At most this many chain indices m (times the branches) are followed to their fixed
points; a wider half-plane (huge τ·R) leaves the result unconverged instead of taking
memory in proportion to τ·R."""


def _chain_indices(a0, mats, taus, sigma: float, rank: int | None = None, reach: float | None = None) -> float:
    """The chain indices (times the branches) :func:`chain_guesses` follows for roots with
    Re λ ≥ ``sigma``: rank A · (R τ/2π + 2), R the :func:`root_bound` at ``sigma``."""
    if rank is None:
        rank = max(1, int(np.linalg.matrix_rank(sum(mats))))
    if reach is None:
        reach = root_bound(a0, mats, taus, sigma) * float(taus[0]) / (2.0 * math.pi)
    return rank * (reach + 2.0)


def chain_guesses(a0, mats, taus, sigma: float, top: int | None = None) -> np.ndarray | None:
    """Starting points near every root with Re λ ≥ ``sigma`` of a system with one delay
    τ (A = Σ A_i), in the upper half-plane, sorted by decreasing real part: the
    asymptotic root chains of retarded systems with large delay (Lichtner, Wolfrum &
    Yanchuk, SIAM J. Math. Anal. 43 (2011) 788). A root satisfies e^{λτ} = μ(λ) for an
    eigenvalue μ of (λI − A0)⁻¹A (the r nonzero ones: those of the r × r matrix
    Vᵀ(λI − A0)⁻¹U for A = UVᵀ), so λ = (Log μ(λ) + 2πim)/τ: a fixed point for every
    integer m and every one of the r = rank A branches of μ, reached in a few steps
    when |dμ/dλ|/(τ|μ|) is small (large τ). m runs to R τ/2π (:func:`root_bound` at
    ``sigma``); each fixed point also starts from its neighbours m ± 1, where the
    principal logarithm jumps. Not a proof: the argument principle verifies. None when
    the indices exceed :data:`CHAIN_SCAN_LIMIT`; with ``top``, only m = 0 … top
    (``sigma`` then unused)."""
    tau, a = float(taus[0]), sum(mats)
    n, rank = a0.shape[0], max(1, int(np.linalg.matrix_rank(a)))
    left, size, right = np.linalg.svd(a)
    u, vt = left[:, :rank] * size[:rank], right[:rank]  # A = U Vᵀ: the nonzero μ are those of Vᵀ(λI − A0)⁻¹U
    if top is None:
        reach = root_bound(a0, mats, taus, sigma) * tau / (2.0 * math.pi)
        if not _chain_indices(a0, mats, taus, sigma, rank, reach) <= CHAIN_SCAN_LIMIT:
            return None
        top = int(math.ceil(reach)) + 1
    m = np.arange(top + 1)
    eye = np.eye(n)
    found = []
    for branch in range(rank):
        lam = 2j * math.pi * m / tau + 1.0 / tau
        for _ in range(CHAIN_FIXED_POINT):
            with np.errstate(all="ignore"):
                small = vt @ np.linalg.solve(lam[:, None, None] * eye - a0, np.broadcast_to(u, (m.size, n, rank)))
                mu = small[:, :, 0] if rank == 1 else np.linalg.eigvals(small)
                pick = np.take_along_axis(mu, np.argsort(-np.abs(mu), axis=1)[:, branch:branch + 1], axis=1)[:, 0]
                lam = (np.log(pick) + 2j * math.pi * m) / tau
        found.append(lam)
    guesses = np.concatenate(found)
    guesses = guesses[np.isfinite(guesses)]
    return guesses[np.argsort(-guesses.real, kind="stable")]


def _refined_pairs(a0, mats, taus, start, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Newton from ``start``: the roots refined to ``tol`` with the conjugates of those in
    the upper half-plane (a real system), one of each repeated root (equal to
    :data:`CHAIN_DIGITS` decimals), sorted by decreasing real part, then imaginary part;
    with their last steps."""
    roots, steps = newton(a0, mats, taus, start, tol)
    keep = np.isfinite(roots) & (steps <= tol * np.maximum(1.0, np.abs(roots)))
    roots, steps = roots[keep], steps[keep]
    upper = roots.imag > 1e-9 * np.maximum(1.0, np.abs(roots))
    roots, steps = np.concatenate([roots, roots[upper].conj()]), np.concatenate([steps, steps[upper]])
    _, first = np.unique(np.round(roots, CHAIN_DIGITS), return_index=True)  # one of each repeated root
    roots, steps = roots[first], steps[first]
    order = np.lexsort((-roots.imag, -roots.real))
    return roots[order], steps[order]


def _chain_roots(a0, mats, taus, guesses, known, want, right_of, most, tol, ranks):
    """Rightmost roots of a one-delay system whose collocation within :data:`MAX_NODES`
    missed some (large τ: the roots near the axis crowd at spacing 2π/τ): Newton from
    the chain ``guesses`` (:func:`chain_guesses`) whose real parts lead, their neighbours
    m ± 1, the eigenvalues of A0 (the strong spectrum) and the roots ``known`` already;
    the conjugates of the refined roots join (a real system). (roots, steps, split) once
    the argument principle counts exactly the reported roots right of the verifying
    line; (roots, steps, None) with the roots refined in the last round when the count
    never matched after :data:`CHAIN_ROUNDS` doublings of the candidates (unconverged:
    a root refined right of the axis still proves instability); None beyond
    :data:`CHAIN_LIMIT` of them (or of :data:`CHAIN_SCAN_LIMIT` chain indices, ``guesses`` None)."""
    if guesses is None:
        return None
    edge = 0.0 if right_of is None else right_of
    shift = 2j * math.pi / float(taus[0])
    take = max(want, int(np.count_nonzero(guesses.real > edge))) + 4 * SPARE
    if most is not None:
        take = min(take, max(want, most) + 4 * SPARE)
    found = None
    for _ in range(CHAIN_ROUNDS):
        if 3 * take > CHAIN_LIMIT:
            break
        lead = guesses[:take]
        found = _verified(a0, mats, taus, np.concatenate([lead, lead + shift, lead - shift, known]), want, right_of,
                          most, tol, ranks)
        if found[2] is not None:
            return found
        if take >= guesses.size:
            break
        take *= 2
    return found


def _verified(a0, mats, taus, start, want, right_of, most, tol, ranks):
    """Newton from ``start`` and the eigenvalues of A0 (the strong spectrum), the
    conjugates joining (:func:`_refined_pairs`): (roots, steps, split) where the argument
    principle counts exactly the roots reported right of the verifying line, else
    (roots, steps, None)."""
    roots, steps = _refined_pairs(a0, mats, taus, np.concatenate([start, np.linalg.eigvals(a0)]), tol)
    split = verifying_line(roots, want, right_of, most)
    if split is not None and split[0] < roots.size:
        if int(counts_right_of(a0, mats, list(taus), split[1], ranks)) == split[0]:
            return roots, steps, split
    return roots, steps, None


GRID_TURN = 0.2
"""Grid step of :func:`grid_guesses` in units of 1/τ_max: e^{−λτ_max} turns by 0.2 rad
from one point to the next."""
GRID_LIMIT = 4_000_000
"""At most this many grid points (about 8 s of 8 × 8 determinants); a wider region leaves
a result with several delays unconverged."""


def real_part_bound(a0, mats, taus) -> float:
    """X with Re λ ≤ X for every root: for a root, λv = (A0 + Σ A_i e^{−λτ_i})v with
    ‖v‖ = 1 in the coordinates of a diagonal S, so Re λ = Re v*(S⁻¹A0S)v + Σ Re
    e^{−λτ_i} v*(S⁻¹A_iS)v ≤ μ + Σ c_i e^{−Re λ τ_i}, μ the logarithmic norm (the largest
    eigenvalue of the symmetric part) of S⁻¹A0S and c_i ≥ ‖S⁻¹A_iS‖₂ (:func:`root_bound`'s
    norms); the right side falls as Re λ grows, so Re λ ≤ X, its fixed point (bisection)."""
    scale = balancing(np.abs(a0) + sum(np.abs(a) for a in mats))
    similar = lambda a: a * scale[None, :] / scale[:, None]  # noqa: E731
    b = similar(a0)
    mu = float(np.linalg.eigvalsh(0.5 * (b + b.T)).max())
    c = [float(np.sqrt(np.abs(similar(a)).sum(0).max() * np.abs(similar(a)).sum(1).max())) for a in mats]
    excess = lambda x: mu + sum(ci * math.exp(min(-x * tau, 700.0)) for ci, tau in zip(c, taus)) - x  # noqa: E731
    lo, hi = mu, mu + sum(c) + 1.0  # excess(lo) ≥ 0 for every delay ≥ 0 and excess(hi) < 0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if excess(mid) >= 0 else (lo, mid)
    return hi


def _weak_reach(a0, mats, taus, sigma: float, ws: np.ndarray) -> float:
    """The largest real part a root at a height ω of ``ws`` away from the eigenvalues of
    A0 can have, estimated: there Δ(λ) = (λI − A0)(I − Σ (λI − A0)⁻¹A_i e^{−λτ_i}) is
    singular only if Σ_i c_i e^{−Re λ τ_i} ≥ 1, c_i = ‖(σ + iω − A0)⁻¹A_i‖₂ (the resolvent
    taken on the line Re λ = σ); the largest such Re λ over the rows (bisection). Not a
    bound (near an eigenvalue of A0 the resolvent grows: Newton starts there as well), and
    the argument principle verifies."""
    n = a0.shape[0]
    right = np.concatenate(mats, axis=1)
    c = np.empty((ws.size, len(mats)))
    with np.errstate(all="ignore"):
        for start in range(0, ws.size, CHUNK):  # a chunk of rows at a time: bounded memory
            lam = sigma + 1j * ws[start:start + CHUNK]
            shifted = lam[:, None, None] * np.eye(n) - a0
            solved = np.linalg.solve(shifted, np.broadcast_to(right, (lam.size, *right.shape)))
            c[start:start + CHUNK] = np.stack([np.linalg.norm(solved[:, :, i * n:(i + 1) * n], 2, axis=(1, 2))
                                               for i in range(len(mats))], 1)
    c = np.where(np.isfinite(c), c, 0.0)
    delays = np.asarray(taus, dtype=float)[None, :]
    total = lambda x: (c * np.exp(np.minimum(-delays * x[:, None], 700.0))).sum(axis=1)  # noqa: E731
    lo, hi = np.full(ws.size, sigma), np.full(ws.size, sigma + 1.0)
    while np.any(total(hi) >= 1.0) and float(hi.max() - sigma) < 1e6:
        hi = np.where(total(hi) >= 1.0, sigma + 2.0 * (hi - sigma), hi)
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        big = total(mid) >= 1.0
        lo, hi = np.where(big, mid, lo), np.where(big, hi, mid)
    return float(np.where(total(np.full(ws.size, sigma)) >= 1.0, hi, sigma).max())


def _grid(a0, mats, taus, sigma: float):
    """The rectangle [σ, X] × [0, R] that holds the roots with Re λ ≥ σ in the upper
    half-plane that the grid looks for (R: :func:`root_bound` at σ; X: the reach of the
    weak spectrum (:func:`_weak_reach`), within the proven :func:`real_part_bound`), as
    its two axes at the step :data:`GRID_TURN`/τ_max; None beyond :data:`GRID_LIMIT` points."""
    step = GRID_TURN / float(taus.max())
    top = root_bound(a0, mats, taus, sigma)
    if not (math.isfinite(top) and top / step < GRID_LIMIT):
        return None
    ws = step * np.arange(math.ceil(top / step) + 2)
    if 2 * ws.size > GRID_LIMIT:  # at least two columns
        return None
    right = min(real_part_bound(a0, mats, taus), top, _weak_reach(a0, mats, taus, sigma, ws) + 2.0 * step)
    columns = math.ceil(max(0.0, right - sigma) / step) + 2
    if columns * ws.size > GRID_LIMIT:
        return None
    return sigma + step * np.arange(columns), ws


def grid_guesses(a0, mats, taus, sigma: float) -> np.ndarray | None:
    """Starting points near every root with Re λ ≥ ``sigma`` in the upper half-plane of a
    system with several delays, where no root chains serve (QPmR's idea, Vyhlídal &
    Zítek 2009): the cells of the :func:`_grid` over which both the real and the imaginary
    part of the scaled characteristic function det(λI − A0 − Σ A_i e^{−λτ_i})/(λ − c)ⁿ
    (c real, left of the region, so that nothing overflows and no zero is added) change
    sign, at their centres. Not a proof: the argument principle verifies. None beyond the
    grid's limit."""
    grid = _grid(a0, mats, taus, sigma)
    if grid is None:
        return None
    xs, ws = grid
    n = a0.shape[0]
    c = sigma - 1.0 - float(np.abs(np.linalg.eigvals(a0)).max())
    eye = np.eye(n)
    block = max(1, CHUNK // xs.size)
    signs = np.empty((2, ws.size, xs.size), dtype=np.int8)
    with np.errstate(all="ignore"):
        for start in range(0, ws.size, block):
            lam = xs[None, :] + 1j * ws[start:start + block, None]
            delayed = sum(np.exp(-lam * tau)[..., None, None] * a for a, tau in zip(mats, taus))
            m = lam[..., None, None] * eye - a0 - delayed
            value = np.linalg.det(m / (lam - c)[..., None, None])
            signs[0, start:start + block], signs[1, start:start + block] = np.sign(value.real), np.sign(value.imag)
    corners = np.stack([signs[:, :-1, :-1], signs[:, 1:, :-1], signs[:, :-1, 1:], signs[:, 1:, 1:]])
    both = np.all(corners.min(axis=0) != corners.max(axis=0), axis=0)
    rows, columns = np.nonzero(both)
    half = 0.5 * (xs[1] - xs[0]) if xs.size > 1 else 0.0
    guesses = xs[columns] + half + 1j * (ws[rows] + half)
    return guesses[np.argsort(-guesses.real, kind="stable")]


def _grid_roots(a0, mats, taus, sigma, known, want, right_of, most, tol, ranks):
    """Rightmost roots of a system with several delays whose collocation within
    :data:`MAX_NODES` missed some: Newton from :func:`grid_guesses` at ``sigma``, the
    eigenvalues of A0 and the roots ``known``, verified as the chains are
    (:func:`_verified`); None where the grid exceeds its limit."""
    guesses = grid_guesses(a0, mats, taus, sigma)
    if guesses is None:
        return None
    return _verified(a0, mats, taus, np.concatenate([guesses, known]), want, right_of, most, tol, ranks)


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
