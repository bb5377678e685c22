"""The errors of the API and their phrasing: the generated functions an API call runs
raise :class:`MissingParameter`, :class:`NotAnInput` and :class:`Requirement` in terms
of their own inputs; :func:`_phrased` turns them into a ValueError in terms of the
user's call (which parameters the call needs, in physical units where the model scales)
and checks the call's dimensional values for plausibility."""
from __future__ import annotations

import functools
import math

from . import plausible, runtime, units
from .decide import Undecided
from .lookup import _method, _model


class MissingParameter(ValueError):
    """Parameters a generated function needs that the call did not give; the API
    rephrases it in terms of the user's call (:func:`_phrased`)."""

    def __init__(self, function: str, missing: list[str], needs: list[str]):
        super().__init__(f"missing parameter {', '.join(missing)}; {function} needs {', '.join(needs)}")
        self.function, self.missing, self.needs = function, missing, needs


class NotAnInput(ValueError):
    """Parameters of the model that the called function does not take."""

    def __init__(self, function: str, unused: list[str], needs: list[str]):
        super().__init__(f"parameter {', '.join(unused)} is not an input of {function}; inputs: {', '.join(needs)}")
        self.function, self.unused, self.needs = function, unused, needs


class Requirement(ValueError):
    """A requirement between inputs (e.g. Mp > Mn) that the values break."""

    def __init__(self, function: str, text: str):
        super().__init__(f"{function}: requires {text}")
        self.function, self.text = function, text


SWEEPS = {"stable_intervals": "intervals", "critical_gain": "critical", "delay_margin": "margin"}
"""API functions whose second argument is a swept parameter, and their commands."""


def _phrased(fn):
    """Run an API call with its parameters checked for plausibility (a
    :class:`~derive.plausible.PlausibilityWarning` per implausible dimensional value)
    and the errors of the generated functions it calls phrased in terms of the call:
    which parameters the call needs, not which internal function does; where ``eval``
    of a generated function refuses (undecided) or fails in its arithmetic, the message
    names the dimensional values far outside their typical range as the likely cause."""
    command = SWEEPS.get(fn.__name__, {"evaluate": "eval"}.get(fn.__name__, fn.__name__))

    @functools.wraps(fn)
    def call(model, *args, **kwargs):
        params = {k: v for k, v in kwargs.items() if k not in ("method", "backend", "sensitivities", "samples")}
        if isinstance(model, str) and model in runtime.manifest().models:
            parameters = _model(model).parameters
            if fn.__name__ == "stable_intervals" and len(args) >= 3:
                params = {**params, args[0]: args[2]} if args[0] not in params else params
            plausible.check(parameters, params)
        try:
            return fn(model, *args, **kwargs)
        except (MissingParameter, NotAnInput, Requirement) as error:
            raise ValueError(_rephrase(error, command, model, args, kwargs)) from None
        except (Undecided, runtime.NumericFailure) as error:
            if not (command == "eval" and args and (cause := _far_outside(model, params))):
                raise
            text = f"{cause} outside the accurate domain of {args[0]}: {str(error).removeprefix(f'{args[0]}: ')}"
            if isinstance(error, Undecided):  # a refusal stays undecided (exit 3), now naming its likely cause
                raise Undecided(text, error.partial) from None
            raise runtime.OutsideAccuracy(text) from None
    return call


def _far_outside(model, params: dict) -> str:
    """The dimensional values among ``params`` far outside their typical range
    (:func:`derive.plausible.implausible`), as ``T = 1e+308 s (typical 0 … 0.1 s) is``,
    or empty: the likely cause where a generated function refuses or fails."""
    if not isinstance(model, str) or model not in runtime.manifest().models:
        return ""
    found = []
    for name, value, entry, _ in plausible.implausible_values(_model(model).parameters, params):
        if math.isfinite(value):
            unit = "" if entry.unit == "1" else f" {entry.unit}"
            lo, hi = entry.typical
            found.append(f"{name} = {value:g}{unit} (typical {lo:g} … {hi:g}{unit})")
    return f"{' and '.join(found)} {'is' if len(found) == 1 else 'are'}" if found else ""


def _rephrase(error: ValueError, command: str, model: str, args: tuple, kwargs: dict) -> str:
    """The message of ``error`` for the user's call ``command model ...``."""
    sweep = args[0] if command in SWEEPS.values() and args else None
    where = f"{command} {model}" + (f" {args[0]}" if args and command != "stability" else "")
    if command != "eval":
        try:
            where += f" (method {_method(model, kwargs.get('method')).name})"
        except ValueError:
            pass
    if isinstance(error, Requirement):
        return f"{where}: the parameters must satisfy {error.text}"
    scaling = _model(model).scaling
    physical = scaling is not None and error.function == scaling.function and command != "eval"
    needs = [n for n in error.needs if n != sweep]
    text = f"in physical units it needs {', '.join(needs)}" if physical else f"it needs {', '.join(needs) or 'nothing'}"
    if not physical and scaling is not None and command != "eval":
        dimensional = sorted(units.scaling_inputs(model) - {sweep}, key=str.lower)
        text += f", or in physical units {', '.join(dimensional)}"
    if sweep:
        text += f" ({sweep} is swept)"
    if isinstance(error, MissingParameter):
        return f"{where}: missing parameter {', '.join(error.missing)}; {text}"
    return f"{where}: {', '.join(error.unused)} is not a parameter of this call; {text}"
