"""The arguments of an API call checked into the input values of a generated function
at run time: unknown, missing and out-of-domain parameters, broken requirements and
points outside a function's accurate domain raise errors naming them (phrased for the
call by :mod:`derive.errors`); dimensional parameters reach a method's inputs through
the model's scaling (:mod:`derive.units`)."""
from __future__ import annotations

import dataclasses

from . import runtime, suggest, units
from .domains import check_value, domain_text
from .errors import MissingParameter, NotAnInput, Requirement
from .lookup import _function, _model
from .manifest import Function, Input, Method


def _inputs(model: str, spec: Function, params: dict) -> dict[str, float]:
    """Checked input values of a function: unknown, missing and out-of-domain
    parameters raise ValueError naming them; a parameter left out takes its
    default (manifest ``default``) if the model declares one."""
    names = spec.input_names
    declared = _model(model).parameters
    known = set(declared)
    unknown = sorted(set(params) - known)
    if unknown:
        raise ValueError(suggest.unknown("parameter", unknown[0], sorted(known, key=str.lower), f" of model {model}"))
    unused = sorted(set(params) - set(names))
    if unused:
        raise NotAnInput(spec.name, unused, names)
    params = {**{n: declared[n].default for n in names if n not in params and declared[n].default is not None},
              **params}
    missing = [n for n in names if n not in params]
    if missing:
        raise MissingParameter(spec.name, missing, names)
    values = {i.name: check_value(i.name, params[i.name], i.domain) for i in spec.inputs}
    for c in spec.constraints:
        if not runtime.holds(c.python, values):
            raise Requirement(spec.name, c.text)
    for c in (spec.accuracy.conditions if spec.accuracy else ()):
        if not runtime.holds(c.python, values, model):
            at = ", ".join(f"{k} = {values[k]!r}" for k in values if _names(k, c.text))
            raise runtime.OutsideAccuracy(f"{spec.name}: {at} is outside its accurate domain, which requires "
                                          f"{c.text}")
    return values


def _names(name: str, text: str) -> bool:
    """Whether the condition ``text`` mentions the parameter ``name`` (as a word)."""
    return name in text.replace("(", " ").replace(")", " ").replace("*", " ").split()


def _call(model: str, spec: Function, params: dict, sweep: str | None = None) -> units.Call:
    """The parameters of a call on their way to the inputs of ``spec`` (dimensional ones
    through the model's scaling)."""
    return units.prepare(model, spec.input_names, params,
                         lambda fn, p: _inputs(model, fn, p), sweep)


def _method_spec(model: str, method: Method) -> Function:
    """The function spec of a method, its inputs extended by the delays of a
    ``delay`` method, in the domain the model declares for each (zero included where it
    is declared nonnegative: the delay-free system; never negative)."""
    spec = _function(model, method.function)
    if not method.delayed:
        return spec
    parameters = _model(model).parameters

    def domain(name: str) -> str:
        return "nonnegative" if parameters[name].domain == "nonnegative" else "positive"
    delays = tuple(Input(d, parameters[d].unit, parameters[d].description, domain(d), domain_text(d, domain(d)))
                   for d in method.delays)
    return dataclasses.replace(spec, inputs=spec.inputs + delays)


def _checked(model: str, spec: Function, params: dict) -> dict[str, float]:
    """The input values of ``spec`` checked for domains and requirements; the accurate
    domain is left to the decision (outside it the verdict is undecided)."""
    return _inputs(model, dataclasses.replace(spec, accuracy=None), params)
