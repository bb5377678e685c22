"""Time responses of linear closed loops, knowing no model: the retarded delay system

    x'(t) = A0 x(t) + Σ_i A_i x(t − τ_i),   x(θ) = x0 for θ ≤ 0,

by the method of steps on a grid h = τ_min / steps, and the map z_{j+1} = Φ z_j of a
sampled loop. On each step the delayed term w(s) = Σ_i A_i x(t_j + s − τ_i) is a cubic
in s (the cubic Hermite interpolant of the computed past from its values and the
derivatives x' = A0 x + Σ A_i x(· − τ_i), evaluated at four points of the step), and
x' = A0 x + w(s) is solved exactly over the step by one matrix exponential of the
augmented chain (x, w, w', w'', w''') (Van Loan). The only error is that of the Hermite
interpolation of the past, O(h⁴) globally on a bounded time range; :func:`delay_response`
estimates it by a second run with half the step (the difference of the two runs over 15,
Richardson for a fourth-order method, is the estimate reported for the finer run). An
affine input b0 + b1 t (a step or ramp of the desired force, a constant disturbance) is
added to the delayed term: still a cubic on every step, so the chain stays exact.

The forced exponential :func:`flow_response`, the map with inputs :func:`map_response`
and the motion between the samples of a sampled loop :func:`inside_response` (of an
act-and-wait loop over its period, :func:`period_inside`) are exact up to rounding.

The decay rate is read from a response by :func:`fitted_rate`: a least-squares line
through the logarithms of the largest ‖x‖ in equal windows of the last half."""
from __future__ import annotations

import math

import numpy as np
from scipy.linalg import expm

WINDOWS = 8
"""Windows of the last half of a response whose maxima :func:`fitted_rate` fits."""
MAX_BLOCKS = 2000
"""Most delay intervals τ_min of one run: a longer duration is cut to this many."""


