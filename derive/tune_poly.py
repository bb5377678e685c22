"""The optimum gain of a polynomial loop p(λ; g) = D(λ) + g N(λ), at run time, as a
value: the g in [lo, hi] with the smallest spectral abscissa max Re λ (a characteristic
polynomial in s) or spectral radius max |λ| (in z), found among a candidate set that is
complete for such loops, each candidate solved by Newton on its own defining equations.

The measure f(g) = max_k v(λ_k(g)) (v = Re λ, or |λ|) is the maximum of the branches of
the roots, analytic in g wherever the roots are simple. Its minimum over [lo, hi] is
therefore at

* an end of the range (``end``);
* a gain with a multiple root (``multiple root``): λ a root of W = D'N − DN' (p = p' = 0
  with g = −D/N eliminated), g = −D(λ)/N(λ) real in range;
* a gain where two distinct branches share the top value without meeting (``level``: a
  real root level with a pair, two pairs, or in z two real roots ±r): Newton on p(λ_a) = 0,
  p(λ_b) = 0, v(λ_a) = v(λ_b) in (g, λ_a, λ_b) (three or four real unknowns, two for ±r);
* a smooth stationary point of the top branch (``stationary``): dv/dg = 0 with
  dλ/dg = −N(λ)/p'(λ), solved by bracketing on g;
* in z, a gain with a root at the origin (|λ| has a kink there).

The multiple roots are the roots of one polynomial and are complete. The level and
stationary gains are found by tracking every root over a grid of gains that holds the
multiple-root gains as nodes (so the branches are analytic between nodes): between two
nodes the roots are matched by their first-order predictions (each must be the other's
nearest, by a factor four, else the interval is halved), a change of the top branch's
identity brackets a level gain, and the cubic Hermite interpolants (values and slopes at
both nodes) of the top branch and of its difference to every other branch guard what a
node pair could hide: an interval whose interpolant dips to a level or turns is halved
(to :data:`MAX_DEPTH` halvings). The enumeration is complete where those interpolants
resolve the branches; what is left unresolved at the depth limit is counted, and the
optimum is checked against the minimum over all nodes. Knows no model."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

EPS = float(np.finfo(float).eps)
NODES = 257
"""Equidistant nodes of the tracking grid before refinement."""
MAX_DEPTH = 30
"""Most halvings of one interval of the tracking grid."""
NEWTON_STEPS = 60
CLUSTER = 1e-4
"""Computed roots this near (relative) a solved root are taken for it (:meth:`Loop.measure`)."""
SEPARATION = 4.0
"""A predicted root must be this many times nearer its match than any other root."""


@dataclass(frozen=True)
class Candidate:
    """A candidate gain, the measure f there, its ``kind``, the roots that set it and the
    estimated rounding error of the gain and of the measure."""

    gain: float
    measure: float
    kind: str
    roots: tuple
    gain_error: float
    measure_error: float


@dataclass(frozen=True)
class Optimum:
    """The ``best`` candidate, every candidate found, the tracking grid's node count, the
    intervals left unresolved at the depth limit and the smallest measure over the nodes."""

    best: Candidate
    candidates: tuple
    nodes: int
    unresolved: int
    node_minimum: float


class Branches:
    """What :func:`level` needs of a characteristic function besides p, dp, dg and scale: the
    measure's branch value v of a root λ, Re λ, or |λ| for a map (``discrete``)."""

    discrete: bool

    def value(self, lam):
        return np.abs(lam) if self.discrete else np.real(lam)


