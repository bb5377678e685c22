"""The time response of a model's closed loop at run time, from its own declarations:
the matrices its stability method's generated function returns (the manifest says which
kind: ``delay`` → x' = A0 x + Σ A_i x(t − τ_i) by the method of steps of
:mod:`derive.responses`; ``eigenvalues`` → x' = A x exactly, by the matrix exponential;
``map`` → z_{j+1} = Φ z_j at the samples), started from an offset of the named states
(a constant history for a delay system), and driven by the inputs the method declares
(its ``forcing`` function: a step or ramp of the desired force, a constant disturbance
force) with the contact force as the output. The response is the deviation from the
equilibrium before t = 0. For a delay system the input is an affine term of the method
of steps; for a state matrix the exponential of the chain with the input; for a map the
sampled input enters at the samples, and the declared flow inside a sample gives the
continuous motion between them. The rate is fitted to the deviation from the forced
motion (the equilibrium of a step, the affine motion of a ramp); a structural root at
the origin (a singular A0 + Σ A_i, A, or Φ − I) leaves a constant part, which is
projected out (the spectral projection of the history onto λ = 0) before.

Beside the fitted rate stands the rightmost root's real part of the same method (or
log of the spectral radius per sample), so that the two can be compared; a dimensional
call gives the time in s (the model's time scale). Polynomial methods carry no state
and do not simulate."""
from __future__ import annotations

import csv
import html
import io
import math
import re
from dataclasses import dataclass

import numpy as np

from . import files, responses, runtime
from .arguments import _call, _checked, _method_spec
from .lookup import _function, _method, _model
from .verdicts import _decided, _root_rate

SIMULATED = ("delay", "eigenvalues", "map")
"""Kinds of stability method whose generated function gives a state-space loop."""
SETTLE = 8.0
"""The default duration lets the rightmost mode change by e^SETTLE."""
INPUTS = ("step", "ramp")
"""The shapes of the desired force: a step of ``amplitude``, or a ramp of slope ``amplitude`` from t = 0."""
SQUARE = ("flow", "flow_act", "entry", "exit")
"""The matrix outputs of a ``forcing`` function (the others are columns and rows)."""
CONTACT = "F_contact"
"""The name of the contact force output (CSV column, plot label)."""


