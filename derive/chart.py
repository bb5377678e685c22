"""Stability charts over any two parameters of a model, for any of its stability
methods, at run time.

Every point gets the verdict of the method (stable / unstable / undecided, or
outside where a requirement between the parameters fails), its margin (the abscissa
of the roots, or the spectral radius of a map) and the number of roots (multipliers)
on the wrong side. The generated function of the method is evaluated in C where a
compiler is at hand (else the generated Python), once per distinct input; then

* kind ``delay`` (the exact delay system): the rightmost roots are tracked from row
  to row by Newton's method and verified at every point by the argument principle,
  re-discretized only where tracking fails (:mod:`derive.continuation`);
* a polynomial criterion (``hurwitz``, ``schur``) with a generated verdict function of the same
  inputs (act_and_wait ``stable``, two_dof_sampled ``map_stable``, cooperating ``stable``): that
  verdict in C for every point by one call of its batch entry point ``<name>_many``, the margins
  from the stacked roots, and the decider only where the C verdict is undecided;
* every other kind, every point that is left, and the Python backend: the registry's decider at
  each point (:func:`derive.decide.decide`),

in blocks of columns spread over the cores or a Dask cluster (:mod:`derive.sweep`).
The region boundary is the level set margin = 0 (continuous) or 1 (maps), sub-grid
accurate; generated closed forms of a gain (``--boundary FUNCTION``: every output
named after the y parameter, e.g. act_and_wait ``boundary_gains``) are drawn over it.
Matplotlib (the ``generate`` extra) is imported only to write a PNG.

A parameter may be an arithmetic expression of the axes (``let``, :mod:`derive.axis_expressions`),
and an axis then need not be a parameter itself: a PI loop written with its integral time Ti
is charted over its two gains by ``--x kp:... --y ki:... --let Ti=kp/ki``, each point the exact
verdict of the loop with Ti = kp/ki there.
"""
from __future__ import annotations

import dataclasses
import math
import os
import tempfile
import time
import warnings
from dataclasses import dataclass, field

import numpy as np

from . import api, arguments, axis_expressions, balls, c_verdicts, continuation, decide, files, lookup, runtime, sweep
from .domains import check_value
from .manifest import Function, Method

STABLE, UNSTABLE, UNDECIDED, OUTSIDE = 1, 0, -1, -2
LABELS = {STABLE: "stable", UNSTABLE: "unstable", UNDECIDED: "undecided", OUTSIDE: "outside"}
MAX_POINTS = 4_000_000
"""Points of one chart at most (a 2000 × 2000 grid)."""


@dataclass(frozen=True)
class Axis:
    """``points`` equidistant values of the parameter ``name`` from ``lo`` to ``hi``."""

    name: str
    lo: float
    hi: float
    points: int

    @classmethod
    def parse(cls, text: str) -> Axis:
        """``NAME:LO:HI:N``, e.g. ``tau:0.01:3:200``; ValueError otherwise."""
        parts = text.split(":")
        if len(parts) != 4 or not parts[0]:
            raise ValueError(f"an axis is NAME:LO:HI:N, got {text!r}")
        name, lo, hi, points = parts
        try:
            lo_, hi_ = float(lo), float(hi)
        except ValueError:
            raise ValueError(f"axis {name}: LO and HI must be numbers, got {lo!r}, {hi!r}") from None
        if not (math.isfinite(lo_) and math.isfinite(hi_) and lo_ < hi_):
            raise ValueError(f"axis {name}: need finite LO < HI, got {lo}:{hi}")
        if not points.isdigit() or int(points) < 2:
            raise ValueError(f"axis {name}: N must be an integer >= 2, got {points!r}")
        return cls(name, lo_, hi_, int(points))

    @property
    def values(self) -> np.ndarray:
        return np.linspace(self.lo, self.hi, self.points)