class Loop(Branches):
    """p(λ; g) = D(λ) + g N(λ) (coefficients highest first) and the measure's branch value v."""

    def __init__(self, D, N, discrete: bool):
        size = max(len(D), len(N))
        self.D = np.concatenate([np.zeros(size - len(D)), np.asarray(D, float)])
        self.N = np.concatenate([np.zeros(size - len(N)), np.asarray(N, float)])
        self.dD, self.dN = np.polyder(self.D), np.polyder(self.N)
        self.discrete = discrete

    def coefficients(self, g: float) -> np.ndarray:
        return self.D + g * self.N

    def p(self, lam, g):
        return np.polyval(self.D, lam) + g * np.polyval(self.N, lam)

    def dp(self, lam, g):
        return np.polyval(self.dD, lam) + g * np.polyval(self.dN, lam)

    def dg(self, lam, g):
        """∂p/∂g = N(λ)."""
        return np.polyval(self.N, lam)

    def scale(self, lam, g) -> float:
        """The size of the terms of p(λ; g): its rounding is about EPS times this."""
        return float(np.polyval(np.abs(self.D) + abs(g) * np.abs(self.N), abs(lam)))

    def slope(self, lam, g):
        """dv/dg along the branch through the simple root λ."""
        rate = -np.polyval(self.N, lam) / self.dp(lam, g)
        if not self.discrete:
            return np.real(rate)
        return np.real(np.conj(lam) * rate) / np.maximum(np.abs(lam), 1e-300)

    def polished(self, lam, g, steps: int = 4) -> np.ndarray:
        """The roots ``lam`` (an array) after Newton steps on p(·; g), real roots kept real,
        each root's step kept only while it lowers its residual."""
        best = np.array(lam, complex, ndmin=1)
        real = best.imag == 0
        residual = np.abs(self.p(best, g))
        for _ in range(steps):
            with np.errstate(all="ignore"):  # a step to infinity is not kept
                step = best - self.p(best, g) / self.dp(best, g)
                step = np.where(real, step.real + 0j, step)
                r = np.abs(self.p(step, g))
            better = r < residual
            if not better.any():
                break
            best, residual = np.where(better, step, best), np.where(better, r, residual)
        return best

    def modes(self, g: float, roots=None) -> np.ndarray:
        """The roots at g with a pair counted once (its root with Im > 0), polished.
        Real roots of the companion matrix come with a zero imaginary part."""
        roots = np.roots(self.coefficients(g)) if roots is None else roots
        return self.polished(roots[roots.imag >= 0], g)

    def measure(self, g: float, known=()) -> float:
        """f(g), with the ``known`` roots (solved elsewhere, e.g. a multiple root) replacing
        the computed roots within :data:`CLUSTER` of them (a k-fold root is computed to
        about EPS^(1/k))."""
        known = [complex(z) for z in known]
        found = [z for z in self.modes(g)
                 if all(min(abs(z - k), abs(z - np.conj(k))) > CLUSTER * max(1.0, abs(k)) for k in known)]
        return float(max(self.value(np.array(found + known, complex))))


@dataclass
class _Node:
    g: float
    modes: np.ndarray
    values: np.ndarray
    slopes: np.ndarray
    rates: np.ndarray

    @property
    def top(self) -> int:
        return int(np.argmax(self.values))


def _nodes(loop: Loop, gains) -> list[_Node]:
    """The tracking nodes at ``gains``: every root from the companion matrices at once
    (eigenvalues of a stack), polished together."""
    gains = np.asarray(gains, float)
    coeffs = loop.D[None, :] + gains[:, None] * loop.N[None, :]
    n = coeffs.shape[1] - 1
    companion = np.zeros((gains.size, n, n))
    companion[:, 0, :] = -coeffs[:, 1:] / coeffs[:, :1]
    companion[:, np.arange(1, n), np.arange(n - 1)] = 1.0
    roots = loop.polished(np.linalg.eigvals(companion), gains[:, None]) if n else np.zeros((gains.size, 0))
    with np.errstate(divide="ignore", invalid="ignore"):
        rates = -np.polyval(loop.N, roots) / loop.dp(roots, gains[:, None])
        slopes = loop.slope(roots, gains[:, None])
    nodes = []
    for g, row, rate, slope in zip(gains, roots, rates, slopes):
        upper = row.imag >= 0
        nodes.append(_Node(float(g), row[upper], np.asarray(loop.value(row[upper]), float), slope[upper], rate[upper]))
    return nodes


