"""One registry from a stability kind to the code that decides it. A model's
stability method names a kind and a generated function; the decider takes that
function's outputs (and the delays of a delay system) and returns a three-valued
verdict — stable, unstable or undecided — with the roots or multipliers and what
decided. Knows no model.

Continuous time (roots in the open left half-plane):
``hurwitz`` polynomial coefficients a0 (leading) … an, Liénard–Chipart;
``eigenvalues`` a state matrix; ``delay`` the matrices A0, A1, … of the retarded
system x' = A0 x + Σ A_i x(t − τ_i), roots by :mod:`derive.spectral`; ``pade`` the
same matrices with every delay replaced by its Padé [m/n] approximant (methods
``padeMN``, derived from a model's ``delay`` method).
Discrete time (multipliers in the open unit disk): ``schur`` polynomial
coefficients (Schur–Cohn), ``map`` the matrix of a map (spectral radius).

Every decider attaches an error bound to each quantity it decides on, from the
accuracy ``rtol`` that the generated function declares for its outputs and the
rounding of the decider itself; a quantity within its bound makes the verdict
undecided (``stable`` is None, ``reason`` says which quantity), and so does an
engine that did not converge or an input outside the function's accurate domain.
Where the double path leaves a polynomial or matrix verdict undecided, the same
decision is redone in ball arithmetic at increasing precision on the generated
function itself evaluated in balls (:mod:`derive.balls`, :mod:`derive.certify`,
python-flint imported only then): undecided remains only what is proven within 1e-12
of its scale of the boundary. Where the function cannot be evaluated in balls, the
balls of its declared accuracy decide as before. An exact-delay or Padé verdict the
double path leaves undecided is decided again on the generated matrices in balls
(:mod:`derive.certify_delay`: Krawczyk-proven roots, a certified argument-principle
count; the Padé realization's polynomial and eigenvalues).
The kinds and their properties (discrete or not, what the function returns, which
are declared) are :data:`derive.manifest.KINDS`; this module holds the code that decides.
"""
from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from . import pade, polynomials, suggest
from .manifest import Method

EIGEN_BACKWARD = 10.0
"""Backward error of the QR algorithm in units of n·u·‖A‖_F (a generous constant)."""
DELAY_TOL = 1e-10
"""Tolerance of the exact delay engine's Newton steps (relative to max(1, |λ|)); a
root is refined when its step and relative residual are below it (the residual
1e3 times)."""
DELAY_BAND = 1e-8
"""An exact-delay root with |Re λ| ≤ DELAY_BAND·max(1, |λ|) (plus its accuracy) is
on the imaginary axis as far as the engine can tell: the verdict is undecided."""


class Undecided(Exception):
    """An answer that rests on a verdict that could not be decided. ``partial`` holds
    what was decided (e.g. the stable intervals found and the undecided ranges)."""

    def __init__(self, message: str, partial=None):
        super().__init__(message)
        self.partial = partial


@dataclass(frozen=True)
class Decision:
    """A verdict (True stable, False unstable, None undecided), the roots (or
    multipliers) it rests on, what decided it, and why it is undecided."""

    stable: bool | None
    roots: np.ndarray
    details: dict = field(default_factory=dict)
    reason: str = ""


def _matrix(outputs: list) -> np.ndarray:
    """The first output as a finite matrix (ValueError otherwise)."""
    matrix = np.array(outputs[0], dtype=float)
    if not np.all(np.isfinite(matrix)):
        raise ValueError("the generated matrix is not finite at this point")
    return matrix


def _certified(decision: Decision, result) -> Decision:
    """The fast-path ``decision`` with the certified verdict ``result``
    (:class:`derive.certify.Certified`) and its enclosures in the details; where the balls
    enclosed the roots, the roots are the enclosures' midpoints (not the double roots the
    balls overruled) and ``root_radii`` their radii."""
    details = {**decision.details, "certified": {"bits": result.bits, "enclosures": result.enclosures}}
    if result.roots is None:
        return Decision(result.stable, decision.roots, details, result.reason)
    roots = np.array([mid for mid, _ in result.roots], dtype=complex)
    details["root_radii"] = [radius for _, radius in result.roots]
    return Decision(result.stable, roots, details, result.reason)


