"""The sampled front door: a continuous plant under a digital controller with the
sampling period h, a zero-order hold and a computation delay of d samples, as the exact
discrete map of one sampling period, its characteristic polynomial, the Schur–Cohn verdict
on it and the bisection search of the critical gain. Knows no model.

The loop (the act-and-wait paper's system (1) with R = d, the machinery of
:mod:`derive.symbolic.discrete`): the plant x' = A x + B u, y = C x is held over each
period, x(j+1) = A_d x(j) + B_d u(j − d) with A_d = e^{A h}, B_d = ∫_0^h e^{A s} ds B (exact
zero-order hold, :func:`~derive.symbolic.discrete.zoh_2x2` by damping case); the controller
is a discrete transfer function K(z) = g Kn(z)/Kd(z) of the error e(j) = −y(j) (the swept
gain g an overall factor), realized in controllable canonical form c(j+1) = F c(j) + G e(j),
u(j) = g (H c(j) + J e(j)). The state (x(j), c(j), u(j−1), …, u(j−d)) gives the map Φ; its
characteristic polynomial is z^d det(zI − A_d) Kd(z) + g Kn(z) C adj(zI − A_d) B_d (checked
as a certificate), so an integrator (Kd(1) = 0) gives the multiplier 1 at g = 0, which small
gains move inside the unit circle where dz/dg < 0 there (the search starts just above 0).
The gain enters through u(j) alone, so Φ = Φ0 + g c rᵀ (``map_pencil``, certified): the
search brackets the edge on the Schur–Cohn verdict and then solves it on the unit circle
inside the bracket (:mod:`derive.unit_circle`: g = 1/w(z), w = rᵀ (zI − Φ0)⁻¹ c).
"""
from __future__ import annotations

import sympy as sp

from ..domains import Range
from . import criteria, discrete
from .declarations import (
    Accuracy,
    Certificate,
    Derivation,
    Formula,
    Function,
    ModelSpec,
    Output,
    Search,
    StabilityMethod,
)
from .transfer import S, TransferFunction

Z = sp.Symbol("z")
"""The variable of discrete transfer functions and characteristic polynomials (``tf`` in :data:`S` read as z)."""

RTOL = 1e-11
"""Stated relative accuracy of the map and its characteristic polynomial (checked by the tests against
50-digit references)."""
FLOAT_NOTE = ("in the float build the coefficients are taken as known to RTOL u_float/u_double (about "
              f"{RTOL * 2.0**29:.1g} of the largest), which rarely decides the clustered multipliers of a sampled "
              "loop: there the verdict, and the search on it, refuse with FORCESTAB_EUNDECIDED rather than guess "
              "(measured in docs/accuracy.md); decide in the double build")
"""What the headers of the verdict and the search say of the float build."""


def _realization(controller: TransferFunction, gain: sp.Symbol):
    """F, G, H, J of a proper K(z)/g in controllable canonical form (K's numerator has the factor g)."""
    scaled = sp.expand(controller.num / gain)
    if scaled.has(gain) or not scaled.is_polynomial(S) or controller.den.has(gain):
        raise ValueError(f"the controller's numerator must be {gain} times a polynomial free of {gain}")
    num, den = sp.Poly(scaled, S), sp.Poly(controller.den, S)
    q = den.degree()
    if num.degree() > q:
        raise ValueError("the digital controller must be proper (deg num <= deg den): it cannot use future samples")
    lead = den.LC()
    a = [sp.cancel(c / lead) for c in den.all_coeffs()]          # 1, a1, ..., aq
    b = [sp.Integer(0)] * (q - num.degree()) + [sp.cancel(c / lead) for c in num.all_coeffs()]  # b0, ..., bq
    f, g_, h = sp.zeros(q, q), sp.zeros(q, 1), sp.zeros(1, q)
    for i in range(q - 1):
        f[i, i + 1] = 1
    for k in range(q):
        f[q - 1, k] = -a[q - k]
        h[0, k] = sp.cancel(b[q - k] - a[q - k] * b[0])
    if q:
        g_[q - 1, 0] = 1
    return f, g_, h, sp.Matrix([[b[0]]])


