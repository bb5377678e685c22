"""Loading the generated evaluators: the manifest, the standalone Python modules,
the CasADi modules and the C sources (compiled once per content into a cache
folder and called through ctypes)."""
from __future__ import annotations

import ctypes
import functools
import hashlib
import importlib.util
import json
import marshal
import os
import types
from pathlib import Path

import numpy as np

from . import cache, locations
from .decide import Undecided
from .manifest import Function, Manifest
from .statuses import Status

UNSTABLE, UNDECIDED = Status.EUNSTABLE, Status.EUNDECIDED
"""FORCESTAB_EUNSTABLE and FORCESTAB_EUNDECIDED of the generated C (:mod:`derive.statuses`)."""


class OutsideAccuracy(ValueError):
    """An input outside the domain in which a generated function is accurate."""


class NumericFailure(ValueError):
    """A generated function that failed in its arithmetic (an overflow, a math domain
    error) at finite inputs in its domain: the inputs lie outside where it computes."""


def _generated() -> Path:
    return locations.generated()


_EXTRA: list[Path] = []
"""Folders of user models added by :func:`use` (``--models DIR``)."""


def use(*folders) -> None:
    """Use the models generated into ``folders`` (by ``forcestab generate --model FILE
    --out DIR``) beside the built-in ones, as ``$FORCESTAB_MODELS`` does."""
    for folder in folders:
        path = Path(folder).resolve()
        if path not in _EXTRA:
            _EXTRA.append(path)
    clear()


def _read(path: Path) -> dict:
    if not path.is_file():
        raise ValueError(f"{path} is missing: run `forcestab generate`"
                         + ("" if path.parent == _generated() else " --model FILE --out DIR"))
    return json.loads(path.read_text(encoding="utf-8"))


@functools.cache
def _manifest_and_folders() -> tuple[Manifest, dict]:
    found = Manifest.from_json(_read(_generated() / "manifest.json"))
    models = dict(found.models)
    folders = {name: _generated() for name in models}
    for folder in [*locations.model_folders(), *_EXTRA]:
        extra = Manifest.from_json(_read(folder / "manifest.json"))
        for name, entry in extra.models.items():
            if name in folders and folders[name] != folder:
                raise ValueError(f"model {name} of {folder} has the name of a model of {folders[name]}: rename it")
            models[name] = entry
            folders[name] = folder
    return Manifest(found.generated_by, models), folders


def manifest() -> Manifest:
    """The manifest of every model: the built-in ones and those of the folders of
    ``$FORCESTAB_MODELS`` and :func:`use`."""
    return _manifest_and_folders()[0]


def folder(model: str) -> Path:
    """The generated folder holding ``model``'s files (the default one looked up only where no
    other holds it: ``_generated`` costs about 1 ms, and every evaluation in balls asks)."""
    found = _manifest_and_folders()[1].get(model)
    return found if found is not None else _generated()


def _code(path: Path):
    """The code object of the generated source ``path``, compiled once per content and
    Python version into the user's private, verified cache (:mod:`derive.cache`), never
    into generated/: compiling the drill module (107 kB) costs about a quarter of
    ``import numpy``, loading its bytecode a hundredth of that."""
    source = path.read_bytes()
    key = hashlib.sha256(source + importlib.util.MAGIC_NUMBER + str(path).encode()).hexdigest()[:16]

    def build(partial: Path) -> None:
        partial.write_bytes(marshal.dumps(compile(source, str(path), "exec")))

    return marshal.loads(cache.library(key, f"{path.stem}.code", build).read_bytes())


@functools.cache
def _module(backend: str, model: str):
    """The generated module, executed from its source (by way of its cached bytecode,
    :func:`_code`) so that no bytecode is written into generated/."""
    path = folder(model) / backend / f"{model}.py"
    module = types.ModuleType(f"forcestab_generated_{backend}_{model}")
    module.__file__ = str(path)
    try:
        exec(_code(path), module.__dict__)  # noqa: S102
    except ImportError as error:  # an optional package of the backend (CasADi): one line, exit 2
        raise ValueError(f"--backend {backend} needs {error.name or 'a package'}, which is not installed: "
                         f"pip install {error.name or backend}, or the [{backend}] extra") from None
    return module


@functools.cache
def _casadi_functions(model: str) -> dict:
    return _module("casadi", model).functions()


