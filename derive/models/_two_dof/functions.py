"""What both cases declare from section 2: the generated evaluator of the modal
parameters, the state matrices of (14) and the notation of the printed formulas."""
from __future__ import annotations

import sympy as sp

from ...symbolic.declarations import Accuracy, Function, Output
from .accuracy import RANGES
from .derivation import Physics


def modal_function(ph: Physics) -> Function:
    """Generated evaluator of the modal parameters (13) from the physical ones (15)."""
    s = ph.symbols
    return Function("modal_parameters", ("m", "M", "k", "ks"),
                    (Output("omega_n1", ph.modal[s["omega_n1"]], "lower natural angular frequency", "rad/s"),
                     Output("omega_n2", ph.modal[s["omega_n2"]], "higher natural angular frequency", "rad/s"),
                     Output("d1", ph.d[0], "modal parameter d1 of (13)"),
                     Output("d2", ph.d[1], "modal parameter d2 of (13)"),
                     Output("R", ph.modal_values(ph.r_modal), "modal feedback matrix R of (13)-(14)", "1/s^2")),
                    "(13)-(16)", "Natural angular frequencies, d1, d2 and R of the modal form (13)-(14).",
                    accuracy=Accuracy(1e-12, RANGES))


def notation(ph: Physics) -> dict:
    """Symbols of the paper for the printed formulas."""
    return dict(ph.symbols)


def modal_state_matrices(ph: Physics):
    """(14) as x' = A0 x + A1 x_m on the states (ξ, η, ξ', η'): A0 and A1 in the modal symbols."""
    s = ph.symbols
    omega = sp.diag(s["omega_n1"]**2, s["omega_n2"]**2)
    a0 = sp.BlockMatrix([[sp.zeros(2), sp.eye(2)], [-omega, sp.zeros(2)]]).as_explicit()
    a1 = sp.BlockMatrix([[sp.zeros(2), sp.zeros(2)], [-(s["P"] - 1) * ph.r_modal, sp.zeros(2)]]).as_explicit()
    return sp.Matrix(a0), sp.Matrix(a1)
