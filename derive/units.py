"""Physical units at run time: how the parameters of a call reach the inputs of a
stability method. A model may declare a scaling (manifest ``scaling``, from
:class:`derive.symbolic.declarations.Scaling`): the generated function that maps its
dimensional parameters to the dimensionless inputs of its methods, the linear pairs
among them (e.g. kF -> f = d1 kF, T -> tau = rate T) and the pair of the delay, whose
factor is the time scale. Knows no model: everything comes from the manifest.

A call is dimensional when it names a parameter that the scaling function takes and
the method does not (``m1``, ``k``, ``T``, ``kF``, …); then every dimensionless input
the scaling function makes must come from it, not from the call. A swept parameter
(the gain of ``critical_gain``, ``stable_intervals``, the delay of a margin) may be
dimensional too: each probe then goes through the scaling function, or through the
factor of its linear pair.
"""
from __future__ import annotations

from dataclasses import dataclass

from . import runtime
from .manifest import Function, Model, Scaling


def _model(model: str) -> Model:
    return runtime.manifest().models[model]


@dataclass(frozen=True)
class Call:
    """The parameters of one call on their way to a method's inputs ``names``.

    ``fixed``: the method's inputs other than the swept one (dimensionless where the
    model scales); ``dimensional``: the checked inputs of the scaling function (the
    swept one excepted), or None for a call in the method's own parameters; ``sweep``:
    the swept parameter as the caller names it, ``target`` the method input it moves,
    ``factor`` the method value per unit of the swept one (1 for the method's own, the
    factor of a linear pair), None when every probe goes through the scaling function;
    ``rate``: the time scale in 1/s of a dimensional call (roots in 1/s are the
    method's times it), else None."""

    model: str
    names: tuple[str, ...]
    fixed: dict
    dimensional: dict | None = None
    sweep: str | None = None
    target: str | None = None
    factor: float | None = 1.0
    rate: float | None = None

    def values(self, g: float | None = None) -> dict:
        """The method's inputs, with the swept parameter at ``g``."""
        if self.sweep is None:
            return dict(self.fixed)
        if self.factor is not None:
            return {**self.fixed, self.target: self.factor * g}
        made = _scaled(self.model, {**self.dimensional, self.sweep: g})
        return {**self.fixed, **{k: v for k, v in made.items() if k in self.names}}


def _scaling(model: str) -> tuple[Scaling, Function] | None:
    """The scaling entry of the model and the spec of its function, or None."""
    scaling = _model(model).scaling
    return (scaling, _model(model).functions[scaling.function]) if scaling else None


def _scaled(model: str, dimensional: dict) -> dict:
    """The outputs of the scaling function at the (checked) dimensional parameters."""
    return runtime.call(model, _scaling(model)[1], "python", dimensional)


def scaling_inputs(model: str) -> set[str]:
    """The dimensional parameters of the model's scaling function (empty if it has none)."""
    found = _scaling(model)
    return set(found[1].input_names) if found else set()


def is_dimensional(model: str, names, params: dict, sweep: str | None = None) -> bool:
    """Whether the call names a dimensional parameter that the method (inputs ``names``) does not take."""
    given = set(params) | ({sweep} if sweep else set())
    return bool((given & scaling_inputs(model)) - set(names))


def prepare(model: str, names, params: dict, check, sweep: str | None = None) -> Call:
    """The :class:`Call` of ``params`` for a method with inputs ``names``; ``check(spec,
    params)`` validates the parameters of a function spec (defaults, domains,
    requirements) and returns the values. ``sweep``: the swept parameter (not in
    ``params``). ValueError naming the parameter for a mixed or incomplete call."""
    names = tuple(names)
    if not is_dimensional(model, names, params, sweep):
        return Call(model, names, dict(params), sweep=sweep, target=sweep)
    scaling, spec = _scaling(model)
    made = {o.name for o in spec.outputs}
    inputs = {i.name: i for i in spec.inputs}
    mixed = sorted(set(params) & made & set(names))
    if mixed:
        raise ValueError(f"parameter {', '.join(mixed)} is made by {scaling.function} from the dimensional "
                         f"parameters given: give either {', '.join(mixed)} or the dimensional ones "
                         f"({', '.join(inputs)})")
    own = {k: v for k, v in params.items() if k not in inputs}
    given = {k: v for k, v in params.items() if k in inputs}
    target, factor = sweep, 1.0
    if sweep in inputs:
        # a dimensional sweep: placeholder 1 for the checks; linear pairs go by their factor
        given[sweep] = 1.0
        target = scaling.linear.get(sweep)
    elif sweep in made:
        partner = {v: k for k, v in scaling.linear.items()}.get(sweep)
        if partner is None or partner in params:
            raise ValueError(f"parameter {sweep} is made by {scaling.function} from the dimensional parameters: "
                             f"sweep {partner or 'a dimensional parameter'} instead")
        given[partner] = 0.0
    dimensional = check(spec, given)
    values = _scaled(model, dimensional)
    if sweep in inputs:
        factor = values[target] if target else None
    rate = None
    if scaling.time:
        dim_t, dimless_t = scaling.time
        rate = _scaled(model, {**dimensional, dim_t: 1.0})[dimless_t]
    if sweep in inputs:
        dimensional.pop(sweep)
    fixed = {**{k: v for k, v in values.items() if k in names and k != target}, **own}
    return Call(model, names, fixed, dimensional, sweep, target, factor, rate)


def unit(model: str, name: str) -> str:
    """The unit of a parameter of the model."""
    return _model(model).parameters[name].unit
