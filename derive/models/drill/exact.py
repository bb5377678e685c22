"""The exact delay in the (tau, f) plane: the D-subdivision of the quasi-polynomial
det K(lambda) of (16) and its gain–delay form."""
from __future__ import annotations

from dataclasses import dataclass

from ...symbolic import dsubdivision
from .parameters import MODEL
from .scaling import Scaled


@dataclass(frozen=True)
class Exact:
    """det K(lambda) = lambda mu (D(lambda) + f e^(-lambda tau) N(lambda)) and its crossing curves."""

    form: object         # D, N of the gain-delay form
    curves: object       # the crossing curves (tau_k(omega), f(omega))
    exact_form: object   # the generated gain-delay declaration
    form_certificates: list  # its certificates


def exact(sc: Scaled) -> Exact:
    """(16): D-subdivision of the exact quasi-polynomial in the (tau, f) plane."""
    f, omega = MODEL.symbols("f", "omega")
    form = dsubdivision.gain_delay_form(sc.quasi, f)
    curves = dsubdivision.crossing_curves(form, omega=omega)
    exact_form, form_certificates = dsubdivision.gain_delay(form, "f", 0, "tau", ("alpha", "beta", "mu"), "(16)")
    return Exact(form=form, curves=curves, exact_form=exact_form, form_certificates=form_certificates)