@dataclass(frozen=True)
class Simulation:
    """A simulated response: ``t`` (``time_unit``), the ``states`` by name and their
    values ``x`` (one row per time), the ``fitted_rate`` read from the response and the
    ``root_rate`` of the method (rightmost real part, or log ρ per sample over the
    period), both in 1/``time_unit``; ``error`` the estimated largest error of a state
    relative to the largest |state| of the response (method of steps; 0 for the exact
    exponential and the map)."""

    model: str
    method: str
    kind: str
    t: np.ndarray
    states: tuple[str, ...]
    x: np.ndarray
    time_unit: str
    fitted_rate: float
    root_rate: float
    error: float
    offset: dict
    parameters: dict
    force: np.ndarray | None = None
    force_unit: str = ""
    inputs: dict | None = None
    sample_t: np.ndarray | None = None
    equilibrium_force: float | None = None

    def to_dict(self) -> dict:
        forced = {} if self.force is None else {
            "force_unit": self.force_unit, "inputs": self.inputs, "final_force": float(self.force[-1]),
            "equilibrium_force": self.equilibrium_force}
        return {"model": self.model, "method": self.method, "kind": self.kind, "time_unit": self.time_unit,
                "fitted_rate": self.fitted_rate, "root_rate": self.root_rate, "error": self.error,
                "offset": self.offset, "parameters": self.parameters, "points": int(self.t.size),
                "duration": float(self.t[-1]), "states": list(self.states), **forced,
                **({"samples": int(self.sample_t.size)} if self.sample_t is not None else {})}

    def summary(self) -> dict:
        return self.to_dict()

    def __repr__(self) -> str:
        return (f"Simulation({self.model}, method {self.method}: fitted rate {self.fitted_rate:.6g}, "
                f"rightmost root {self.root_rate:.6g} 1/{self.time_unit}, {self.t.size} points)")

    def _repr_html_(self) -> str:
        rows = "".join(f"<tr><th>{html.escape(str(k))}</th><td>{html.escape(str(v))}</td></tr>"
                       for k, v in self.to_dict().items())
        return f"<table>{rows}</table>"

    def csv_text(self) -> str:
        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        force = [] if self.force is None else [f"{CONTACT} [{self.force_unit}]"]
        writer.writerow([f"t [{self.time_unit}]", *force, *self.states])
        forces = self.force if self.force is not None else [None] * self.t.size
        for time, f, row in zip(self.t, forces, self.x):
            writer.writerow([repr(float(time)), *([] if f is None else [repr(float(f))]),
                             *(repr(float(v)) for v in row)])
        return out.getvalue()

    def write_csv(self, path, create_folders: bool = False) -> None:
        files.write_atomic(path, self.csv_text().encode(), create_folders)

    def write_png(self, path, shown: tuple[str, ...] = (), dpi: int = 150, create_folders: bool = False) -> None:
        """The contact force (default where the method declares it) or the ``shown``
        states (default: every one otherwise), a map's samples as markers on the motion
        between them, with both rates in the title (Matplotlib, imported here)."""
        try:
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure
        except ImportError:
            raise ValueError("writing a PNG needs matplotlib: pip install 'forcestab[generate]'") from None
        fig = Figure(figsize=(7.0, 4.6))
        FigureCanvasAgg(fig)
        ax = fig.add_subplot()
        style = "-" if self.kind != "map" or self.sample_t is not None else ".-"
        driven = ", ".join(f"{k} {v:g}" for k, v in (self.inputs or {}).items() if k != "input" and v) \
            if self.inputs and (self.inputs["input"] or self.inputs["disturbance"]) else ""
        what = f" ({self.inputs['input'] or 'disturbance'}: {driven})" if driven else ""
        curves = ([(f"{CONTACT} [{self.force_unit}]{what}", self.force)] if self.force is not None and not shown
                  else [(name, self.x[:, self.states.index(name)]) for name in shown or self.states])
        if self.force is not None and not shown and self.equilibrium_force is not None:
            ax.axhline(self.equilibrium_force, linestyle="--", linewidth=0.8, color="0.4",
                       label=f"equilibrium {self.equilibrium_force:.4g}")
        for label, values in curves:
            line, = ax.plot(self.t, values, style, linewidth=1.0, markersize=2, label=label)
            if self.sample_t is not None:
                at = np.searchsorted(self.t, self.sample_t)
                ax.plot(self.t[at], values[at], "o", markersize=2.5, color=line.get_color())
        ax.set_xlabel(f"t [{self.time_unit}]" + ("; markers: the samples" if self.sample_t is not None else ""))
        ax.set_ylabel("deviation from the equilibrium before t = 0")
        ax.legend(loc="best", fontsize=8)
        ax.grid(True, linewidth=0.3)
        ax.set_title(f"{self.model}, method {self.method}: fitted rate {self.fitted_rate:.4g}, rightmost root "
                     f"{self.root_rate:.4g} 1/{self.time_unit}", fontsize=9)
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=dpi, metadata={"Software": None})
        files.write_atomic(path, buffer.getvalue(), create_folders)


def state_names(description: str, n: int) -> tuple[str, ...]:
    """The state names of a matrix output's description ("... on (x, x', x1) ..."), else x1 … xn."""
    found = re.search(r"\bon (?:the states |z = )?\(", description)
    if found:
        depth, start = 0, found.end()
        for i in range(start, len(description)):
            depth += {"(": 1, ")": -1}.get(description[i], 0)
            if depth < 0:
                names = [s.strip() for s in re.split(r",(?![^()]*\))", description[start:i])]
                if len(names) == n and all(names):
                    return tuple(names)
                break
    return tuple(f"x{i + 1}" for i in range(n))


def _constant_part(singular: np.ndarray, weight: np.ndarray, x0: np.ndarray) -> np.ndarray:
    """The spectral projection onto a simple root at the origin: c v with
    c = uᵀ (weight-applied history) / uᵀ W v for the left and right null vectors u, v of
    ``singular`` (zero if it is not singular)."""
    u_, s, vt = np.linalg.svd(singular)
    if s[-1] > 1e-10 * max(s[0], 1.0):
        return np.zeros_like(x0)
    v, u = vt[-1], u_[:, -1]
    return (u @ x0) / (u @ weight @ v) * v


def _io(model: str, m, values: dict, call) -> dict | None:
    """The declared inputs and contact force of method ``m`` (None if it declares none):
    ``bF``, ``bd``, ``cF`` as flat arrays, a map's ``flow``, and the force ``unit`` (N per
    method unit) with its ``label``."""
    if not m.forcing:
        return None
    fn = _function(model, m.forcing)
    out = runtime.call(model, fn, "python", {k: values[k] for k in fn.input_names}, flatten=False)
    io = {o.name: np.asarray(out[o.name], dtype=float) for o in fn.outputs}
    io = {k: (v if k in SQUARE else v.ravel()) for k, v in io.items()}
    unit, label = 1.0, "N" if next(o.unit for o in fn.outputs if o.name == "cF").startswith("N") else "1"
    if m.force_unit and call.dimensional is not None:
        scale = _function(model, m.force_unit)
        found = runtime.call(model, scale, "python", {k: call.dimensional[k] for k in scale.input_names},
                             flatten=False)
        unit, label = float(np.ravel(found[scale.outputs[0].name])[0]), scale.outputs[0].unit
    return {**io, "unit": unit, "label": label}