def _polynomial(test: Callable, certified: str) -> Callable:
    """The decider of a polynomial criterion: ``test`` in double; where it is undecided,
    the same criterion on the generated coefficients evaluated in balls (``enclose``,
    :func:`derive.balls.evaluator`: certified test ``<name>_exact`` of :mod:`derive.certify`,
    escalating in precision; final where it decides or proves the boundary), and
    otherwise the certified test of that name on the double coefficients with the
    declared accuracy."""
    def decide(outputs: list, method: Method, values: dict, rtol: float, enclose=None) -> Decision:
        coeffs = polynomials.trimmed(np.ravel(outputs))
        if not all(np.isfinite(coeffs)):
            return Decision(None, np.zeros(0, complex), {"coefficients": coeffs},
                            "a coefficient is not finite at this point")
        if len(coeffs) < 2:
            raise ValueError("polynomial of degree < 1")
        stable, details = test(coeffs, rtol)
        decision = Decision(stable, np.roots(coeffs), {"coefficients": coeffs, **details}, details.pop("reason", ""))
        if stable is not None:
            return decision
        from . import certify
        exact = getattr(certify, f"{certified}_exact")(enclose, len(coeffs) - 1) if enclose else None
        if exact is not None and (exact.stable is not None or exact.boundary):
            return _certified(decision, exact)
        declared = _certified(decision, getattr(certify, certified)(coeffs, rtol))
        return declared if declared.stable is not None or exact is None else _certified(decision, exact)
    return decide


def _perturbation(matrix: np.ndarray, rtol: float) -> float:
    """The bound on ‖E‖_F of :func:`eigenvalue_bounds`: the data error rtol·‖A‖_F plus the
    backward error of the eigenvalue solver."""
    n = matrix.shape[0]
    return (rtol + EIGEN_BACKWARD * n * polynomials.UNIT_ROUNDOFF) * float(np.linalg.norm(matrix, "fro"))


