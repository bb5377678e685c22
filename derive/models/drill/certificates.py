"""The certificates: what the derivation proves about the paper's claims, each with the
evidence SymPy found."""
from __future__ import annotations

import sympy as sp

from ...symbolic import charpoly
from ...symbolic.declarations import Certificate, Function, linear_pairs
from .parameters import MODEL, SCALING
from .steps import Steps


def certificates(r_: Steps, functions: list[Function]) -> list[Certificate]:
    """The gain-delay form's certificates, the scaling's, then those of (15)-(22)."""
    lam = charpoly.LAMBDA
    form_certificates, form, curves = r_.ex.form_certificates, r_.ex.form, r_.ex.curves
    holds, evidence = r_.lg.delta2_positive
    zero_roots, multiplier = r_.lg.zero_roots, r_.lg.multiplier
    removed, removed_exact, dde_factor = r_.re.removed, r_.re.removed_exact, r_.re.dde_factor
    io, k_mat = r_.io, r_.sc.k_mat
    return [
        *form_certificates,
        Certificate("(9), (11), (16)", "the equations with the inputs w_F, w_d give K(lambda) of (16) on the "
                    "unknowns: the input columns are the only addition",
                    (io.k_forced[:, :3] - k_mat).applyfunc(sp.expand) == sp.zeros(3, 3),
                    "the first three columns of the forced matrix minus K expand to zero"),
        linear_pairs(SCALING, next(fn for fn in functions if fn.name == SCALING.function), MODEL),
        Certificate("(22)", "Delta2 > 0 for all positive alpha, beta, mu, f (tau = 0 is always stable)",
                    holds, evidence),
        Certificate("(17)", f"P5 = lambda^{zero_roots} P4 with P5 = (1 + lambda tau) K(lambda); "
                    "the structural root comes from the cyclic coordinate", zero_roots == 1,
                    f"{zero_roots} structural root(s) at lambda = 0; multiplier {multiplier}"),
        Certificate("(15)", "the state-space realization has exactly one structural zero eigenvalue",
                    removed == 1, f"{removed} kernel vector(s) of the state matrix removed"),
        Certificate("(15)", "det(lambda I - A0 - A1 e^(-lambda tau)) of the exact delay system is det K(lambda) "
                    "over lambda times a constant", removed_exact == 1 and not dde_factor.has(lam),
                    f"det K / (lambda det(...)) = {dde_factor}; {removed_exact} common kernel vector removed"),
        Certificate("(16)", "the D-subdivision form has no real crossing at lambda = 0 besides the structural root",
                    curves.static_gain == sp.oo, f"D(0) = {form.D.subs(lam, 0)}, N(0) = {form.N.subs(lam, 0)}"),
    ]
