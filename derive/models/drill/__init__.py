"""Manipulator–drill system with force control and time delay.

A. Schneider, I. Zeidis, K. Zimmermann, "Stability of a 'Manipulator–Drill' System
with Force Control and Time Delay". Equation numbers below are the paper's.

The physics (:mod:`.physics`): energies (2)–(7), generalized forces (5), (8), the control
law (11), the stationary mode (10); the scaling (14) (:mod:`.scaling`). Everything else
is derived by the generic machinery, step by step (:mod:`.steps`): the paper's lag model
(:mod:`.lag`), the state-space and Padé forms (:mod:`.realizations`) and the exact
D-subdivision (:mod:`.exact`). The paper's printed formulas sit in :mod:`.printed` as
data only; the declarations of the generated functions, certificates and stability
methods in :mod:`.functions`, :mod:`.certificates`, :mod:`.methods`; the accurate
domains and test points in :mod:`.accuracy`.
"""
from __future__ import annotations

from ...symbolic.declarations import Derivation
from .accuracy import FLOAT, JOINT, RANGES, RTOL, TEST_POINTS, WIDER, accurate
from .certificates import certificates
from .formulas import formulas, notation
from .functions import LAG_TRUST, crossings, functions
from .methods import methods
from .parameters import DESIGN, DIMENSIONLESS, MODEL, SCALING
from .printed import NUMBERED, PRINTED, TABLE
from .realizations import PADE_ORDERS
from .steps import steps

__all__ = ["DESIGN", "DIMENSIONLESS", "FLOAT", "JOINT", "LAG_TRUST", "MODEL", "PADE_ORDERS", "PRINTED", "RANGES",
           "RTOL", "SCALING", "TABLE", "TEST_POINTS", "WIDER", "derive"]


def derive() -> Derivation:
    """Derive the drill model from its energies, control law and scaling: the steps
    (2)-(27), then the formulas, generated functions, exact crossings, certificates and
    stability methods declared on them."""
    r = steps()
    shown = formulas(r)
    generated = functions(r)
    kernels = crossings(r)
    proven = certificates(r, generated)
    stability = methods(r)
    return Derivation(MODEL, shown, [accurate(fn) for fn in generated], list(PRINTED), proven, stability,
                      notation(r), gain_delay=r.ex.exact_form, crossings=kernels, scaling=SCALING,
                      numbered=list(NUMBERED))
