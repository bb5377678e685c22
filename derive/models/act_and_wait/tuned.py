"""The tuned act-and-wait gain: the P that minimizes the spectral radius of the map
M = A^K + A^(K−R−1) B D of (9) (method ``eig``, K ≥ R + 1), in closed form.

D = (P, 0) enters M by one column, so tr M = t0 + t1 P and det M = d0 + d1 P are affine in P
(checked here). Between the two gains where the multipliers coalesce (the discriminant
tr² − 4 det, a quadratic in P, vanishes) they are a complex pair of radius √det, monotone in
P; outside, a real pair whose larger modulus grows away from the interval. So the smallest
radius is at a coalescence: with P = (2μ − t0)/t1 (tr = 2μ) the double root μ satisfies
det = μ², i.e. t1 μ² − 2 d1 μ + (t0 d1 − t1 d0) = 0; of its two roots (checked to solve it)
(d1 ± √Δ)/t1, Δ = d1² − t0 t1 d1 + t1² d0, the smaller in modulus is written without
cancellation as (t0 d1 − t1 d0)/(d1 + sign(d1) √Δ) (the product of the roots over the
larger). Δ ≥ 0: Δ = (A^K)_12 · det[A^K q, q] with q = A^(K−R−1) B, and both factors carry
the same sin or sinh of the flow over K samples, leaving the quadratic form
q2² + 2ζω q1 q2 + ω² q1² (scaled), positive off the sector between the eigen-directions of
Ahat, which the flow of Bhat never enters. That the coalescence is the global minimum over
real P is checked by brute-force scans (tests/test_tuned_gain.py)."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .parameters import MODEL


@dataclass(frozen=True)
class Tuned:
    """P_opt and the radius there, in the entries of A^K and A^(K−R−1) B; the certificates' facts."""

    gain: sp.Expr
    radius: sp.Expr
    affine: bool       # tr M and det M are affine in P, the double root's roots are the closed form
    double: bool       # at P_opt the characteristic polynomial is (mu - mu_opt)^2
    definitions: tuple  # the symbols of the closed form


def tuned(m_sym: sp.Matrix) -> Tuned:
    """The double-root condition of the 2x2 act-and-wait map, solved for the gain."""
    P = MODEL.symbols("P")[0]
    tr, det = sp.expand(m_sym.trace()), sp.expand(m_sym.det())
    affine = sp.diff(tr, P, 2) == 0 and sp.diff(det, P, 2) == 0
    t0, t1, d0, d1 = tr.subs(P, 0), sp.diff(tr, P), det.subs(P, 0), sp.diff(det, P)
    mu = sp.Symbol("mu", real=True)
    double_root = sp.expand((det - mu**2).subs(P, (2 * mu - t0) / t1) * t1)
    delta = sp.expand(d1**2 - t0 * t1 * d1 + t1**2 * d0)
    # The quadratic's two roots by the quadratic formula, checked below to solve it: a quadratic
    # (degree 2 in mu, Delta not 0) has no others (solve found the same two, at 25 times the cost).
    roots = [(d1 + s * sp.sqrt(delta)) / t1 for s in (1, -1)] if sp.degree(double_root, mu) == 2 and delta != 0 else []
    product = sp.cancel(sp.Poly(double_root, mu).all_coeffs()[2] / sp.Poly(double_root, mu).all_coeffs()[0])
    sd, dl = sp.Symbol("tuned_sign", real=True), sp.Symbol("tuned_delta", real=True)
    small = product / ((d1 + sd * sp.sqrt(dl)) / t1)
    checks = [sp.expand(double_root.subs(mu, r)) == 0 for r in roots]
    mu_sym = sp.Symbol("mu_opt", real=True)
    definitions = ((dl, sp.Max(delta, 0)), (sd, sp.Piecewise((1, d1 >= 0), (-1, True))), (mu_sym, sp.cancel(small)))
    double = all(sp.expand(((det - (tr / 2) ** 2).subs(P, (2 * r - t0) / t1)) * t1**2) == 0 for r in roots)
    return Tuned(gain=(2 * mu_sym - t0) / t1, radius=sp.Abs(mu_sym), affine=affine and len(checks) == 2 and all(checks),
                 double=double, definitions=definitions)