def _predicted_match(loop: Loop, source: _Node, target: _Node) -> np.ndarray | None:
    """For each mode of ``source`` the nearest mode of ``target`` (of the same kind, real or
    pair) to its first-order prediction, or None where that is not :data:`SEPARATION`
    times nearer than the next."""
    predicted = source.modes + (target.g - source.g) * source.rates
    distance = np.abs(predicted[:, None] - target.modes[None, :])
    distance[(source.modes.imag == 0)[:, None] != (target.modes.imag == 0)[None, :]] = np.inf
    if not np.all(np.isfinite(predicted)):
        return None
    if distance.shape[1] > 1:
        two = np.sort(distance, axis=1)[:, :2]
        if not np.all(SEPARATION * two[:, 0] < two[:, 1]):
            return None
    return np.argmin(distance, axis=1)


def _matched(loop: Loop, left: _Node, right: _Node) -> np.ndarray | None:
    """For each mode of ``left`` the index of the same branch at ``right``, or None where the
    first-order predictions do not identify the branches unambiguously both ways (or the
    counts of real roots and pairs differ: the branches met in between)."""
    if len(left.modes) != len(right.modes) or \
            np.count_nonzero(left.modes.imag == 0) != np.count_nonzero(right.modes.imag == 0):
        return None
    forward = _predicted_match(loop, left, right)
    backward = _predicted_match(loop, right, left) if forward is not None else None
    if forward is None or backward is None or not np.array_equal(backward[forward], np.arange(len(forward))):
        return None
    return forward


_T = np.linspace(0.0, 1.0, 17)
_HERMITE = np.array([2 * _T**3 - 3 * _T**2 + 1, _T**3 - 2 * _T**2 + _T, -2 * _T**3 + 3 * _T**2, _T**3 - _T**2])
_S = np.linspace(0.0, 1.0, 33)[1:-1]
_HERMITE_SLOPE = np.array([6 * _S**2 - 6 * _S, 3 * _S**2 - 4 * _S + 1, 3 * _S**2 - 2 * _S])


def _hermite(y0, y1, d0, d1, h):
    """The cubic Hermite interpolant on [0, h] of values y and slopes d, at 17 equidistant points."""
    return y0 * _HERMITE[0] + h * d0 * _HERMITE[1] + y1 * _HERMITE[2] + h * d1 * _HERMITE[3]


def _continued(loop: Loop, z: complex, g0: float, g: float) -> complex:
    """The branch through the root z at g0 continued to the gain g (predictor, then Newton)."""
    rate = -np.polyval(loop.N, z) / loop.dp(z, g0)
    guess = z + (g - g0) * rate
    if z.imag == 0:
        guess = complex(guess.real, 0.0)
    return complex(loop.polished(guess, g, steps=NEWTON_STEPS)[0])