@dataclass
class Chart:
    """A computed chart: arrays of shape (y points, x points)."""

    model: str
    method: str
    kind: str
    x: Axis
    y: Axis
    fixed: dict
    verdict: np.ndarray
    margin: np.ndarray
    wrong_side: np.ndarray
    margin_name: str
    level: float
    units: dict
    boundaries: list = field(default_factory=list)
    stats: dict = field(default_factory=dict)
    descriptions: dict = field(default_factory=dict)
    let: dict = field(default_factory=dict)

    def summary(self) -> dict:
        """Counts per verdict, what decided, and the time taken."""
        counts = {LABELS[v]: int(np.count_nonzero(self.verdict == v)) for v in LABELS}
        let = {"let": ", ".join(f"{k}={v}" for k, v in self.let.items())} if self.let else {}
        return {"model": self.model, "method": self.method, "x": self.x.name, "y": self.y.name, **let,
                "points": int(self.verdict.size), **counts, **self.stats}

    def let_values(self) -> dict:
        """The ``let`` parameters on the grid (rows: y)."""
        return {name: _let_grid(name, text, self.x, self.y) for name, text in self.let.items()}


def chart(model: str, x: Axis, y: Axis, method: str | None = None, executor: str = "local",
          scheduler: str | None = None, workers: int | None = None, progress: bool | None = None,
          boundaries: tuple[str, ...] = (), backend: str = "auto", let: dict | None = None, **params) -> Chart:
    """The chart of ``model`` over the axes ``x`` and ``y`` (parameters of the
    method's function or its delays, or names that ``let`` uses) with the parameters in
    ``let`` (name: an arithmetic expression of the axes) computed at each point and every
    other parameter in ``params`` (or its default). See the module docstring; ValueError
    names a bad parameter, axis, expression, method, executor, boundary function or backend
    (:func:`fastest_backend`)."""
    sweep.check_executor(executor, scheduler)
    backend = fastest_backend(model, backend)
    m = lookup._method(model, method)
    spec = arguments._method_spec(model, m)
    names = spec.input_names
    let = dict(let or {})
    if x.name == y.name:
        raise ValueError("the x and y axes need two different parameters")
    let_values = _let_values(spec, m.name, x, y, let, params)
    used = {n for text in let.values() for n in axis_expressions.names(text)}
    for axis in (x, y):
        if axis.name in params:
            raise ValueError(f"parameter {axis.name} is an axis: do not give it a value")
        if axis.name not in names:
            if axis.name in used:
                continue
            raise ValueError(f"axis {axis.name!r} is not a parameter of method {m.name} (nor used by a --let "
                             f"expression); parameters: {', '.join(names)}")
        domain = next(i.domain for i in spec.inputs if i.name == axis.name)
        for value in axis.values:
            check_value(axis.name, value, domain)
    if x.points * y.points > MAX_POINTS:
        raise ValueError(f"{x.points} x {y.points} points: at most {MAX_POINTS} per chart")
    corner = {a.name: a.lo for a in (x, y) if a.name in names}
    fixed = arguments._inputs(model, dataclasses.replace(spec, constraints=()),
                              {**params, **corner, **{n: float(v.flat[0]) for n, v in let_values.items()}})
    fixed = {k: v for k, v in fixed.items() if k not in (x.name, y.name) and k not in let}
    curves = [_boundary(model, name, x, y, fixed) for name in boundaries]
    workers = workers or os.cpu_count() or 1
    width = max(8, math.ceil(x.points / (4 * workers)))
    starts = list(range(0, x.points, width))
    task = dict(model=model, method=m, spec=spec, fixed=fixed, x=x.name, y=y.name, ys=y.values,
                backend=backend, let=let)
    tasks = [{**task, "xs": x.values[s:s + width]} for s in starts]
    started = time.perf_counter()
    blocks = sweep.run(block, tasks, executor, scheduler, workers, [y.points * len(t["xs"]) for t in tasks], progress)
    seconds = time.perf_counter() - started
    joined = {key: np.concatenate([b[key] for b in blocks], axis=1) for key in ("verdict", "margin", "wrong_side")}
    discrete = m.discrete
    parameters = api.describe(model).parameters
    stats = {"engine": "continuation" if m.exact_delay else "decider", "backend": task["backend"],
             "executor": executor, "workers": workers, "seconds": round(seconds, 3),
             "cpu_seconds": round(sum(b["cpu"] for b in blocks), 3)}
    if m.exact_delay:
        stats["rediscretized"] = int(sum(b["refreshed"] for b in blocks))
    compiled = c_verdicts.verdict_function(model, m) if backend == "c" else None
    if compiled is not None:
        stats["verdict in C"] = compiled.name  # the decider only where it is undecided (decide_points)
    units = {a.name: parameters[a.name].unit if a.name in names else None for a in (x, y)}
    described = {a.name: parameters[a.name].description if a.name in names
                 else ", ".join(f"{k} = {v}" for k, v in let.items()) for a in (x, y)}
    return Chart(model, m.name, m.kind, x, y, fixed, joined["verdict"], joined["margin"], joined["wrong_side"],
                 "spectral_radius" if discrete else "abscissa", 1.0 if discrete else 0.0, units, curves, stats,
                 described, let)


