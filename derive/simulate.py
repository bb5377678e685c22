"""The time response of a model's closed loop at run time, from its own declarations:
the matrices its stability method's generated function returns (the manifest says which
kind: ``delay`` → x' = A0 x + Σ A_i x(t − τ_i) by the method of steps of
:mod:`derive.responses`; ``eigenvalues`` → x' = A x exactly, by the matrix exponential;
``map`` → z_{j+1} = Φ z_j at the samples), started from an offset of the named states
(a constant history for a delay system). The response is the deviation from the
equilibrium: a step of the desired force (or a constant disturbance) moves the
equilibrium, and the deviation from the new one is exactly this free response from the
offset the step makes; a structural root at the origin (a singular A0 + Σ A_i, A, or
Φ − I) leaves a constant part, which is projected out (the spectral projection of the
history onto λ = 0) before the rate is fitted.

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
from scipy.linalg import expm

from . import files, responses, runtime
from .arguments import _call, _checked, _method_spec
from .lookup import _function, _method, _model
from .verdicts import _decided, _root_rate

SIMULATED = ("delay", "eigenvalues", "map")
"""Kinds of stability method whose generated function gives a state-space loop."""
SETTLE = 8.0
"""The default duration lets the rightmost mode change by e^SETTLE."""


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

    def to_dict(self) -> dict:
        return {"model": self.model, "method": self.method, "kind": self.kind, "time_unit": self.time_unit,
                "fitted_rate": self.fitted_rate, "root_rate": self.root_rate, "error": self.error,
                "offset": self.offset, "parameters": self.parameters, "points": int(self.t.size),
                "duration": float(self.t[-1]), "states": list(self.states)}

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
        writer.writerow([f"t [{self.time_unit}]", *self.states])
        for time, row in zip(self.t, self.x):
            writer.writerow([repr(float(time)), *(repr(float(v)) for v in row)])
        return out.getvalue()

    def write_csv(self, path, create_folders: bool = False) -> None:
        files.write_atomic(path, self.csv_text().encode(), create_folders)

    def write_png(self, path, shown: tuple[str, ...] = (), dpi: int = 150, create_folders: bool = False) -> None:
        """The response of the ``shown`` states (default: every one) and its fitted
        envelope, with both rates in the title (Matplotlib, imported here)."""
        try:
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure
        except ImportError:
            raise ValueError("writing a PNG needs matplotlib: pip install 'forcestab[generate]'") from None
        fig = Figure(figsize=(7.0, 4.6))
        FigureCanvasAgg(fig)
        ax = fig.add_subplot()
        style = "-" if self.kind != "map" else ".-"
        for name in shown or self.states:
            ax.plot(self.t, self.x[:, self.states.index(name)], style, linewidth=1.0, markersize=2, label=name)
        ax.set_xlabel(f"t [{self.time_unit}]")
        ax.set_ylabel("deviation from equilibrium")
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


def simulate(model: str, /, *, method: str | None = None, offset: dict | None = None, duration: float | None = None,
             steps: int = 8, **params) -> Simulation:
    """The response of the closed loop of ``model`` at one parameter point (see the module)."""
    if method is None:
        methods = _model(model).stability
        usable = [n for n, x in methods.items() if x.kind in SIMULATED]
        method = next((n for n in usable if not methods[n].approximates), usable[0] if usable else None)
    m = _method(model, method)
    if m.kind not in SIMULATED:
        usable = [n for n, x in _model(model).stability.items() if x.kind in SIMULATED]
        raise ValueError(f"method {m.name} of {model} is a {m.kind} test with no state to simulate; use "
                         + (", ".join(usable) or "another model"))
    spec = _method_spec(model, m)
    call = _call(model, spec, params)
    values = _checked(model, spec, call.values())
    fn = _function(model, m.function)
    out = runtime.call(model, fn, "python", {k: values[k] for k in fn.input_names}, flatten=False)
    mats = [np.asarray(out[o.name], dtype=float) for o in fn.outputs]
    names = state_names(fn.outputs[0].description, mats[0].shape[0])
    x0 = np.zeros(len(names))
    offset = dict(offset) if offset else {names[0]: 1.0}
    for key, value in offset.items():
        if key not in names:
            raise ValueError(f"offset: unknown state {key!r} of {model} method {m.name}; states: {', '.join(names)}")
        if not math.isfinite(float(value)):
            raise ValueError(f"offset {key} = {value!r} must be finite")
        x0[names.index(key)] = float(value)
    if duration is not None and not (math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration = {duration!r} must be positive and finite")
    if not 4 <= steps <= 1000:
        raise ValueError(f"steps = {steps!r} must be between 4 and 1000")
    decided = _decided(model, m, values)
    rate = _root_rate(call) if not m.discrete else 1.0
    dimensional = call.dimensional is not None and call.rate is not None and not m.discrete
    time_unit = "s" if dimensional else ("samples" if m.discrete else "1")
    period = float(values.get(m.period, 1.0)) if m.discrete and m.period else 1.0
    if m.discrete:
        radius = decided["spectral_radius"]
        root = math.log(radius) / period if radius > 0 else -math.inf
        samples = int(duration / period) if duration else int(min(max(SETTLE / max(abs(root) * period, 1e-9), 40),
                                                                   20000))
        z = responses.map_response(mats[0], x0, max(samples, 2))
        t = period * np.arange(z.shape[0], dtype=float)
        rest = _constant_part(mats[0] - np.eye(len(names)), np.eye(len(names)), x0)
        error = 0.0
    else:
        root = decided["abscissa"]
        omega = max((abs(im) for re_, im in decided["roots"] if re_ >= root - 1e-9 * (1 + abs(root))), default=0.0)
        taus = [float(values[d]) for d in m.delays]
        natural = max(SETTLE / max(abs(root), 1e-12), 20 * 2 * math.pi / omega if omega else 0.0,
                      10 * max(taus, default=0.0))
        span = duration * rate if duration and dimensional else (duration or natural)
        if m.delayed:
            t, z, error = responses.delay_response(mats[0], mats[1:], taus, x0, span, steps)
            error /= max(float(np.abs(z).max()), 1e-300)
            history = x0 + sum(a @ x0 * tau for a, tau in zip(mats[1:], taus))
            weight = np.eye(len(names)) + sum(a * tau for a, tau in zip(mats[1:], taus))
            rest = _constant_part(sum(mats), weight, history)
        else:
            t = np.linspace(0.0, span, 2001)
            step = expm(mats[0] * (t[1] - t[0]))
            z = responses.map_response(step, x0, t.size - 1)
            rest = _constant_part(mats[0], np.eye(len(names)), x0)
            error = 0.0
        if dimensional:
            t = t / rate
            root *= rate
    fitted = responses.fitted_rate(t, z - rest)
    return Simulation(model, m.name, m.kind, t, names, z, time_unit, fitted, root, error,
                      {k: float(v) for k, v in offset.items()},
                      {**(call.dimensional or {}), **values} if call.dimensional is not None else values)
