"""The derived formulas that REPORT.md shows and the printed formulas are compared with,
and the notation in which the printed formulas are read."""
from __future__ import annotations

import sympy as sp

from ...symbolic import charpoly, mechanics
from ...symbolic.declarations import Formula
from .lag import ABC
from .parameters import DIMENSIONLESS, MODEL
from .printed import TABLE
from .steps import Steps


def formulas(r_: Steps) -> list[Formula]:
    """Every derived formula of the paper, (9) to (27) and 3.2, in the paper's order."""
    rho, d1, d2, M1, _, _, _, F0 = r_.ph.derived
    eom, motion, (v, s, u0), k_dim = r_.ph.eom, r_.ph.motion, r_.ph.unknowns, r_.ph.k_dim
    groups, k_mat = r_.sc.groups, r_.sc.k_mat
    coeffs, (a_, b_, c_), (a0_, b0_, c0_) = r_.lg.coeffs, r_.lg.abc, r_.lg.abc0
    delta3, p3, delta2, root_branch, fstar_asym = r_.lg.minors[2], r_.lg.p3, r_.lg.delta2, r_.lg.root_branch, \
        r_.lg.fstar_asym
    kf_star_asym, table = r_.dim.kf_star_asym, r_.dim.table
    exact, a_0, a_1 = r_.re.exact, r_.re.a_0, r_.re.a_1
    form, curves = r_.ex.form, r_.ex.curves
    values = {MODEL.parameter(n).symbol: sp.Rational(v) for n, v in TABLE.items()}
    return [
        Formula("kinetic", "(4)", "Kinetic energy (2) with the gear kinematics (3) substituted", r_.ph.kinetic),
        Formula("law", "(12)", "Control voltage U(t): (11) with the force of the sensor (6)-(7) on the tool",
                r_.ph.law),
        Formula("eom", "(9)", "Equations of motion from Lagrange's equations (1)", sp.Matrix(eom)),
        Formula("F0", "(10)", "Resistance force for which F = Fp is stationary", motion[F0]),
        Formula("velocity", "(10)", "Stationary velocity", motion[v]),
        Formula("stationary", "(10)", "Stationary voltage and sensor offset x2 - x1",
                sp.Matrix([motion[u0], motion[s]])),
        Formula("deviation", "(13)", "Characteristic matrix of the deviation equations (13)", k_dim),
        Formula("groups", "(15)", "Dimensionless groups from the scaling (14)",
                [sp.Eq(g, d) for g, d in groups.items()]),
        Formula("group_values", "(15)", "The dimensionless groups alpha, beta, mu, f, tau of (15)",
                list(groups.values())),
        Formula("K", "(16)", "Characteristic matrix K(lambda) of (15)", k_mat),
        Formula("P4", "(17)", "P4 coefficients, highest power first (P5 = lambda P4)", coeffs),
        Formula("Delta3", "(18)", "Liénard–Chipart minor Delta3 of P4", delta3),
        Formula("A", "(20)", "A of (19): Delta3 = -(A f^2 + B f + C)", a_),
        Formula("B", "(20)", "B of (19)", b_),
        Formula("C", "(20)", "C of (19)", c_),
        Formula("P3", "(21)", "P3 coefficients (tau = 0)", p3),
        Formula("Delta2", "(22)", "Hurwitz minor Delta2 of P3", delta2),
        Formula("A0", "(23)", "A at beta = 0", a0_),
        Formula("B0", "(23)", "B at beta = 0", b0_),
        Formula("C0", "(23)", "C at beta = 0", c0_),
        Formula("ABC0", "(23)", "A, B, C at beta = 0, as one list", [a0_, b0_, c0_]),
        Formula("fstar_abc", "(25)", "Critical gain: smallest positive root of A f^2 + B f + C", root_branch),
        Formula("fstar_asym", "(26)", "Small-tau expansion of f* at beta = 0 (SymPy series)", fstar_asym),
        Formula("kF_star_asym", "(27)", "Dimensional form of (26)", kf_star_asym),
        Formula("dde", "(15)", "Exact delay system x' = A0 x + A1 x(t - tau) on (" + ", ".join(exact.states) + ")",
                [a_0, a_1]),
        Formula("dsub_form", "(16)", "det K(lambda) = lambda mu (D(lambda) + f e^(-lambda tau) N(lambda)): D, N",
                [form.D, form.N]),
        Formula("dsub_gain", "(16)", "D-subdivision: gain f(omega) on the curve of a root i omega", curves.gain),
        Formula("dsub_phase", "(16)", "D-subdivision: cos(omega tau), sin(omega tau) on the curve",
                [sp.simplify(curves.cos), sp.simplify(curves.sin)]),
        Formula("table_rho", "3.2", "rho = r/j from the table", table[rho]),
        *(Formula(f"table_{q}", "3.2", f"{q} from ({eq}) at the table's data, in terms of rho",
                  r_.ph.definitions[q].subs(values)) for q, eq in ((d1, 8), (d2, 8), (M1, 9))),
    ]


def notation(r_: Steps) -> dict:
    """The symbols of the paper by name, for parsing the printed formulas."""
    alpha, beta, mu, f, tau = MODEL.symbols(*DIMENSIONLESS)
    m1, M2, JG, r, j, Mp, Mn, phi_n, Un, k, b, T, kF = MODEL.symbols(
        "m1", "M2", "JG", "r", "j", "Mp", "Mn", "phi_n", "Un", "k", "b", "T", "kF")
    rho, d1, d2, M1, _, l0, Fp, _ = r_.ph.derived
    A_, B_, C_ = ABC
    lam = charpoly.LAMBDA
    notation = {s_.name: s_ for s_ in (alpha, beta, mu, f, tau, m1, M2, JG, r, j, Mp, Mn, phi_n, Un, k, b, T, kF,
                                       rho, d1, d2, M1, l0, Fp, A_, B_, C_)}
    x1, x2, U = mechanics.coordinates("x1 x2 U")
    t = mechanics.TIME
    delayed = {f"{q.func.__name__}{suffix}_T": mechanics.delayed(signal, T)
               for q in (x1, x2) for suffix, signal in (("", q), ("dot", q.diff(t)))}
    notation.update({"lam": lam, "J": M1 * rho**2, "x1": x1, "x2": x2, "U": U, "t": mechanics.TIME,
                     "Derivative": sp.Derivative, "F0": r_.ph.derived[7], **delayed})
    return notation
