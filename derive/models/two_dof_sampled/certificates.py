"""The certificates: section 2's, then what the derivation proves about (23)-(26), each
with the evidence SymPy found."""
from __future__ import annotations

import sympy as sp

from ...symbolic.declarations import Certificate
from ...symbolic.zero import is_zero
from .steps import Steps


def certificates(r: Steps) -> list[Certificate]:
    """The certificates of section 2 and of (23)-(26)."""
    ph, residual, autonomous = r.ph, r.mp.residual, r.mp.autonomous
    structure_ok, zero_roots, at_one, cs = r.pl.structure_ok, r.pl.zero_roots, r.pl.at_one, r.pl.cs
    P, d1, d2 = ph.symbols["P"], ph.symbols["d1"], ph.symbols["d2"]
    return list(ph.certificates) + [
        Certificate("(23)", "(23) solves xi'' + Omega xi = a_j on [t_j, t_{j+1})", all(r == 0 for r in residual),
                    "substituted into (14) with the held input"),
        Certificate("(25)", "A = H_{j+1} H_j^{-1} + H_0 does not depend on t_j", autonomous,
                    "each entry of (S - H_0) H_j - H_{j+1}, S the step of the initial value problem (free of "
                    f"t_j), reduces to 0 by sin^2 + cos^2 = 1, and det H_j = {r.mp.det_h_j} by it"),
        Certificate("(26)", f"det(zI - A) = z^{zero_roots} q(z) with q(z) = z p1 p2 - (1 - P)(z + 1)"
                    "((1 - c1) p2/d1^2 + (1 - c2) p1/d2^2), p_i = z^2 - 2 c_i z + 1",
                    structure_ok and zero_roots == 1, "expanded difference is zero"),
        Certificate("(26)", "q(1) = 4 (1 - c1)(1 - c2) P with 1/d1^2 + 1/d2^2 = 1: multiplier 1 only at P = 0 "
                    "(or c_i = 1)", is_zero(at_one.subs(d2, 1 / sp.sqrt(1 - 1 / d1**2))
                                                - 4 * (1 - cs[0]) * (1 - cs[1]) * P), str(at_one)),
    ]