def _let_values(spec: Function, method: str, x: Axis, y: Axis, let: dict, params: dict) -> dict:
    """The ``let`` parameters on the grid (rows: y), each checked: a parameter of the method that
    is neither an axis nor given a value, an arithmetic expression of the axes, in its domain at
    every point (ValueError naming it and the first point where it is not)."""
    found = {}
    for name, text in let.items():
        if name not in spec.input_names:
            raise ValueError(f"--let {name}: not a parameter of method {method}; parameters: "
                             f"{', '.join(spec.input_names)}")
        if name in params or name in (x.name, y.name):
            raise ValueError(f"--let {name}: {name} is {'an axis' if name in (x.name, y.name) else 'given a value'}"
                             " as well")
        values = _let_grid(name, text, x, y)
        domain = next(i.domain for i in spec.inputs if i.name == name)
        for (i, j), value in np.ndenumerate(values):
            try:
                check_value(name, value, domain)
            except ValueError as error:
                at = f"{x.name} = {float(x.values[j])!r}, {y.name} = {float(y.values[i])!r}"
                raise ValueError(f"--let {name}={text} at {at}: {error}") from None
        found[name] = values
    return found


def _let_grid(name: str, text: str, x: Axis, y: Axis) -> np.ndarray:
    """The ``let`` parameter ``name`` = ``text`` on the grid of the axes (rows: y)."""
    grid_y, grid_x = np.meshgrid(y.values, x.values, indexing="ij")
    return axis_expressions.evaluate(axis_expressions.parse(name, text, (x.name, y.name)),
                                     {x.name: grid_x, y.name: grid_y})


SWEEP_BACKENDS = ("auto", "c", "python")
"""How a sweep evaluates the generated function: ``auto`` in C where it compiles here
(else in Python, with a warning saying why), ``c`` in C or a one-line error, ``python``."""


def fastest_backend(model: str, backend: str = "auto") -> str:
    """The backend a sweep uses (:data:`SWEEP_BACKENDS`): ``c`` where asked for or, for
    ``auto``, where the generated C compiles here; ValueError (one line) for ``c`` without
    a working compiler or an unknown backend; ``auto`` falls back to ``python`` with a
    warning that names the compiler's failure."""
    if backend not in SWEEP_BACKENDS:
        raise ValueError(f"unknown backend {backend!r} of a sweep; known: {', '.join(SWEEP_BACKENDS)}")
    if backend == "python":
        return "python"
    try:
        runtime.compile_c(model)
    except (ValueError, RuntimeError, OSError) as error:
        if backend == "c":
            raise ValueError(str(error)) from None
        warnings.warn(f"{error}; evaluating in Python instead (--backend python to ask for it)", stacklevel=2)
        return "python"
    return "c"


def _columns(task: dict) -> tuple[dict, tuple[int, int]]:
    """Every parameter of the method as an array over the block's points (rows: y)."""
    grid_y, grid_x = np.meshgrid(task["ys"], task["xs"], indexing="ij")
    columns = {name: np.full(grid_x.size, value) for name, value in task["fixed"].items()}
    columns[task["x"]], columns[task["y"]] = grid_x.ravel(), grid_y.ravel()
    for name, text in task.get("let", {}).items():
        tree = axis_expressions.parse(name, text, (task["x"], task["y"]))
        columns[name] = axis_expressions.evaluate(tree, {task["x"]: columns[task["x"]], task["y"]: columns[task["y"]]})
    return columns, grid_x.shape


