"""The Python API behind the ``forcestab`` command line.

``generate``/``check`` derive every registered model and write/compare ``generated/``.
``evaluate``, ``stability`` and ``stable_intervals`` run on the generated evaluators
and ``generated/manifest.json`` alone, so they need no symbolic work at run time.
"""
from __future__ import annotations

import difflib
import math
import os
import shutil
import tempfile
from pathlib import Path

import numpy as np

from . import criteria, delay, discrete, runtime, spectral
from .model import check_value

BACKENDS = ("python", "c", "casadi")


def project_root() -> Path:
    """The checkout holding ``templates/`` and ``generated/`` (FORCESTAB_ROOT overrides)."""
    return Path(os.environ.get("FORCESTAB_ROOT", Path(__file__).resolve().parent.parent))


def render(root: Path | None = None) -> dict[str, str]:
    """Every file of ``generated/`` as derived now: relative path -> text."""
    from . import outputs
    return outputs.render_all(root or project_root())


def _current(directory: Path) -> dict[str, str]:
    """The files under ``directory`` (bytecode caches left by an import excepted)."""
    if not directory.is_dir():
        return {}
    return {p.relative_to(directory).as_posix(): p.read_text(encoding="utf-8")
            for p in sorted(directory.rglob("*")) if p.is_file() and "__pycache__" not in p.parts}


def generate(root: Path | None = None) -> dict[str, list[str]]:
    """Re-derive every model and rewrite ``generated/`` atomically: everything is
    rendered in memory first, written to a sibling folder, and swapped in by rename.
    Returns the relative paths ``added``, ``changed``, ``removed`` and ``unchanged``."""
    root = root or project_root()
    files = render(root)
    target = root / "generated"
    old = _current(target)
    staging = Path(tempfile.mkdtemp(prefix=".generated-", dir=root))
    try:
        for rel, text in files.items():
            path = staging / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8", newline="\n")
        backup = root / f"{staging.name}-old"
        if target.exists():
            target.rename(backup)
        staging.rename(target)
        shutil.rmtree(backup, ignore_errors=True)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    runtime.clear()
    return {"added": sorted(set(files) - set(old)),
            "changed": sorted(p for p in files if p in old and old[p] != files[p]),
            "removed": sorted(set(old) - set(files)),
            "unchanged": sorted(p for p in files if old.get(p) == files[p])}


def check(root: Path | None = None) -> str:
    """Unified diff between ``generated/`` and a fresh derivation; empty if current.
    Writes nothing."""
    root = root or project_root()
    return stale(render(root), root / "generated")


def stale(files: dict[str, str], directory: Path) -> str:
    """Unified diff from the files in ``directory`` to ``files``; empty if equal."""
    old = _current(directory)
    chunks = []
    for rel in sorted(set(files) | set(old)):
        a, b = old.get(rel), files.get(rel)
        if a != b:
            chunks.extend(difflib.unified_diff((a or "").splitlines(keepends=True), (b or "").splitlines(keepends=True),
                                               f"generated/{rel}" if a is not None else "/dev/null",
                                               f"generated/{rel} (derived)" if b is not None else "/dev/null"))
    return "".join(chunks)


def models() -> list[str]:
    return sorted(runtime.manifest()["models"])


def _model(model: str) -> dict:
    entries = runtime.manifest()["models"]
    if model not in entries:
        raise ValueError(f"unknown model {model!r}; known models: {', '.join(sorted(entries))}")
    return entries[model]


def _function(model: str, function: str) -> dict:
    functions = _model(model)["functions"]
    if function not in functions:
        raise ValueError(f"unknown function {function!r} of model {model}; known: {', '.join(functions)}")
    return functions[function]


