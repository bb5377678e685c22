"""Plausibility of dimensional values: a value far outside the range a model declares
as typical for a machine of its kind (:class:`derive.symbolic.declarations.Parameter` ``typical``,
manifest ``typical``) is most likely a unit slip (15 for a delay of 15 ms given in s).
It draws a :class:`PlausibilityWarning`, never an error: the value is still used."""
from __future__ import annotations

import math
import warnings

from .manifest import Parameter

FACTOR = 10.0
"""A value is implausible when it lies more than this factor below the lower or above
the upper end of its typical range."""


class PlausibilityWarning(UserWarning):
    """A dimensional value orders of magnitude outside its typical range."""


def implausible(name: str, value: float, entry: Parameter) -> str:
    """Why ``value`` of the parameter (manifest ``entry``) is implausible, or empty."""
    typical = entry.typical
    if not typical or not math.isfinite(value):
        return ""
    lo, hi = typical
    unit = "" if entry.unit == "1" else f" {entry.unit}"
    if value > FACTOR * hi or (lo > 0 and 0 < value < lo / FACTOR) or (lo > 0 and value < 0):
        return (f"{name} = {value:g}{unit} is far outside its typical range {lo:g} … {hi:g}{unit} "
                f"({entry.description}); check the unit")
    return ""


def implausible_values(parameters: dict[str, Parameter], values: dict) -> list[tuple[str, float, Parameter, str]]:
    """(name, value, parameter, message) for every implausible value among ``values``
    (parameter name -> number; names and values not of the model are left to the
    domain checks)."""
    found = []
    for name, raw in values.items():
        entry = parameters.get(name)
        try:
            value = float(raw)
        except (TypeError, ValueError):
            continue
        if entry is not None and (message := implausible(name, value, entry)):
            found.append((name, value, entry, message))
    return found


def check(parameters: dict[str, Parameter], values: dict) -> list[str]:
    """Warn (:class:`PlausibilityWarning`) for every implausible value among ``values``
    (:func:`implausible_values`); returns the messages."""
    found = [message for *_, message in implausible_values(parameters, values)]
    for message in found:
        warnings.warn(message, PlausibilityWarning, stacklevel=3)
    return found