REALS = {"double": ctypes.c_double, "float": ctypes.c_float}
"""The scalar types the generated C compiles for (``-DFORCESTAB_REAL=...``), as ctypes."""
C_FLAGS = ("-std=c99", "-O3", "-fno-math-errno", "-fno-trapping-math", "-ffp-contract=off")
"""How the run time compiles the generated C on the host: bit for bit the results of ``-O2`` (no
``-ffast-math``, no contraction into fused multiply-adds), but ``sqrt`` without ``errno`` and arithmetic
free to be computed unconditionally, so that the branch-free loops of the closed forms' ``<name>_many``
vectorize (docs/vector-c.md)."""


def compile_c(model: str, real: str = "double") -> Path:
    """Shared library built from ``generated/c/<model>.c`` with $CC (default cc) for the
    scalar type ``real`` (:data:`REALS`), cached by the content of the source and header
    in the user's private, verified cache (:mod:`derive.cache`)."""
    source = folder(model) / "c" / f"{model}.c"
    header = source.with_suffix(".h")
    compiler = os.environ.get("CC", "cc")
    digest = hashlib.sha256(source.read_bytes() + header.read_bytes() + real.encode()
                            + compiler.encode() + " ".join(C_FLAGS).encode()).hexdigest()[:16]

    def build(partial: Path) -> None:
        cache.compile_shared([compiler, *C_FLAGS, f"-DFORCESTAB_REAL={real}", "-shared", "-fPIC",
                              str(source), "-o", str(partial), "-lm"], str(source))

    return cache.library(digest, f"lib{model}.so", build)


@functools.cache
def _library(model: str, real: str = "double"):
    return ctypes.CDLL(str(compile_c(model, real)))


@functools.cache
def _condition(code: str):
    """A condition of the manifest compiled once (a chart evaluates it at every point)."""
    return compile(code, "<condition>", "eval")


def holds(code: str, values: dict, model: str | None = None) -> bool:
    """Evaluate a condition written by the Python printer (a comparison of inputs; with
    ``model``, in the namespace of its generated module, whose helpers it may call)."""
    namespace = dict(_module("python", model).__dict__) if model else {}
    namespace["__builtins__"] = {}
    return bool(eval(_condition(code), namespace, dict(values)))  # noqa: S307 - our own manifest


def _flatten(spec: Function, out: dict) -> dict[str, float]:
    result = {}
    for o in spec.outputs:
        value = out[o.name]
        if o.shape:
            for i, row in enumerate(value):
                for j, x in enumerate(row):
                    result[f"{o.name}[{i},{j}]"] = float(x)
        else:
            result[o.name] = float(value)
    return result


def c_symbol(name: str, real: str = "double") -> str:
    """The link name of the generated C function ``name`` compiled for the scalar type ``real``:
    the header maps each public name to ``<name>_double`` or ``<name>_float``."""
    if real not in REALS:
        raise ValueError(f"real must be one of {', '.join(REALS)}, not {real!r}")
    return f"{name}_{real}"


def c_function(library: ctypes.CDLL, name: str, real: str = "double"):
    """The function of a shared library built from the generated C (:func:`compile_c`) by its
    public name ``name``."""
    return library[c_symbol(name, real)]


@functools.cache
def _c_function(model: str, name: str, inputs: int, outputs: int, real: str = "double"):
    """The C function with its argument types declared once (outputs as ctypes arrays)."""
    fn = c_function(_library(model, real), name, real)
    fn.restype = ctypes.c_int
    fn.argtypes = [REALS[real]] * inputs + [ctypes.POINTER(REALS[real])] * outputs
    return fn


def _c_buffers(spec: Function, real: str = "double") -> list:
    return [(REALS[real] * max(1, o.size))() for o in spec.outputs]


