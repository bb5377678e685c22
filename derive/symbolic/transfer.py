"""The second front door: a delayed feedback loop given by its characteristic
quasi-polynomial, or by a plant and a controller as transfer functions or state-space
matrices (python-control's conventions: ``tf(num, den)`` with coefficients highest
power first, ``ss(A, B, C, D)``, ``pade(T, n)``), yields the same machinery as a model
derived from energies: the gain–delay form D(λ) + g e^{−λT} N(λ) with its
certificates, the exact delay method, the exact critical gain and delay margin as
generated C, Python and CasADi. Knows no model.

The loop is the negative feedback u(t) = −C y(t − T) of the plant y = P u (the delay
anywhere in the loop gives the same characteristic function):
1 + C(λ) P(λ) e^{−λT} = 0, i.e. den_C den_P + e^{−λT} num_C num_P = 0, with the swept
gain g a factor of num_C num_P (a P controller's kp, or the kp of kp (1 + Td s)).
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..domains import Range
from . import dsubdivision
from .charpoly import LAMBDA
from .declarations import (
    CROSSING_SYMBOLS,
    Accuracy,
    Certificate,
    Crossing,
    Derivation,
    Formula,
    Function,
    ModelSpec,
    Output,
    StabilityMethod,
)
from .zero import is_zero

S = sp.Symbol("s")
"""The Laplace variable of transfer functions written as expressions (python-control's ``s``)."""


def _polynomial(coefficients) -> sp.Expr:
    """A polynomial in :data:`S` from coefficients highest power first, or an expression in s."""
    if isinstance(coefficients, (list, tuple)):
        n = len(coefficients) - 1
        return sp.expand(sum(sp.sympify(c) * S**(n - k) for k, c in enumerate(coefficients)))
    return sp.expand(sp.sympify(coefficients))


@dataclass(frozen=True)
class TransferFunction:
    """A SISO transfer function num(s)/den(s), polynomials in :data:`S` whose
    coefficients may hold model parameters."""

    num: sp.Expr
    den: sp.Expr

    def __post_init__(self):
        if sp.expand(self.den) == 0:
            raise ValueError("a transfer function needs a nonzero denominator")
        for part in (self.num, self.den):
            if not sp.sympify(part).is_polynomial(S):
                raise ValueError(f"{part} is not a polynomial in s")

    def __mul__(self, other: TransferFunction) -> TransferFunction:
        other = other if isinstance(other, TransferFunction) else tf([other], [1])
        return TransferFunction(sp.expand(self.num * other.num), sp.expand(self.den * other.den))

    __rmul__ = __mul__

    def expr(self, var=S) -> sp.Expr:
        """num/den as an expression in ``var``."""
        return (self.num / self.den).subs(S, var)


def tf(num, den) -> TransferFunction:
    """``tf([b0, b1, ...], [a0, a1, ...])``: coefficients highest power first (as
    ``control.tf``), SymPy expressions of the parameters allowed; or expressions in :data:`S`."""
    return TransferFunction(_polynomial(num), _polynomial(den))


def ss(A, B, C, D=0, *, input: int = 0, output: int = 0) -> TransferFunction:
    """The transfer function C (sI − A)^{-1} B + D of a state-space system of any order (as
    ``control.ss`` then ``control.ss2tf``): numerator C adj(sI − A) B + D det(sI − A)
    over det(sI − A), no factor cancelled (a hidden mode stays a pole of the loop). A MIMO
    plant (B n x m, C p x n, D p x m) closes one loop: from the input column ``input`` to
    the output row ``output``; the other inputs are held at zero, the other outputs unused."""
    A, B, C = sp.Matrix(A), sp.Matrix(B), sp.Matrix(C)
    n = A.shape[0]
    if A.shape != (n, n) or B.rows != n or C.cols != n:
        raise ValueError(f"ss needs A n x n, B n x m, C p x n; got {A.shape}, {B.shape}, {C.shape}")
    if not (0 <= input < B.cols and 0 <= output < C.rows):
        raise ValueError(f"ss: input {input} and output {output} must index the {B.cols} input(s) and {C.rows} "
                         "output(s)")
    D = sp.Matrix(D) if isinstance(D, (list, tuple, sp.MatrixBase)) else sp.Matrix([[D]])
    D = D[output, input] if D.shape == (C.rows, B.cols) else (D[0, 0] if D.shape == (1, 1) else None)
    if D is None:
        raise ValueError(f"ss: D must be a scalar or {C.rows} x {B.cols}")
    B, C = B[:, input], C[output, :]
    resolvent = S * sp.eye(n) - A
    den = sp.expand(resolvent.det(method="berkowitz"))
    num = sp.expand((C * resolvent.adjugate() * B)[0, 0] + sp.sympify(D) * den)
    return TransferFunction(*_cleared(num, den))


def _cleared(num: sp.Expr, den: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """num and den times the least common multiple of the denominators of their
    coefficients in s (e.g. the masses of A = M^{-1} K): polynomials in the parameters,
    the same ratio, no factor cancelled (a hidden mode of A stays a root of den)."""
    parts = [sp.together(c) for e in (num, den) for c in sp.Poly(e, S).all_coeffs()]
    common = sp.lcm([sp.fraction(c)[1] for c in parts]) if parts else sp.Integer(1)
    return sp.expand(sp.cancel(num * common)), sp.expand(sp.cancel(den * common))


def pade(T, n: int = 1, numdeg: int | None = None) -> tuple[list, list]:
    """The Padé approximant of e^{−sT} as ``(num, den)``, coefficients highest power
    first, denominator degree ``n`` and numerator degree ``numdeg`` (default n), the
    denominator's leading coefficient 1, as ``control.pade`` returns them (here exact,
    in the symbol T if it is one)."""
    from ..pade import coefficients
    m = n if numdeg is None else numdeg
    num, den = coefficients(m, n)
    T = sp.sympify(T)
    scaled = lambda cs: [sp.Rational(c.numerator, c.denominator) * T**k for k, c in enumerate(cs)][::-1]  # noqa: E731
    num, den = scaled(num), scaled(den)
    return [sp.simplify(c / den[0]) for c in num], [sp.simplify(c / den[0]) for c in den]


def loop_quasi_polynomial(plant: TransferFunction, controller: TransferFunction, delay: sp.Symbol,
                          lam=LAMBDA) -> sp.Expr:
    """den_C den_P + e^{−λT} num_C num_P: the characteristic function of the loop
    u = −C e^{−sT} y, y = P u (zeros of 1 + C P e^{−λT} with the poles cleared)."""
    return sp.expand((controller.den * plant.den).subs(S, lam)
                     + sp.exp(-lam * delay) * (controller.num * plant.num).subs(S, lam))


def _coefficients(expr, lam=LAMBDA) -> tuple[sp.Expr, ...]:
    """Coefficients of the polynomial ``expr`` in ``lam``, ascending."""
    return tuple(sp.expand(c) for c in reversed(sp.Poly(expr, lam).all_coeffs()))


def _ranges(spec: ModelSpec, names) -> dict:
    """The accurate ranges of the generated functions: three decades beyond each
    parameter's typical range (from 0 where it starts at 0); none without one."""
    found = {}
    for n in names:
        typical = spec.parameter(n).typical
        if typical:
            lo, hi = typical
            found[n] = Range(1e-3 * lo if lo > 0 else 0.0, 1e3 * hi)
    return found


def _column(numerator, order: int, lead) -> sp.Matrix:
    """The input column of the observable canonical realization for the numerator
    β(s) = Σ β_k s^k of y/u = β(s)/Δ(s): β_{n−1−i}/lead in row i."""
    coefficients = list(numerator) + [0] * (order - len(numerator))
    return sp.Matrix([sp.cancel(coefficients[order - 1 - i] / lead) for i in range(order)])


def _reference_input(order: int, lead, g, nn, disturbance, inputs, delay: str, source: str,
                     accuracy) -> Function | None:
    """The desired force r of the loop closed as u = g (r − y(t − T)), y/r = g N/Δ, and the
    disturbance d of numerator M, y/d = M/Δ (``disturbance``: M's coefficients ascending, or
    None), in the observable canonical realization whose first state is the fed-back output y:
    bF = g N, bd = M as columns (:func:`_column`), the output row e_1; None for a loop whose N
    has the degree of D (the output would need the top derivative: no state row) or one with a
    parameter named like an output."""
    if len(nn) > order or {"bF", "bd", "cF"} & set(inputs):
        return None
    c = sp.zeros(1, order)
    c[0, 0] = 1
    entries = [Output("bF", _column([g * x for x in nn], order, lead), "input of the desired value r of the fed-"
                      f"back output: u = g (r - y(t - {delay}))")]
    if disturbance is not None:
        entries.append(Output("bd", _column(disturbance, order, lead), "input of a constant disturbance d (y/d = "
                              "M/Delta, the declared numerator M over the characteristic function)"))
    entries.append(Output("cF", c, "the fed-back output y (the measured force): the first state"))
    return Function("forcing", inputs, tuple(entries), source,
                    "The reference, the disturbance and the fed-back output of the delay system: x' = A0 x + A1 x(t - "
                    f"{delay}) + bF r + bd d, y = cF x.", accuracy=accuracy)


def _disturbance_numerator(disturbance, order: int, lam) -> tuple | None:
    """M's coefficients ascending, from ``disturbance`` (None, coefficients highest power first,
    or an expression in s); ValueError unless y/d = M/Δ is strictly proper."""
    if disturbance is None:
        return None
    m = _polynomial(disturbance).subs(lam, S)
    if not m.is_polynomial(S):
        raise ValueError(f"the disturbance's numerator {m} is not a polynomial in s")
    found = _coefficients(m, S) if m != 0 else ()
    if len(found) > order:
        raise ValueError(f"the disturbance's numerator {m} has degree {len(found) - 1}; y/d needs a degree below "
                         f"the characteristic function's {order}")
    return found


ACCURACY_NOTE = ("stated for the coefficient products of a small loop; checked for the examples against 50-digit "
                 "references (tests/test_own_model.py); check yours with derive.pipeline.reference.run_function")


def delay_model(spec: ModelSpec, quasi: sp.Expr, gain: str, delay: str, *, equation: str = "",
                formulas=(), printed=(), certificates=(), notation=None, rtol: float = 1e-10,
                disturbance=None) -> Derivation:
    """The derivation of a model whose characteristic function ``quasi`` (in
    :data:`~derive.symbolic.charpoly.LAMBDA`) is D(λ) + g e^{−λT} N(λ) with g the parameter
    ``gain`` and T the parameter ``delay``: the generated gain–delay form, the exact
    delay system x' = A0 x + A1 x(t − T) (the observable canonical realization of N/D
    closed by u = −g y(t − T), its first state the fed-back output y), its inputs
    (``forcing``: the desired value r of y with u = g (r − y(t − T)), and with
    ``disturbance`` = M(s), coefficients highest power first or an expression in s, a
    disturbance d with y/d = M/(D + g e^{−sT} N) in the normalization of ``quasi``), the
    exact method (default; ``padeMN`` follow from it),
    the exact critical gain ``<gain>_star_exact`` at a delay and the delay margin
    ``<delay>_margin_exact`` at a gain. ValueError if ``quasi`` is not of that form or
    has a root at λ = 0 for every gain (never asymptotically stable).

    An integrator in the loop (D(0) = 0 ≠ N(0): a PI controller, a free plant) is handled by
    the theory of :func:`~derive.symbolic.dsubdivision.gain_delay`: the root at 0 of g = 0, its
    direction −N(0)/D′(0) for small g, then the crossings of the imaginary axis. A Hurwitz
    certificate of D (or that direction) that neither the term signs nor AM–GM grouping prove
    becomes a run-time requirement (the report says which and why), checked at each point by
    the critical-gain search; such a loop has no ``<delay>_margin_exact`` (the delay margin
    rests on the certificate) and no CasADi form of its critical gain."""
    lam = LAMBDA
    g, T = spec.symbols(gain, delay)
    form = dsubdivision.gain_delay_form(quasi, g, lam)
    if form.delay != T:
        raise ValueError(f"the delay of the characteristic function is {form.delay}, not the parameter {delay}")
    if form.zero_roots:
        raise ValueError(f"the loop has {form.zero_roots} root(s) at lambda = 0 for every {gain} (a pole at 0 that "
                         "the feedback cannot move): it is never asymptotically stable")
    used = (form.D.free_symbols | form.N.free_symbols) - {lam}
    parameters = tuple(p.name for p in spec.parameters if p.symbol in used and p.name not in (gain, delay))
    unknown = used - set(spec.symbols(*parameters)) - {lam}
    if unknown:
        raise ValueError(f"the characteristic function uses {', '.join(sorted(map(str, unknown)))}, which are not "
                         f"parameters of {spec.name} (or are the gain {gain} or delay {delay} outside e^(-lambda "
                         f"{delay}))")
    source = equation or "loop"
    declaration, form_certificates = dsubdivision.gain_delay(form, gain, 0, delay, parameters, source, lam,
                                                             run_time=True)
    d, nn = _coefficients(form.D), declaration.N
    order = len(d) - 1
    lead = d[-1]
    a0 = sp.zeros(order, order)
    for i in range(order - 1):
        a0[i, i + 1] = 1
    a0[:, 0] = -_column(d[:order], order, lead)
    a1 = sp.zeros(order, order)
    a1[:, 0] = -_column([g * c for c in nn], order, lead)
    e = sp.Symbol("E_")
    det = sp.expand((lam * sp.eye(order) - a0 - a1 * e).det(method="berkowitz") * lead)
    realized = is_zero(det - (form.D + g * e * form.N))
    inputs = parameters + (gain,)
    ranges = _ranges(spec, inputs + (delay,))
    accurate = lambda names: Accuracy(rtol, {n: r for n, r in ranges.items() if n in names},  # noqa: E731
                                      note=ACCURACY_NOTE, joint=True)
    unit = lambda name: spec.parameter(name).unit  # noqa: E731
    rate_unit = "1/" + unit(delay) if unit(delay) != "1" else "1"
    _, _, g_plus, omega_plus = CROSSING_SYMBOLS["gain"]
    tau_margin, omega_margin = CROSSING_SYMBOLS["delay"]
    functions = [
        dsubdivision.form_function(declaration, spec, source, accurate(parameters)),
        Function("dde_matrices", inputs,
                 (Output("A0", a0, "undelayed state matrix (observable canonical form of N/D: x1 is the fed-back "
                         "output y)", rate_unit),
                  Output("A1", a1, f"delayed state matrix: x' = A0 x + A1 x(t - {delay})", rate_unit)),
                 source, f"The loop as a delay system x' = A0 x + A1 x(t - {delay}) (u = -{gain} y(t - {delay})).",
                 accuracy=accurate(inputs)),
    ]
    numerator = _disturbance_numerator(disturbance, order, lam)
    stray = set().union(*(sp.sympify(x).free_symbols for x in numerator or ())) - set(spec.symbols(*inputs))
    if stray:
        raise ValueError(f"the disturbance's numerator uses {', '.join(sorted(map(str, stray)))}, which the loop "
                         "does not")
    forcing = _reference_input(order, lead, g, nn, numerator, inputs, delay, source, accurate(inputs))
    functions += [forcing] if forcing else []
    if declaration.lower:
        start = (f"stable for small {gain} > 0 as checked at the point: Routh's array of D"
                 + (" over lambda and the direction -N(0)/D'(0) of the root at 0 of the integrator" if declaration.zeros
                    else "") + f"; {gain}_star = 0 where it is not")
        lower_edge = "0 < " if declaration.zeros else "0 <= "
    else:
        start, lower_edge = f"stable at {gain} = 0 by the Hurwitz certificate of D", "0 <= "
    crossings = [
        Crossing(f"{gain}_star_exact", parameters + (delay,), "gain", spec.symbols(*parameters, delay),
                 (Output(f"{gain}_star", g_plus, f"critical gain: the smallest {gain} > 0 at which a root reaches the "
                         f"imaginary axis; +inf if none", unit(gain)),
                  Output("omega_star", omega_plus, "angular frequency of the critical root (0 if none)", rate_unit)),
                 source, f"Exact critical gain at the delay {delay}: the loop is stable for {lower_edge}{gain} < "
                 f"{gain}_star (by D-subdivision of the exact characteristic function; {start}).",
                 {"parameter": gain, "upper": f"{gain}_star"}, casadi_guess="omega_star"),
    ]
    if not declaration.lower:
        crossings.append(Crossing(
            f"{delay}_margin_exact", parameters + (gain,), "delay", spec.symbols(*parameters, gain),
            (Output(f"{delay}_margin", tau_margin, f"delay margin: stable for 0 <= {delay} < {delay}_margin; "
                    "+inf if stable for every delay", unit(delay)),
             Output("omega_margin", omega_margin, f"angular frequency of the root that crosses at {delay}_margin "
                    "(0 if none)", rate_unit)),
            source, f"Delay margin at the gain {gain}, by D-subdivision of the exact characteristic function.",
            {"parameter": delay, "upper": f"{delay}_margin"}, casadi_guess="omega_margin"))
    proven = list(certificates) + form_certificates + [
        Certificate(source, f"det(lambda I - A0 - A1 e^(-lambda {delay})) times the leading coefficient of D is "
                    "the characteristic function", realized, "expanded difference is 0"),
    ]
    derived = list(formulas) + [
        Formula("characteristic", source, "Characteristic function D(lambda) + g e^(-lambda T) N(lambda)",
                sp.collect(sp.expand(quasi), sp.exp(-lam * T))),
        Formula("D", source, "D(lambda)", sp.factor(form.D)),
        Formula("N", source, "N(lambda)", sp.factor(form.N)),
    ]
    stability = [StabilityMethod("exact", "delay", "dde_matrices",
                                 "exact delay: rightmost roots of the loop by spectral collocation and Newton "
                                 "refinement", delays=(delay,), forcing="forcing" if forcing else "")]
    symbols = {p.name: p.symbol for p in spec.parameters}
    return Derivation(spec, derived, functions, list(printed), proven, stability,
                      {**symbols, "lam": lam, "s": lam, **(notation or {})},
                      gain_delay=declaration, crossings=crossings)


DISTURBANCE = "input"
"""Where a disturbance enters a :func:`feedback_model` loop by default: at the plant input, added to the
controller's output (a force on the actuated mass of a force loop)."""


def disturbance_numerator(plant: TransferFunction, controller: TransferFunction, disturbance) -> sp.Expr | None:
    """M(s) of y/d = M/(den_C den_P + e^{−sT} num_C num_P) for a disturbance d of the loop
    :func:`loop_quasi_polynomial`: ``"input"`` (d added to the controller's output u, y = P (u + d):
    M = num_P den_C), a :class:`TransferFunction` P_d from d to y over the plant's denominator
    (the plant given from (u, d): y = P u + P_d d, M = num_Pd den_C den_P/den_Pd), or None."""
    if disturbance is None:
        return None
    if disturbance == "input":
        return sp.expand(plant.num * controller.den)
    if not isinstance(disturbance, TransferFunction):
        raise ValueError(f"disturbance must be 'input', a tf from d to the output, or None; not {disturbance!r}")
    ratio = sp.cancel(plant.den / disturbance.den)
    if ratio.has(S):
        raise ValueError(f"the disturbance's tf must share the plant's denominator {plant.den}, not "
                         f"{disturbance.den}")
    return sp.expand(disturbance.num * controller.den * ratio)


def feedback_model(spec: ModelSpec, plant: TransferFunction, controller: TransferFunction, gain: str, delay: str,
                   disturbance=DISTURBANCE, **options) -> Derivation:
    """:func:`delay_model` of the loop ``controller``–``plant`` closed through the delay
    e^{−s·delay} (:func:`loop_quasi_polynomial`), with the plant, controller and loop
    transfer functions in the report, and the ``disturbance`` of :func:`disturbance_numerator`
    (default: at the plant input)."""
    T = spec.symbols(delay)[0]
    lam = LAMBDA
    formulas = [Formula("plant", options.get("equation", "loop"), "Plant P(s)", plant.expr(lam)),
                Formula("controller", options.get("equation", "loop"), "Controller C(s)", controller.expr(lam)),
                Formula("loop", options.get("equation", "loop"), "Open loop C(s) P(s) e^(-s T)",
                        sp.factor(controller.expr(lam) * plant.expr(lam)) * sp.exp(-lam * T)),
                *options.pop("formulas", ())]
    return delay_model(spec, loop_quasi_polynomial(plant, controller, T, lam), gain, delay, formulas=formulas,
                       disturbance=disturbance_numerator(plant, controller, disturbance), **options)
