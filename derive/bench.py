"""``forcestab bench``: speed of every evaluation path, as ratios measured in one run
on one machine, written to ``benchmarks/results.md`` with the machine's description.
Not part of the test suite (the tests assert values, never times).

For each model and non-delay stability method, points per second on random valid
points (``benchmarks/points.json``) of

  (a) a naive per-point loop: the generated Python function, then ``numpy.roots``
      (polynomial methods) or ``numpy.linalg.eigvals`` (matrix methods);
  (b) batched numpy: the generated C function at every point, then one stacked
      ``eigvals`` (companion matrices for polynomials);
  (c) the generated Python verdict (a generated function of the method's inputs whose
      first output is its verdict, :func:`derive.lookup.verdict_function`), per point;
      without one, as (a);
  (d) the same in generated C, one call of its batch entry point ``<name>_many``;
  (e) CasADi ``Function.map`` of the verdict (or of the method's function, then (b)'s
      batched eigvals) over all points in one call,

as ratios to (a); and for a polynomial method with a verdict function, the chart's decision
(:func:`derive.chart.decide_points`) with the Python decider at every point against the C
verdict (the decider only where it is undecided). For each delay method, at the benchmark points: the exact engine
(:func:`derive.spectral.rightmost`, roots right of Re = −1, at most 20, to 1e-10)
against QPmR (``qpmr``, the test extra, on the box that the engine's result covers)
and, when ``$FORCESTAB_DDEBIFTOOL`` names a DDE-BIFTOOL checkout and ``octave`` is on
the PATH, against DDE-BIFTOOL's ``dde_stst_eig_cheb`` on the same matrices (its
defaults: Re ≥ −1, at most 20 roots, residual 1e-6; and with ``maxsize`` 2000 so that
it can converge at large delays); then the 200 × 200 exact chart by continuation and
its check by the root finder on a 20 × 20 subgrid. Times are CPU seconds of one
process on one BLAS thread (Octave: ``cputime`` with ``OPENBLAS_NUM_THREADS=1``), the
chart's wall-clock seconds on every core.
"""
from __future__ import annotations

import json
import math
import os
import platform
import shutil
import subprocess
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np

from . import api, arguments, chart, files, locations, lookup, runtime, spectral
from .manifest import Function, Method

DDEBIFTOOL_ENV = "FORCESTAB_DDEBIFTOOL"
"""Environment variable naming a DDE-BIFTOOL checkout (the folder holding ``ddebiftool/``)."""
MIN_SECONDS = 0.3
"""Each measurement repeats until it has taken this much CPU time."""


def _cpu(fn) -> float:
    """CPU seconds per call of ``fn`` (repeated for :data:`MIN_SECONDS`, at least twice)."""
    fn()
    calls, start = 0, time.process_time()
    while calls < 2 or time.process_time() - start < MIN_SECONDS:
        fn()
        calls += 1
    return (time.process_time() - start) / calls


def _settings() -> dict:
    root = locations.checkout()
    if root is None:
        raise ValueError("forcestab bench runs from a checkout (it reads benchmarks/points.json)")
    return json.loads((root / "benchmarks" / "points.json").read_text(encoding="utf-8"))


def _points(model: str, function: Function, setting: dict, count: int, seed: int = 0) -> list[dict]:
    """Random valid points of ``function``: each input uniform in its range, else its
    nominal value or default; points that break a requirement are dropped."""
    rng = np.random.default_rng(seed)
    parameters = api.describe(model).parameters
    points = []
    for _ in range(count):
        point = {}
        for name in function.input_names:
            if name in setting.get("ranges", {}):
                point[name] = float(rng.uniform(*setting["ranges"][name]))
            else:
                default = parameters[name].default
                point[name] = float(setting["nominal"].get(name, math.nan if default is None else default))
        if all(runtime.holds(c.python, point) for c in function.constraints):
            points.append(point)
    return points


def _polynomial_verdicts(discrete: bool, coefficients: np.ndarray) -> np.ndarray:
    """Verdicts of stacked polynomials (rows: leading coefficient first) from the
    eigenvalues of their companion matrices, one stacked call per degree (leading
    zeros dropped, as the deciders do)."""
    zeros = np.argmax(coefficients != 0, axis=1)
    verdicts = np.zeros(coefficients.shape[0], bool)
    for skip in np.unique(zeros):
        rows = np.flatnonzero(zeros == skip)
        c = coefficients[rows, skip:]
        degree = c.shape[1] - 1
        stack = np.zeros((rows.size, degree, degree))
        stack[:, 0, :] = -c[:, 1:] / c[:, :1]
        stack[:, np.arange(1, degree), np.arange(degree - 1)] = 1.0
        verdicts[rows] = _verdicts(discrete, np.linalg.eigvals(stack))
    return verdicts