def _inputs(model: str, spec: dict, params: dict) -> dict[str, float]:
    """Checked input values of a function: unknown, missing and out-of-domain
    parameters raise ValueError naming them; a parameter left out takes its
    default (manifest ``default``) if the model declares one."""
    names = [i["name"] for i in spec["inputs"]]
    declared = _model(model)["parameters"]
    known = set(declared)
    unknown = sorted(set(params) - known)
    if unknown:
        raise ValueError(f"unknown parameter {', '.join(unknown)} of model {model}; known: {', '.join(sorted(known))}")
    unused = sorted(set(params) - set(names))
    if unused:
        raise ValueError(f"parameter {', '.join(unused)} is not an input of {spec['name']}; inputs: {', '.join(names)}")
    params = {**{n: declared[n]["default"] for n in names if n not in params and "default" in declared[n]}, **params}
    missing = [n for n in names if n not in params]
    if missing:
        raise ValueError(f"missing parameter {', '.join(missing)}; {spec['name']} needs {', '.join(names)}")
    values = {i["name"]: check_value(i["name"], params[i["name"]], i["domain"]) for i in spec["inputs"]}
    for c in spec["constraints"]:
        if not runtime.holds(c["python"], values):
            raise ValueError(f"{spec['name']}: requires {c['text']}")
    return values


def evaluate(model: str, function: str, backend: str = "python", sensitivities: bool = False,
             **params) -> dict[str, float]:
    """Evaluate a generated function; matrix outputs appear as ``name[i,j]``.

    With ``backend="casadi"`` and ``sensitivities=True`` the derivatives of every
    output with respect to every input are added as ``d<output>_d<input>`` (by AD).
    """
    spec = _function(model, function)
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; known: {', '.join(BACKENDS)}")
    if backend not in spec["backends"]:
        raise ValueError(f"{function} has no {backend} backend; it has: {', '.join(spec['backends'])}")
    if sensitivities and backend != "casadi":
        raise ValueError("sensitivities need backend casadi")
    values = _inputs(model, spec, params)
    result = runtime.call(model, spec, backend, values)
    if sensitivities:
        result.update(runtime.sensitivities(model, spec, values))
    return result


def _method(model: str, method: str | None) -> dict:
    """A stability method of the model (``None``: the first one it declares), or
    ``padeMN`` (digits m <= n) realized numerically from its exact delay method."""
    methods = _model(model)["stability"]
    if method is None:
        method = next(iter(methods))
    if method in methods:
        return {**methods[method], "name": method}
    order = delay.pade_order(method)
    exact = next((m for m in methods.values() if m["kind"] == "delay"), None)
    if order and exact and order[0] <= order[1]:
        return {**exact, "kind": "pade", "order": list(order), "name": method,
                "description": f"Padé [{order[0]}/{order[1]}] of every delay of the exact delay system"}
    extra = ", or padeMN (m <= n)" if exact else ""
    raise ValueError(f"unknown method {method!r} for model {model}; known: {', '.join(methods)}{extra}")


def _method_spec(model: str, method: dict) -> dict:
    """The function spec of a method, its inputs extended by the delays of a
    ``delay`` method (which must be positive)."""
    spec = _function(model, method["function"])
    if method["kind"] not in ("delay", "pade"):
        return spec
    parameters = _model(model)["parameters"]
    delays = [{"name": d, "domain": "positive", "unit": parameters[d]["unit"]} for d in method["delays"]]
    return {**spec, "inputs": spec["inputs"] + delays}


def _roots(model: str, method: dict, values: dict) -> tuple[np.ndarray, dict]:
    spec = _function(model, method["function"])
    kind = method["kind"]
    if kind in ("delay", "pade"):
        return _delay_roots(model, method, spec, values)
    out = runtime.call(model, spec, "python", values, flatten=False)
    if kind in ("hurwitz", "schur"):
        coeffs = criteria.trimmed(np.ravel([out[o["name"]] for o in spec["outputs"]]))
        test = criteria.lienard_chipart if kind == "hurwitz" else criteria.schur_cohn
        stable, decided = test(coeffs)
        return np.roots(coeffs), {"stable": stable, "coefficients": coeffs, "conditions": decided}
    matrix = np.array(out[spec["outputs"][0]["name"]], dtype=float)
    if not np.all(np.isfinite(matrix)):
        raise ValueError(f"{spec['name']} is not finite at {values}")
    roots = np.linalg.eigvals(matrix)
    stable = np.abs(roots).max() < 1 if kind == "map" else roots.real.max() < 0
    return roots, {"stable": bool(stable)}


