"""The printed formulas of section 2 and the values (16), as data only (compared once,
in ``two_dof_delay``)."""
from __future__ import annotations

from ...symbolic.declarations import Printed

PRINTED = (
    Printed("mass", "(1)", "mass matrix", "Matrix([[m, 0], [0, M]])", "mass"),
    Printed("stiffness", "(1)", "stiffness matrix", "Matrix([[k + ks, -ks], [-ks, ks]])", "stiffness"),
    Printed("equilibrium", "(4)", "equilibrium q10, q20", "[Fd/k, Fd*(1/k + 1/ks)]", "equilibrium"),
    Printed("Fm", "(9)", "measured force", "ks*(y_m - x_m) + Fd", "Fm"),
    Printed("B", "(11)", "feedback matrix B of (10)-(12)", "Matrix([[0, 0], [-ks, ks]])", "B"),
    Printed("R", "(13)", "modal feedback matrix R",
            "Matrix([[omega_n1**2/d1**2, -omega_n2**2/(d1*d2)], [-omega_n1**2/(d1*d2), omega_n2**2/d2**2]])",
            "R_modal"),
    Printed("omega_n1", "(16)", "omega_n1 in rad/s for (15)", "57.097", "value_omega_n1", digits=5),
    Printed("omega_n2", "(16)", "omega_n2 in rad/s for (15)", "553.841", "value_omega_n2", digits=6),
    Printed("d1", "(16)", "d1 for (15)", "1.0113", "value_d1", digits=5),
    Printed("d2", "(16)", "d2 for (15)", "6.7102", "value_d2", digits=5),
)