def _verdicts(discrete: bool, values: np.ndarray) -> np.ndarray:
    """Verdicts from stacked roots (continuous: Re < 0; discrete: |z| < 1)."""
    return np.abs(values).max(axis=-1) < 1 if discrete else values.real.max(axis=-1) < 0


def _answered(fn, undecided: type, point: dict):
    """The generated Python verdict at a point, None where it is undecided (it raises there; the C
    path returns a status per point instead, and the rates count every point either way)."""
    try:
        return fn(**point)
    except undecided:
        return None


def method_rates(model: str, method: Method, points: list[dict]) -> dict:
    """Points per second of the paths (a)–(e) for one non-delay method."""
    function = api.describe(model).functions[method.function]
    names = function.input_names
    columns = {n: np.array([p[n] for p in points]) for n in names}
    module = runtime._module("python", model)
    generated = getattr(module, function.name)
    outputs = [o.name for o in function.outputs]
    polynomial = method.polynomial

    def naive():
        for p in points:
            out = generated(**p)
            if polynomial:
                np.roots([out[o] for o in outputs])
            else:
                np.linalg.eigvals(np.array(out[outputs[0]]))

    def stacked(out):
        if polynomial:
            return _polynomial_verdicts(method.discrete, np.stack([out[o] for o in outputs], 1))
        return _verdicts(method.discrete, np.linalg.eigvals(out[outputs[0]]))

    rates = {"points": len(points), "naive": len(points) / _cpu(naive)}
    rates["batched numpy"] = len(points) / _cpu(lambda: stacked(runtime.call_many(model, function, "c", columns)))
    verdict = lookup.verdict_function(model, function)
    rates["verdict"] = verdict.name if verdict else ""
    if verdict:
        fn = getattr(module, verdict.name)
        rates["generated Python"] = len(points) / _cpu(lambda: [_answered(fn, module.Undecided, p) for p in points])
        rates["generated C"] = len(points) / _cpu(lambda: runtime.c_many(model, verdict, columns))
    if verdict and polynomial:
        for label, compiled in (("chart decider", False), ("chart C verdict", True)):
            rates[label] = len(points) / _cpu(lambda: chart.decide_points(model, method, "c", columns, compiled))
    try:
        target = verdict or function
        runtime.call_many(model, target, "casadi", columns)
        rates["CasADi map"] = len(points) / _cpu(
            lambda: runtime.call_many(model, target, "casadi", columns) if verdict
            else stacked(runtime.call_many(model, function, "casadi", columns)))
    except ImportError:
        pass
    return rates


