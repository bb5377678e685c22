"""The exact stable interval of the gain at a delay: (18) as D0(λ) + g e^{−λτ} N(λ),
g = P − 1, its gain–delay form and the crossing kernel on the side of P = 1 that the band
rule selects."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import dsubdivision
from ...symbolic.declarations import CROSSING_SYMBOLS, Crossing, Output
from .. import _two_dof as two_dof
from .boundary import Bands
from .parameters import MODEL
from .physics import Characteristic

PHYSICAL = ("m", "M", "k", "ks")


@dataclass(frozen=True)
class Exact:
    """The gain-delay form of (18) and the crossing kernel of the stable interval."""

    exact_form: object   # the generated gain-delay declaration
    form_certificates: list  # its certificates
    crossings: list      # the crossing kernel stable_P_exact


def exact(ph: two_dof.Physics, ch: Characteristic, bd: Bands) -> Exact:
    """(18)-(20), 3.2: at P = 1 the roots are ±iω_n1, ±iω_n2 and every other root comes from
    Re λ = −∞, so the stable interval next to P = 1 is on the side where both pairs move
    left (the band rule's sensitivities) and ends at the nearest crossing gain on that side
    (P = 0 is the static one)."""
    s = ph.symbols
    m, M, k, ks, P = (s[n] for n in ("m", "M", "k", "ks", "P"))
    tau = MODEL.parameter("tau").symbol
    det_phys, sensitivity, physical = ch.det_phys, bd.sensitivity, PHYSICAL
    g = sp.Symbol("g", real=True)
    exact_form, form_certificates = dsubdivision.gain_delay(
        dsubdivision.gain_delay_form(sp.expand(det_phys).subs(P, g + 1), g), "P", 1, "tau", physical, "(18)")
    g_minus, _, g_plus, _ = CROSSING_SYMBOLS["gain"]
    s1, s2 = (ph.modal_values(e) for e in sensitivity)
    below, above = sp.And(s1 > 0, s2 > 0), sp.And(s1 < 0, s2 < 0)
    crossings = [
        Crossing("stable_P_exact", ("tau",) + physical, "gain", (m, M, k, ks, tau),
                 (Output("P_lo", sp.Piecewise((1 + g_minus, below), (sp.Float(1), True)),
                         "lower edge of the stable interval (P_lo, P_hi) next to P = 1 (P_lo = P_hi = 1: none)"),
                  Output("P_hi", sp.Piecewise((1 + g_plus, above), (sp.Float(1), True)),
                         "upper edge of the stable interval next to P = 1")),
                 "(18)-(20), 3.2", "Exact stable interval of the gain P at the delay tau: on the side of P = 1 "
                 "where Re d lambda/dP < 0 at both i omega_n1 and i omega_n2 (band rule), up to the nearest "
                 "crossing of (19)-(20) or the static boundary P = 0.",
                 {"parameter": "P", "lower": "P_lo", "upper": "P_hi"}, domains={"tau": "positive"}),
    ]
    return Exact(exact_form=exact_form, form_certificates=form_certificates, crossings=crossings)
