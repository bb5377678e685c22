"""The factorization (18) of the symmetric case into F3 (antisymmetric coordinates) and
F5 (symmetric coordinates), the Liénard–Chipart conditions (19) on both, and the same
split of the exact quasi-polynomial into two factors affine in the gain s."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import charpoly, criteria, dsubdivision, symmetry
from .algebra import positive
from .parameters import MODEL
from .scaling import Scaled

NAMES = ["x", "x1", "x2", "U1", "U2"]
PAIRS = [(1, 2), (3, 4)]
"""The signals of (17) and the pairs (x1, x2), (U1, U2) that the symmetric coordinates combine."""


@dataclass(frozen=True)
class Factors:
    """F8 = F3 F5 of (18) with the first-order model, and the conditions (19)."""

    blocks: object       # symmetry.Blocks of K17
    c3: sp.Expr          # content of det of the antisymmetric block
    c5: sp.Expr          # content of det of the symmetric block
    f8: sp.Poly          # det K17
    f8_constant: sp.Expr  # F8 / (F3 F5)
    f8_is_product: bool  # F8 = f8_constant F3 F5
    f3c: list            # coefficients of F3, highest power first
    f5c: list            # coefficients of F5
    f8c: list            # coefficients of F8
    minors3: list        # Hurwitz minors of F3
    minors5: list        # Hurwitz minors of F5
    stable: sp.Expr      # the Liénard–Chipart verdict on F3 and F5
    no_delay_ok: list    # positivity certificates of the conditions at tau = 0


@dataclass(frozen=True)
class ExactFactors:
    """The exact quasi-polynomial of (17) split like (18)."""

    forms: dict          # "antisymmetric", "symmetric" -> D + e^(-lambda tau) (R + s N)
    curves: dict         # the same keys -> their crossing curves
    factors_ok: bool     # det K17_exact is the product of the two blocks' determinants


def factors(sc: Scaled) -> Factors:
    """(18): symmetric (x, x1 + x2, U1 + U2) and antisymmetric (x1 - x2, U1 - U2) coordinates;
    (19): the Liénard–Chipart conditions on F3 and F5, and (4, 2.) those without delay."""
    lam = charpoly.LAMBDA
    tau = MODEL.parameter("tau").symbol
    blocks = symmetry.blocks(sc.k17, PAIRS, NAMES)
    c5, f5 = symmetry.primitive(charpoly.expanded_determinant(blocks.plus), lam)
    c3, f3 = symmetry.primitive(charpoly.expanded_determinant(blocks.minus), lam)
    f8 = charpoly.determinant_polynomial(sc.k17, lam)
    f8_constant = sp.cancel(f8.LC() / (f3.LC() * f5.LC()))
    f8_is_product = sp.expand(f8.as_expr() - f8_constant * f3.as_expr() * f5.as_expr()) == 0
    f3c, f5c, f8c = ([sp.expand(c) for c in p.all_coeffs()] for p in (f3, f5, f8))
    minors3, minors5 = criteria.hurwitz_minors(f3c), criteria.hurwitz_minors(f5c)
    conditions = f3c + f5c + [minors3[i - 1] for i in (2,)] + [minors5[i - 1] for i in (4, 2)]
    stable = criteria.positive_conditions_verdict(conditions)
    # Without delay (tau = 0) F3 and F5 drop to degrees 2 and 4: their Liénard–Chipart conditions.
    f3_0, f5_0 = ([sp.expand(c.subs(tau, 0)) for c in p][1:] for p in (f3c, f5c))
    no_delay = f3_0 + f5_0 + [criteria.hurwitz_minors(f5_0)[2]]
    return Factors(blocks=blocks, c3=c3, c5=c5, f8=f8, f8_constant=f8_constant, f8_is_product=f8_is_product,
                   f3c=f3c, f5c=f5c, f8c=f8c, minors3=minors3, minors5=minors5, stable=stable,
                   no_delay_ok=[positive(c) for c in no_delay])


def exact_factors(sc: Scaled, quasi) -> ExactFactors:
    """(7), (18): the exact factors D(lambda) + e^{-lambda tau} (R(lambda) + s N(lambda)) of
    the blocks with the exact delay, and their crossing curves (tau_k(omega), s(omega))."""
    s = MODEL.parameter("s").symbol
    blocks_exact = symmetry.blocks(sc.k17_exact, PAIRS, NAMES)
    omega = MODEL.parameter("omega").symbol
    minus, plus = (charpoly.expanded_determinant(b) for b in (blocks_exact.minus, blocks_exact.plus))
    forms = {"antisymmetric": dsubdivision.affine_gain_delay_form(minus, s),
             "symmetric": dsubdivision.affine_gain_delay_form(plus, s)}
    curves = {key: dsubdivision.affine_crossing_curves(form, omega=omega) for key, form in forms.items()}
    factors_ok = sp.expand(quasi - minus * plus) == 0
    return ExactFactors(forms=forms, curves=curves, factors_ok=factors_ok)
