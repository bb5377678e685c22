"""Force control with actuator dynamics under sampling with zero-order hold and a
one-step delay.

R. R. Tóth, G. Stépán, "Erőszabályozás aktuátor dinamikájának figyelembevételével",
section 3.3. The physics of section 2 is derived in :mod:`.._two_dof`; this package adds
the measured states (21) ξ_m(t) = ξ(t_{j−1}) on [t_j, t_{j+1}), the held input (22),
the piecewise solution (23), the matrices H_j, H_{j+1}, H_0 of (24) and the
6-dimensional map A = H_{j+1} H_j⁻¹ + H_0 (25)–(26) (:mod:`.physics`); then the
characteristic polynomial of A by its structure and the Schur–Cohn conditions on it
(:mod:`.polynomial`). The printed formulas of section 2 are compared in
``two_dof_delay`` only (one errata entry each); those of 3.3 sit in :mod:`.printed`.
"""
from __future__ import annotations

from ...symbolic.declarations import Derivation
from .accuracy import FLOAT_P, FLOAT_PHASES, MAP_RTOL, PHASES, RANGES, RTOL, TEST_POINTS
from .certificates import certificates
from .formulas import formulas, notation
from .functions import functions
from .methods import methods
from .parameters import MODEL
from .printed import NUMBERED, PRINTED
from .steps import steps

__all__ = ["FLOAT_P", "FLOAT_PHASES", "MAP_RTOL", "MODEL", "PHASES", "PRINTED", "RANGES", "RTOL", "TEST_POINTS",
           "derive"]


def derive() -> Derivation:
    """Section 3.3 from the shared physics (14) with the sampled measured states (21): the
    steps, then the generated functions, formulas, certificates and stability methods."""
    r = steps()
    generated = functions(r)
    shown = formulas(r)
    proven = certificates(r)
    stability = methods()
    return Derivation(MODEL, shown, generated, list(PRINTED), proven, stability, notation(r),
                      numbered=list(NUMBERED))
