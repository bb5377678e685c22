"""The declarations of the generated functions: the modal parameters, the map A, its
characteristic polynomial and the Schur–Cohn verdict on it."""
from __future__ import annotations

import sympy as sp

from ...symbolic.declarations import Function, Output
from .. import _two_dof as two_dof
from .accuracy import MAP_RTOL, accuracy
from .parameters import MODEL
from .steps import Steps


def functions(r: Steps) -> list[Function]:
    """The generated functions of (13)-(16) and (25)-(26), in the order of the manifest."""
    ph, a_phys, omega_n2, coeffs_tau, zero_roots = r.ph, r.pl.a_phys, r.pl.omega_n2, r.pl.coeffs_tau, r.pl.zero_roots
    stable, margins, c_sym, recursion = r.pl.stable, r.pl.margins, r.pl.c_sym, r.pl.recursion
    physical = ("m", "M", "k", "ks")
    return [
        two_dof.modal_function(ph),
        Function("map_matrix", ("tau", "P") + physical,
                 (Output("A", a_phys, "map z_{j+1} = A z_j on (a_1, a_2, xi, eta, xi', eta') at the samples"),),
                 "(25)-(26)", "The 6x6 map of one sampling period with zero-order hold and one-step delay.",
                 accuracy=accuracy(omega_n2, rtol=MAP_RTOL)),
        Function("map_charpoly", ("tau", "P") + physical,
                 tuple(Output(f"c{i}", ci, f"coefficient of z^{len(coeffs_tau) - 1 - i}")
                       for i, ci in enumerate(coeffs_tau)),
                 "(26)", f"Characteristic polynomial of A divided by z^{zero_roots} (monic, degree "
                 f"{len(coeffs_tau) - 1}), leading coefficient first.", accuracy=accuracy(omega_n2, joint=True)),
        Function("map_stable", ("tau", "P") + physical,
                 (Output("stable", stable, "1 if every eigenvalue of A is inside the unit circle, 0 if not"),
                  *[Output(f"margin{i + 1}", m_, f"Schur-Cohn margin 1 - k{i + 1}^2 (must be > 0; NaN where an "
                                                 "earlier margin is not decided positive)")
                    for i, m_ in enumerate(margins)]),
                 "(26)", "Stable/unstable test of the map without an eigenvalue solver: the normalized "
                 "Schur-Cohn (Jury) recursion on the characteristic polynomial of A, each margin with its "
                 "error bound.", definitions=tuple(zip(c_sym, coeffs_tau)) + recursion,
                 accuracy=accuracy(omega_n2, note="the verdict is decided correctly or undecided", single=True),
                 verdict="stable", gain="P"),
        forcing(ph, omega_n2),
    ]


def forcing(ph: two_dof.Physics, omega_n2) -> Function:
    """The inputs and the contact force of the map (25) and the flow inside one sample:
    the controller holds a_j = (1 - P) R xi(t_{j-1}) + Phi^T f_F w_F (22) with (2), so a
    change of F_d enters the held rows at the sample; inside it (14) is
    xi'' + Omega^2 xi = a + Phi^T f_d w_d with a held (23): the flow on (a, xi, xi') in the
    time of one sample (tau times the rate matrix; the held rows zero)."""
    tau = MODEL.parameter("tau").symbol
    a0, _ = two_dof.modal_state_matrices(ph)
    held = sp.zeros(2, 2).col_join(sp.eye(2))
    flow = sp.zeros(2, 6).col_join(held.row_join(a0))
    return Function(
        "forcing", ("tau", "P", "m", "M", "k", "ks"),
        (Output("bF", ph.modal_values(ph.inputs[:, 0].col_join(sp.zeros(4, 1))),
                "jump of the held inputs (a_1, a_2) at a sample per N of change of the desired force F_d",
                "1/(kg^(1/2) s^2)"),
         Output("flow", ph.modal_values(tau * flow),
                "flow z' = flow z + bd w_d inside a sample on (a_1, a_2, xi, eta, xi', eta'), time in samples"),
         Output("bd", ph.modal_values(tau * sp.zeros(4, 1).col_join(ph.inputs[:, 1])),
                "input of a disturbance force on the workpiece (N) in the flow", "1/(kg^(1/2) s)"),
         Output("cF", ph.modal_values(sp.zeros(1, 2).row_join(ph.contact).row_join(sp.zeros(1, 2))),
                "contact force k_s (q2 - q1) on the states", "N/(kg^(1/2) m)")),
        "(2), (14), (22)-(23)", "Inputs, contact force and the flow inside a sample of the map (25): "
        "z_{j+1} = A z_j + bF w_F(t_j) + int_0^1 e^{flow (1 - s)} ds bd w_d, F = cF z.",
        accuracy=accuracy(omega_n2, rtol=MAP_RTOL))
