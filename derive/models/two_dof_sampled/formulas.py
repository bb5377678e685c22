"""The derived formulas that REPORT.md shows and the printed formulas are compared with,
and the notation in which the printed formulas are read."""
from __future__ import annotations

import sympy as sp

from ...symbolic.declarations import Formula
from .. import _two_dof as two_dof
from .parameters import MODEL
from .steps import Steps


def formulas(r: Steps) -> list[Formula]:
    """Section 2's formulas, then those of (22)-(26)."""
    ph, a_j, h_j, h_next, h_0, a_map = r.ph, r.mp.a_j, r.mp.h_j, r.mp.h_next, r.mp.h_0, r.mp.a_map
    zero_roots, q, at_one = r.pl.zero_roots, r.pl.q, r.pl.at_one
    return list(ph.formulas) + [
        Formula("a_j", "(22)", "Held input", a_j),
        Formula("solution", "(23)", "General solution of (14) on [t_j, t_{j+1}) with the held input a_j", r.mp.modes),
        Formula("H_j", "(24)", "H_j (states at t_j from a_j and C_1..C_4)", h_j),
        Formula("H_next", "(24)", "H_{j+1} (states at t_{j+1})", h_next),
        Formula("H_0", "(24)", "H_0 (a_{j+1} from the states at t_j)", h_0),
        Formula("step", "(25)", "One sampling step z_j -> z_{j+1} from the initial value problem (without H)",
                r.mp.step),
        Formula("A", "(26)", "The map A = H_{j+1} H_j^{-1} + H_0", a_map),
        Formula("charpoly", "(26)", f"det(z I - A) / z^{zero_roots} with c_i = cos(omega_ni tau)", q),
        Formula("q_at_one", "(26)", "The characteristic polynomial at z = 1", at_one),
    ] + [Formula(f"A_row{i + 1}", "(26)", f"Row {i + 1} of A", list(a_map.row(i))) for i in range(6)]


def notation(r: Steps) -> dict:
    """The symbols of the paper by name, for parsing the printed formulas."""
    ph, xi_prev = r.ph, r.mp.xi_prev
    tau = MODEL.parameter("tau").symbol
    notation = two_dof.notation(ph)
    notation.update({"tau": tau, "R": ph.r_modal, "xi_prev": xi_prev[0], "eta_prev": xi_prev[1],
                     "cos": sp.cos, "sin": sp.sin, **r.mp.names,
                     "Omega": sp.diag(ph.symbols["omega_n1"]**2, ph.symbols["omega_n2"]**2),
                     "H_j": r.mp.h_j, "H_next": r.mp.h_next, "H_0": r.mp.h_0})
    return notation