def _state_space(plant):
    """(A, B, C) of a plant given as ``(A, B, C)`` matrices or a strictly proper :class:`TransferFunction`
    (controllable canonical form)."""
    if isinstance(plant, TransferFunction):
        num, den = sp.Poly(plant.num, S), sp.Poly(plant.den, S)
        n = den.degree()
        if num.degree() >= n:
            raise ValueError("the plant of a sampled loop must be strictly proper")
        a = [sp.cancel(c / den.LC()) for c in reversed(den.all_coeffs())]
        b = [sp.cancel(c / den.LC()) for c in reversed(num.all_coeffs())] + [0] * (n - num.degree() - 1)
        am = sp.zeros(n, n)
        for i in range(n - 1):
            am[i, i + 1] = 1
        for k in range(n):
            am[n - 1, k] = -a[k]
        bm = sp.zeros(n, 1)
        bm[n - 1, 0] = 1
        return am, bm, sp.Matrix([b[:n]])
    a, b, c = (sp.Matrix(x) for x in plant)
    return a, b, c


def _hold(a, b, period):
    """Exact zero-order hold over the period: 1 state in closed form, 2 states by damping case."""
    n = a.shape[0]
    if n == 1:
        lam = a[0, 0]
        return sp.Matrix([[sp.exp(lam * period)]]), sp.Matrix([[sp.Piecewise(
            ((sp.exp(lam * period) - 1) / lam, sp.Ne(lam, 0)), (period, True)) * b[0, 0]]])
    if n == 2:
        sigma = -a.trace() / 2
        disc = sp.together(sp.expand(sigma**2 - a.det()))
        top, bottom = sp.fraction(disc)
        if not criteria.positive_where_nonnegative(bottom)[0]:
            raise ValueError(f"the sign of the plant's discriminant {disc} is not that of its numerator")
        return discrete.zoh_2x2(a, b, sp.expand(top), period)
    raise ValueError(f"the exact zero-order hold is derived in closed form for plants of order 1 and 2; this plant "
                     f"has {n} states (no numeric matrix exponential in the generated code: close it through a "
                     "continuous delay with feedback_model, see docs/controllers.md)")


