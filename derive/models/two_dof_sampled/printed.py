"""The paper's printed formulas of 3.3, as data only, each with the key of the derived
formula it is compared with (section 2 and (16) are compared once, in two_dof_delay)."""
from __future__ import annotations

from ...symbolic.declarations import Numbered, Printed

_ROWS = (
    "[0, 0, (P - 1)*omega_n1**2/d1**2, (P - 1)*omega_n2**2/(d1*d2), 0, 0]",
    "[0, 0, (P - 1)*omega_n1**2/(d1*d2), (P - 1)*omega_n2**2/d2**2, 0, 0]",
    "[(1 - cos(omega_n1*tau))/omega_n1**2, 0, cos(omega_n1*tau), 0, sin(omega_n1*tau)/omega_n1, 0]",
    "[0, (1 - cos(omega_n2*tau))/omega_n2**2, 0, cos(omega_n2*tau), 0, sin(omega_n2*tau)/omega_n2]",
    "[sin(omega_n1*tau)/omega_n1, 0, -omega_n1*sin(omega_n1*tau), 0, 0, cos(omega_n1*tau), 0]",
    "[0, sin(omega_n2*tau)/omega_n2, 0, -omega_n2*sin(omega_n2*tau), 0, cos(omega_n2*tau)]",
)
_SIGN = ("with (22), a_{j+1} = (1 - P) R xi(t_j): the diagonal entries of R enter with (1 - P); the printed "
         "row writes (P - 1) times the moduli of the entries of R, which flips the sign of the diagonal entry")
_NOTES = {0: _SIGN, 1: _SIGN, 4: "the printed row has 7 entries: a spurious 0 before cos(omega_n1 tau); without it "
                                "the row matches"}
# Section 2 and (16) are compared once, in two_dof_delay; here the print of 3.3.
PRINTED = (
    Printed("a_j", "(22)", "held input a_j in terms of xi(t_{j-1})", "(1 - P)*R*Matrix([xi_prev, eta_prev])", "a_j"),
    Printed("solution", "(23)", "xi(t), eta(t) on [t_j, t_{j+1}); a_j = (a1, a2)",
            "Omega**-1*Matrix([a1, a2]) + Matrix([C1*cos(omega_n1*t) + C2*sin(omega_n1*t),"
            " C3*cos(omega_n2*t) + C4*sin(omega_n2*t)])", "solution"),
    Printed("step", "(25)", "the map A = H_{j+1} H_j^-1 + H_0, with H_j, H_{j+1}, H_0 the derived matrices of (24)",
            "H_next*H_j**-1 + H_0", "step"),
) + tuple(Printed(f"A_row{i + 1}", "(26)", f"row {i + 1} of the map A", text, f"A_row{i + 1}", note=_NOTES.get(i, ""))
          for i, text in enumerate(_ROWS))

NUMBERED = (
    Numbered("(1)-(20)", "elsewhere", "the model and the continuous delay: compared in the report of two_dof_delay"),
    Numbered("(21)", "definition", "the sampled measurement xi_m(t) = xi(t_{j-1}) with zero-order hold: model input"),
    Numbered("(24)", "definition", "the relations that name H_j, H_{j+1}, H_0 (their entries are not printed): "
                                   "built from (22)-(23) (formulas H_j, H_next, H_0); (25) built from them is "
                                   "compared with the one-step map"),
)
