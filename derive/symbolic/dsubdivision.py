"""D-subdivision of a characteristic quasi-polynomial in the plane of a gain g and
a delay τ: the curves on which a root crosses the imaginary axis. Knows no model.

For Q(λ) = D(λ) + g e^{−λτ} N(λ), a root λ = iω (ω > 0) needs
e^{−iωτ} = −D(iω) / (g N(iω)); splitting into real and imaginary parts gives

    g(ω) = |D(iω)| / |N(iω)|,
    cos ωτ = −Re(D N̄) / (g |N|²),   sin ωτ = Im(D N̄) / (g |N|²),

so the boundary is the family of curves (τ_k(ω), g(ω)), τ_k = (θ(ω) + 2πk)/ω with
θ ∈ (0, 2π], k = 0, 1, 2, …; a real root crosses at λ = 0 where g = −D(0)/N(0).
The curves are followed numerically by :mod:`derive.crossings`.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from . import criteria
from .charpoly import LAMBDA, delays_in
from .declarations import Certificate, Function, GainDelay, Output
from .zero import is_zero


@dataclass(frozen=True)
class GainDelayForm:
    """Q(λ) = λ^zero_roots (D(λ) + g e^{−λτ} N(λ)), D and N polynomials in λ."""

    gain: sp.Symbol
    delay: sp.Expr
    D: sp.Expr
    N: sp.Expr
    zero_roots: int


@dataclass(frozen=True)
class Curves:
    """Symbolic crossing curves in the real frequency ``omega``."""

    omega: sp.Symbol
    gain: sp.Expr
    cos: sp.Expr
    sin: sp.Expr
    theta: sp.Expr
    tau0: sp.Expr
    static_gain: sp.Expr


def gain_delay_form(quasi, gain: sp.Symbol, lam=LAMBDA) -> GainDelayForm:
    """Split ``quasi`` as D(λ) + g e^{−λτ} N(λ) with one delay τ and the gain g only
    in the delayed term; common structural factors λ are removed. ValueError if the
    quasi-polynomial does not have this form."""
    quasi = sp.expand(quasi)
    delays = delays_in(quasi, lam)
    if len(delays) != 1:
        raise ValueError(f"need exactly one delay, found {len(delays)}")
    tau = delays[0]
    e = sp.exp(-lam * tau)
    delayed = sp.expand(quasi.coeff(e))
    d = sp.expand(quasi - delayed * e)
    n = sp.expand(delayed / gain)
    if d.has(gain) or n.has(gain) or d.has(sp.exp) or n.has(sp.exp) or sp.expand(n * gain - delayed) != 0:
        raise ValueError(f"the quasi-polynomial is not D(λ) + {gain} e^(-λ{tau}) N(λ)")
    zeros = 0
    while sp.expand(d.subs(lam, 0)) == 0 and sp.expand(n.subs(lam, 0)) == 0 and (d != 0 or n != 0):
        d, n = sp.expand(sp.cancel(d / lam)), sp.expand(sp.cancel(n / lam))
        zeros += 1
    return GainDelayForm(gain, tau, d, n, zeros)


def crossing_curves(form: GainDelayForm, lam=LAMBDA, omega: sp.Symbol | None = None) -> Curves:
    """The curves g(ω), θ(ω) and τ_0(ω) = θ/ω by the real/imaginary split."""
    w = omega if omega is not None else sp.Symbol("omega", positive=True)
    dr, di = (sp.expand(x) for x in sp.expand_complex(form.D.subs(lam, sp.I * w)).as_real_imag())
    nr, ni = (sp.expand(x) for x in sp.expand_complex(form.N.subs(lam, sp.I * w)).as_real_imag())
    n2 = nr**2 + ni**2
    g = sp.sqrt((dr**2 + di**2) / n2)
    cos = -(dr * nr + di * ni) / (g * n2)
    sin = (di * nr - dr * ni) / (g * n2)
    theta = sp.atan2(-sin, -cos) + sp.pi
    static = sp.cancel(-form.D.subs(lam, 0) / form.N.subs(lam, 0)) if form.N.subs(lam, 0) != 0 else sp.oo
    return Curves(w, g, cos, sin, theta, theta / w, static)


def crossing_speed(form: GainDelayForm, lam=LAMBDA) -> sp.Expr:
    """E(λ) with dλ/dg = E(λ)/g at a root on a crossing curve: from
    Q = D + g e^{−λτ} N = 0, dλ/dg = D N / (g (D′N − D N′ + τ D N)). A pair of roots
    enters the right half-plane with growing g where Re E(iω) > 0."""
    d, n = form.D, form.N
    return d * n / (sp.diff(d, lam) * n - d * sp.diff(n, lam) + form.delay * d * n)


@dataclass(frozen=True)
class AffineGainDelayForm:
    """Q(λ) = λ^zero_roots (D(λ) + e^{−λτ} (R(λ) + g N(λ))), D, R and N polynomials
    in λ: the gain g is one of several gains fed back through the delay."""

    gain: sp.Symbol
    delay: sp.Expr
    D: sp.Expr
    R: sp.Expr
    N: sp.Expr
    zero_roots: int


def affine_gain_delay_form(quasi, gain: sp.Symbol, lam=LAMBDA) -> AffineGainDelayForm:
    """Split ``quasi`` as D(λ) + e^{−λτ} (R(λ) + g N(λ)) with one delay τ and the gain
    g only in the delayed term, affinely; common structural factors λ are removed.
    ValueError if the quasi-polynomial does not have this form."""
    quasi = sp.expand(quasi)
    delays = delays_in(quasi, lam)
    if len(delays) != 1:
        raise ValueError(f"need exactly one delay, found {len(delays)}")
    tau = delays[0]
    e = sp.exp(-lam * tau)
    delayed = sp.expand(quasi.coeff(e))
    d = sp.expand(quasi - delayed * e)
    n = sp.expand(delayed.coeff(gain))
    r = sp.expand(delayed - n * gain)
    if any(p.has(gain) or p.has(sp.exp) for p in (d, r, n)) or n == 0:
        raise ValueError(f"the quasi-polynomial is not D(λ) + e^(-λ{tau}) (R(λ) + {gain} N(λ))")
    zeros = 0
    while all(sp.expand(p.subs(lam, 0)) == 0 for p in (d, r, n)):
        d, r, n = (sp.expand(sp.cancel(p / lam)) for p in (d, r, n))
        zeros += 1
    return AffineGainDelayForm(gain, tau, d, r, n, zeros)


@dataclass(frozen=True)
class AffineCurves:
    """The branches g₊(ω) ≥ g₋(ω) of the crossing curves of an affine form, real where
    ``radicand`` ≥ 0 (no crossing at ω otherwise)."""

    plus: Curves
    minus: Curves
    radicand: sp.Expr


def affine_crossing_curves(form: AffineGainDelayForm, lam=LAMBDA, omega: sp.Symbol | None = None) -> AffineCurves:
    """The two branches g±(ω) of the crossing curves of an affine form.

    A root λ = iω needs |R + g N| = |D| at λ = iω, a quadratic in g:
    |N|² g² + 2 Re(R N̄) g + |R|² − |D|² = 0, so
    g± = (−Re(R N̄) ± √(Re(R N̄)² − |N|² (|R|² − |D|²))) / |N|²
    (real where the radicand is ≥ 0; its root is taken of max(radicand, 0), so that
    every branch evaluates to a real number), and then e^{−iωτ} = −D conj(R + g N) / |D|²:
    cos ωτ = −Re(D conj(R + g N)) / |D|², sin ωτ = Im(D conj(R + g N)) / |D|².
    The static crossing (λ = 0) is at g = −(D(0) + R(0)) / N(0)."""
    w = omega if omega is not None else sp.Symbol("omega", positive=True)

    def parts(p):
        return [sp.expand(x) for x in sp.expand_complex(p.subs(lam, sp.I * w)).as_real_imag()]

    (dr, di), (rr, ri), (nr, ni) = parts(form.D), parts(form.R), parts(form.N)
    n2, d2 = nr**2 + ni**2, dr**2 + di**2
    cross = rr * nr + ri * ni
    radicand = cross**2 - n2 * (rr**2 + ri**2 - d2)
    n0 = form.N.subs(lam, 0)
    static = sp.cancel(-(form.D + form.R).subs(lam, 0) / n0) if n0 != 0 else sp.oo
    # Where the radicand takes both signs on the domain, SymPy's Max can drop neither argument:
    # built unevaluated (the same Max, without its comparisons of the radicand with 0).
    clipped = sp.Max(radicand, 0, evaluate=not criteria.takes_signs(radicand, (1, -1)))
    branches = []
    for sign in (1, -1):
        g = (-cross + sign * sp.sqrt(clipped)) / n2
        pr, pi = rr + g * nr, ri + g * ni
        cos = -(dr * pr + di * pi) / d2
        sin = (di * pr - dr * pi) / d2
        theta = sp.atan2(-sin, -cos) + sp.pi
        branches.append(Curves(w, g, cos, sin, theta, theta / w, static))
    return AffineCurves(branches[0], branches[1], radicand)


def affine_crossing_speed(form: AffineGainDelayForm, lam=LAMBDA) -> sp.Expr:
    """dλ/dg at a root of D + e^{−λτ} (R + g N) = 0, in λ and g: with
    e^{−λτ} = −D/(R + g N) at the root,
    dλ/dg = D N / ((R + g N) D′ − D (R′ + g N′) + τ D (R + g N)).
    A pair of roots enters the right half-plane with growing g where Re dλ/dg > 0."""
    d, r, n, g = form.D, form.R, form.N, form.gain
    p = r + g * n
    return d * n / (p * sp.diff(d, lam) - d * sp.diff(p, lam) + form.delay * d * p)


def _coefficients(expr, var) -> tuple[sp.Expr, ...]:
    """Coefficients of the polynomial ``expr`` in ``var``, ascending."""
    return tuple(sp.expand(c) for c in reversed(sp.Poly(expr, var).all_coeffs()))


def _squared_magnitude(coeffs, w, x) -> tuple[sp.Expr, ...]:
    """Coefficients (ascending in x = ω²) of |c(iω)|² for real coefficients c (ascending in λ)."""
    value = sum(c * (sp.I * w)**k for k, c in enumerate(coeffs))
    re, im = (sp.expand(e) for e in sp.expand_complex(sp.expand(value)).as_real_imag())
    poly = sp.Poly(sp.expand(re**2 + im**2), w)
    if any(k % 2 for (k,), c in poly.terms() if c != 0):
        raise ValueError("|c(i omega)|^2 must be even in omega")
    degree = poly.degree() // 2
    return tuple(sp.expand(poly.coeff_monomial(w**(2 * k))) for k in range(degree + 1))


def positivity(expr) -> tuple[bool, str]:
    """Whether the polynomial ``expr`` in the (nonnegative or positive) parameters is proven
    positive: by the signs of its terms (:func:`~derive.symbolic.criteria.positive_where_nonnegative`),
    else by dominating each negative term with two positive ones
    (:func:`~derive.symbolic.criteria.positive_by_am_gm`); a rational ``expr`` by its numerator
    where its denominator is proven positive. The evidence names the proof, or why neither
    applies."""
    top, bottom = sp.fraction(sp.together(sp.expand(expr)))
    if bottom != 1:
        ok, signs = criteria.positive_where_nonnegative(bottom)
        if not ok:
            return False, f"denominator {bottom}: {signs}"
        expr = sp.expand(top)
    ok, signs = criteria.positive_where_nonnegative(expr)
    if ok:
        return True, signs
    if sp.expand(expr).free_symbols and all(s.is_nonnegative for s in sp.expand(expr).free_symbols):
        ok, grouped = criteria.positive_by_am_gm(expr)
        if ok:
            return True, f"{signs}; AM-GM: {grouped}"
        return False, f"{signs}; AM-GM: {grouped}"
    return False, signs


RUN_TIME = ("not proven symbolically: a run-time requirement, checked at each point by the crossing search "
            "(Routh's array of D at the point, and the direction of the root at lambda = 0 where D(0) = 0), which "
            "answers 0 (no stable interval next to g = 0) where it fails and undecided on a zero pivot")
"""What a certificate that the symbolic proofs could not give becomes where the model allows run-time checks."""


def gain_delay(form: GainDelayForm, gain: str, offset, delay: str, parameters: tuple[str, ...], equation: str,
               lam=LAMBDA, run_time: bool = False) -> tuple[GainDelay, list[Certificate]]:
    """The declaration of a gain–delay form for the exact crossing searches, and the
    certificates they rest on: deg N < deg D (retarded: |g(ω)| grows without bound, so
    the gain window is bounded); D(iω) conj(N(iω)) real for every ω (the real case), or
    else D Hurwitz for every admissible parameter (no root of D on the imaginary axis,
    which the scan needs, and g = 0 stable). ``equation`` is the source's number of the
    characteristic function.

    A simple root of D at λ = 0 (an integrator in the loop, D(0) = 0 ≠ N(0)): at g = 0 the
    loop has that root; by the implicit function theorem on D(λ) + g e^{−λτ} N(λ) = 0 it
    moves as dλ/dg = −N(0)/D′(0) = −N(0)/D̃(0) (D̃ = D/λ), into the left half-plane for small
    g > 0 iff N(0) D̃(0) > 0; the other roots are those of D̃, which must be Hurwitz. The
    searches then take D̃ with ``zeros`` = 1 and check both at run time (``lower``), and the
    certificates prove what they can of them. With ``run_time``, a Hurwitz (or direction)
    certificate that no proof gives becomes a run-time requirement (:data:`RUN_TIME`: the
    declaration's ``lower``), shown in the report with its reason, instead of a refusal."""
    w, x = sp.Symbol("omega_", positive=True), sp.Symbol("x_", positive=True)
    full, n = _coefficients(form.D, lam), _coefficients(form.N, lam)
    integrators = 0
    while integrators < len(full) - 1 and sp.expand(full[integrators]) == 0:
        integrators += 1
    if integrators > 1:
        raise ValueError(f"D(lambda) has a root of order {integrators} at lambda = 0 ({integrators} integrators in "
                         "the loop): for small gains the roots leave 0 as lambda^k = -g N(0)/..., some into the right "
                         "half-plane or along the imaginary axis; only a single integrator is supported")
    d = full[integrators:]
    p, q = _squared_magnitude(full, w, x), _squared_magnitude(n, w, x)
    value_d = sum(c * (sp.I * w)**k for k, c in enumerate(full))
    value_n = sum(c * (sp.I * w)**k for k, c in enumerate(n))
    cross = sp.expand(sp.im(sp.expand_complex(sp.expand(value_d * sp.conjugate(value_n)))))
    real = not integrators and is_zero(cross)
    degree_d, degree_n = sp.degree(form.D, lam), sp.degree(form.N, lam)
    lead = sp.Poly(form.D, lam).LC()
    certificates = [Certificate(equation, "deg N < deg D with a nonzero leading coefficient of D: retarded, "
                                "the crossing gain abs D(i omega) / abs N(i omega) grows without bound, so every "
                                "crossing with a gain of at most G lies in a bounded window of omega",
                                degree_n < degree_d and bool(lead.is_nonzero or sp.ask(sp.Q.nonzero(lead))),
                                f"deg D = {degree_d}, deg N = {degree_n}, leading coefficient {lead}")]
    lower = bool(integrators)
    if real:
        certificates.append(Certificate(equation, "D(i omega) conj N(i omega) is real for every omega: "
                                        "crossings only at omega tau = k pi", True, "imaginary part expands to 0"))
    else:
        minors = criteria.hurwitz_minors(list(reversed(d)))
        proofs = [positivity(m_) for m_ in minors]
        name = "D(lambda)/lambda" if integrators else "D(lambda)"
        holds = all(ok for ok, _ in proofs) and bool(lead.is_positive)
        evidence = "; ".join(f"Delta{k + 1}: {e}" for k, (_, e) in enumerate(proofs))
        claim = (f"{name} is Hurwitz wherever the parameters are admissible (positive Hurwitz minors): no root of "
                 f"{'D/lambda' if integrators else 'D'} on the imaginary axis, "
                 + ("the other roots of g = 0 are stable" if integrators else "g = 0 is stable"))
        certificates.append(Certificate(equation, claim, holds, evidence,
                                        RUN_TIME if run_time and not holds else ""))
        lower = lower or (run_time and not holds)
    if integrators:
        product = sp.expand(n[0] * d[0])
        holds, evidence = positivity(product)
        certificates.append(Certificate(
            equation, "at g = 0 the loop has the root lambda = 0 (an integrator: D(0) = 0 != N(0)); it moves as "
            "d lambda / d g = -N(0) / D'(0) (implicit function of D(lambda) + g e^(-lambda tau) N(lambda) = 0), "
            "into the left half-plane for small g > 0: N(0) D'(0) > 0", holds,
            f"N(0) D'(0) = {product}: {evidence}", RUN_TIME if run_time and not holds else ""))
    return GainDelay(gain, sp.sympify(offset), delay, tuple(parameters), d, n, p, q, bool(real),
                     zeros=integrators, lower=lower), certificates


def affine_gain_delay(form: AffineGainDelayForm, gain: str, offset, delay: str, parameters: tuple[str, ...],
                      equation: str, lam=LAMBDA) -> tuple[GainDelay, list[Certificate]]:
    """The declaration of an affine gain–delay form D + e^{−λτ} (R + g N) for the exact
    crossing searches, and the certificates they rest on: deg R < deg D and deg N < deg D
    with a nonzero leading coefficient of D (retarded: every crossing with |g| <= G lies in
    the bounded window where |D|² <= 2 |R|² + 2 G² |N|², see :mod:`derive.gain_delay`). No
    certificate gives the stability next to g = 0 (it depends on the delay): the searches
    check it at run time (``lower``). D and R are divided by the power of λ they share;
    ``equation`` is the source's number of the characteristic function."""
    w = sp.Symbol("omega_", positive=True)
    d, r, n = (_coefficients(e, lam) if e != 0 else (sp.Integer(0),) for e in (form.D, form.R, form.N))
    p, rho, q = (_squared_magnitude(c, w, None) if any(x != 0 for x in c) else (sp.Integer(0),) for c in (d, r, n))
    zeros = 0
    while len(d) > 1 and d[0] == 0 and r[0] == 0:
        d, r, zeros = d[1:], (r[1:] or (sp.Integer(0),)), zeros + 1
    degree_d = sp.degree(form.D, lam)
    degree_r = sp.degree(form.R, lam) if form.R != 0 else -1
    degree_n = sp.degree(form.N, lam)
    lead = sp.Poly(form.D, lam).LC()
    certificates = [Certificate(equation, "deg R < deg D and deg N < deg D with a nonzero leading coefficient of D: "
                                "retarded; a crossing with abs(g) <= G has abs D <= abs R + G abs N, so it lies in the "
                                "bounded window of omega where abs D^2 <= 2 abs R^2 + 2 G^2 abs N^2",
                                degree_r < degree_d and degree_n < degree_d
                                and bool(lead.is_nonzero or sp.ask(sp.Q.nonzero(lead))),
                                f"deg D = {degree_d}, deg R = {degree_r}, deg N = {degree_n}, leading coefficient "
                                f"{lead}")]
    return GainDelay(gain, sp.sympify(offset), delay, tuple(parameters), d, n, p, q, False, r, rho, zeros,
                     True), certificates


FORM_FUNCTION = "gain_delay_form"
"""The generated function holding a model's gain–delay form (the run time's margins read it)."""


def form_function(form: GainDelay, spec, equation: str, accuracy=None) -> Function:
    """The generated function of the coefficients of D, N, |D(iω)|², |N(iω)|² of a form,
    accurate as ``accuracy`` (a :class:`~derive.symbolic.declarations.Accuracy`) states; ``equation``
    is the source's number of the characteristic function."""
    gain = f"{form.gain} - {form.offset}" if form.offset != 0 else form.gain
    return Function(FORM_FUNCTION, form.parameters,
                    (Output("D", sp.Matrix(form.D), "coefficients of D(lambda)" + (f"/lambda^{form.zeros}" if form.zeros
                                                                                   else "") + ", ascending powers"),
                     Output("N", sp.Matrix(form.N), "coefficients of N(lambda), ascending powers"),
                     Output("p", sp.Matrix(form.p), "coefficients of |D(i omega)|^2, ascending powers of omega^2"),
                     Output("q", sp.Matrix(form.q), "coefficients of |N(i omega)|^2, ascending powers of omega^2")),
                    equation, f"The characteristic function as D(lambda) + g e^(-lambda {form.delay}) N(lambda), "
                    f"g = {gain}: the D-subdivision form of the exact crossing searches.", accuracy=accuracy)