def _distinct(names: list[str], columns: dict) -> tuple[dict, np.ndarray]:
    """The distinct points of the inputs ``names`` (as columns) and, for each point of ``columns``,
    the index of its distinct point."""
    table = np.stack([columns[n] for n in names], axis=1)
    distinct, inverse = np.unique(table, axis=0, return_inverse=True)
    return dict(zip(names, distinct.T)), inverse.ravel()


def _evaluate(model: str, method: Method, backend: str, columns: dict) -> tuple[dict, Function]:
    """Outputs of the method's generated function (and its spec), once per distinct input."""
    function = api.describe(model).functions[method.function]
    distinct, inverse = _distinct(function.input_names, columns)
    out = runtime.call_many(model, function, backend, distinct)
    return {name: value[inverse] for name, value in out.items()}, function


def _compiled_verdicts(model: str, method: Method, backend: str, columns: dict) -> np.ndarray:
    """STABLE or UNSTABLE where the generated verdict function of a polynomial criterion
    (:mod:`derive.c_verdicts`, e.g. act_and_wait ``stable`` for ``jury``), called in C
    once per distinct input by its batch entry point, decides a point; UNDECIDED where it does not
    (a status, e.g. a margin within its error bound), for every point without such a function, and
    for every point of another backend or kind."""
    verdict = c_verdicts.verdict_function(model, method) if backend == "c" else None
    if verdict is None:
        return np.full(len(next(iter(columns.values()))), UNDECIDED)
    return c_verdicts.decided(model, verdict, columns)


def _root_margins(coefficients: np.ndarray, discrete: bool) -> tuple[np.ndarray, np.ndarray]:
    """Margin and roots on the wrong side of each row of polynomial coefficients (leading first), from
    the roots as :func:`numpy.roots` finds them (the eigenvalues of the companion matrix of the
    coefficients without leading and trailing zeros, and a root 0 per trailing zero), stacked per
    degree; NaN and -1 for a row that is not finite or of degree < 1."""
    rows, width = coefficients.shape
    margin, wrong = np.full(rows, np.nan), np.full(rows, -1)
    nonzero = coefficients != 0.0
    lead = np.where(nonzero.any(axis=1), nonzero.argmax(axis=1), width)
    trail = np.where(nonzero.any(axis=1), nonzero[:, ::-1].argmax(axis=1), 0)
    usable = np.isfinite(coefficients).all(axis=1) & (width - lead >= 2)
    for first, zeros in sorted(set(zip(lead[usable].tolist(), trail[usable].tolist()))):
        at = np.flatnonzero(usable & (lead == first) & (trail == zeros))
        c = coefficients[at, first:width - zeros]
        degree = c.shape[1] - 1
        companion = np.zeros((at.size, degree, degree))
        companion[:, np.arange(1, degree), np.arange(degree - 1)] = 1.0
        companion[:, 0, :] = -c[:, 1:] / c[:, :1]
        roots = np.concatenate([np.linalg.eigvals(companion) if degree else np.zeros((at.size, 0)),
                                np.zeros((at.size, zeros))], axis=1)
        margin[at] = np.abs(roots).max(axis=1) if discrete else roots.real.max(axis=1)
        wrong[at] = np.count_nonzero(np.abs(roots) >= 1 if discrete else roots.real >= 0, axis=1)
    return margin, wrong


def _outside(model: str, method: Method, columns: dict) -> np.ndarray:
    """Points where a requirement between the parameters of the method's function fails."""
    function = api.describe(model).functions[method.function]
    bad = np.zeros(len(next(iter(columns.values()))), bool)
    for c in function.constraints:
        for k in range(bad.size):
            if not runtime.holds(c.python, {name: float(v[k]) for name, v in columns.items()}):
                bad[k] = True
    return bad