def _delay_roots(model: str, method: dict, spec: dict, values: dict) -> tuple[np.ndarray, dict]:
    names = {i["name"] for i in spec["inputs"]}
    out = runtime.call(model, spec, "python", {k: v for k, v in values.items() if k in names}, flatten=False)
    mats = [np.array(out[o["name"]], dtype=float) for o in spec["outputs"]]
    delayed = list(zip(mats[1:], (values[d] for d in method["delays"])))
    if method["kind"] == "pade":
        roots = np.linalg.eigvals(delay.pade_realization(mats[0], delayed, *method["order"]))
        return roots, {"stable": bool(roots.real.max() < 0)}
    found = spectral.rightmost(mats[0], delayed, right_of=0.0)
    return found.roots, {"stable": found.abscissa < 0 and found.unstable() == 0, "converged": found.converged,
                         "accuracy": found.accuracy, "nodes": found.nodes,
                         **({"reason": found.reason} if found.reason else {})}


def stability(model: str, method: str | None = None, **params) -> dict:
    """Stability verdict of ``model`` at one parameter point.

    Returns ``stable`` and the ``roots`` as [re, im]: for a continuous-time method the
    characteristic roots by decreasing real part and their ``abscissa`` (largest real
    part; structural roots at the origin excluded), for a discrete-time method the
    multipliers by decreasing modulus and their ``spectral_radius``. Polynomial
    methods add the coefficients and the ``conditions`` that decided
    (Liénard–Chipart or Schur–Cohn). The exact delay method (kind ``delay``) returns
    every root right of the imaginary axis and at least six rightmost ones, with
    ``converged``, the achieved ``accuracy`` (largest last Newton step or relative
    residual) and the collocation size ``nodes``; a result that did not converge
    says why in ``reason``.
    """
    m = _method(model, method)
    method = m["name"]
    values = _inputs(model, _method_spec(model, m), params)
    roots, result = _roots(model, m, values)
    discrete = m["kind"] in ("schur", "map")
    order = sorted(roots, key=(lambda z: (-abs(z), -z.imag)) if discrete else (lambda z: (-z.real, -z.imag)))
    measure = {"spectral_radius": float(np.abs(roots).max())} if discrete else \
        {"abscissa": float(max(r.real for r in roots))}
    return {"model": model, "method": method, "stable": bool(result.pop("stable")), **measure,
            "roots": [[float(z.real), float(z.imag)] for z in order],
            "excluded_roots_at_origin": m["excluded_roots"], **result}


def stable_intervals(model: str, gain: str, lo: float, hi: float, method: str | None = None, samples: int = 2001,
                     **params) -> list[tuple[float, float]]:
    """Maximal sub-intervals of [lo, hi] of the parameter ``gain`` in which the model
    is stable, edges located by bisection to 1e-9 relative. The verdict is sampled at
    ``samples`` equidistant points first: an interval shorter than (hi − lo)/samples
    can be missed."""
    m, spec, domain = _gain_setup(model, gain, method, params)
    lo = check_value(gain, lo, domain)
    hi = check_value(gain, hi, domain)
    if not lo < hi:
        raise ValueError(f"range of {gain}: need lo < hi, got {lo}:{hi}")
    if samples < 2:
        raise ValueError("samples must be at least 2")
    fixed = _inputs(model, spec, {**params, gain: lo})

    def stable(g: float) -> bool:
        result = _roots(model, m, {**fixed, gain: g})[1]
        if not result.get("converged", True):
            raise ValueError(f"{m['name']} at {gain} = {g!r}: roots did not converge ({result['reason']})")
        return result["stable"]

    grid = np.linspace(lo, hi, samples)
    verdicts = [stable(float(g)) for g in grid]
    edges = []
    for a, b, va, vb in zip(grid[:-1], grid[1:], verdicts[:-1], verdicts[1:]):
        if va != vb:
            a, b = float(a), float(b)
            while b - a > 1e-9 * max(abs(a), abs(b), 1e-300) * 0.5:
                mid = 0.5 * (a + b)
                if stable(mid) == va:
                    a = mid
                else:
                    b = mid
            edges.append(0.5 * (a + b))
    intervals, start = [], lo if verdicts[0] else None
    for e in edges:
        if start is None:
            start = e
        else:
            intervals.append((start, e))
            start = None
    if start is not None:
        intervals.append((start, hi))
    return [(float(a), float(b)) for a, b in intervals]