def eigenvalue_bounds(matrix: np.ndarray, rtol: float) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues of ``matrix`` (entries known to ``rtol`` relative to the largest, i.e. a
    perturbation E with ‖E‖_F ≤ rtol·‖A‖_F) and a first-order bound on the error of each:
    κ_i·(rtol + EIGEN_BACKWARD·n·u)·‖A‖_F times :data:`polynomials.SAFETY`, κ_i = 1/|y_iᴴx_i|
    the condition number of λ_i (unit left and right eigenvectors; infinite if defective).
    An eigenvalue undecided by this bound is one that a relative perturbation of the
    matrix of about rtol moves onto the stability boundary."""
    import scipy.linalg  # only here: a third of a light start-up (docs/performance.md)

    roots, left, right = scipy.linalg.eig(matrix, left=True, right=True)
    overlap = np.abs(np.einsum("ij,ij->j", left.conj(), right))
    with np.errstate(divide="ignore"):
        kappa = np.where(overlap > 0, 1.0 / overlap, np.inf)
    return roots, polynomials.SAFETY * kappa * _perturbation(matrix, rtol)


PSEUDOSPECTRAL_EVALUATIONS = 20_000
"""At most this many singular value decompositions certify a boundary clear of the
pseudospectrum (:func:`boundary_clear`); beyond, the verdict stays undecided."""


def boundary_clear(matrix: np.ndarray, eps: float, discrete: bool) -> bool:
    """Whether σ_min(zI − A) > ``eps`` at every z of the stability boundary (the unit
    circle, or the imaginary axis), i.e. the ε-pseudospectrum of the real matrix A does
    not touch it: then no perturbation with ‖E‖₂ ≤ eps moves an eigenvalue across, and
    the computed eigenvalues are on the right sides. σ_min(zI − A) is 1-Lipschitz in z and
    the boundary is parametrized by arc length t (z = e^{it}, t ∈ [0, π]; z = it,
    t ∈ [0, ‖A‖₂ + 2 eps], beyond which σ_min ≥ t − ‖A‖₂ > eps), so a segment whose end
    values s_a, s_b satisfy (s_a + s_b − (b − a))/2 > eps is clear; others are halved.
    Computed singular values are lowered by their rounding bound."""
    n = matrix.shape[0]
    norm2 = float(np.linalg.norm(matrix, 2))
    top = np.pi if discrete else norm2 + 2.0 * eps
    rounding = polynomials.SAFETY * EIGEN_BACKWARD * n * polynomials.UNIT_ROUNDOFF

    def sigma(t: np.ndarray) -> np.ndarray:
        z = np.exp(1j * t) if discrete else 1j * t
        shifted = z[:, None, None] * np.eye(n) - matrix
        return np.linalg.svd(shifted, compute_uv=False)[:, -1] - rounding * (np.abs(z) + norm2)

    ends = np.linspace(0.0, top, 65)
    values = sigma(ends)
    left, right, s_left, s_right = ends[:-1], ends[1:], values[:-1], values[1:]
    used = ends.size
    while used <= PSEUDOSPECTRAL_EVALUATIONS:
        if np.any(s_left <= eps) or np.any(s_right <= eps):
            return False
        open_ = (s_left + s_right - (right - left)) / 2.0 <= eps
        if not np.any(open_):
            return True
        left, right, s_left, s_right = left[open_], right[open_], s_left[open_], s_right[open_]
        mid = (left + right) / 2.0
        s_mid = sigma(mid)
        used += mid.size
        left, right = np.concatenate([left, mid]), np.concatenate([mid, right])
        s_left, s_right = np.concatenate([s_left, s_mid]), np.concatenate([s_mid, s_right])
    return False


def _margins(roots: np.ndarray, discrete: bool) -> np.ndarray:
    """How far each root lies inside: 1 − |μ| (discrete) or −Re λ (continuous)."""
    return 1.0 - np.abs(roots) if discrete else -roots.real


def _eigen_decision(roots: np.ndarray, bounds: np.ndarray, discrete: bool) -> Decision:
    """Every root strictly inside (left half-plane or unit disk) by more than its bound:
    stable; one outside by more than its bound: unstable; else undecided. Each root is
    its own condition, named by its index (roots that print alike stay apart)."""
    margins = _margins(roots, discrete)
    what = "1 - |mu|" if discrete else "-Re lambda"
    conditions = {f"{what} of root {i + 1} at {complex(z):.6g}": (float(m), float(b))
                  for i, (z, m, b) in enumerate(zip(roots, margins, bounds))}
    stable, reason = polynomials.verdict(conditions)
    return Decision(stable, roots, {"error_bounds": [float(b) for b in bounds]}, reason)


def _matrix_decision(matrix: np.ndarray, rtol: float, discrete: bool, enclose=None) -> Decision:
    """:func:`_eigen_decision` on the first-order bounds; where they leave it undecided,
    the rigorous enclosures of the spectrum of the generated matrix evaluated in balls
    (``enclose``, :func:`derive.balls.evaluator`; :func:`derive.certify.spectrum_exact`,
    escalating in precision; final where it decides or proves the boundary); otherwise
    the enclosures of the declared-accuracy ball matrix (:func:`derive.certify.spectrum`),
    and where they cannot, the pseudospectral test :func:`boundary_clear` with the same
    perturbation, by the computed eigenvalues."""
    roots, bounds = eigenvalue_bounds(matrix, rtol)
    decision = _eigen_decision(roots, bounds, discrete)
    if decision.stable is not None or not np.all(np.isfinite(roots)):
        return decision
    from . import certify
    exact = certify.spectrum_exact(enclose, discrete) if enclose else None
    if exact is not None and (exact.stable is not None or exact.boundary):
        return _certified(decision, exact)
    certified = _certified(decision, certify.spectrum(matrix, rtol, discrete))
    if certified.stable is not None:
        return certified
    eps = polynomials.SAFETY * _perturbation(matrix, rtol)
    if boundary_clear(matrix, eps, discrete):
        return Decision(bool(np.all(_margins(roots, discrete) > 0)), roots,
                        {**decision.details, "pseudospectral_eps": eps})
    return certified if exact is None else _certified(decision, exact)


def _eigenvalues(outputs: list, method: Method, values: dict, rtol: float, enclose=None) -> Decision:
    return _matrix_decision(_matrix(outputs), rtol, discrete=False, enclose=enclose)


def _spectral_radius(outputs: list, method: Method, values: dict, rtol: float, enclose=None) -> Decision:
    return _matrix_decision(_matrix(outputs), rtol, discrete=True, enclose=enclose)


def _delayed(outputs: list, method: Method, values: dict):
    mats = [np.array(o, dtype=float) for o in outputs]
    return mats[0], list(zip(mats[1:], (values[d] for d in method.delays)))


class DelayOutOfReach(ValueError):
    """A delay so large that the phase of e^(−λτ) at the roots that decide has no digit
    left in double precision: bad input (one line naming the delay), not a verdict."""


PHASE_LIMIT = 2.0 ** 53
"""τ·R beyond which the phase ωτ of a root of modulus up to R is not known to 1 rad."""


def _undelayed_terms(a0, delayed, method: Method):
    """A0 with every term of zero delay folded in (x(t − 0) = x(t)), the delayed terms
    left; DelayOutOfReach where a delay times the root bound reaches :data:`PHASE_LIMIT`."""
    from . import spectral
    a0 = np.array(a0, dtype=float) + sum((np.array(a, dtype=float) for a, tau in delayed if tau == 0.0),
                                         np.zeros_like(a0, dtype=float))
    rest = [(a, tau) for a, tau in delayed if tau != 0.0]
    if rest and np.all(np.isfinite(a0)) and all(np.all(np.isfinite(a)) for a, _ in rest):
        reach = max(1.0, float(spectral.root_bound(a0, [a for a, _ in rest], [tau for _, tau in rest])))
        for name, tau in zip(method.delays, (tau for _, tau in delayed)):
            if tau * reach >= PHASE_LIMIT:
                raise DelayOutOfReach(
                    f"parameter {name} = {tau:g} is too large for the exact delay engine: {name} times the bound "
                    f"{reach:.3g} of the roots' moduli must stay below 2^53 ≈ 9e15 (beyond it the phase of "
                    f"e^(-lambda {name}) has no digit left in double precision)")
    return a0, rest


def _exact_delay(outputs: list, method: Method, values: dict, rtol: float, enclose=None) -> Decision:
    """:func:`_engine_delay` in double; where it is undecided, the certified verdict in
    balls (:func:`derive.certify_delay.exact_delay` on the generated matrices evaluated
    by ``enclose``: a Krawczyk-proven root right of the axis, or an argument-principle
    count on a half-disk beyond which no root lies), escalating in precision. At zero
    delay (every delay 0) the delay-free system x' = (A0 + Σ A_i) x, decided by its
    eigenvalues (in balls where the double bounds leave it undecided)."""
    a0, delayed = _undelayed_terms(*_delayed(outputs, method, values), method)
    taus = [values[d] for d in method.delays]
    if not delayed:
        from . import certify_delay
        return _matrix_decision(a0, rtol, discrete=False,
                                enclose=certify_delay.folded(enclose, taus) if enclose else None)
    decision = _engine_delay(a0, delayed)
    if decision.stable is not None or enclose is None:
        return decision
    from . import certify_delay
    rank = int(np.linalg.matrix_rank(np.vstack([a for a, _ in delayed])))
    result = certify_delay.exact_delay(enclose, taus, decision.roots, rank)
    if result is None:
        return decision
    certified = _certified(decision, result)
    if result.stable is None and not result.boundary:
        return dataclasses.replace(certified, reason=f"{decision.reason}; in balls: {result.reason}")
    return certified


def _engine_delay(a0, delayed) -> Decision:
    """Unstable if a root refined to the tolerance lies right of the band
    (:data:`DELAY_BAND`), whatever else the engine found; stable only if the engine
    converged and every root lies left of it; else undecided with the reason."""
    from . import spectral
    found = spectral.rightmost(a0, delayed, right_of=0.0, tol=DELAY_TOL)
    details = {"converged": found.converged, "accuracy": found.accuracy, "nodes": found.nodes,
               **({"reason": found.reason} if found.reason else {}), **({} if found.complete else {"complete": False})}
    size = np.maximum(1.0, np.abs(found.roots))
    band = DELAY_BAND * size + found.steps
    refined = (found.steps <= DELAY_TOL * size) & (found.residuals <= 1e3 * DELAY_TOL)
    if np.any(refined & (found.roots.real > band)):
        return Decision(False, found.roots, details)
    if not found.converged:
        return _counted(a0, delayed, found.roots, details, f"the exact delay engine did not converge: {found.reason}")
    near = np.abs(found.roots.real) <= band
    if np.any(near):
        z = found.roots[near][0]
        return Decision(None, found.roots, details,
                        f"the root {z:.6g} lies within {band[near][0]:.3g} of the imaginary axis")
    return Decision(bool(np.all(found.roots.real < 0)), found.roots, details)


COUNT_LINE = 1e-6
"""Where the roots did not converge, the verdict comes from the argument principle alone:
unstable if it counts a root right of Re λ = COUNT_LINE, stable if none right of
Re λ = −COUNT_LINE."""


def _counted(a0, delayed, roots, details: dict, reason: str) -> Decision:
    """The verdict of :func:`_exact_delay` from the cheap count when the roots did not
    converge (e.g. thousands of roots near the axis at a very large delay)."""
    from . import spectral
    right = spectral.count_right_of(a0, delayed, COUNT_LINE)
    if right is not None and right > 0:
        return Decision(False, roots, {**details, "counted_unstable": right})
    if spectral.count_right_of(a0, delayed, -COUNT_LINE) == 0:
        return Decision(True, roots, {**details, "counted_unstable": 0})
    return Decision(None, roots, details, reason)


def _pade(outputs: list, method: Method, values: dict, rtol: float, enclose=None) -> Decision:
    """Eigenvalues of the Padé realization, each refined by Newton's method on the
    characteristic function det(λI − A0 − Σ A_i R_mn(λτ_i)) itself (the realization's
    companion blocks make its eigenvalues far worse conditioned than these roots): a
    refined root is known to its last step plus :data:`DELAY_BAND`; one that does not
    refine keeps the bound of :func:`eigenvalue_bounds`. Where that is undecided,
    Liénard–Chipart, then eigenvalue enclosures, on the realization built in balls from
    the generated matrices (:func:`derive.certify_delay.pade_exact`)."""
    a0, delayed = _delayed(outputs, method, values)
    m, n = method.order
    roots, bounds = eigenvalue_bounds(pade.pade_realization(a0, delayed, m, n), rtol)
    refined, steps = pade.refine_roots(a0, delayed, m, n, roots, DELAY_TOL)
    good = np.isfinite(refined) & (steps <= DELAY_TOL * np.maximum(1.0, np.abs(refined)))
    roots = np.where(good, refined, roots)
    bounds = np.where(good, DELAY_BAND * np.maximum(1.0, np.abs(roots)) + steps, bounds)
    decision = _eigen_decision(roots, bounds, discrete=False)
    if decision.stable is not None or enclose is None:
        return decision
    from . import certify_delay
    exact = certify_delay.pade_exact(enclose, [values[d] for d in method.delays], m, n, a0.shape[0])
    return decision if exact is None or (exact.stable is None and not exact.boundary) else _certified(decision, exact)


DECIDERS: dict[str, Callable[..., Decision]] = {
    "hurwitz": _polynomial(polynomials.lienard_chipart, "hurwitz"),
    "eigenvalues": _eigenvalues,
    "schur": _polynomial(polynomials.schur_cohn, "schur"),
    "map": _spectral_radius,
    "delay": _exact_delay,
    "pade": _pade,
}
"""The code that decides, per kind of :data:`derive.manifest.KINDS`."""


def derived_methods(methods: dict[str, Method]) -> list[str]:
    """The method families a model has beyond those it declares (``padeMN`` from a delay method)."""
    return ["padeMN (m <= n)"] if any(m.exact_delay for m in methods.values()) else []


def resolve(model: str, methods: dict[str, Method], name: str | None) -> Method:
    """The method ``name`` of a model's manifest ``methods`` (None: the first one), or
    ``padeMN`` (digits m <= n) derived from its ``delay`` method; ValueError otherwise."""
    if name is None:
        name = next(iter(methods))
    if not isinstance(name, str):
        raise ValueError(f"method must be a name, got {name!r}")
    if name in methods:
        return methods[name]
    order = pade.pade_order(name)
    exact = next((m for m in methods.values() if m.exact_delay), None)
    if order and exact and order[0] <= order[1]:
        return dataclasses.replace(exact, kind="pade", order=tuple(order), name=name, approximates=exact.name,
                                   description=f"Padé [{order[0]}/{order[1]}] of every delay of the exact delay system")
    extra = "".join(f", or {m}" for m in derived_methods(methods))
    raise ValueError(f"unknown method {name!r} for model {model}{suggest.hint(name, methods)}; "
                     f"known: {', '.join(methods)}{extra}")


def decide(method: Method, outputs: list, values: dict, rtol: float = 0.0, enclose=None) -> Decision:
    """The verdict of ``method`` from the outputs of its generated function, which are
    accurate to ``rtol`` (the function's declared accuracy); ``enclose`` (optional,
    :func:`derive.balls.evaluator`) evaluates the same function in balls at a given
    precision, for every kind where the double path is undecided."""
    return DECIDERS[method.kind](outputs, method, values, rtol, enclose)
