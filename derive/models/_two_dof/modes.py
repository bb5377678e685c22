"""The modal transformation (13)–(14): the modes of det(K − ω² M) = 0, mass-normalized
and oriented, turn (12) into unit-mass modes with ω_n1, ω_n2, d_1, d_2 and the rank-one
feedback matrix R; the identities behind it proven on the roots."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import zero
from ...symbolic.declarations import parameter_symbol
from .parameters import PHYSICAL
from .physics import Loop


@dataclass(frozen=True)
class Modes:
    """(13)-(14) in the symbols of :data:`PHYSICAL`."""

    w_roots: tuple       # ω_n1², ω_n2² in m, M, k, k_s (the lower without cancellation)
    disc: sp.Expr        # the discriminant of det(K - w M)
    sum_of_squares: sp.Expr  # the same as a sum of squares
    between: sp.Expr     # det(K - w M) at w = (k + ks)/m
    unit_modes: bool     # Φᵀ M Φ = I and Φᵀ K Φ = diag(w1, w2)
    modal_symbols: tuple  # ω_n1, ω_n2, d_1, d_2
    r_modal: sp.Matrix   # R of (13) in ω_n1, ω_n2, d_1, d_2
    r_exact: bool        # Φᵀ B Φ = R
    d_sum_ok: bool       # 1/d1² + 1/d2² = 1
    d: list              # d_1, d_2 in m, M, k, k_s
    modes: sp.Matrix     # Φ, mass-normalized, columns oriented with workpiece component > 0
    r_physical: sp.Matrix  # R = Φᵀ B Φ in m, M, k, k_s
    modal: dict          # modal symbol -> expression in m, M, k, k_s
    modes_modal: sp.Matrix  # Φ in ω_n1, ω_n2, d_1, d_2, M, k_s


def modal_form(lp: Loop) -> Modes:
    """(13)-(14): the modes, ω_n1, ω_n2, d_1, d_2 and R, with the identities proven on
    symbols W1, W2 that are roots of det(K - w M)."""
    m, M, k, ks = (p.symbol for p in PHYSICAL)
    mass, stiffness, feedback = lp.mass, lp.stiffness, lp.feedback
    # (13)–(14): modes of det(K − ω² M) = 0, mass-normalized, workpiece component > 0.
    w = sp.Symbol("w", positive=True)
    char = sp.Poly(sp.expand((stiffness - w * mass).det()), w)
    a2, a1, a0 = char.all_coeffs()
    disc = sp.expand(a1**2 - 4 * a2 * a0)
    sum_of_squares = (M * (k + ks) - m * ks)**2 + 4 * m * M * ks**2
    # The lower root in the form without cancellation: w1 = 2 a0 / (−a1 + √disc).
    w_roots = (2 * a0 / (-a1 + sp.sqrt(disc)), (-a1 + sp.sqrt(disc)) / (2 * a2))
    between = sp.expand(char.as_expr().subs(w, (k + ks) / m))
    # Row 2 of (K − ω² M) φ = 0 with φ = (a, 1): a = 1 − M ω²/k_s; orientation σ = sign(a).
    # The identities are proven on symbols W1, W2 that are roots of det(K − w M):
    # symmetric expressions by Vieta's formulas, one-root expressions modulo the polynomial.
    roots = sp.symbols("W1 W2", positive=True)
    orientation = (1, -1)
    shape_a = [1 - M * wi / ks for wi in roots]
    d_sym = [sp.sqrt(1 + m * a**2 / M) for a in shape_a]
    modes_sym = sp.Matrix.hstack(*[sigma * sp.Matrix([a, 1]) / (sp.sqrt(M) * di)
                                   for a, di, sigma in zip(shape_a, d_sym, orientation)])

    # Vieta's W1 + W2 = −a1/a2 and W1 W2 = a0/a2, with W1 eliminated from the product.
    vieta = [a2 * (roots[0] + roots[1]) + a1, a2 * roots[1]**2 + a1 * roots[1] + a0]

    def vanishes(expr) -> bool:
        """``expr`` = 0 for W1, W2 the two roots of det(K − w M): in the polynomial ring, the
        square roots and W1, W2 reduced modulo their relations (:func:`~derive.symbolic.zero.vanishes_at_roots`);
        where that does not prove it, cancelled, then by Vieta's formulas or modulo det(K − w M)."""
        if zero.vanishes_at_roots(expr, roots, vieta, (m, M, k, ks)):
            return True
        num = sp.expand(sp.fraction(sp.cancel(sp.together(expr)))[0])
        present = [r for r in roots if num.has(r)]
        if len(present) == 1:
            r = present[0]
            return sp.rem(sp.Poly(num, r), sp.Poly(char.as_expr().subs(w, r), r)).is_zero
        sym, rest, (e1, e2) = sp.polys.polyfuncs.symmetrize(num, *roots, formal=True)
        return rest == 0 and sp.expand(sym.subs({e1[0]: -a1 / a2, e2[0]: a0 / a2}) * a2**4) == 0

    gram = modes_sym.T * mass * modes_sym - sp.eye(2)
    spectral = modes_sym.T * stiffness * modes_sym - sp.diag(*roots)
    # Each distinct entry once (Φᵀ M Φ is symmetric: its two off-diagonal entries are one expression).
    unit_modes = all(vanishes(e) for e in dict.fromkeys(list(gram) + list(spectral)))
    r_sym = modes_sym.T * feedback * modes_sym

    om1, om2, d1, d2 = (parameter_symbol(n) for n in ("omega_n1", "omega_n2", "d1", "d2"))
    # R_ij = σ_i σ_j k_s (1 − a_j) / (M d_i d_j) and k_s (1 − a_j) = M ω_j²:
    r_modal = sp.Matrix(2, 2, lambda i, j: orientation[i] * orientation[j] * (om1, om2)[j]**2
                        / ((d1, d2)[i] * (d1, d2)[j]))
    to_roots = {om1: sp.sqrt(roots[0]), om2: sp.sqrt(roots[1]), d1: d_sym[0], d2: d_sym[1]}
    r_exact = all(sp.cancel(e) == 0 for e in r_sym - r_modal.subs(to_roots))
    d_sum_ok = vanishes(1 / d_sym[0]**2 + 1 / d_sym[1]**2 - 1)
    explicit = dict(zip(roots, w_roots))
    d = [di.subs(explicit) for di in d_sym]
    modes = modes_sym.subs(explicit)
    r_physical = r_sym.subs(explicit)
    modal = {om1: sp.sqrt(w_roots[0]), om2: sp.sqrt(w_roots[1]), d1: d[0], d2: d[1]}
    # The same modes in the modal parameters: a_j = 1 − M ω_nj²/k_s, d_j for the normalization.
    modes_modal = sp.Matrix.hstack(*[sigma * sp.Matrix([1 - M * om**2 / ks, 1]) / (sp.sqrt(M) * dj)
                                     for om, dj, sigma in zip((om1, om2), (d1, d2), orientation)])
    return Modes(w_roots=w_roots, disc=disc, sum_of_squares=sum_of_squares, between=between, unit_modes=unit_modes,
                 modal_symbols=(om1, om2, d1, d2), r_modal=r_modal, r_exact=r_exact, d_sum_ok=d_sum_ok, d=d,
                 modes=modes, r_physical=r_physical, modal=modal, modes_modal=modes_modal)