def _gain_setup(model: str, gain: str, method: str | None, params: dict) -> tuple[dict, dict, str]:
    """The method, its input spec and the domain of the gain ``gain``; ValueError if
    the method has no such input or ``params`` gives the gain a value."""
    m = _method(model, method)
    spec = _method_spec(model, m)
    names = [i["name"] for i in spec["inputs"]]
    if gain not in names:
        raise ValueError(f"unknown gain {gain!r} for method {m['name']}; parameters: {', '.join(names)}")
    if gain in params:
        raise ValueError(f"parameter {gain} is the gain: do not give it a value")
    return m, spec, next(i["domain"] for i in spec["inputs"] if i["name"] == gain)


def _gain_verdict(model: str, gain: str, method: str | None, params: dict):
    """The method and ``stable(g)`` for the gain ``gain`` with the other parameters fixed."""
    m, spec, domain = _gain_setup(model, gain, method, params)
    start = 0.0 if domain in ("real", "nonnegative") else 1e-12
    fixed = _inputs(model, spec, {**params, gain: start})

    def roots(g: float):
        return _roots(model, m, {**fixed, gain: g})

    return m, start, roots, fixed


CRITICAL_SCAN = 200
CRITICAL_LIMIT = 1e12


def critical_gain(model: str, gain: str, method: str | None = None, **params) -> dict:
    """Upper edge of the stable interval of ``gain`` that contains small positive gains.

    From gain 0 (or 1e-12 for a positive gain) the step doubles until the model is
    unstable (up to 1e12; beyond it the edge is +inf); the range up to that first
    unstable gain is then scanned at 200 points, so that an unstable gap wider than
    1/200 of it is not jumped over, and the first change is bisected to 1e-12 relative.

    Returns ``{gain: edge, "type", "critical_root", "method"}``: for a discrete method
    ``type`` is ``hopf`` (complex pair: secondary Hopf), ``flip`` (real −1) or ``fold``
    (real +1) of the largest multiplier just past the edge, and ``f_vib_over_fs`` the
    vibration frequencies (26) below twice the sampling frequency, lowest first, with
    the period of the method (``period`` parameter, else 1); for a continuous-time
    method ``type`` is ``hopf`` or ``fold`` of the rightmost root and ``frequency`` its
    imaginary part over 2π. ValueError if small positive gains are unstable.
    """
    m, start, roots, fixed = _gain_verdict(model, gain, method, params)

    def stable(g: float) -> bool:
        return roots(g)[1]["stable"]

    if not stable(start):
        raise ValueError(f"{model} is unstable at {gain} = {start:g}: no stable interval starts at small gains")
    step, hi = 1.0, None
    while start + step <= CRITICAL_LIMIT:
        if not stable(start + step):
            hi = start + step
            break
        step *= 2.0
    result = {"model": model, "method": m["name"]}
    if hi is None:
        return {gain: math.inf, **result, "type": None}
    grid = np.linspace(start, hi, CRITICAL_SCAN + 1)
    lo = start
    for g in grid[1:]:
        if not stable(float(g)):
            hi = float(g)
            break
        lo = float(g)
    while hi - lo > 1e-12 * max(abs(hi), 1e-300):
        mid = 0.5 * (lo + hi)
        if stable(mid):
            lo = mid
        else:
            hi = mid
    values, _ = roots(hi)
    if m["kind"] in ("schur", "map"):
        critical = max(values, key=lambda z: (abs(z), z.imag))
        phase = abs(math.atan2(critical.imag, critical.real))
        kind = "fold" if phase < 1e-6 else "flip" if math.pi - phase < 1e-6 else "hopf"
        period = fixed[m["period"]] if m["period"] else 1.0
        extra = {"f_vib_over_fs": discrete.vibration_frequencies(complex(critical), period),
                 "multiplier_modulus": float(abs(critical))}
    else:
        critical = max(values, key=lambda z: (z.real, z.imag))
        kind = "hopf" if abs(critical.imag) > 1e-9 * max(1.0, abs(critical)) else "fold"
        extra = {"frequency": float(abs(critical.imag)) / (2 * math.pi)}
    return {gain: lo, **result, "type": kind, "critical_root": [float(critical.real), float(critical.imag)], **extra}


def describe(model: str) -> dict:
    """The manifest entry of a model (parameters, functions, stability methods)."""
    return _model(model)
