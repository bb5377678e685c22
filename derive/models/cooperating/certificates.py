"""The certificates: what the derivation proves about the paper's claims (2.2 to 3.2),
each with the evidence SymPy found."""
from __future__ import annotations

import sympy as sp

from ...symbolic.declarations import Certificate
from .algebra import positive
from .parameters import MODEL
from .steps import Steps


def holds_all(checks) -> bool:
    """Whether every (holds, evidence) pair holds."""
    return all(h for h, _ in checks)


def evidence_all(checks) -> str:
    """The evidence of (holds, evidence) pairs, joined."""
    return "; ".join(e for _, e in checks)


def certificates(r: Steps, exact_forms) -> list[Certificate]:
    """The certificates of the gain-delay forms, then those of 2.2, (9), (13), (16), (18)-(23),
    3.2 and the state-space forms."""
    mu = MODEL.parameter("mu").symbol
    Fp, ly, blocks = r.ph.Fp, r.ly, r.fa.blocks
    f2_stationary, (u1_value, u2_value) = r.st.f2, r.st.voltages
    lag_is_model, f8_constant, f8_is_product, c3, c5 = (r.dev.lag_is_model, r.fa.f8_constant, r.fa.f8_is_product,
                                                        r.fa.c3, r.fa.c5)
    dimension_checks, exact_factors_ok, no_delay_ok = r.sc.dimension_checks, r.ex.factors_ok, r.fa.no_delay_ok
    content, delta2_same = r.lg.content, r.lg.delta2_same
    d23_positive, c0_positive, b0_positive = r.nf.d23_discriminant, r.nf.c0_positive, r.nf.b0_positive
    extrema_tau, eig_ok, dde_ok, dde_factor = r.cg.extrema_tau, r.ss.eig_ok, r.ss.dde_ok, r.ss.dde_factor
    return [
        *(c_ for _, cs in exact_forms for c_ in cs),
        Certificate("2.2", "the stationary regime with F1 = F_p has F2 = -F_p", f2_stationary == -Fp,
                    f"F2 = {f2_stationary}; U = ({u1_value}, {u2_value})"),
        Certificate("(9)", "the first-order model (9) is the lag 1/(1 + lambda T_i) of the exact delay e^(-lambda T_i)",
                    lag_is_model, "rows of U_i: (1 + lambda T_i) x (exact row with e^(-lambda T_i) -> 1/(1 + lambda "
                    "T_i)) = first-order row; mechanical rows equal"),
        Certificate("(13)", "k_F = 0, T = 0 gives M y'' + K_V y' + K_p y = 0", ly.linear, "no remainder"),
        Certificate("(13)", "M is positive definite (leading principal minors)", holds_all(ly.checks["M"]),
                    evidence_all(ly.checks["M"])),
        Certificate("(13)", "K_p is positive definite for k_p1, k_p2 > 0 (leading principal minors)",
                    holds_all(ly.checks["Kp"]), evidence_all(ly.checks["Kp"])),
        Certificate("(13)", "K_V is positive semidefinite (all seven principal minors >= 0)",
                    holds_all(ly.checks["KV"]), evidence_all(ly.checks["KV"])),
        Certificate("(13)", "dV/dt = -y'^T K_V y' along (13)", ly.rate_ok, "SymPy: dV/dt + y'^T K_V y' = 0"),
        Certificate("3.1", "with k_p1 = k_p2 = 0 K_p is singular (a free common translation, root lambda = 0): "
                    "'any gains' of 3.1 needs one k_p > 0", ly.singular == 0, f"det K_p = {ly.singular}"),
        Certificate("(16)", "every group of (17) is dimensionless in the units of the parameters",
                    all(ok for ok, _ in dimension_checks.values()),
                    ", ".join(f"{g}: {unit}" for g, (_, unit) in dimension_checks.items())),
        Certificate("(18)", "det K(lambda) of (17) = F3 F5 (symmetric/antisymmetric coordinates)",
                    f8_is_product and f8_constant == 1, f"det K / (F3 F5) = {f8_constant}; blocks "
                    f"{blocks.plus.shape[0]} + {blocks.minus.shape[0]}, contents {c5}, {c3}"),
        Certificate("(18)", "the exact quasi-polynomial factors the same way", exact_factors_ok,
                    "det K_exact = det(symmetric block) det(antisymmetric block)"),
        Certificate("4, 2.", "without delay (tau = 0) the symmetric loop is stable for all parameters: F3, F5 of "
                    "degrees 2, 4 have positive coefficients and Delta3(F5) > 0", holds_all(no_delay_ok),
                    evidence_all(no_delay_ok)),
        Certificate("(19)", "the content of Delta4 (beta = 0) is positive", content.is_positive, f"content {content}"),
        Certificate("(19)", "at beta = 0, Delta2(F5) = mu^2 Delta2(F3): F3 adds no condition beyond F5's",
                    delta2_same, "SymPy: the difference expands to 0"),
        Certificate("(23)", "D of (23) is positive: its discriminant in tau is negative",
                    positive(-d23_positive * mu)[0],
                    f"discriminant {sp.factor(d23_positive)}"),
        Certificate("(23)", "S* of (23) is positive: q0 > 0 and B > 0 at f = 0 (both roots positive)",
                    c0_positive[0] and b0_positive[0], f"q0: {c0_positive[1]}; B: {b0_positive[1]}"),
        Certificate("3.2", "k_p*(T) for kF -> 0 has no interior critical point at the table's data (J = 6.96e-6)",
                    not extrema_tau, f"critical points in tau: {extrema_tau or 'none'}"),
        Certificate("(17)", "det(lambda I - A) of the state matrix is F8/a0", eig_ok, "SymPy, 8 x 8"),
        Certificate("(7), (17)", "det(lambda I - A0 - A1 e^(-lambda tau)) is det K_exact over a constant", dde_ok,
                    f"det K_exact / det(...) = {dde_factor}"),
    ]
