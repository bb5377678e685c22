"""The declarations of the generated functions: the modal parameters, the map A, its
characteristic polynomial and the Schur–Cohn verdict on it."""
from __future__ import annotations

from ...symbolic.declarations import Function, Output
from .. import _two_dof as two_dof
from .accuracy import MAP_RTOL, accuracy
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
    ]