def _particular(singular: np.ndarray, weight: np.ndarray, g0: np.ndarray, g1: np.ndarray):
    """(p0, p1) of the forced motion p0 + p1 t: singular · p1 = −g1, singular · p0 = weight p1 − g0
    (least squares where singular); for a map pass singular = Φ − I, weight = I."""
    def solve(rhs):
        return np.linalg.lstsq(singular, rhs, rcond=None)[0]
    p1 = solve(-g1)
    return solve(weight @ p1 - g0), p1


LARGEST_INPUT = 1e100
"""The largest |amplitude| and |disturbance|: the response of a linear loop scales with them, and
beyond this its states and their squares would overflow before the response decays."""


def _finite(name: str, value, largest: float = math.inf) -> float:
    if not (math.isfinite(float(value)) and abs(float(value)) <= largest):
        raise ValueError(f"{name} = {value!r} must be finite" + (f" and at most {largest:g} in magnitude"
                                                                 if largest < math.inf else ""))
    return float(value)


def simulate(model: str, /, *, method: str | None = None, offset: dict | None = None, duration: float | None = None,
             steps: int = 8, input: str | None = None, amplitude: float = 1.0, disturbance: float = 0.0,
             inside: int = 16, **params) -> Simulation:
    """The response of the closed loop of ``model`` at one parameter point (see the module):
    ``input`` "step" or "ramp" of the desired force (``amplitude``: the step, or the slope
    per time unit; N for a dimensional call or a physical model), a constant
    ``disturbance`` force from t = 0, ``inside`` points per sample of a map's motion."""
    if method is None:
        methods = _model(model).stability
        usable = [n for n, x in methods.items() if x.kind in SIMULATED]
        method = next((n for n in usable if not methods[n].approximates), usable[0] if usable else None)
    m = _method(model, method)
    if m.kind not in SIMULATED:
        usable = [n for n, x in _model(model).stability.items() if x.kind in SIMULATED]
        raise ValueError(f"method {m.name} of {model} is a {m.kind} test with no state to simulate; use "
                         + (", ".join(usable) or "another model"))
    if input is not None and input not in INPUTS:
        raise ValueError(f"input = {input!r} must be one of {', '.join(INPUTS)}")
    amplitude, disturbance = (_finite(k, v, LARGEST_INPUT) for k, v in (("amplitude", amplitude),
                                                                          ("disturbance", disturbance)))
    forced = input is not None or disturbance != 0.0
    if forced and not m.forcing:
        with_io = [n for n, x in _model(model).stability.items() if x.kind in SIMULATED and x.forcing]
        raise ValueError(f"method {m.name} of {model} declares no input (desired force, disturbance); "
                         + (f"use method {', '.join(with_io)}" if with_io else "only the free response from --offset"))
    if disturbance != 0.0 and m.forcing and all(o.name != "bd" for o in _function(model, m.forcing).outputs):
        raise ValueError(f"method {m.name} of {model} declares no disturbance input (only the desired force)")
    if not 1 <= inside <= 1000:
        raise ValueError(f"inside = {inside!r} must be between 1 and 1000")
    spec = _method_spec(model, m)
    call = _call(model, spec, params)
    values = _checked(model, spec, call.values())
    fn = _function(model, m.function)
    out = runtime.call(model, fn, "python", {k: values[k] for k in fn.input_names}, flatten=False)
    mats = [np.asarray(out[o.name], dtype=float) for o in fn.outputs]
    names = state_names(fn.outputs[0].description, mats[0].shape[0])
    x0 = np.zeros(len(names))
    offset = dict(offset) if offset else ({} if forced else {names[0]: 1.0})
    for key, value in offset.items():
        if key not in names:
            raise ValueError(f"offset: unknown state {key!r} of {model} method {m.name}; states: {', '.join(names)}")
        x0[names.index(key)] = _finite(f"offset {key}", value)
    if duration is not None and not (math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration = {duration!r} must be positive and finite")
    if not 4 <= steps <= 1000:
        raise ValueError(f"steps = {steps!r} must be between 4 and 1000")
    io = _io(model, m, values, call)
    decided = _decided(model, m, values)
    rate = _root_rate(call) if not m.discrete else 1.0
    dimensional = call.dimensional is not None and call.rate is not None and not m.discrete
    time_unit = "s" if dimensional else ("samples" if m.discrete else "1")
    period = float(values.get(m.period, 1.0)) if m.discrete and m.period else 1.0
    unit = io["unit"] if io else 1.0
    level = amplitude / unit if input == "step" else 0.0
    slope = amplitude / unit / (rate if dimensional else 1.0) if input == "ramp" else 0.0
    n = len(names)
    zero = np.zeros(n)
    b_f, b_d = (io.get("bF", zero), io.get("bd", zero)) if io else (zero, zero)
    sample_t, fine = None, None
    if m.discrete:
        radius = decided["spectral_radius"]
        root = math.log(radius) / period if radius > 0 else -math.inf
        samples = int(duration / period) if duration else int(min(max(SETTLE / max(abs(root) * period, 1e-9), 40),
                                                                   20000))
        taus, flow = [], io.get("flow") if io else None
        acting = flow is not None and "flow_act" in io
        through = None
        if acting:
            columns = [np.column_stack([io[g].ravel(), io.get("gd", np.zeros_like(io["g"])).ravel()])
                       for g in ("g", "g_act")]
            through = responses.HeldPeriod((flow, io["flow_act"]), columns, int(round(float(io["act"][0]))),
                                           int(round(period)), inside)
        if input == "ramp" and period > 1 and (through is None or "exit" not in io):
            raise ValueError(f"method {m.name} of {model} spans {period:g} samples: a ramp of the desired force "
                             "inside its period needs the flows of its samples and their exit (use --input step)")
        ramp = through.ramp_column(io["exit"]) if input == "ramp" and period > 1 else zero
        gamma = responses.disturbance_step(flow, b_d) if flow is not None and not acting else b_d
        g0, g1 = b_f * level + gamma * disturbance / unit + ramp * slope, b_f * slope * period
        z = responses.map_response(mats[0], x0, max(samples, 2), (g0, g1))
        t = period * np.arange(z.shape[0], dtype=float)
        singular, weight = mats[0] - np.eye(n), np.eye(n)
        error = 0.0
        if flow is not None and inside > 1:
            sample_t = t
            if acting:
                t_fine, fine = responses.period_inside((flow, io["flow_act"]), columns, io["entry"], through.act,
                                                       through.period, z, (level, disturbance / unit), inside,
                                                       slope)
                names = state_names(next(o.description for o in _function(model, m.forcing).outputs
                                         if o.name == "flow"), fine.shape[1])
            else:
                t_fine, fine = responses.inside_response(flow, b_d, disturbance / unit, z, inside)
                t_fine = t_fine * period
    else:
        root = decided["abscissa"]
        omega = max((abs(im) for re_, im in decided["roots"] if re_ >= root - 1e-9 * (1 + abs(root))), default=0.0)
        taus = [float(values[d]) for d in m.delays]
        natural = max(SETTLE / max(abs(root), 1e-12), 20 * 2 * math.pi / omega if omega else 0.0,
                      10 * max(taus, default=0.0))
        span = duration * rate if duration and dimensional else (duration or natural)
        g0, g1 = b_f * level + b_d * disturbance / unit, b_f * slope
        late = io.get("bFT") if io else None
        if m.delayed:
            delayed = None if late is None else (late * level, late * slope, taus[0])
            t, z, error = responses.delay_response(mats[0], mats[1:], taus, x0, span, steps, (g0, g1), delayed)
            if late is not None:
                g0, g1 = g0 + late * (level - slope * taus[0]), g1 + late * slope
            error /= max(float(np.abs(z).max()), 1e-300)
            singular = sum(mats)
            weight = np.eye(n) + sum(a * tau for a, tau in zip(mats[1:], taus))
        else:
            t, z = responses.flow_response(mats[0], x0, span, 2000, (g0, g1))
            singular, weight = mats[0], np.eye(n)
            error = 0.0
        if dimensional:
            t = t / rate
            root *= rate
    p0, p1 = _particular(singular, weight, g0, g1) if forced else (zero, zero)
    moving = p1 * (t[:, None] * (rate if dimensional else 1.0) / (period if m.discrete else 1.0))
    free = z - p0 - moving
    start = x0 - p0
    history = start + (sum(a @ start * tau for a, tau in zip(mats[1:], taus)) if m.delayed and not m.discrete
                       else 0.0)
    rest = _constant_part(singular, weight, history)
    fitted = responses.fitted_rate(t, free - rest)
    force = equilibrium = None
    if io:
        states = fine if fine is not None else z
        force = states @ io["cF"] * unit
        if input != "ramp" and np.linalg.matrix_rank(singular) == n:
            equilibrium = float(io["cF"] @ p0 * unit)
    if fine is not None:
        t, z = t_fine, fine
    return Simulation(model, m.name, m.kind, t, names, z, time_unit, fitted, root, error,
                      {k: float(v) for k, v in offset.items()},
                      {**(call.dimensional or {}), **values} if call.dimensional is not None else values,
                      force, io["label"] if io else "", {"input": input, "amplitude": amplitude,
                                                         "disturbance": disturbance} if io else None,
                      sample_t, equilibrium)
