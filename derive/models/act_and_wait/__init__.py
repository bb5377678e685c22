"""Digital force control with the act-and-wait concept.

T. Insperger, L. L. Kovács, P. Galambos, G. Stépán, "Increasing the Accuracy of
Digital Force Control Process Using the Act-and-Wait Concept". Equation numbers
below are the paper's.

The physics (:mod:`.physics`): the sampled, one-step-delayed proportional force control
(14) of a damped oscillator, its act-and-wait version (20)–(22), and the steady state of
(11) with Coulomb friction. The general discrete-time machinery (zero-order hold, the
augmented map (3)–(4), the act-and-wait map (7)–(9), the frequencies (24)–(26)) is
:mod:`derive.symbolic.discrete`, applied in :mod:`.maps`, step by step (:mod:`.steps`);
the paper's printed formulas and values sit in :mod:`.printed`; the numeric controllers
of the study in :mod:`.controllers`.

Structures generated: K = 1 is the continuous controller with R = 1 (Ψ, three
multipliers); K ≥ R + 1 is act-and-wait for any R ≥ 1 (M, two multipliers), written
in closed form for real K and R through A^h = e^{Â h}, so K and R are inputs checked
to be integers. The closed forms hold the exponentials e^{±2πα h ζ} and cosh/sinh of
2πα h √(ζ² − 1) separately: they overflow once 2παKζ exceeds about 700, and lose
about log10(1/α) digits for small α (cancellation in ∫ e^{Â s} ds).
"""
from __future__ import annotations

from ...symbolic.declarations import Derivation
from .accuracy import CHARPOLY_RTOL, CUBIC, EXPONENT, EXPONENT_ONE, POWER_RTOL, RANGES, RTOL, TEST_POINTS
from .certificates import certificates
from .controllers import CONTROLLERS, Controllers, controllers, prediction_formulas, predictions, transition
from .formulas import damping_cases, formulas, notation
from .functions import functions, searches
from .methods import methods
from .parameters import MODEL, SCALING
from .printed import (
    ALPHA_PRINTED,
    DAMPING_CASES,
    DT_MS,
    EXPERIMENT,
    FREQ_PRINTED,
    MEASURED,
    NUMBERED,
    PRINTED,
    TESTS,
    ZETA,
)
from .steps import steps

__all__ = ["ALPHA_PRINTED", "CHARPOLY_RTOL", "CONTROLLERS", "CUBIC", "DAMPING_CASES", "DT_MS", "EXPERIMENT",
           "EXPONENT", "EXPONENT_ONE", "FREQ_PRINTED", "MEASURED", "MODEL", "POWER_RTOL", "PRINTED", "RANGES", "RTOL",
           "SCALING", "TESTS", "TEST_POINTS", "ZETA", "Controllers", "controllers", "derive", "predictions",
           "transition"]


def derive() -> Derivation:
    """Derive the continuous and the act-and-wait digital force control from (14) and (22):
    the steps, then the formulas, generated functions, the predictions compared with
    print, certificates and stability methods."""
    r = steps()
    shown = formulas(r)
    generated = functions(r)
    shown += prediction_formulas(controllers({fn.name: fn for fn in generated}), float(r.ex.alpha_of["a"]))
    bisections = searches()
    proven = certificates(r, generated)
    stability = methods()
    symbols = notation(r)
    shown += damping_cases(r, symbols)
    return Derivation(MODEL, shown, generated, list(PRINTED), proven, stability, symbols, scaling=SCALING,
                      searches=bisections, numbered=list(NUMBERED))