def level(loop, a: complex, b: complex, g0: float):
    """Newton on p(λ_a; g) = 0, p(λ_b; g) = 0, v(λ_a) = v(λ_b) from the branches a, b at g0:
    (g, λ_a, λ_b, gain error, measure error), or None where it does not converge. A real
    root keeps one unknown, a pair two (σ, ω). ``loop`` is a :class:`Loop` or any
    characteristic function with its ``p``, ``dp`` (∂/∂λ), ``dg`` (∂/∂g), ``value``,
    ``scale`` (the size of the terms of p) and ``discrete``."""
    real_a, real_b = a.imag == 0, b.imag == 0
    x = np.array([g0, a.real] + ([] if real_a else [a.imag]) + [b.real] + ([] if real_b else [b.imag]), float)
    split = 2 if real_a else 3

    def unpack(x):
        la = complex(x[1], 0.0 if real_a else x[2])
        lb = complex(x[split], 0.0 if real_b else x[split + 1])
        return x[0], la, lb

    def parts(value, real):
        return [value.real] if real else [value.real, value.imag]

    def gradient(lam, real):
        if not loop.discrete:
            return [1.0] if real else [1.0, 0.0]
        r = max(abs(lam), 1e-300)
        return [math.copysign(1.0, lam.real)] if real else [lam.real / r, lam.imag / r]

    def system(x):
        g, la, lb = unpack(x)
        F = parts(loop.p(la, g), real_a) + parts(loop.p(lb, g), real_b) + [float(loop.value(la) - loop.value(lb))]
        J = np.zeros((len(x), len(x)))
        row = 0
        for lam, real, col in ((la, real_a, 1), (lb, real_b, split)):
            n_lam, d = loop.dg(lam, g), loop.dp(lam, g)
            if real:
                J[row, 0], J[row, col] = n_lam.real, d.real
                row += 1
            else:
                J[row:row + 2, 0] = [n_lam.real, n_lam.imag]
                J[row:row + 2, col:col + 2] = [[d.real, -d.imag], [d.imag, d.real]]
                row += 2
        ga, gb = gradient(la, real_a), gradient(lb, real_b)
        J[row, 1:1 + len(ga)] = ga
        J[row, split:split + len(gb)] = [-v for v in gb]
        return np.array(F), J

    for _ in range(NEWTON_STEPS):
        F, J = system(x)
        try:
            step = np.linalg.solve(J, -F)
        except np.linalg.LinAlgError:
            return None
        if not np.all(np.isfinite(step)):
            return None
        x = x + step
        if np.all(np.abs(step) <= 4 * EPS * np.maximum(np.abs(x), 1e-300)):
            break
    F, J = system(x)
    g, la, lb = unpack(x)
    sizes = [loop.scale(la, g)] * (1 if real_a else 2) + [loop.scale(lb, g)] * (1 if real_b else 2) \
        + [abs(loop.value(la))]
    if not np.all(np.abs(F) <= 1e3 * EPS * np.maximum(np.array(sizes), 1e-300)):
        return None
    if min(abs(la - lb), abs(la - np.conj(lb))) <= 1e-7 * max(1.0, abs(la)):
        return None  # the branches met: a multiple root, solved as such
    try:
        error = np.abs(np.linalg.inv(J)) @ (EPS * np.array(sizes))
    except np.linalg.LinAlgError:
        return None
    gain_error = float(error[0])
    measure_error = float(np.dot(np.abs(gradient(la, real_a)), error[1:split]))
    return g, la, lb, gain_error, measure_error


def _multiple_roots(loop: Loop, lo: float, hi: float) -> list[tuple[float, complex, float, float]]:
    """(g, λ, gain error, measure error) of every gain in [lo, hi] where p has a multiple root:
    the roots λ of W = D'N − DN', polished, with g = −D(λ)/N(λ) real."""
    W = np.polysub(np.polymul(loop.dD, loop.N), np.polymul(loop.D, loop.dN))
    W = np.trim_zeros(W, "f")
    if len(W) < 2:
        return []
    dW = np.polyder(W)
    found = []
    for s in np.roots(W):
        s = complex(s)
        for _ in range(NEWTON_STEPS):
            d = np.polyval(dW, s)
            if d == 0:
                break
            step = np.polyval(W, s) / d
            s = s - (step.real if s.imag == 0 else step)
            if abs(step) <= 4 * EPS * max(abs(s), 1e-300):
                break
        n_s = np.polyval(loop.N, s)
        if n_s == 0:
            continue  # a root of D and N alike: fixed in g
        g = -np.polyval(loop.D, s) / n_s
        if abs(g.imag) > 1e-8 * max(1.0, abs(g)):
            continue
        g = float(g.real)
        if not lo - 1e-12 * (hi - lo) <= g <= hi + 1e-12 * (hi - lo):
            continue
        size = float(np.polyval(np.abs(W), abs(s)))
        d = abs(np.polyval(dW, s))
        lam_error = EPS * size / d if d else math.inf
        gain_error = lam_error * abs(loop.dp(s, g) / n_s) + EPS * abs(g) + EPS * loop.scale(s, g) / abs(n_s)
        found.append((min(max(g, lo), hi), s, float(gain_error), float(lam_error)))
    return found