def _c_status(spec: Function, status: int, real: str = "double") -> None:
    """ValueError naming the bad input or requirement of a nonzero C status (of the C
    compiled for the scalar type ``real``, whose accurate domain may be narrower)."""
    n = len(spec.inputs)
    if status != 0:
        conditions = {c.c_status: c for c in spec.constraints}
        accurate = {c.c_status: c for c in (spec.accuracy.conditions_of(real) if spec.accuracy else ())}
        if 1 <= status <= n:
            raise ValueError(f"parameter {spec.inputs[status - 1].name} is outside its domain (C status {status})")
        if status in conditions:
            raise ValueError(f"{spec.name}: requires {conditions[status].text}")
        if status in accurate:
            raise OutsideAccuracy(f"{spec.name}: outside its accurate domain, which requires "
                                  f"{accurate[status].text} (C status {status})")
        if status == UNSTABLE and spec.search is not None:
            search = spec.search
            raise ValueError(f"{spec.name}: unstable at {search.gain} = {search.lower}, "
                             "the lower end of the search")
        if status == UNSTABLE and spec.crossing is not None:
            raise ValueError(f"{spec.name}: the loop is not stable at zero delay")
        if status == UNDECIDED and spec.crossing is not None:
            raise Undecided(f"{spec.name}: the crossing search did not resolve within its bound of evaluations")
        if status == UNDECIDED:
            raise Undecided(f"{spec.name}: undecided (C status {status}): a deciding quantity lies within its "
                            "error bound")
        raise RuntimeError(f"C function {spec.backends['c']} returned status {status}")


def _c_call(model: str, spec: Function, values: dict, real: str = "double") -> dict:
    """Outputs of the generated C in the scalar type ``real`` (float only for measuring
    the float build: inputs rounded to float, outputs widened back)."""
    fn = _c_function(model, spec.backends["c"], len(spec.inputs), len(spec.outputs), real=real)
    buffers = _c_buffers(spec, real)
    _c_status(spec, fn(*[values[i.name] for i in spec.inputs], *buffers), real)
    out = {}
    for o, buf in zip(spec.outputs, buffers):
        if o.shape:
            rows, cols = o.shape
            out[o.name] = [[buf[r * cols + c] for c in range(cols)] for r in range(rows)]
        else:
            out[o.name] = buf[0]
    return out


def call_c(model: str, spec: Function, values: dict, real: str = "double") -> dict:
    """Outputs (flattened) of the generated C compiled for the scalar type ``real``
    (:data:`REALS`); bad input raises as :func:`call` does."""
    return _flatten(spec, _c_call(model, spec, values, real))


def _casadi_arguments(model: str, spec: Function, values: dict) -> dict:
    """The CasADi inputs of a function: its inputs, and for an exact crossing (an implicit
    function) the guess of the crossing frequency from the Python backend."""
    arguments = {i.name: values[i.name] for i in spec.inputs}
    guess = spec.crossing.casadi_guess if spec.crossing is not None else None
    if guess:
        start = _python_call(model, spec, arguments)[guess.from_]
        if not (start > 0 and start < float("inf")):
            raise ValueError(f"{spec.name}: no crossing here ({guess.from_} = {start}), "
                             "so the implicit function is not defined")
        arguments[guess.input] = start
    return arguments


def _casadi_call(model: str, spec: Function, values: dict) -> dict:
    fn = _casadi_functions(model)[spec.name]
    res = fn(**_casadi_arguments(model, spec, values))
    return {o.name: (res[o.name].full().tolist() if o.shape else float(res[o.name])) for o in spec.outputs}


def _python_call(model: str, spec: Function, values: dict) -> dict:
    module = _module("python", model)
    try:
        return getattr(module, spec.name)(**values)
    except getattr(module, "Undecided", ()) as error:
        raise Undecided(str(error)) from None
    except (ArithmeticError, ValueError) as error:
        if isinstance(error, ValueError) and "math domain error" not in str(error):
            raise
        at = ", ".join(f"{k}={v!r}" for k, v in values.items())
        raise NumericFailure(f"{spec.name}: numeric failure ({error}) at {at}") from None


CALLERS = {"c": _c_call, "python": _python_call, "casadi": _casadi_call}
"""How the run time calls a generated function of each backend (every backend of
:data:`derive.manifest.BACKENDS`, which the build layer renders)."""


def call(model: str, spec: Function, backend: str, values: dict, flatten: bool = True) -> dict:
    """Outputs of one generated function in one backend."""
    out = CALLERS[backend](model, spec, values)
    return _flatten(spec, out) if flatten else out


