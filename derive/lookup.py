"""The models of the manifest and their functions and stability methods, looked up by
name at run time: an unknown name raises ValueError with the known ones (and the
nearest, :mod:`derive.suggest`)."""
from __future__ import annotations

from . import decide, runtime, suggest
from .manifest import Function, Method, Model


def models() -> list[str]:
    """The names of the models, sorted: the built-in ones and those of the folders in use
    (``FORCESTAB_MODELS``, :func:`derive.runtime.use`).

    Examples
    --------
    >>> from derive import api
    >>> "drill" in api.models()
    True
    """
    return sorted(runtime.manifest().models)


def _model(model: str) -> Model:
    entries = runtime.manifest().models
    if model not in entries:
        raise ValueError(suggest.unknown("model", model, sorted(entries)))
    return entries[model]


def _function(model: str, function: str) -> Function:
    functions = _model(model).functions
    if function not in functions:
        raise ValueError(suggest.unknown("function", function, functions, f" of model {model}"))
    return functions[function]


def _method(model: str, method: str | None) -> Method:
    """A stability method of the model (``None``: the first exact one it declares, i.e.
    the first that ``approximates`` nothing), or ``padeMN`` (digits m <= n) realized
    numerically from its exact delay method."""
    methods = _model(model).stability
    if method is None:
        method = next((name for name, m in methods.items() if not m.approximates), None)
    return decide.resolve(model, methods, method)


def verdict_function(model: str, function: Function) -> Function | None:
    """The generated verdict function of the inputs of ``function`` (one of the same inputs whose
    first output is its verdict, e.g. act_and_wait ``stable`` beside ``charpoly``), or None."""
    for spec in _model(model).functions.values():
        if spec.verdict and spec.verdict == spec.outputs[0].name and spec.input_names == function.input_names:
            return spec
    return None
