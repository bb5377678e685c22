"""The derived formulas that REPORT.md shows and the printed formulas are compared with,
and the notation in which the printed formulas are read."""
from __future__ import annotations

import sympy as sp

from ...symbolic import discrete
from ...symbolic.declarations import Formula
from .maps import margins
from .parameters import MODEL
from .physics import OMEGA_N, X1, X2, X_PREV, XDDOT, XDOT, X
from .printed import DAMPING_CASES, PSI_DELAYS
from .steps import Steps


def formulas(r: Steps) -> list[Formula]:
    """The derived formulas of (4) to (26) and section IV, in the paper's order."""
    P, K, R = MODEL.symbols("P", "K", "R")
    eq17, dimensionless, a_hat, b_hat = r.eq17, r.dimensionless, r.a_hat, r.b_hat
    a_d, b_d, m_blocks, cubic, quadratic = r.zoh.a_d, r.zoh.b_d, r.mp.m_blocks, r.mp.cubic, r.mp.quadratic
    roots, fe12, f26 = r.bd.roots, r.fe12, r.f26
    omega_n, zeta_exp, alpha_of = r.ex.omega_n, r.ex.zeta_exp, r.ex.alpha_of
    return [
        *(Formula(f"Psi4_R{delay}", "(4)", f"Psi from (1)-(2) on z = (x(j), u(j-1), ..., u(j-R)), R = {delay} "
                  "(block coefficients of z(j+1))", discrete.augmented_blocks(delay)) for delay in PSI_DELAYS),
        Formula("eq15", "(15)", "Variational system (14) in x = q - q_d over m_b, omega_n and zeta: xddot + ... = 0",
                r.eq15),
        Formula("eq17", "(17)", "Variational system (14) scaled to the sampling time: x'' + ... = 0", eq17),
        Formula("eq22", "(22)", "Act-and-wait variational system: (20) through the chain (14)-(17), x'' + ... = 0",
                r.eq22),
        Formula("rhs23", "(23)", "State-space right side of (22) on (x, x')", r.rhs23),
        Formula("dimensionless", "(15)-(16)", "Dimensionless groups",
                [sp.Eq(s_, v) for s_, v in dimensionless.items()]),
        Formula("Ahat", "(18)", "State matrix Ahat", a_hat),
        Formula("Bhat", "(18)", "Input matrix Bhat (Dhat = (P, 0))", b_hat),
        Formula("A19", "(19)", "A = e^Ahat (SymPy matrix exponential, by damping case)", a_d),
        Formula("B19", "(19)", "B = integral_0^1 e^(Ahat s) ds Bhat (SymPy integral, by damping case)", b_d),
        Formula("Phi8_last", "(8)", "Coefficient of u(-R) in x(K) (variation of constants)",
                discrete.input_coefficient(K, R, -R)),
        Formula("M9", "(9)", "M from the variation-of-constants sum over one act-and-wait period", m_blocks),
        Formula("cubic", "(4)", "Characteristic polynomial of Psi (K = 1, R = 1), a_ij, b_i the entries of A, B",
                cubic),
        Formula("quadratic", "(9)", "Characteristic polynomial of M, p_ij the entries of A^K, q_i of A^(K-R-1) B",
                quadratic),
        Formula("jury_cubic", "(4)", "Schur–Cohn margins 1 - k_i^2 (all > 0) of the cubic", margins(cubic)),
        Formula("jury_quadratic", "(9)", "Schur–Cohn margins 1 - k_i^2 (all > 0) of the quadratic",
                margins(quadratic)),
        Formula("hopf_gain", "(9)", "Act-and-wait: P where det M = 1 (complex pair on the unit circle)",
                roots["hopf"]),
        Formula("flip_gain", "(9)", "Act-and-wait: P where M has the multiplier -1", roots["flip"]),
        Formula("fold_gain", "(9)", "Act-and-wait: P where M has the multiplier +1", roots["fold"]),
        Formula("Fe12", "(12)", "Maximum steady-state force error from (11)", fe12),
        Formula("f26", "(26)", "Vibration frequencies f_vib/f_s from the phase angle phi of mu_1 (24)-(25)", f26),
        Formula("omega_n", "IV", "omega_n = sqrt(k/m_b) in rad/s", omega_n),
        Formula("zeta_exp", "IV", "zeta = b/(2 m_b omega_n)", zeta_exp),
        Formula("f_n", "IV", "f_n = omega_n/(2 pi) in Hz", omega_n / (2 * sp.pi)),
        *(Formula(f"alpha_{t}", "Table I", f"alpha = f_n dt, test {t}", a) for t, a in alpha_of.items()),
    ]



def damping_cases(r: Steps, notation: dict) -> list[Formula]:
    """(19) by damping case (under, critical, over): e^Ahat and Ahat into ``notation``, and
    B as a formula each."""
    zeta = MODEL.parameter("zeta").symbol
    a_d, a_hat, b_d = r.zoh.a_d, r.a_hat, r.zoh.b_d
    formulas = []
    for case, value in DAMPING_CASES:
        notation[f"eA_{case}"] = a_d.subs(zeta, value)
        notation[f"Ahat_{case}"] = a_hat.subs(zeta, value)
        formulas.append(Formula(f"B19_{case}", "(19)", f"B = integral of e^(Ahat s) ds Bhat, {case}",
                                b_d.subs(zeta, value)))
    return formulas


def notation(r: Steps) -> dict:
    """The symbols of the paper by name, for parsing the printed formulas (the damping
    cases added by :func:`damping_cases`)."""
    K, R, P = MODEL.symbols("K", "R", "P")
    b_hat, friction_c = r.b_hat, r.friction_c
    phi, period, h = r.frequency_symbols
    eye = sp.eye(2)
    notation = {"A": discrete.A, "B": discrete.B, "D": discrete.D, "K": K, "R": R, "P": P, "I2": eye,
                "Ahat": r.a_hat, "Bhat": b_hat}
    notation["phi"], notation["T"], notation["h"] = phi, period, h
    notation["C"] = friction_c
    notation["Dhat"], notation["g"], notation["dx_prev"] = r.d_hat, r.g, sp.Symbol("x'_{j-1}", real=True)
    notation["I"] = sp.Integer(1)  # the identity block of (4), in the ring of A, B, D
    notation.update({"x": X, "x_prev": X_PREV, "xdot": XDOT, "xddot": XDDOT, "dx": X1, "ddx": X2,
                     "omega_n": OMEGA_N})
    notation["alpha"], notation["zeta"] = MODEL.symbols("alpha", "zeta")
    return notation