def optimum(D, N, lo: float, hi: float, discrete: bool, nodes: int = NODES) -> Optimum:
    """The g in [lo, hi] minimizing max v(λ) over the roots of D + g N (see the module).
    D + g N must keep its degree on [lo, hi] (its leading coefficient nonzero)."""
    loop = Loop(D, N, discrete)
    lead = loop.coefficients(lo)[0], loop.coefficients(hi)[0]
    if not (lead[0] * lead[1] > 0):
        raise ValueError("the leading coefficient of D + g N vanishes in the range")
    candidates: list[Candidate] = []
    for g in (lo, hi):
        candidates.append(Candidate(g, loop.measure(g), "end", (), 0.0, 0.0))
    multiple = _multiple_roots(loop, lo, hi)
    for g, s, gain_error, lam_error in multiple:
        candidates.append(Candidate(g, loop.measure(g, [s]), "multiple root", (s,), gain_error, lam_error))
    special = [g for g, *_ in multiple]
    if discrete and loop.N[-1] != 0:
        g = -loop.D[-1] / loop.N[-1]
        if lo < g < hi:
            candidates.append(Candidate(g, loop.measure(g), "root at the origin", (0j,), EPS * abs(g), 0.0))
            special.append(g)
    # the tracking grid: equidistant nodes, each special gain cut out by a window of ± gap
    gap = 1e-9 * (hi - lo)
    grid = np.linspace(lo, hi, nodes)
    near = np.zeros(grid.size, bool)
    for g in special:
        near |= np.abs(grid - g) <= gap
    edges = sorted(set(float(x) for x in grid[~near])
                   | {min(max(g + side * gap, lo), hi) for g in special for side in (-1, 1)})
    segments = [(a, b) for a, b in zip(edges, edges[1:])
                if not any(abs((a + b) / 2 - g) <= gap for g in special)]
    evaluated = {n.g: n for n in _nodes(loop, edges)}

    def node(g: float) -> _Node:
        if g not in evaluated:
            evaluated[g] = _nodes(loop, [g])[0]
        return evaluated[g]

    unresolved = 0
    stack = [(a, b, 0) for a, b in reversed(segments)]
    while stack:
        a, b, depth = stack.pop()
        left, right = node(a), node(b)
        match = _matched(loop, left, right)
        deeper = depth < MAX_DEPTH
        if match is None:
            if deeper:
                stack += [((a + b) / 2, b, depth + 1), (a, (a + b) / 2, depth + 1)]
            else:
                unresolved += 1
            continue
        found, split = _events(loop, left, right, match)
        if split and deeper:
            stack += [((a + b) / 2, b, depth + 1), (a, (a + b) / 2, depth + 1)]
            continue
        unresolved += int(split)
        candidates += found
    node_minimum = min(float(n.values.max()) for n in evaluated.values())
    best = min(candidates, key=lambda c: (c.measure, c.gain))
    return Optimum(best, tuple(candidates), len(evaluated), unresolved, node_minimum)