@functools.cache
def _c_many_function(model: str, name: str, arrays: int, real: str = "double"):
    """The batch entry point ``<name>_many`` of the C (:func:`c_symbol` naming) with its argument
    types declared once: the count, then every input and output array and the statuses by address."""
    try:
        fn = c_function(_library(model, real), f"{name}_many", real)
    except AttributeError:
        raise ValueError(f"the generated C of model {model} has no {name}_many: regenerate it (forcestab generate"
                         + ("" if folder(model) == _generated() else " --model FILE --out DIR") + ")") from None
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_size_t] + [ctypes.c_void_p] * (arrays + 1)
    return fn


def c_many(model: str, spec: Function, columns: dict, real: str = "double") -> tuple[dict[str, np.ndarray], np.ndarray]:
    """Outputs and statuses of the generated C (for the scalar type ``real``) at many points by one
    call of its batch entry point ``<name>_many``: ``columns`` maps every input to a 1-d array (all of
    one length); each output comes back as an array of shape (points, *shape), NaN at a point whose
    status (the C status of the scalar call there, in the int array returned) is not 0. Raises nothing
    for a bad point (:func:`call_many` does)."""
    dtype = np.float64 if real == "double" else np.float32
    args = [np.ascontiguousarray(np.asarray(columns[name], dtype=float).ravel(), dtype=dtype)
            for name in spec.input_names]
    points = args[0].size if args else 1
    if any(a.size != points for a in args):
        raise ValueError(f"{spec.name}: every input needs the same number of points")
    flat = [np.empty((points, max(1, o.size)), dtype=dtype) for o in spec.outputs]
    statuses = np.zeros(points, dtype=np.intc)
    if points:
        fn = _c_many_function(model, spec.backends["c"], len(args) + len(flat), real)
        fn(points, *[a.ctypes.data for a in args], *[a.ctypes.data for a in flat], statuses.ctypes.data)
    outputs = {o.name: a.reshape((points,) + o.shape) for o, a in zip(spec.outputs, flat)}
    return outputs, statuses


def call_many(model: str, spec: Function, backend: str, columns: dict) -> dict[str, np.ndarray]:
    """Outputs of one generated function at many points: ``columns`` maps every
    input to a 1-d array (all of one length); each output comes back as an array of
    shape (points, *shape). C: one call of the batch entry point ``<name>_many``
    (:func:`c_many`); Python: one call per point; CasADi: one call of
    ``Function.map`` over all points. Bad input raises as :func:`call` does (for the
    first bad point)."""
    names = spec.input_names
    if backend == "c":
        outputs, statuses = c_many(model, spec, columns)
        bad = np.flatnonzero(statuses)
        if bad.size:
            _c_status(spec, int(statuses[bad[0]]))
        return outputs
    args = [np.asarray(columns[name], dtype=float).ravel() for name in names]
    points = args[0].size if args else 1
    shapes = [o.shape for o in spec.outputs]
    result = {o.name: np.empty((points,) + shape) for o, shape in zip(spec.outputs, shapes)}
    if backend == "casadi":
        fn = _casadi_functions(model)[spec.name].map(points)
        out = fn(**{name: np.asarray(a)[None, :] for name, a in zip(names, args)})
        for o, shape in zip(spec.outputs, shapes):
            value = np.asarray(out[o.name].full())
            rows, cols = shape if shape else (1, 1)
            result[o.name][:] = value.reshape(rows, points, cols).transpose(1, 0, 2).reshape((points,) + shape)
    else:
        fn = getattr(_module("python", model), spec.name)
        for k in range(points):
            out = fn(**{name: float(a[k]) for name, a in zip(names, args)})
            for o in spec.outputs:
                result[o.name][k] = out[o.name]
    return result


def sensitivities(model: str, spec: Function, values: dict) -> dict[str, float]:
    """d<output>_d<input> for every scalar output and input, by CasADi's AD."""
    fn = _module("casadi", model).sensitivities(spec.name)
    res = fn(**_casadi_arguments(model, spec, values))
    guess = spec.crossing.casadi_guess if spec.crossing is not None else None
    result = {}
    for name in fn.name_out():
        if guess and name.endswith(f"_d{guess.input}"):
            continue
        value = res[name].full()
        if value.size == 1:
            result[name] = float(value.item())
        else:
            for idx, x in enumerate(value.ravel()):
                result[f"{name}[{idx}]"] = float(x)
    return result


def clear() -> None:
    """Forget loaded manifests and modules (after ``generate``)."""
    for cached in (_manifest_and_folders, _module, _casadi_functions, _library, _c_function, _c_many_function):
        cached.cache_clear()