DRIVER = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <string.h>
#include <time.h>
#include "MODEL.h"
#define N NPOINTS
#define REPEAT REPEATS
static double cpu(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
INPUTS
static double out_a[N * SIZE], out_b[N * SIZE];
static int st_a[N], st_b[N];
int main(void)
{
    double scalar = 1e30, many = 1e30;
    for (int r = 0; r < REPEAT; ++r) {
        double t0 = cpu();
        for (int k = 0; k < N; ++k) st_a[k] = SCALAR_CALL;
        double t1 = cpu();
        (void)MANY_CALL;
        double t2 = cpu();
        if (t1 - t0 < scalar) scalar = t1 - t0;
        if (t2 - t1 < many) many = t2 - t1;
    }
    if (memcmp(out_a, out_b, sizeof out_a) || memcmp(st_a, st_b, sizeof st_a)) { puts("DIFFERENT"); return 1; }
    printf("%.3f %.3f\n", 1e9 * scalar / N, 1e9 * many / N);
    return 0;
}
"""


def c_loop_vs_many(model: str, name: str, points: list[dict], folder: Path,
                   flags: tuple = runtime.C_FLAGS, generated: Path | None = None) -> tuple[float, float]:
    """CPU ns per point of a C loop of the scalar call and of one ``<name>_many`` call (one output),
    compiled with ``flags`` in a C driver at ``points`` (the minimum of 20 runs; the two results checked
    bit for bit, ValueError if they differ)."""
    spec = api.describe(model).functions[name]
    if len(spec.outputs) != 1:
        raise ValueError(f"{name}: the driver times functions of one output")
    symbol, size = spec.backends["c"], max(1, spec.outputs[0].size)
    inputs = "\n".join(f"static const double in_{i.name}[N] = {{{', '.join(repr(p[i.name]) for p in points)}}};"
                       for i in spec.inputs)
    scalar = f"{symbol}({', '.join(f'in_{i.name}[k]' for i in spec.inputs)}, out_a + k * SIZE)"
    many = f"{symbol}_many(N, {', '.join(f'in_{i.name}' for i in spec.inputs)}, out_b, st_b)"
    text = (DRIVER.replace("SCALAR_CALL", scalar).replace("MANY_CALL", many).replace("MODEL", model)
            .replace("NPOINTS", str(len(points))).replace("REPEATS", "20").replace("SIZE", str(size))
            .replace("INPUTS", inputs))
    source = folder / f"{model}_{name}_bench.c"
    source.write_text(text)
    program = folder / f"{model}_{name}_{len(list(folder.iterdir()))}"
    c_dir = (generated or runtime.folder(model)) / "c"
    subprocess.run([os.environ.get("CC", "cc"), *flags, f"-I{c_dir}", str(source), str(c_dir / f"{model}.c"),
                    "-o", str(program), "-lm"], check=True, capture_output=True)
    done = subprocess.run([str(program)], capture_output=True, text=True)
    if done.returncode != 0:
        raise ValueError(f"{model} {name}: _many and the scalar call differ")
    a, b = done.stdout.split()
    return float(a), float(b)


VECTOR_CASE = ("drill", "fstar")
"""The closed form whose ``_many`` the summary times against the C loop of its scalar call."""
SWEEP_CASE = ("act_and_wait", "jury", "P")
"""The polynomial criterion whose critical gain the summary times in C and in Python."""


def vector_rate(settings: dict) -> dict:
    """ns per point of :data:`VECTOR_CASE` by the C loop of the scalar call and by ``_many``, with the run
    time's flags and for this CPU (``-march=native``); {} without a C compiler."""
    model, name = VECTOR_CASE
    function = api.describe(model).functions[name]
    points = _points(model, function, settings[model], 20000, seed=1)
    found = {}
    with tempfile.TemporaryDirectory() as tmp:
        native = (*runtime.C_FLAGS, "-march=native")
        for label, flags in (("run-time flags", runtime.C_FLAGS), ("-march=native", native)):
            try:
                found[label] = c_loop_vs_many(model, name, points, Path(tmp), flags)
            except (OSError, subprocess.CalledProcessError):
                return found
    return found


def sweep_rate(settings: dict) -> dict:
    """CPU seconds of ``critical_gain`` of :data:`SWEEP_CASE` with its verdicts in C and in Python."""
    from . import sweeps
    model, method, gain = SWEEP_CASE
    function = api.describe(model).functions[api.describe(model).stability[method].function]
    parameters = api.describe(model).parameters
    fixed = {n: float(settings[model]["nominal"].get(n, parameters[n].default)) for n in function.input_names
             if n != gain}
    times = {}
    for label, use_c in (("C", True), ("Python", False)):
        sweeps.USE_C = use_c
        try:
            times[label] = _cpu(lambda: api.critical_gain(model, gain, method=method, **fixed))
        finally:
            sweeps.USE_C = True
    return times


def _matrices(model: str, method: Method, point: dict) -> tuple[np.ndarray, list[tuple[np.ndarray, float]]]:
    spec = api.describe(model).functions[method.function]
    inputs = arguments._method_spec(model, method)
    values = arguments._inputs(model, inputs, {k: v for k, v in point.items() if k in inputs.input_names})
    out = runtime.call(model, spec, "python", {n: values[n] for n in spec.input_names}, flatten=False)
    mats = [np.array(out[o.name], dtype=float) for o in spec.outputs]
    return mats[0], list(zip(mats[1:], (values[d] for d in method.delays)))


def _quasi_polynomial(a0, a1, tau) -> tuple[np.ndarray, np.ndarray]:
    """QPmR's layout of det(λI − A0 − A1 e^{−λτ}) = Σ_j P_j(λ) e^{−jλτ}: rows of
    coefficients ascending in λ, one per delay jτ (j ≤ rank A1), by interpolation in z."""
    rank = int(np.linalg.matrix_rank(a1))
    zs = np.arange(rank + 1, dtype=float)
    values = np.array([np.poly(a0 + z * a1) for z in zs])             # descending in λ, one row per z
    per_power = np.linalg.solve(np.vander(zs, increasing=True), values)  # rows: z^j
    return per_power[:, ::-1].copy(), tau * np.arange(rank + 1)


def delay_rows(model: str, method: Method, setting: dict) -> list[dict]:
    """The exact engine against QPmR and DDE-BIFTOOL at the model's delay points."""
    rows = []
    for point in setting.get("delay_points", []):
        values = {**setting["nominal"], **point}
        a0, delayed = _matrices(model, method, values)
        found = spectral.rightmost(a0, delayed, count=1, right_of=-1.0, most=20)
        row = {"point": point, "roots": int(found.roots.size), "nodes": found.nodes, "converged": found.converged,
               "accuracy": found.accuracy, "abscissa": found.abscissa, "line": found.line,
               "ours": _cpu(lambda: spectral.rightmost(a0, delayed, count=1, right_of=-1.0, most=20)),
               "_roots": found.roots, "_system": (a0, delayed)}
        row.update(_qpmr(a0, delayed, found))
        rows.append(row)
    _ddebiftool(rows)
    for row in rows:
        del row["_roots"], row["_system"]
    return rows


def _qpmr(a0, delayed, found) -> dict:
    try:
        import qpmr
    except ImportError:
        return {}
    if len(delayed) != 1 or not found.converged:
        return {}
    coefs, delays = _quasi_polynomial(a0, delayed[0][0], delayed[0][1])
    top = float(np.abs(found.roots.imag).max()) + 1.0
    region = (found.line + 1e-3 * (1 + abs(found.line)), found.abscissa + 1.0, 0.0, top)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", np.exceptions.ComplexWarning)  # qpmr casts internally
        roots, _ = qpmr.qpmr(coefs, delays, region=region, e=1e-10)
        seconds = _cpu(lambda: qpmr.qpmr(coefs, delays, region=region, e=1e-10))
    roots = np.asarray(roots, dtype=complex)
    ours = found.roots[(found.roots.imag >= 0) & (found.roots.real > region[0])]
    return {"qpmr": seconds, "qpmr roots": int(roots.size), "qpmr agree": roots.size == ours.size and all(
        np.min(np.abs(ours - z)) < 1e-7 * max(1.0, abs(z)) for z in roots)}


OCTAVE = """addpath('{path}/ddebiftool');
function run_point(A, tau, opts)
  s = dde_stst_eig_cheb(A, tau, opts{{:}});
  t0 = cputime; calls = 0;
  while calls < 2 || cputime - t0 < {seconds}
    s = dde_stst_eig_cheb(A, tau, opts{{:}}); calls = calls + 1;
  end
  err = max([s.err(:); 0]);
  printf('point %.9e %d %.6e\\n', (cputime - t0) / calls, numel(s.l0), err);
  printf('%.17g %.17g\\n', [real(s.l0(:)).'; imag(s.l0(:)).']);
end
"""


def _ddebiftool(rows: list[dict]) -> None:
    """DDE-BIFTOOL's time and roots at each row's matrices (in place), both variants."""
    folder, octave = os.environ.get(DDEBIFTOOL_ENV), shutil.which("octave")
    if not rows or not folder or not octave or not (Path(folder) / "ddebiftool" / "dde_stst_eig_cheb.m").is_file():
        return
    script = [OCTAVE.format(path=Path(folder).resolve().as_posix(), seconds=MIN_SECONDS)]
    variants = (("DDE-BIFTOOL", "{}"), ("DDE-BIFTOOL maxsize 2000", "{'maxsize', 2000}"))
    for row in rows:
        a0, delayed = row["_system"]
        stack = np.stack([a0, *(a for a, _ in delayed)], axis=2)
        entries = ",".join(repr(float(x)) for x in stack.ravel(order="F"))
        taus = " ".join(repr(float(t)) for _, t in delayed)
        for _, options in variants:
            script.append(f"run_point(reshape([{entries}], {list(stack.shape)}), [{taus}], {options});")
    with tempfile.TemporaryDirectory() as scratch:
        path = Path(scratch) / "bench_ddebiftool.m"
        path.write_text("\n".join(script) + "\n", encoding="utf-8")
        done = subprocess.run([octave, "--no-gui", "--quiet", "--no-window-system", str(path)], capture_output=True,
                              text=True, env={**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"},
                              cwd=scratch)
    blocks = [b for b in done.stdout.split("point ")[1:]]
    if len(blocks) != len(rows) * len(variants):
        raise RuntimeError(f"DDE-BIFTOOL run failed:\n{done.stderr[-2000:]}")
    for k, text in enumerate(blocks):
        row, (label, _) = rows[k // len(variants)], variants[k % len(variants)]
        lines = text.strip().splitlines()
        seconds, count, err = lines[0].split()
        theirs = np.array([complex(float(a), float(b)) for a, b in (line.split() for line in lines[1:])])
        ours = row["_roots"]
        inside = theirs[theirs.real > row["line"] + 1e-6 * (1 + abs(row["line"]))]
        distance = max((np.min(np.abs(ours - z)) / max(1.0, abs(z)) for z in inside), default=math.nan)
        row[label] = {"seconds": float(seconds), "roots": int(count), "residual": float(err),
                      "abscissa": float(theirs.real.max()) if theirs.size else math.nan, "distance": float(distance)}


def chart_row(model: str, method: Method, setting: dict) -> dict:
    """The 200 × 200 exact chart by continuation on every core and its check by the
    root finder on a 20 × 20 subgrid (disagreements in the number of unstable roots)."""
    x, y = chart.Axis.parse(setting["chart"]["x"]), chart.Axis.parse(setting["chart"]["y"])
    fixed = {k: v for k, v in setting["nominal"].items() if k not in (x.name, y.name)}
    found = chart.chart(model, x, y, method=method.name, progress=False, **fixed)
    wrong, finder = 0, 0.0
    step_x, step_y = max(1, x.points // 20), max(1, y.points // 20)
    for i in range(0, y.points, step_y):
        for j in range(0, x.points, step_x):
            a0, delayed = _matrices(model, method, {**fixed, x.name: x.values[j], y.name: y.values[i]})
            started = time.process_time()
            exact = spectral.rightmost(a0, delayed, count=1, right_of=0.0)
            finder += time.process_time() - started
            wrong += int(not (exact.converged and exact.complete) or exact.unstable() != found.wrong_side[i, j])
    checked = len(range(0, y.points, step_y)) * len(range(0, x.points, step_x))
    return {"x": setting["chart"]["x"], "y": setting["chart"]["y"], "seconds": found.stats["seconds"],
            "cpu seconds": found.stats["cpu_seconds"],
            "per point ÷ root finder": found.stats["cpu_seconds"] / (x.points * y.points) / (finder / checked),
            "workers": found.stats["workers"], "rediscretized": found.stats["rediscretized"],
            "undecided": found.summary()["undecided"], "checked": checked, "disagreements": wrong}


def machine() -> dict:
    """What the numbers were measured on."""
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    info = {"cpu": cpu, "cores": os.cpu_count(), "system": f"{platform.system()} {platform.release()}",
            "python": platform.python_version(), "numpy": np.__version__}
    if hasattr(os, "getloadavg"):
        info["load average at the start"] = " ".join(f"{x:.1f}" for x in os.getloadavg())
    try:
        import scipy
        info["scipy"] = scipy.__version__
    except ImportError:
        pass
    blas = [f"{p['internal_api']} {p.get('version') or ''}".strip() for p in spectral.BLAS.info()
            if p.get("user_api") == "blas"]
    info["blas"] = ", ".join(blas)
    octave = shutil.which("octave")
    if octave and os.environ.get(DDEBIFTOOL_ENV):
        done = subprocess.run([octave, "--version"], capture_output=True, text=True)
        info["octave"] = done.stdout.splitlines()[0] if done.stdout else ""
    return info


QUICK = {"points": 200, "delay_points": 2, "chart_points": 40, "min_seconds": 0.05, "startup_repeat": 3}
"""``forcestab bench --quick`` (under a minute on a quiet machine): at most this many random
points, the first delay points, a 40 × 40 chart, shorter timing loops, 3 start-up runs."""


def _quick(settings: dict) -> dict:
    """The benchmark points of :data:`QUICK`: fewer delay points, coarser charts."""
    shrunk = {}
    for model, setting in settings.items():
        if not isinstance(setting, dict):
            shrunk[model] = setting
            continue
        setting = dict(setting)
        if "delay_points" in setting:
            setting["delay_points"] = setting["delay_points"][:QUICK["delay_points"]]
        if "chart" in setting:
            setting["chart"] = {k: ":".join(v.split(":")[:3] + [str(QUICK["chart_points"])])
                                for k, v in setting["chart"].items()}
        shrunk[model] = setting
    return shrunk


STARTUP_POINT = ["alpha=0.5", "beta=0", "mu=0.3", "tau=0.1"]
STARTUP_TARGETS = {"eval": 2.0, "stability": 3.0}


def _child_cpu(command: list[str], env: dict | None = None) -> float:
    """CPU seconds (user + system) of one fresh process running ``command``."""
    import resource
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(command, check=True, capture_output=True, env=env)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime


def startup(repeat: int = 10) -> dict:
    """CPU time of ``forcestab eval drill fstar …`` and ``forcestab stability drill …``
    (exact) over that of ``python -c "import numpy"``: each a fresh process, interleaved,
    the minimum of ``repeat`` runs (targets :data:`STARTUP_TARGETS`). The children run as
    an installed package does, with its bytecode (``PYTHONDONTWRITEBYTECODE`` unset) and the
    generated modules' code cached after the first run."""
    import sys
    commands = {"import numpy": [sys.executable, "-c", "import numpy"],
                "eval": [sys.executable, "-m", "derive.cli", "eval", "drill", "fstar", *STARTUP_POINT],
                "stability": [sys.executable, "-m", "derive.cli", "stability", "drill", *STARTUP_POINT, "f=2"]}
    installed = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}  # as pip leaves a package
    for command in commands.values():
        _child_cpu(command, installed)  # warm the file cache, the bytecode and the cached generated code
    times = {name: [] for name in commands}
    for _ in range(repeat):
        for name, command in commands.items():
            times[name].append(_child_cpu(command, installed))
    best = {name: min(values) for name, values in times.items()}
    return {"cpu_s": best, "ratio": {n: best[n] / best["import numpy"] for n in STARTUP_TARGETS},
            "target": STARTUP_TARGETS, "repeat": repeat}


def run(models: list[str] | None, count: int, output: str | None, quick: bool = False) -> Path:
    """Measure every path of every model (or those named) and write the Markdown report
    (with ``quick``, the smaller run of :data:`QUICK`)."""
    global MIN_SECONDS
    settings = _settings()
    if quick:
        settings, count, MIN_SECONDS = _quick(settings), min(count, QUICK["points"]), QUICK["min_seconds"]
    models = models or [m for m in api.models() if m in settings]  # unnamed: the models with benchmark points
    unknown = [m for m in models if m not in api.models()]
    if unknown:
        raise ValueError(f"unknown model {', '.join(unknown)}; known models: {', '.join(api.models())}")
    results = {}
    for model in models:
        setting = settings.get(model)
        if setting is None:
            raise ValueError(f"benchmarks/points.json has no entry for model {model}")
        entry = {"methods": {}, "delay": {}, "chart": {}}
        for name, method in api.describe(model).stability.items():
            if method.exact_delay:
                entry["delay"][name] = delay_rows(model, method, setting)
                if "chart" in setting:
                    entry["chart"][name] = chart_row(model, method, setting)
            else:
                function = api.describe(model).functions[method.function]
                entry["methods"][name] = method_rates(model, method, _points(model, function, setting, count))
        results[model] = entry
    path = Path(output) if output else locations.checkout() / "benchmarks" / "results.md"
    described = {**machine(), "run": "quick (forcestab bench --quick)" if quick else "full"}
    extra = {"vector": vector_rate(settings), "sweep": sweep_rate(settings),
             "generate": None if quick else generate_cpu()}
    text = report(results, described, startup(QUICK["startup_repeat"] if quick else 10), extra)
    files.write_atomic(path, text.encode())
    return path


COLD_RUNS = 3
"""How many cold runs of every built-in model :func:`generate_cpu` takes the median of."""


def generate_cpu() -> dict:
    """CPU seconds of ``forcestab generate --out <temporary folder>``: ``warm`` with an unchanged
    derivation cache (the second of two runs), ``cold`` of every built-in model (the median of
    :data:`COLD_RUNS` runs, each with its own hash seed: one run on a shared host varies by about
    ±10 %) and ``own`` of the slowest worked example model file (``own_model`` names it), both
    derived afresh (``--no-cache``, ``FORCESTAB_DERIVATION_CACHE=0``); ``cold_runs`` lists the cold
    runs. The cold runs need the build dependencies (``[generate]``); without them they are None."""
    import importlib.util
    import os
    import sys
    with tempfile.TemporaryDirectory() as tmp:
        out = str(Path(tmp) / "generated")
        command = [sys.executable, "-m", "derive.cli", "generate", "--out", out]
        _child_cpu(command)
        found = {"warm": _child_cpu(command), "cold": None, "own": None, "own_model": None}
        if not all(importlib.util.find_spec(m) for m in ("sympy", "jinja2", "matplotlib", "casadi")):
            return found
        cold = {**os.environ, "FORCESTAB_DERIVATION_CACHE": "0"}
        found["cold_runs"] = [_child_cpu(command + ["--no-cache"], cold) for _ in range(COLD_RUNS)]
        found["cold"] = float(np.median(found["cold_runs"]))
        own = {}
        for example in sorted(locations.examples().glob("*.py")):
            own[example.stem] = _child_cpu([sys.executable, "-m", "derive.cli", "generate", "--no-cache", "--model",
                                            str(example), "--out", str(Path(tmp) / example.stem)], cold)
        if own:
            found["own_model"] = max(own, key=own.get)
            found["own"] = own[found["own_model"]]
    return found


def summary(results: dict, started: dict | None, extra: dict) -> list[str]:
    """The ratios of issue 23 in one table: start-up, generate with a warm cache, the exact engine against
    DDE-BIFTOOL, ``_many`` against the C loop of the scalar call, charts and a sweep in C against Python."""
    lines = ["", "## Summary", "", "| measured | value | ratio | target |", "|---|---|---|---|"]
    if started is not None:
        base = started["cpu_s"]["import numpy"]
        lines += [f"| `forcestab {name}` ÷ `python -c \"import numpy\"` (CPU) | {1e3 * started['cpu_s'][name]:.0f} ms "
                  f"÷ {1e3 * base:.0f} ms | {started['ratio'][name]:.2f} | ≤ {target:g} |"
                  for name, target in started["target"].items()]
    generate = extra.get("generate") or {}
    rows = (("warm", "derivation cache unchanged", 5),
            ("cold", f"cold, every built-in model (median of {COLD_RUNS} runs)", 30),
            ("own", "cold, the slowest example model file", 5))
    for key, label, target in rows:
        value = generate.get(key)
        shown = f"{value:.1f} CPU s" if value is not None else ("full run only" if not generate else "needs [generate]")
        name = f" ({generate['own_model']})" if key == "own" and generate.get("own_model") else ""
        lines.append(f"| `forcestab generate`, {label}{name} | {shown} | — | ≤ {target} CPU s |")
    shares = [r["ours"] / r["DDE-BIFTOOL"]["seconds"] for entry in results.values() for rows in entry["delay"].values()
              for r in rows if r.get("DDE-BIFTOOL")]
    lines.append(f"| exact engine ÷ DDE-BIFTOOL (CPU, median of {len(shares)} points) | — | "
                 f"{f'{float(np.median(shares)):.2g}' if shares else f'not run (${DDEBIFTOOL_ENV})'} | < 1 |")
    model, name = VECTOR_CASE
    for label, (scalar, many) in extra.get("vector", {}).items():
        lines.append(f"| {model} `{name}_many` ÷ C loop of the scalar call ({label}) | {many:.1f} ÷ {scalar:.1f} ns "
                     f"| {scalar / many:.2f}× faster | vectorized |")
    for model, entry in results.items():
        for method, r in entry["methods"].items():
            if r.get("chart C verdict"):
                lines.append(f"| chart {model} {method}: C verdict ÷ decider (points/s) | {r['chart C verdict']:.3g} "
                             f"÷ {r['chart decider']:.3g} | {_ratio(r['chart C verdict'], r['chart decider'])} | "
                             f"compiled |")
    sweep = extra.get("sweep", {})
    if sweep:
        model, method, gain = SWEEP_CASE
        lines.append(f"| `critical_gain` {model} {method} {gain}: Python ÷ C verdicts (CPU) | "
                     f"{1e3 * sweep['Python']:.0f} ÷ {1e3 * sweep['C']:.0f} ms | "
                     f"{_ratio(sweep['Python'], sweep['C'])} | compiled |")
    return lines


def _ratio(value, base) -> str:
    return f"{value / base:.3g}×" if value and base else "—"


def report(results: dict, described: dict, started: dict | None = None, extra: dict | None = None) -> str:
    """The Markdown report of :func:`run`'s measurements (and of :func:`startup` and the summary's)."""
    lines = ["# forcestab bench", "", "Written by `forcestab bench` (see `derive/bench.py` for what each column",
             "measures); ratios are of one run on this machine:", ""]
    lines += [f"- {k}: {v}" for k, v in described.items()]
    if extra is not None:
        lines += summary(results, started, extra)
    if started is not None:
        base = started["cpu_s"]["import numpy"]
        lines += ["", f"## Start-up: CPU time over `python -c \"import numpy\"` ({1e3 * base:.0f} ms), "
                  f"min of {started['repeat']}", "", "| command | CPU ms | ratio | target |", "|---|---|---|---|"]
        lines += [f"| forcestab {name} | {1e3 * started['cpu_s'][name]:.0f} | {started['ratio'][name]:.2f} | "
                  f"≤ {target:g} |" for name, target in started["target"].items()]
    paths = ("batched numpy", "generated Python", "generated C", "CasADi map")
    lines += ["", "## Stability verdicts: points per second, as multiples of the naive loop (a)", "",
              "| model | method | verdict function | (a) naive, points/s | (b) batched numpy | (c) generated Python "
              "| (d) generated C | (e) CasADi map |", "|---|---|---|---|---|---|---|---|"]
    for model, entry in results.items():
        for name, r in entry["methods"].items():
            lines.append(f"| {model} | {name} | {r['verdict'] or '—'} | {r['naive']:.3g} | "
                         + " | ".join(_ratio(r.get(p), r["naive"]) for p in paths) + " |")
    lines += ["", "## Charts of polynomial criteria: points per second of the chart's decision", "",
              "| model | method | verdict function | decider at every point | C verdict (`_many`), decider where "
              "undecided | ratio |", "|---|---|---|---|---|---|"]
    for model, entry in results.items():
        for name, r in entry["methods"].items():
            if r.get("chart C verdict"):
                lines.append(f"| {model} | {name} | {r['verdict']} | {r['chart decider']:.3g} | "
                             f"{r['chart C verdict']:.3g} | {_ratio(r['chart C verdict'], r['chart decider'])} |")
    lines += ["", "## Exact delay engine: rightmost roots (Re > −1, at most 20) to 1e-10",
              "", "Time of the engine as a fraction of each peer's time on the same matrices (< 1: the engine is "
              "faster); QPmR on the box [line, abscissa + 1] × [0, max Im + 1] that the engine's result covers; "
              "DDE-BIFTOOL with its defaults (residual 1e-6, at most 20 roots with Re ≥ −1, at most a 200 × 200 "
              "matrix) and with maxsize 2000; `distance` is the largest relative distance of a DDE-BIFTOOL root to "
              "the engine's nearest root (of those right of the engine's verifying line).", "",
              "| model | point | roots | N | engine accuracy (absolute) | ÷ QPmR | QPmR agrees | ÷ DDE-BIFTOOL | its "
              "residual "
              "| its abscissa − ours | distance | ÷ DDE-BIFTOOL maxsize 2000 | its residual |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for model, entry in results.items():
        for rows in entry["delay"].values():
            for r in rows:
                point = ", ".join(f"{k} = {v:g}" for k, v in r["point"].items())
                plain, big = r.get("DDE-BIFTOOL"), r.get("DDE-BIFTOOL maxsize 2000")
                lines.append(
                    f"| {model} | {point} | {r['roots']} | {r['nodes']} | "
                    f"{r['accuracy']:.1e}{'' if r['converged'] else ' (not converged)'} | "
                    f"{_ratio(r['ours'], r.get('qpmr'))} | {r.get('qpmr agree', '—')} | "
                    f"{_ratio(r['ours'], plain and plain['seconds'])} | {plain['residual']:.1e} | "
                    f"{plain['abscissa'] - r['abscissa']:.1e} | {plain['distance']:.1e} | "
                    f"{_ratio(r['ours'], big['seconds'])} | {big['residual']:.1e} |" if plain else
                    f"| {model} | {point} | {r['roots']} | {r['nodes']} | {r['accuracy']:.1e} | "
                    f"{_ratio(r['ours'], r.get('qpmr'))} | {r.get('qpmr agree', '—')} | — | — | — | — | — | — |")
    lines += ["", "## Exact charts by continuation (every core), checked by the root finder on a subgrid", "",
              "| model | method | x | y | seconds | CPU seconds (all workers) | CPU per point ÷ root finder's | "
              "workers "
              "| re-discretized points | undecided | checked points | disagreements |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for model, entry in results.items():
        for name, r in entry["chart"].items():
            lines.append(f"| {model} | {name} | {r['x']} | {r['y']} | {r['seconds']:.1f} | {r['cpu seconds']:.1f} | "
                         f"{r['per point ÷ root finder']:.2g} | {r['workers']} | "
                         f"{r['rediscretized']} | {r['undecided']} | {r['checked']} | {r['disagreements']} |")
    return "\n".join(lines) + "\n"