def _events(loop: Loop, left: _Node, right: _Node, match: np.ndarray) -> tuple[list[Candidate], bool]:
    """The level and stationary candidates between two matched nodes, and whether the
    interval must be halved (its events not resolved by the nodes)."""
    h = right.g - left.g
    a = left.top
    b_right = right.top
    inverse = np.argsort(match)
    if match[a] != b_right:
        b = int(inverse[b_right])
        delta_l = left.values[a] - left.values[b]
        delta_r = right.values[match[a]] - right.values[b_right]
        g0 = left.g + h * delta_l / (delta_l - delta_r) if delta_l != delta_r else left.g + h / 2
        lam_a, lam_b = _continued(loop, left.modes[a], left.g, g0), _continued(loop, left.modes[b], left.g, g0)
        solved = level(loop, lam_a, lam_b, g0)
        if solved is None:
            return [], True
        g, la, lb, gain_error, measure_error = solved
        if not left.g - 1e-9 * abs(h) <= g <= right.g + 1e-9 * abs(h):
            return [], True
        g = min(max(g, left.g), right.g)
        measure = loop.measure(g, [la, lb])
        if measure > float(loop.value(la)) + 1e-9 * max(1.0, abs(la)):
            return [], True  # a third branch is above: more than one event in the interval
        kinds = "real root" if la.imag == 0 else "pair", "real root" if lb.imag == 0 else "pair"
        kind = "level: " + (" and ".join(sorted(kinds)) if kinds[0] != kinds[1] else f"two {kinds[0]}s")
        found = [Candidate(g, float(loop.value(la)), kind, (la, lb), gain_error, measure_error)]
        # the top branch before the level gain (a) and after it (b) may turn on the way
        if left.slopes[a] < 0 < loop.slope(la, g):
            found.append(_stationary(loop, left.modes[a], left.g, g))
        if loop.slope(lb, g) < 0 < right.slopes[b_right]:
            found.append(_stationary(loop, lb, g, right.g))
        return found, False
    # the same top branch at both ends: a hidden pair of level gains or a stationary point?
    top_l, top_r = left.values[a], right.values[match[a]]
    slope_l, slope_r = left.slopes[a], right.slopes[match[a]]
    others = np.arange(len(left.modes)) != a
    dl, dr = top_l - left.values[others], top_r - right.values[match[others]]
    sl, sr = slope_l - left.slopes[others], slope_r - right.slopes[match[others]]
    lowest = _hermite(dl[:, None], dr[:, None], sl[:, None], sr[:, None], h).min(axis=1)
    if np.any((lowest <= 0) | ((lowest < 0.25 * np.minimum(dl, dr)) & (lowest < 0.1 * abs(h) * (abs(sl) + abs(sr))))):
        return [], True
    if slope_l < 0 < slope_r:
        return [_stationary(loop, left.modes[a], left.g, right.g)], False
    if np.sign(slope_l) == np.sign(slope_r) and _turns(top_l, top_r, slope_l, slope_r, h):
        return [], True
    return [], False


def _turns(y0, y1, d0, d1, h) -> bool:
    """Whether the cubic Hermite interpolant's slope changes sign inside (0, h)."""
    slope = _HERMITE_SLOPE[0] * (y0 - y1) / h + _HERMITE_SLOPE[1] * d0 + _HERMITE_SLOPE[2] * d1
    return bool(np.any(np.sign(slope) != np.sign(d0)))


def _stationary(loop: Loop, z0: complex, g0: float, g1: float) -> Candidate:
    """The gain in (g0, g1) where the branch through the root z0 at g0 is stationary (its
    slope goes from negative to positive): bisection and secant steps on its slope."""
    def slope(g):
        return float(loop.slope(_continued(loop, z0, g0, g), g))

    a, b = g0, g1
    sa, sb = slope(a), slope(b)
    for step in range(200):
        c = b - sb * (b - a) / (sb - sa) if sb != sa else (a + b) / 2
        if not a < c < b or step % 3 == 2:
            c = (a + b) / 2
        sc = slope(c)
        if sc < 0:
            a, sa = c, sc
        else:
            b, sb = c, sc
        if b - a <= 4 * EPS * max(abs(a), abs(b), 1e-300):
            break
    g = (a + b) / 2
    z = _continued(loop, z0, g0, g)
    d = abs(loop.dp(z, g))
    lam_error = EPS * loop.scale(z, g) / d if d else math.inf
    return Candidate(g, loop.measure(g, [z]), "stationary", (z,), float(b - a + EPS * abs(g)), float(lam_error))
