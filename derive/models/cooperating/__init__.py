"""Two cooperating manipulators holding a load, hybrid position/force control with delay.

I. Zeidis, A. Schneider, "Stability of Cooperating Manipulators with Hybrid
Position/Force Control and Time Delay". Equation numbers below are the paper's.

The physics (:mod:`.physics`): kinetic energy (2)–(3), force function (4), Rayleigh
function (5), generalized forces X_i = d_1i U_i, the control law (7) with the delay, its
first-order model (8)–(9); the symmetric case of 3.2 and the scaling (16)
(:mod:`.deviation`, :mod:`.scaling`). Everything else — equations of motion (6), control
laws (10), deviation system (11)–(12), the matrices of (13) (:mod:`.lyapunov`), the
dimensionless groups of (17), the factors F3, F5 of (18) (:mod:`.factors`), the boundary
(20) and its special cases and limits (:mod:`.limit_gain`), the state-space forms
(:mod:`.state_space`) — is derived by the generic machinery, step by step
(:mod:`.steps`). The paper's printed formulas sit in :mod:`.printed` as data only; the
declarations of the generated functions, certificates and stability methods in
:mod:`.functions`, :mod:`.certificates`, :mod:`.methods`; the accurate domains and test
points in :mod:`.accuracy`.
"""
from __future__ import annotations

from ...symbolic.declarations import Derivation, linear_pairs
from .accuracy import FLOAT, JOINT, RANGES, RTOL, TEST_POINTS, WIDER, accurate
from .certificates import certificates
from .formulas import formulas, notation
from .functions import crossings, functions, gain_delay_forms, searches
from .methods import methods
from .parameters import DIMENSIONLESS, MODEL, SCALING, SYMMETRIC, UNEQUAL
from .printed import NUMBERED, PRINTED, READING, T_RANGE, TABLE
from .steps import steps

__all__ = ["DIMENSIONLESS", "FLOAT", "JOINT", "MODEL", "PRINTED", "RANGES", "READING", "RTOL", "SCALING",
           "SYMMETRIC", "TABLE", "TEST_POINTS", "T_RANGE", "UNEQUAL", "WIDER", "derive"]


def derive() -> Derivation:
    """Derive the cooperating manipulators from their energies, control laws and scaling:
    the steps (2)-(23), then the formulas, generated functions, exact-delay crossings,
    certificates and stability methods declared on them."""
    r = steps()
    shown = formulas(r)
    generated = functions(r)
    exact_forms = gain_delay_forms(r)
    kernels = crossings(r)
    bisections = searches()
    proven = certificates(r, exact_forms)
    stability = methods(r)
    generated = [accurate(fn) for fn in generated]
    proven.append(linear_pairs(SCALING, next(fn for fn in generated if fn.name == SCALING.function), MODEL))
    return Derivation(MODEL, shown, generated, list(PRINTED), proven, stability, notation(r), bisections,
                      scaling=SCALING, gain_delay=tuple(f_ for f_, _ in exact_forms), crossings=kernels,
                      numbered=list(NUMBERED))