def sampled_model(spec: ModelSpec, plant, controller: TransferFunction, gain: str, period: str, steps: int = 1, *,
                  equation: str = "", lower: float = 1e-9, step: float = 1e-3, formulas=(), certificates=(),
                  printed=()) -> Derivation:
    """The derivation of a sampled loop (module docstring): ``plant`` as ``(A, B, C)`` or a
    strictly proper ``tf`` in s (order 1 or 2: the zero-order hold in closed form),
    ``controller`` a proper ``tf`` read in z with the parameter ``gain`` as a factor of its
    numerator, ``period`` the parameter of the sampling period, ``steps`` = d the computation
    delay in samples. Generated: ``map_matrix`` (Φ), ``map_charpoly`` (its characteristic
    polynomial, leading first), ``map_stable`` (Schur–Cohn verdict with its error bounds),
    ``map_pencil`` (Φ0, c, r of Φ = Φ0 + g c rᵀ) and ``<gain>_max_sampled`` (bracketing from
    ``lower`` by ``step`` and bisection on the verdict, then the edge ``<gain>_star`` solved on
    the unit circle inside the bracket);
    stability methods ``schur`` (the default) and ``map`` (spectral radius). The search's
    ``lower`` must be decided stable: with an integrator the multiplier 1 of g = 0 moves in only
    in proportion to g, so ``lower`` must be large enough for the verdict to see it (undecided
    there otherwise: the search says so)."""
    if not isinstance(steps, int) or steps < 0:
        raise ValueError(f"steps (the computation delay in samples) must be an integer >= 0, not {steps!r}")
    g, h = spec.symbols(gain, period)
    a, b, c = _state_space(plant)
    n = a.shape[0]
    if b.shape != (n, 1) or c.shape != (1, n):
        raise ValueError(f"the plant needs A n x n, B n x 1, C 1 x n; got {a.shape}, {b.shape}, {c.shape}")
    f, gc, hc, jc = _realization(controller, g)
    q = f.shape[0]
    a_d, b_d = _hold(a, b, h)
    entries_a = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"ad{i}{j}", real=True))
    entries_b = sp.Matrix(n, 1, lambda i, j: sp.Symbol(f"bd{i}", real=True))
    hold_definitions = tuple(zip(list(entries_a) + list(entries_b), list(a_d) + list(b_d)))
    dim = n + q + steps
    phi = sp.zeros(dim, dim)
    # u(j) = g (H c(j) - J C x(j)); with d = 0 it enters x(j+1) at once, else the delay line
    u_row = sp.zeros(1, dim)
    u_row[0, :n] = -g * jc[0, 0] * c
    u_row[0, n:n + q] = g * hc
    phi[:n, :n] = entries_a
    if steps == 0:
        phi[:n, :] += entries_b * u_row
    else:
        phi[:n, dim - 1] = entries_b
        phi[n + q, :] = u_row
        for i in range(1, steps):
            phi[n + q + i, n + q + i - 1] = 1
    phi[n:n + q, :n] = -gc * c
    phi[n:n + q, n:n + q] = f
    phi = phi.applyfunc(sp.expand)
    # the pencil Φ = Φ0 + g col rowᵀ: the gain enters through u(j) alone
    col = sp.zeros(1, dim)
    if steps == 0:
        col[0, :n] = entries_b.T
    else:
        col[0, n + q] = 1
    row = (u_row / g).applyfunc(sp.expand)
    phi0 = phi.subs(g, 0)
    pencil = (phi - phi0 - g * col.T * row).applyfunc(sp.expand) == sp.zeros(dim, dim)
    charpoly = sp.Poly(phi.charpoly(Z).as_expr(), Z)
    coeffs = [sp.expand(x) for x in charpoly.all_coeffs()]
    resolvent = Z * sp.eye(n) - entries_a
    kn, kd = sp.expand(controller.num.subs(S, Z) / sp.Poly(controller.den, S).LC()), \
        sp.expand(controller.den.subs(S, Z) / sp.Poly(controller.den, S).LC())
    expected = sp.expand(Z**steps * resolvent.det() * kd + kn * (c * resolvent.adjugate() * entries_b)[0, 0])
    matches = sp.expand(charpoly.as_expr() - expected) == 0
    c_sym = [sp.Symbol(f"cp{i}", real=True) for i in range(len(coeffs))]
    verdict, margins, recursion = criteria.schur_cohn_conditions(c_sym, RTOL, "scs")
    used = set().union(*(e.free_symbols for _, e in hold_definitions), *(x.free_symbols for x in coeffs)) \
        - set(entries_a) - set(entries_b)
    inputs = tuple(p.name for p in spec.parameters if p.symbol in used or p.name in (gain, period))
    unknown = used - set(spec.symbols(*inputs))
    if unknown:
        raise ValueError(f"the loop uses {', '.join(sorted(map(str, unknown)))}, which are not parameters of "
                         f"{spec.name}")
    source = equation or "loop"
    ranges = {}
    for name in inputs:
        typical = spec.parameter(name).typical
        if typical and name != gain:
            lo, hi = typical
            ranges[name] = Range(lo if lo > 0 else 0.0, hi)
    accuracy = Accuracy(RTOL, ranges, note="stated for the typical ranges of a small loop; checked for the example "
                        "against 50-digit references (tests/test_own_sampled.py)", joint=True)
    functions = [
        Function("map_matrix", inputs, (Output("Phi", phi, "map of one sampling period on (x, controller state, "
                                                "u(j-1), ..., u(j-d))"),),
                 source, f"The exact map of one sampling period: zero-order hold, {steps}-step computation delay.",
                 definitions=hold_definitions, accuracy=accuracy),
        Function("map_charpoly", inputs, tuple(Output(f"c{i}", x, f"coefficient of z^{len(coeffs) - 1 - i}")
                                               for i, x in enumerate(coeffs)),
                 source, "Characteristic polynomial of the map, leading coefficient first.",
                 definitions=hold_definitions, accuracy=accuracy),
        Function("map_stable", inputs,
                 (Output("stable", verdict, "1 if every multiplier lies inside the unit circle, 0 if not"),
                  *[Output(f"margin{i + 1}", m_, f"Schur-Cohn margin 1 - k{i + 1}^2 (must be > 0; NaN where an "
                                                 "earlier margin is not decided positive)")
                    for i, m_ in enumerate(margins)]),
                 source, "Normalized Schur-Cohn (Jury) verdict on the characteristic polynomial of the map, each "
                 "margin with its error bound; no eigenvalue solver.",
                 definitions=hold_definitions + tuple(zip(c_sym, coeffs)) + recursion,
                 accuracy=Accuracy(RTOL, ranges, note="the verdict is decided correctly or undecided; " + FLOAT_NOTE,
                                   joint=True),
                 verdict="stable", gain=gain),
        Function("map_pencil", tuple(i for i in inputs if i != gain),
                 (Output("D0", discrete.shifted_pencil(phi0), f"Phi0 - I: the map of one sampling period at {gain} = 0 "
                         "less the identity"),
                  Output("col", col, f"column c of Phi = Phi0 + {gain} c r^T"),
                  Output("row", row, f"row r of Phi = Phi0 + {gain} c r^T")),
                 source, f"The map of one sampling period as the pencil Phi0 + {gain} c r^T, rank one in {gain} "
                 "(the gain enters through u(j) alone).",
                 definitions=hold_definitions, accuracy=accuracy.without(gain)),
    ]
    searches = [Search(f"{gain}_max_sampled", "map_stable", gain, lower, step, source,
                       f"Critical gain of the sampled loop: the upper edge of the stable interval of {gain} from "
                       f"{lower!r}, bracketed by bisection on the Schur-Cohn verdict of the exact map and solved "
                       "on the unit circle inside the bracket.", edge="map_pencil")]
    proven = list(certificates) + [
        Certificate(source, "det(z I - Phi) is z^d det(z I - A_d) Kd(z) + g Kn(z) C adj(z I - A_d) B_d: the "
                    "map is the loop of plant, hold, delay and controller", matches, "expanded difference is 0"),
        Certificate(source, f"Phi = Phi0 + {gain} c r^T (map_pencil): the map is rank one in {gain}, so a multiplier "
                    f"z off the spectrum of Phi0 needs {gain} = 1/(r^T (zI - Phi0)^-1 c)", pencil,
                    "expanded difference is 0")]
    derived = list(formulas) + [
        Formula("hold_A", source, "A_d = e^(A h)", a_d),
        Formula("hold_B", source, "B_d = integral_0^h e^(A s) ds B", b_d),
        Formula("charpoly", source, "Characteristic polynomial of the map in the entries of A_d, B_d",
                sp.collect(charpoly.as_expr(), Z)),
    ]
    forcing = _inputs(n, q, steps, (entries_a, entries_b, a, b, c), (gc, jc), g, h, inputs, source,
                      hold_definitions, accuracy)
    functions += [forcing] if forcing else []
    stability = [StabilityMethod("schur", "schur", "map_charpoly", "Schur-Cohn test of the characteristic "
                                 "polynomial of the map"),
                 StabilityMethod("map", "map", "map_matrix", "spectral radius of the exact map of one period",
                                 forcing="forcing" if forcing else "")]
    symbols = {p.name: p.symbol for p in spec.parameters}
    return Derivation(spec, derived, functions, list(printed), proven, stability, {**symbols, "z": Z},
                      searches=searches)


