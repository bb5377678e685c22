"""The declarations of the generated functions: the modal parameters, the gain–delay
form of (18), the D-subdivision curves (19)–(20) and the exact delay system of (14)."""
from __future__ import annotations

import sympy as sp

from ...symbolic import dsubdivision
from ...symbolic.declarations import Constraint, Function, Output
from .. import _two_dof as two_dof
from .accuracy import accurate
from .exact import PHYSICAL
from .parameters import MODEL
from .steps import Steps


def functions(r: Steps) -> list[Function]:
    """The generated functions of (13)-(20), in the order of the manifest."""
    ph, physical, exact_form = r.ph, PHYSICAL, r.ex.exact_form
    m, k = ph.symbols["m"], ph.symbols["k"]
    n, omega = MODEL.symbols("n", "omega")
    tau_n, p_n_value, (a0_phys, a1_phys) = r.cv.tau_n, r.cv.p_n_value, r.dde
    off_asymptote = (Constraint(sp.Ne(k - m * omega**2, 0), "omega != sqrt(k/m) (asymptote of (20))"),
                     Constraint(sp.Eq(sp.Mod(n, 1), 0), "n integer"))
    return [
        two_dof.modal_function(ph),
        dsubdivision.form_function(exact_form, MODEL, "(18)", accurate(1e-12, exact_form.parameters)),
        Function("d_subdivision", ("n", "omega") + physical,
                 (Output("tau", tau_n, "delay of the n-th D-subdivision curve (19)", "s"),
                  Output("P", p_n_value, "gain of the n-th D-subdivision curve (20)")),
                 "(19)-(20)", "Point of the n-th D-subdivision curve at frequency omega: a root i omega of (18) "
                 "at delay tau and gain P.", constraints=off_asymptote,
                 accuracy=accurate(1e-9, ("n", "omega") + physical, scale=1.0)),
        Function("dde_matrices", ("P",) + physical,
                 (Output("A0", a0_phys, "undelayed state matrix on (xi, eta, xi', eta')", "1/s"),
                  Output("A1", a1_phys, "delayed state matrix: x' = A0 x + A1 x(t - tau)", "1/s")),
                 "(14)", "First-order form of (14) with xi_m(t) = xi(t - tau): x' = A0 x + A1 x(t - tau).",
                 accuracy=accurate(1e-12, ("P",) + physical)),
        Function("forcing", ("P",) + physical,
                 (Output("bF", ph.modal_values(sp.zeros(2, 1).col_join(ph.inputs[:, 0])),
                         "input of a change of the desired force F_d (N) on (xi, eta, xi', eta')", "1/(kg^(1/2) s)"),
                  Output("bd", ph.modal_values(sp.zeros(2, 1).col_join(ph.inputs[:, 1])),
                         "input of a disturbance force on the workpiece (N)", "1/(kg^(1/2) s)"),
                  Output("cF", ph.modal_values(ph.contact.row_join(sp.zeros(1, 2))),
                         "contact force k_s (q2 - q1) on the states", "N/(kg^(1/2) m)")),
                 "(1), (2), (14)", "Inputs and output of (14): x' = A0 x + A1 x(t - tau) + bF w_F + bd w_d with the "
                 "modal forces Phi^T f of a change w_F of F_d in (2) and a force w_d on the workpiece; the contact "
                 "force F = cF x.", accuracy=accurate(1e-12, ("P",) + physical)),
    ]