def _augmented(a0: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """(Φ, Γ) with x(t + h) = Φ x(t) + Γ (w, w', w'', w''')(t) for x' = A0 x + w, w a cubic."""
    n = a0.shape[0]
    m = np.zeros((5 * n, 5 * n))
    m[:n, :n] = a0
    for k in range(4):
        m[k * n:(k + 1) * n, (k + 1) * n:(k + 2) * n] = np.eye(n)
    e = expm(m * h)
    return e[:n, :n], e[:n, n:]


def _hermite(xs: np.ndarray, ds: np.ndarray, h: float, x0: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The cubic Hermite interpolant of the computed past at the times ``t`` (x0 before 0);
    ``xs[j]``, ``ds[j]`` are x and its right derivative at j h."""
    out = np.empty((t.size, x0.size))
    past = t <= 0
    out[past] = x0
    if (~past).any():
        tt = t[~past]
        i = np.minimum(np.floor(tt / h).astype(int), xs.shape[0] - 2)
        u = (tt - i * h) / h
        h00, h10 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u
        h01, h11 = -2 * u**3 + 3 * u**2, u**3 - u**2
        out[~past] = (h00[:, None] * xs[i] + h10[:, None] * h * ds[i] + h01[:, None] * xs[i + 1]
                      + h11[:, None] * h * ds[i + 1])
    return out


NODE_WEIGHTS = np.array([[2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2]
                         for u in np.arange(4) / 3.0])
"""The cubic Hermite basis (x_i, h x_i', x_{i+1}, h x_{i+1}') at the four nodes of a step."""


def _delayed(xs, ds, h, x0, j0, per_block, a, tau, lags, t) -> np.ndarray:
    """A_i x(t − τ_i) at the nodes ``t`` (per_block × 4) of a block starting at step j0:
    for a delay of ``lags`` whole steps from the grid values directly, else by :func:`_hermite`."""
    if lags and j0 >= lags:
        lo = j0 - lags
        parts = (xs[lo:lo + per_block], h * ds[lo:lo + per_block], xs[lo + 1:lo + per_block + 1],
                 h * ds[lo + 1:lo + per_block + 1])
        values = np.einsum("qk,kin->iqn", NODE_WEIGHTS, np.stack(parts))
    else:
        n = x0.size
        values = _hermite(xs[:j0 + 2], ds[:j0 + 2], h, x0, (t - tau).reshape(-1)).reshape(per_block, 4, n)
    return values @ a.T


def _run(a0, mats, taus, x0, h: float, steps: int, per_block: int, forcing=None) -> np.ndarray:
    """The state at t = 0, h, …, steps·h, a block of ``per_block`` steps (h · per_block
    = τ_min) at a time: inside a block every delayed argument lies in the computed past,
    so its delayed terms are evaluated at once and the block is summed as
    x_j = Φ^j x_0 + Σ_{i<j} Φ^{j−1−i} Γ g_i. ``forcing`` (b0, b1) adds b0 + b1 t for
    t ≥ 0 to the right side (an affine term is a cubic: exact in the chain)."""
    n = a0.shape[0]
    b0, b1 = _affine(forcing, n)
    phi, gamma = _augmented(a0, h)
    nodes = h * np.arange(4) / 3.0
    to_derivatives = np.diag([1.0, 1.0, 2.0, 6.0]) @ np.linalg.inv(np.vander(nodes, 4, increasing=True))
    powers = np.empty((per_block + 1, n, n))
    powers[0] = np.eye(n)
    for k in range(per_block):
        powers[k + 1] = phi @ powers[k]
    lag = np.arange(per_block)[:, None] - np.arange(per_block)[None, :]
    toeplitz = np.where((lag >= 0)[:, :, None, None], powers[np.clip(lag, 0, None)], 0.0)
    blocks = -(-steps // per_block)
    total = blocks * per_block
    xs = np.zeros((total + 1, n))
    ds = np.zeros((total + 1, n))
    xs[0] = x0
    ds[0] = a0 @ x0 + sum(a @ x0 for a in mats) + b0
    local = h * np.arange(per_block)
    ratios = [tau / h for tau in taus]
    aligned = [round(r) if abs(r - round(r)) < 1e-9 * r else 0 for r in ratios]
    for b in range(blocks):
        j0 = b * per_block
        t = (j0 * h + local)[:, None] + nodes[None, :]
        known = slice(0, j0 + 2)
        w = sum(_delayed(xs, ds, h, x0, j0, per_block, a, tau, lags, t) for a, tau, lags in zip(mats, taus, aligned))
        w = w + b0 + t[:, :, None] * b1
        g = np.einsum("kq,iqn->ikn", to_derivatives, w).reshape(per_block, 4 * n)
        y = g @ gamma.T
        xs[j0 + 1:j0 + per_block + 1] = (powers[1:] @ xs[j0] + np.einsum("jiab,ib->ja", toeplitz, y))
        ends = (j0 + 1 + np.arange(per_block)) * h
        delayed = sum((xs[j0 + 1 - lags:j0 + per_block + 1 - lags] if lags and j0 + 1 >= lags else
                       _hermite(xs[known], ds[known], h, x0, ends - tau)) @ a.T
                      for a, tau, lags in zip(mats, taus, aligned))
        ds[j0 + 1:j0 + per_block + 1] = xs[j0 + 1:j0 + per_block + 1] @ a0.T + delayed + b0 + ends[:, None] * b1
    return xs[:steps + 1]


def delay_response(a0, mats, taus, x0, duration: float, steps: int = 24,
                   forcing=None, delayed=None, estimate: bool = True) -> tuple[np.ndarray, np.ndarray, float]:
    """(t, x, error): the response of the delay system from the constant history ``x0``
    on t = 0, h, … ≤ ``duration`` with h = min τ / ``steps``, and the estimated largest
    error of any state (the run with h/2 against this one, over 15; without ``estimate``
    NaN, the run with h not made: x is the same); ``forcing``
    (b0, b1): the term b0 + b1 t added to the right side for t ≥ 0; ``delayed``
    (c0, c1, T): c0 + c1 (t − T) added for t ≥ T, T a whole number of steps h (an input
    under a delay, zero before 0): by superposition the response to it from zero history,
    shifted by T (a linear time-invariant loop), so the order of the method is kept."""
    a0 = np.asarray(a0, dtype=float)
    mats = [np.asarray(a, dtype=float) for a in mats]
    x0 = np.asarray(x0, dtype=float)
    h = float(min(taus)) / steps
    count = min(int(math.ceil(duration / h - 1e-9)), MAX_BLOCKS * steps)
    if delayed is not None and abs(delayed[2] / h - round(delayed[2] / h)) > 1e-9 * max(delayed[2] / h, 1.0):
        raise ValueError(f"the input delay {delayed[2]!r} is not a whole number of steps h = {h!r}")
    runs = {2: _run(a0, mats, taus, x0, h / 2, 2 * count, 2 * steps, forcing)}
    if estimate:
        runs[1] = _run(a0, mats, taus, x0, h, count, steps, forcing)
    if delayed is not None:
        shift = int(round(delayed[2] / h))
        for factor, run in runs.items():
            late = run.shape[0] - shift * factor
            if late > 0:
                run[shift * factor:] += _run(a0, mats, taus, np.zeros_like(x0), h / factor, late - 1,
                                             steps * factor, delayed[:2])
    fine = runs[2]
    error = float(np.abs(fine[::2] - runs[1]).max()) / 15.0 if estimate else math.nan
    return h * np.arange(count + 1), fine[::2], error


def map_response(phi, z0, samples: int, forcing=None) -> np.ndarray:
    """z_0, …, z_samples of z_{j+1} = Φ z_j (+ g0 + g1 j with ``forcing`` (g0, g1))."""
    phi = np.asarray(phi, dtype=float)
    g0, g1 = _affine(forcing, phi.shape[0])
    out = np.zeros((samples + 1, phi.shape[0]))
    out[0] = z0
    for j in range(samples):
        out[j + 1] = phi @ out[j] + g0 + g1 * j
    return out


def flow_response(a, x0, span: float, points: int, forcing=None) -> tuple[np.ndarray, np.ndarray]:
    """(t, x) of x' = A x + b0 + b1 t on ``points`` equal steps of [0, span], exactly: the
    matrix exponential of the chain (x, σ1, σ0) with σ1' = σ0 = 1 (σ1 = t) over one step."""
    a = np.asarray(a, dtype=float)
    n = a.shape[0]
    b0, b1 = _affine(forcing, n)
    m = np.zeros((n + 2, n + 2))
    m[:n, :n], m[:n, n], m[:n, n + 1], m[n, n + 1] = a, b1, b0, 1.0
    t = np.linspace(0.0, span, points + 1)
    z = map_response(expm(m * (t[1] - t[0])), np.concatenate([x0, [0.0, 1.0]]), points)
    return t, z[:, :n]


def _affine(forcing, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The pair (constant, slope) of an affine input term ``forcing``; zeros of size n for None."""
    if forcing is None:
        return np.zeros(n), np.zeros(n)
    constant, slope = forcing
    return np.asarray(constant, dtype=float), np.asarray(slope, dtype=float)


def _with_input(flow: np.ndarray, columns) -> np.ndarray:
    """[[F, G], [0, 0]]: the system z' = F z + G u with the constant inputs u as the last
    states (``columns`` G: one column, or one per input)."""
    n = flow.shape[0]
    g = np.reshape(np.asarray(columns, dtype=float), (n, -1))
    m = np.zeros((n + g.shape[1], n + g.shape[1]))
    m[:n, :n], m[:n, n:] = flow, g
    return m


def disturbance_step(flow, column) -> np.ndarray:
    """∫_0^1 e^{F (1 − s)} ds g: the state a constant input d = 1 entering z' = F z + g d
    adds over one unit of time (the exponential of the augmented [[F, g], [0, 0]])."""
    flow = np.asarray(flow, dtype=float)
    return expm(_with_input(flow, column))[:flow.shape[0], -1]


def inside_response(flow, column, d: float, z: np.ndarray, inside: int) -> tuple[np.ndarray, np.ndarray]:
    """(t, x): the motion between the samples z_0, …, z_N of a sampled loop, the exact
    flow z(j + s) = e^{F s} z_j + ∫_0^s e^{F (s − σ)} dσ g d (time in samples; the held
    rows of F zero, so they keep the held values) at ``inside`` equal points of every
    sample, the samples themselves included (the held values jump at the sample)."""
    flow = np.asarray(flow, dtype=float)
    n = flow.shape[0]
    m = _with_input(flow, column)
    steps = np.stack([expm(m * s) for s in np.arange(inside) / inside])
    start = np.concatenate([z[:-1], np.full((z.shape[0] - 1, 1), float(d))], axis=1)
    inner = np.einsum("kab,jb->jka", steps, start)[:, :, :n].reshape(-1, n)
    t = np.concatenate([(np.arange(z.shape[0] - 1)[:, None] + np.arange(inside)[None, :] / inside).ravel(),
                        [z.shape[0] - 1.0]])
    return t, np.vstack([inner, z[-1:]])


class HeldPeriod:
    """One period of ``period`` samples of a sampled loop whose flow switches (act-and-wait):
    in sample i the exact flow y' = F y + G u with (F, G) = ``flows[1]``, ``columns[1]`` in
    the acting sample i = ``act`` and ``flows[0]``, ``columns[0]`` in the others, u the
    inputs held over the sample (time in samples), the first of them growing by ``slope``
    from one sample to the next (a ramp of the desired force held at every sample): one
    exponential of [[F, G], [0, 0]] per kind of sample, over the sample and at ``inside``
    equal points of it."""

    def __init__(self, flows, columns, act: int, period: int, inside: int = 1):
        mats = [_with_input(np.asarray(f, dtype=float), c) for f, c in zip(flows, columns)]
        self.n = np.asarray(flows[0]).shape[0]
        self.act, self.period = act, period
        self.fractions = np.arange(inside) / inside
        self.steps = [np.stack([expm(m * s) for s in self.fractions]) for m in mats]
        self.ends = [expm(m) for m in mats]

    def run(self, y: np.ndarray, held, slope: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """(rows, end): y at the ``inside`` points of every sample of the period from y with the
        inputs ``held`` in its first sample, and y at the period's end."""
        state = np.concatenate([np.asarray(y, dtype=float), np.atleast_1d(np.asarray(held, dtype=float))])
        rows = []
        for i in range(self.period):
            k = 1 if i == self.act else 0
            rows.append((self.steps[k] @ state)[:, :self.n])
            state = self.ends[k] @ state
            state[self.n] += slope
        return np.vstack(rows), state[:self.n]

    def ramp_column(self, exit_map) -> np.ndarray:
        """The column r of the period map z(K) = Φ z(0) + bF w(0) + r s for the held ramp
        w(i) = w(0) + s i (zero state and w(0) = 0, s = 1, the other inputs zero), by the
        flows (no cancellation as the flow slows: the sum Σ_{i<K} i A^{K−1−i} e_i B is
        composed sample by sample), in the map's state by ``exit_map`` (the map's state from
        the flow's at the period's end)."""
        inputs = self.ends[0].shape[0] - self.n
        _, end = self.run(np.zeros(self.n), np.zeros(inputs), 1.0)
        return np.asarray(exit_map, dtype=float) @ end


def period_inside(flows, columns, entry, act: int, period: int, z: np.ndarray, held,
                  inside: int, slope: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """(t, y): the motion inside the ``period`` samples of each step z_h → z_{h+1} of a map
    over a period (an act-and-wait loop), time in samples: from y = ``entry`` z_h, the
    :class:`HeldPeriod` of the flows with the inputs ``held`` at t = 0 (the first growing by
    ``slope`` per sample), at ``inside`` equal points of every sample; the last point is
    ``entry`` z_N."""
    through = HeldPeriod(flows, columns, act, period, inside)
    entry = np.asarray(entry, dtype=float)
    held = np.atleast_1d(np.asarray(held, dtype=float)).copy()
    first = held[0]
    times, rows = [], []
    for h in range(z.shape[0] - 1):
        held[0] = first + slope * h * period
        inner, _ = through.run(entry @ z[h], held, slope)
        rows.append(inner)
        times.append((h * period + np.arange(period)[:, None] + through.fractions[None, :]).ravel())
    rows.append((entry @ z[-1])[None, :])
    times.append(np.array([float((z.shape[0] - 1) * period)]))
    return np.concatenate(times), np.vstack(rows)


def fitted_rate(t: np.ndarray, x: np.ndarray) -> float:
    """The growth rate (negative: decay) of ‖x(t)‖: the slope of a least-squares line
    through log max ‖x‖ over :data:`WINDOWS` equal windows of the last half of ``t``
    (NaN where the response vanished)."""
    norm = np.linalg.norm(x, axis=1)
    half = t >= t[-1] / 2
    tt, nn = t[half], norm[half]
    edges = np.linspace(tt[0], tt[-1], WINDOWS + 1)
    centres, peaks = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        inside = (tt >= lo) & (tt <= hi)
        if inside.any() and nn[inside].max() > 0:
            k = np.argmax(nn[inside])
            centres.append(tt[inside][k])
            peaks.append(math.log(nn[inside][k]))
    if len(peaks) < 2:
        return math.nan
    return float(np.polyfit(centres, peaks, 1)[0])


def hold_response(a, b, d, x0, samples: int, *, period: int = 1, delay: int = 1, inside: int = 16,
                  history=None) -> tuple[np.ndarray, np.ndarray]:
    """(t, x): the sampled loop x' = A x + B u(t) with the zero-order hold
    u(t) = g(j) D x(j − delay) on [j, j + 1) (time in samples; g(j) = 1 for j a multiple
    of ``period``, else 0: the act-and-wait switching, ``period`` = 1 the continuous
    controller), from x(0) = ``x0`` and x(j) = ``history`` (default ``x0``) for j < 0,
    at ``inside`` equal points of every sample: the motion inside a sample is the exact
    flow with the held input, (x, u)(j + s) = e^{[[A, B], [0, 0]] s} (x(j), u_j)."""
    if delay < 1 or period < 1 or inside < 1:
        raise ValueError(f"delay, period and inside must be at least 1, got {delay}, {period}, {inside}")
    a, b, d = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (a, b, d))
    b = b.reshape(a.shape[0], -1)
    n, m = b.shape
    flow = np.zeros((n + m, n + m))
    flow[:n, :n], flow[:n, n:] = a, b
    steps = np.stack([expm(flow * s) for s in np.arange(1, inside + 1) / inside])
    past = [np.asarray(x0 if history is None else history, dtype=float)] * delay
    x = np.asarray(x0, dtype=float)
    out = np.empty((samples * inside + 1, n))
    out[0] = x
    for j in range(samples):
        u = d @ past[-delay] if j % period == 0 else np.zeros(m)
        inner = steps @ np.concatenate([x, u])
        out[j * inside + 1:(j + 1) * inside + 1] = inner[:, :n]
        past.append(x)
        past = past[-delay:]
        x = inner[-1, :n]
    return np.arange(samples * inside + 1) / inside, out