def _inputs(n: int, q: int, steps: int, plant, controller, g, h, inputs, source, definitions,
            accuracy) -> Function | None:
    """The inputs and the output of the map: the set point r of the fed-back output, sampled
    with it (e(j) = r(j) − y(j), so r enters the controller state by G and u(j) by g J), a
    disturbance d at the plant input (x' = A x + B (u + d), continuous in time) and the output
    row C on x. With a computation delay (d ≥ 1) the held input u(j − d) is a state, so the
    flow inside a sample is z' = h (A x + B u(j − d)) on the plant rows (the others held;
    time in samples) with the disturbance column h B, and the map's disturbance column
    ∫_0^1 e^{flow (1 − s)} ds bd follows at run time; without one (d = 0: u(j) depends on
    x(j), not a state) no flow is declared and bd is the column B_d of the map itself (a
    constant d over a sample is held exactly). None where a parameter is named like an output."""
    entries_a, entries_b, a, b, c = plant
    gc, jc = controller
    names = {"bF", "bd", "cF", "flow"}
    if names & set(inputs):
        return None
    dim = n + q + steps
    b_f = sp.zeros(dim, 1)
    b_f[n:n + q, 0] = gc
    if steps == 0:
        b_f[:n, 0] = g * jc[0, 0] * entries_b
    else:
        b_f[n + q, 0] = g * jc[0, 0]
    c_f = sp.zeros(1, dim)
    c_f[0, :n] = c
    outputs = [Output("bF", b_f.applyfunc(sp.expand), "input of the set point r(j) of the fed-back output, sampled "
                      "with it: e(j) = r(j) - y(j)")]
    if steps == 0:
        b_d = sp.zeros(dim, 1)
        b_d[:n, 0] = entries_b
        outputs.append(Output("bd", b_d, "input of a constant disturbance d at the plant input over one period "
                              "(B_d on x)"))
    else:
        flow = sp.zeros(dim, dim)
        flow[:n, :n] = h * a
        flow[:n, dim - 1] = h * b
        b_d = sp.zeros(dim, 1)
        b_d[:n, 0] = h * b
        outputs += [Output("flow", flow, "flow z' = flow z + bd d inside a sample on the states of the map, time in "
                           "samples (the plant driven by the held u(j-d); the other rows held)"),
                    Output("bd", b_d, "input of a disturbance d at the plant input in the flow")]
    outputs.append(Output("cF", c_f, "the fed-back output y = C x on the states of the map"))
    return Function("forcing", inputs, tuple(outputs), source,
                    "Inputs and output of the map: z(j+1) = Phi z(j) + bF r(j) (+ the disturbance d at the plant "
                    "input), y = cF z; the motion inside a sample by the flow where the held input is a state.",
                    definitions=definitions if steps == 0 else (), accuracy=accuracy)

