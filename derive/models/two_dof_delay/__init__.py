"""Force control with actuator dynamics under a continuous feedback delay τ.

R. R. Tóth, G. Stépán, "Erőszabályozás aktuátor dinamikájának figyelembevételével",
sections 2, 3.1 and 3.2. The physics of section 2 is derived in :mod:`.._two_dof`; this
package adds the measured states ξ_m(t) = ξ(t − τ) and derives the characteristic
equation (18) (:mod:`.physics`), its D-subdivision (19)–(20) from the real and imaginary
parts, the static boundary P = 0, the line P = 1, the no-delay result (17) and the band
rule of 3.2 from the root sensitivities at P = 1 (:mod:`.boundary`), and the exact
stable interval (:mod:`.exact`), step by step (:mod:`.steps`). The printed formulas sit
in :mod:`.printed`; the declarations in :mod:`.functions`, :mod:`.certificates`,
:mod:`.methods`; the accurate domains and test points in :mod:`.accuracy`.
"""
from __future__ import annotations

from ...symbolic.declarations import Derivation
from .accuracy import RANGES, TEST_POINTS
from .certificates import certificates
from .formulas import formulas, notation
from .functions import functions
from .methods import methods
from .parameters import MODEL
from .printed import NUMBERED, PRINTED
from .steps import steps

__all__ = ["MODEL", "PRINTED", "RANGES", "TEST_POINTS", "derive"]


def derive() -> Derivation:
    """Section 3.2 from the shared physics (14) with ξ_m(t) = ξ(t − τ): the steps, then the
    generated functions, formulas, certificates and the stability method."""
    r = steps()
    generated = functions(r)
    shown = formulas(r)
    proven = certificates(r)
    stability = methods()
    return Derivation(MODEL, shown, generated, list(PRINTED), proven, stability, notation(r),
                      gain_delay=r.ex.exact_form, crossings=r.ex.crossings, numbered=list(NUMBERED))