def block(task: dict) -> dict:
    """One block of columns of a chart (a sweep task): verdict, margin, roots on the
    wrong side, the CPU seconds it took; for the exact delay the number of
    re-discretized points."""
    started = time.process_time()
    columns, shape = _columns(task)
    method = task["method"]
    if method.exact_delay:
        if _outside(task["model"], method, columns).any():
            raise ValueError(f"{task['model']}: a requirement of {method.function} fails inside the chart")
        out = _delay_block(task, columns, shape)
    else:
        verdict, margin, wrong = decide_points(task["model"], method, task["backend"], columns)
        out = {"verdict": verdict.reshape(shape), "margin": margin.reshape(shape), "wrong_side": wrong.reshape(shape),
               "refreshed": 0}
    return {**out, "cpu": time.process_time() - started}


def decide_points(model: str, method: Method, backend: str, columns: dict,
                  compiled: bool = True) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Verdict, margin and roots on the wrong side at each point of ``columns`` (every
    parameter of the method as an array), the generated function evaluated once per distinct
    input: where the method is a polynomial criterion with a generated verdict function, that
    verdict in C (:func:`_compiled_verdicts`, margins from the stacked roots), else and wherever it
    leaves a point undecided the registry's decider (at every point without ``compiled``, which only
    a benchmark asks for); OUTSIDE where a requirement fails, UNDECIDED where the decider raises or
    did not converge."""
    outside = _outside(model, method, columns)
    inside = np.flatnonzero(~outside)
    verdict = np.full(outside.size, OUTSIDE)
    margin = np.full(outside.size, np.nan)
    wrong = np.full(outside.size, -1)
    if inside.size:
        at = {k: v[inside] for k, v in columns.items()}
        outputs, function = _evaluate(model, method, backend, at)
        discrete = method.discrete
        names = [o.name for o in function.outputs]
        in_c = _compiled_verdicts(model, method, backend, at) if compiled else np.full(inside.size, UNDECIDED)
        if (in_c != UNDECIDED).any():
            coefficients = np.stack([np.asarray(outputs[n], dtype=float).reshape(inside.size) for n in names], axis=1)
            found_margin, found_wrong = _root_margins(coefficients, discrete)
            in_c[found_wrong < 0] = UNDECIDED
            done = in_c != UNDECIDED
            verdict[inside[done]], margin[inside[done]], wrong[inside[done]] = \
                in_c[done], found_margin[done], found_wrong[done]
        for k in np.flatnonzero(in_c == UNDECIDED):
            point = inside[k]
            values = {name: float(v[point]) for name, v in columns.items()}
            try:
                found = decide.decide(method, [outputs[n][k] for n in names], values,
                                      enclose=balls.evaluator(model, function, values))
            except ValueError:
                verdict[point] = UNDECIDED
                continue
            verdict[point] = {True: STABLE, False: UNSTABLE}.get(found.stable, UNDECIDED)
            if not found.details.get("converged", True):
                verdict[point] = UNDECIDED
            roots = np.asarray(found.roots)
            if roots.size:
                margin[point] = np.abs(roots).max() if discrete else roots.real.max()
                wrong[point] = np.count_nonzero(np.abs(roots) >= 1 if discrete else roots.real >= 0)
    return verdict, margin, wrong


def _delay_block(task: dict, columns: dict, shape) -> dict:
    """The exact delay by continuation; points of zero delay (the delay-free system) by
    the decider, continuation stepping over them at the smallest positive delay."""
    delays = task["method"].delays
    undelayed = np.logical_or.reduce([columns[d] == 0.0 for d in delays]).reshape(-1)
    if undelayed.all():
        verdict, margin, wrong = decide_points(task["model"], task["method"], task["backend"], columns)
        return {"verdict": verdict.reshape(shape), "margin": margin.reshape(shape), "wrong_side": wrong.reshape(shape),
                "refreshed": 0}
    outputs, function = _evaluate(task["model"], task["method"], task["backend"], columns)
    names = [o.name for o in function.outputs]
    n = outputs[names[0]].shape[-1]
    mats = [outputs[name].reshape(shape + (n, n)) for name in names]
    taus = [np.where(columns[d] == 0.0, np.min(columns[d][columns[d] > 0.0], initial=np.inf), columns[d]).reshape(shape)
            for d in delays]
    found = continuation.track(mats[0], mats[1:], taus)
    verdict = np.where(~found.decided, UNDECIDED, np.where(found.abscissa < 0, STABLE, UNSTABLE))
    margin, wrong = found.abscissa, found.unstable
    if undelayed.any():
        at = np.flatnonzero(undelayed)
        v, m, w = decide_points(task["model"], task["method"], task["backend"], {k: c[at] for k, c in columns.items()})
        verdict, margin, wrong = verdict.reshape(-1).copy(), margin.reshape(-1).copy(), wrong.reshape(-1).copy()
        verdict[at], margin[at], wrong[at] = v, m, w
        verdict, margin, wrong = verdict.reshape(shape), margin.reshape(shape), wrong.reshape(shape)
    return {"verdict": verdict, "margin": margin, "wrong_side": wrong, "refreshed": int(found.refreshed.sum())}


def _boundary(model: str, name: str, x: Axis, y: Axis, fixed: dict) -> tuple[str, list]:
    """A generated closed form drawn over the chart: the function ``name`` of the x
    parameter and fixed ones, each output named after the y parameter (``y_…``,
    ``ystar``, ``y_star``) a curve y(x); NaN where it is undefined."""
    functions = api.describe(model).functions
    if name not in functions:
        raise ValueError(f"unknown boundary function {name!r} of model {model}; known: {', '.join(functions)}")
    function = functions[name]
    inputs = function.input_names
    missing = [i for i in inputs if i != x.name and i not in fixed]
    if missing:
        raise ValueError(f"boundary {name} needs {', '.join(missing)}, which is neither the x axis nor fixed")
    outputs = [o.name for o in function.outputs
               if not o.shape and (o.name.startswith(y.name + "_") or o.name in (y.name + "star",))]
    if not outputs:
        raise ValueError(f"boundary {name} has no output named after {y.name} ({y.name}_..., {y.name}star)")
    curves = {o: np.full(x.points, np.nan) for o in outputs}
    for k, value in enumerate(x.values):
        try:
            out = api.evaluate(model, name, **{i: (value if i == x.name else fixed[i]) for i in inputs})
        except ValueError:
            continue
        for o in outputs:
            curves[o][k] = out[o]
    return name, [(o, x.values, curves[o]) for o in outputs]


def write_csv(found: Chart, path, create_folders: bool = False) -> None:
    """The chart as CSV, one line per point (y outer, x inner), written atomically
    (its folder must exist unless ``create_folders``)."""
    let = found.let_values()
    lines = [",".join([found.x.name, found.y.name, *let, "verdict", found.margin_name, "wrong_side"])]
    for i, yv in enumerate(found.y.values):
        for j, xv in enumerate(found.x.values):
            lets = "".join(f"{float(v[i, j])!r}," for v in let.values())
            lines.append(f"{float(xv)!r},{float(yv)!r},{lets}{LABELS[int(found.verdict[i, j])]},"
                         f"{float(found.margin[i, j])!r},{int(found.wrong_side[i, j])}")
    files.write_atomic(path, ("\n".join(lines) + "\n").encode(), create_folders)


def write_png(found: Chart, path, dpi: int = 150, create_folders: bool = False) -> None:
    """The chart as a PNG image (:func:`figure`), written atomically."""
    fig = figure(found)
    buffer = tempfile.SpooledTemporaryFile()
    fig.savefig(buffer, format="png", dpi=dpi, metadata={"Software": None})
    buffer.seek(0)
    files.write_atomic(path, buffer.read(), create_folders)


def figure(found: Chart):
    """The chart as a Matplotlib figure (Matplotlib imported here; ValueError without
    it), labelled as the studies' figures are: each axis by its meaning, symbol and unit from the
    model's declarations; stable white, unstable grey by the number of roots on the
    wrong side, undecided red, outside blue; the boundary margin = level in black,
    closed forms dashed; a legend for every shade and line, beside the plot so that it
    covers nothing."""
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.colors import ListedColormap
        from matplotlib.figure import Figure
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch
    except ImportError:
        raise ValueError("writing a PNG needs matplotlib: pip install 'forcestab[generate]'") from None
    fig = Figure(figsize=(9.0, 5.2), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    dx, dy = (found.x.hi - found.x.lo) / (found.x.points - 1), (found.y.hi - found.y.lo) / (found.y.points - 1)
    extent = (found.x.lo - dx / 2, found.x.hi + dx / 2, found.y.lo - dy / 2, found.y.hi + dy / 2)
    shade = np.where(found.verdict == STABLE, 0.0, _grey(found.wrong_side))
    ax.imshow(np.ma.masked_where(found.verdict < 0, shade), origin="lower", extent=extent, aspect="auto",
              cmap="Greys", vmin=0.0, vmax=1.0, interpolation="nearest")
    cmap = _greys()
    where = "outside the unit circle" if found.level == 1.0 else "in the right half-plane"
    kind = "multiplier" if found.level == 1.0 else "root"
    handles = [Patch(facecolor="white", edgecolor="0.5", label="stable")]
    for count in sorted({int(c) for c in found.wrong_side[found.verdict == UNSTABLE].ravel() if c >= 0}):
        handles.append(Patch(facecolor=cmap(_grey(count)), edgecolor="0.5",
                             label=f"unstable: {count} {kind}{'' if count == 1 else 's'} {where}"))
    for value, colour, text in ((UNDECIDED, "#d62728", "undecided"),
                                (OUTSIDE, "#9ecae1", "outside (a requirement fails)")):
        if (found.verdict == value).any():
            ax.imshow(np.ma.masked_where(found.verdict != value, np.ones_like(shade)), origin="lower", extent=extent,
                      aspect="auto", cmap=ListedColormap([colour]), interpolation="nearest")
            handles.append(Patch(facecolor=colour, label=text))
    finite = np.isfinite(found.margin)
    if finite.any() and np.nanmin(found.margin) < found.level < np.nanmax(found.margin):
        ax.contour(found.x.values, found.y.values, np.where(finite, found.margin, found.level + 1.0), [found.level],
                   colors="black", linewidths=1.0)
        handles.append(Line2D([], [], color="black", linewidth=1.0,
                              label=f"boundary: {found.margin_name} = {found.level:g}"))
    for name, curves in found.boundaries:
        for label, xs, ys in curves:
            inside = (ys >= found.y.lo) & (ys <= found.y.hi)
            if inside.any():
                (line,) = ax.plot(xs, np.where(inside, ys, np.nan), "--", linewidth=1.2, label=f"{name}: {label}")
                handles.append(line)
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, frameon=False)
    ax.set_xlim(found.x.lo, found.x.hi)
    ax.set_ylim(found.y.lo, found.y.hi)
    ax.set_xlabel(_label(found.x.name, found.units[found.x.name], found.descriptions.get(found.x.name, "")))
    ax.set_ylabel(_label(found.y.name, found.units[found.y.name], found.descriptions.get(found.y.name, "")))
    fixed = ", ".join([f"{k} = {v:g}" for k, v in found.fixed.items()] + [f"{k} = {v}" for k, v in found.let.items()])
    ax.set_title(f"{found.model}, method {found.method}\n{fixed}", fontsize=9)
    return fig


def _grey(count):
    """The grey of a point with ``count`` roots on the wrong side (darker for more)."""
    return np.minimum(1.0, 0.25 + 0.1 * np.maximum(count, 0))


def _greys():
    from matplotlib import colormaps
    return colormaps["Greys"]


def _label(name: str, unit: str | None, description: str = "") -> str:
    """An axis label: the parameter's meaning, its name and unit (``1``: dimensionless); an axis
    that is no parameter (``unit`` None) by its name and the ``let`` expressions that use it."""
    if unit is None:
        return f"{name} ({description})"
    unit_text = "dimensionless" if unit in ("1", "") else unit
    return f"{description}, {name} [{unit_text}]" if description else f"{name} [{unit_text}]"
