"""Physics shared by the two signal-processing cases of the 2-DOF force control model.

R. R. Tóth, G. Stépán, "Erőszabályozás aktuátor dinamikájának figyelembevételével"
(Effects of actuator dynamics in force control). Equation numbers are the paper's.

Section 2 (:mod:`.physics`): the energies of the workpiece (m, k), the force sensor
(k_s) and the actuator (M) give the equations of motion (1) by Lagrange's equations; the
P control (2) closes the loop; the equilibrium (3)–(4) and the deviation equations
(5)–(12) keep the measured states x_m, y_m apart, so that every signal-processing case
shares (12); the modal transformation (13)–(14) (:mod:`.modes`) turns (12) into
unit-mass modes with ω_n1, ω_n2, d_1, d_2 and the rank-one feedback matrix R;
:mod:`.derivation` composes them once per process.

The leading underscore keeps this package out of the model registry
(:func:`derive.models.names` skips private names): it is the one folder of physics
that ``two_dof_delay`` (continuous delay, 3.2) and ``two_dof_sampled`` (sampling, 3.3)
import; each of those adds only how the measured states are formed.
"""
from __future__ import annotations

from .accuracy import RANGES
from .derivation import Physics, physics
from .functions import modal_function, modal_state_matrices, notation
from .parameters import GAIN, PAPER, PHYSICAL
from .printed import PRINTED

__all__ = ["GAIN", "PAPER", "PHYSICAL", "PRINTED", "RANGES", "Physics", "modal_function", "modal_state_matrices",
           "notation", "physics"]
