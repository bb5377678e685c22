"""Declarations shared by every model: parameters, domains, generated functions,
formulas for the report and printed formulas for the errata.

A model module under :mod:`derive.models` exposes ``MODEL`` (a :class:`ModelSpec`)
and ``derive() -> Derivation``; nothing in the generic machinery knows a model.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import sympy as sp

from .. import gain_delay, search
from ..domains import DOMAINS, Range, check_value, domain
from ..manifest import DECLARED_KINDS, KINDS
from . import ranges
from .zero import is_zero


@dataclass(frozen=True)
class Parameter:
    """A model parameter, named after the paper's symbol in ASCII; ``default`` (if
    given) is the value the API uses when a call leaves the parameter out.
    ``typical`` (lo, hi) is the range of values a machine of the model's kind has
    (lo may be 0 for "no lower bound"); a value more than
    :data:`derive.plausible.FACTOR` outside it draws a plausibility warning (a unit
    slip, e.g. a delay of 15 s meant as 15 ms), never an error."""

    name: str
    description: str
    unit: str = "1"
    domain: str = "positive"
    default: float | None = None
    typical: tuple[float, float] | None = None

    def __post_init__(self):
        if self.domain not in DOMAINS:
            raise ValueError(f"domain of {self.name} must be one of {sorted(DOMAINS)}")
        if self.default is not None:
            check_value(self.name, self.default, self.domain)
        if self.typical is not None and not (len(self.typical) == 2 and 0 <= self.typical[0] < self.typical[1]):
            raise ValueError(f"typical range of {self.name} must be (lo, hi) with 0 <= lo < hi")

    @property
    def symbol(self) -> sp.Symbol:
        return parameter_symbol(self.name, self.domain)


def parameter_symbol(name: str, domain_name: str = "positive") -> sp.Symbol:
    """The SymPy symbol of a parameter, with the assumptions its domain gives."""
    return sp.Symbol(name, real=True, **dict(domain(domain_name).assumptions))


@dataclass(frozen=True)
class Output:
    """One output of a generated function: a scalar expression or a matrix."""

    name: str
    expr: object
    description: str
    unit: str = "1"

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(self.expr.shape) if isinstance(self.expr, sp.MatrixBase) else ()


@dataclass(frozen=True)
class Constraint:
    """A relation between inputs that the domain requires, e.g. ``Mp > Mn``."""

    relation: sp.Basic
    text: str


@dataclass(frozen=True)
class Accuracy:
    """Where a generated function's double result is accurate: every output within
    ``rtol`` of the exact value of its expression, relative to the output's largest
    entry (normwise; with ``joint``, to the largest entry of all outputs; a verdict
    output is decided correctly or undecided), for inputs
    inside ``ranges`` (input name -> :class:`~derive.domains.Range`) that satisfy
    ``bounds``. Outside it the generated function refuses: C returns the status of
    the failed condition, Python raises ValueError naming it. The differential tests
    (tests/test_differential.py) check the statement against 50-digit references.

    The C compiled with -DFORCESTAB_REAL=float checks a narrower domain where one is
    declared (``float_ranges``, ``float_bounds``): where float's range (about 1e±38)
    would overflow, or its precision would not carry the result. Python and the double
    C never see it. Its accuracy is measured (benchmarks/accuracy.py --float), not
    declared, and stated in the C header."""

    rtol: float
    ranges: dict = field(default_factory=dict)
    bounds: tuple[Constraint, ...] = ()
    note: str = ""
    joint: bool = False
    """The error is relative to the largest entry of all outputs together (coefficients
    of one polynomial, minors of one matrix) instead of each output's own."""
    scale: float = 0.0
    """The error is relative to max(scale, the exact value) (an output of natural size 1
    that passes through 0, e.g. P = 1 + (P − 1) on a D-subdivision curve)."""
    beyond: float = math.inf
    """An output whose exact modulus exceeds this carries no digits: it only says that
    the modulus exceeds beyond/10 (e.g. a boundary gain far outside the range of the gain)."""
    float_ranges: dict = field(default_factory=dict)
    """Input -> :class:`~derive.domains.Range` of the float build where it is narrower
    than ``ranges`` (within it); it replaces that range's check in float."""
    float_bounds: tuple[Constraint, ...] = ()
    """Further bounds of the float build (checked after every other condition)."""

    def __post_init__(self):
        if not 0 < self.rtol < 1:
            raise ValueError("rtol must lie in (0, 1)")
        for name, r in {**self.ranges, **self.float_ranges}.items():
            if not isinstance(r, Range):
                raise ValueError(f"accurate range of {name} must be a derive.domains.Range")
        for name, r in self.float_ranges.items():
            wide = self.ranges.get(name)
            if wide is not None and not (wide.lo <= r.lo and r.hi <= wide.hi and r != wide):
                raise ValueError(f"float range {r.text(name)} must be narrower than {wide.text(name)}")

    def range(self, name: str, real: str = "double") -> Range | None:
        """The accurate range of input ``name`` in the scalar type ``real`` (None: none)."""
        return (self.float_ranges.get(name) if real == "float" else None) or self.ranges.get(name)

    def typed_conditions(self, inputs: tuple[str, ...], symbols: dict) -> tuple[tuple, ...]:
        """Every condition of the accurate domain as (double, float) constraints, in status
        order: the ranges in input order and the bounds (one condition each, in float
        with its ``float_ranges`` entry where there is one), then the float build's own
        conditions (double None): its ranges of inputs without a double one, its bounds."""
        def ranged(n, real):
            r = self.range(n, real)
            return Constraint(ranges.relation(r, symbols[n]), r.text(n)) if r is not None else None

        shared = tuple((ranged(n, "double"), ranged(n, "float")) for n in inputs if n in self.ranges)
        alone = tuple((None, ranged(n, "float")) for n in inputs if n in self.float_ranges and n not in self.ranges)
        return shared + tuple((c, c) for c in self.bounds) + alone + tuple((None, c) for c in self.float_bounds)

    def conditions(self, inputs: tuple[str, ...], symbols: dict, real: str = "double") -> tuple[Constraint, ...]:
        """The checks of the accurate domain in the scalar type ``real`` (double or float)
        in status order (:meth:`typed_conditions`)."""
        column = ("double", "float").index(real)
        return tuple(pair[column] for pair in self.typed_conditions(inputs, symbols) if pair[column] is not None)

    def without(self, name: str) -> Accuracy:
        """This accuracy without input ``name``: its ranges and the bounds that involve it
        dropped (the accurate domain of a search over ``name``)."""
        free = lambda c: name not in {s.name for s in c.relation.free_symbols}  # noqa: E731
        return replace(self, ranges={n: r for n, r in self.ranges.items() if n != name},
                       bounds=tuple(filter(free, self.bounds)),
                       float_ranges={n: r for n, r in self.float_ranges.items() if n != name},
                       float_bounds=tuple(filter(free, self.float_bounds)))


@dataclass(frozen=True)
class Function:
    """A function emitted in every backend (C, Python, CasADi).

    ``verdict`` names the output that is 1 (stable), 0 (unstable) or NaN (undecided:
    a deciding quantity within its own error bound); where it is NaN, C returns
    FORCESTAB_EUNDECIDED with NaN in every output and Python raises ``Undecided``.
    ``accuracy`` states where the double result can be trusted (:class:`Accuracy`).
    ``gain`` names an input that a controller varies with the others fixed: the C then
    also gets ``<name>_prepare`` (the terms free of the gain, once, into a caller-owned
    struct) and ``<name>_evaluate`` (at one gain); a :class:`Search` needs it of its test."""

    name: str
    inputs: tuple[str, ...]
    outputs: tuple[Output, ...]
    equation: str
    description: str
    domains: dict = field(default_factory=dict)
    constraints: tuple[Constraint, ...] = ()
    definitions: tuple[tuple[sp.Symbol, sp.Expr], ...] = ()
    """Intermediate quantities (symbol, expression) in order, computed before the
    outputs, which may use their symbols (e.g. the entries of a matrix exponential)."""
    accuracy: Accuracy | None = None
    verdict: str = ""
    gain: str = ""
    approximation: str = ""
    """Non-empty for an approximation: what it approximates and how far to trust it
    (shown in the manifest, the C header and the report)."""

    def __post_init__(self):
        if self.gain and self.gain not in self.inputs:
            raise ValueError(f"{self.name}: gain {self.gain!r} is not an input")
        if self.verdict and self.verdict not in [o.name for o in self.outputs]:
            raise ValueError(f"{self.name}: verdict {self.verdict!r} is not an output")
        ranged = set(self.accuracy.ranges) | set(self.accuracy.float_ranges) if self.accuracy is not None else set()
        if ranged - set(self.inputs):
            raise ValueError(f"{self.name}: accurate ranges for non-inputs {ranged - set(self.inputs)}")


@dataclass(frozen=True)
class Formula:
    """A derived formula shown in REPORT.md with the paper's equation number."""

    key: str
    equation: str
    title: str
    expr: object


@dataclass(frozen=True)
class Printed:
    """A formula or value as printed in the paper: data to compare against, classified by
    the rule of :mod:`derive.symbolic.errata` (docs/errata-rule.md).

    ``text`` is SymPy syntax in the paper's notation (``lam`` for lambda); ``derived`` is the key of
    the :class:`Formula` it is compared with. For values, ``digits`` is the
    number of significant digits printed. The rest says what the printed item is, never
    what its verdict should be:

    - ``inputs``: keys of other printed values of the paper from which the paper computed
      this number (its provenance); it is then also recomputed from those printed, rounded
      values by the derived relation (the derived formula holds the inputs' notation
      symbols, or is a rational multiple of the single input's derived value).
    - ``resolution``: a measured value or one read off a figure, with the measurement's
      resolution in the printed unit; compared as measured against predicted, never an erratum.
    - ``up_to_factor``: the printed statement is unchanged by a positive common factor
      (coefficients of an equation = 0, of an inequality against 0); such a factor is a
      normalisation.
    - ``approximation``: the printed formula is stated as an approximation (e.g. ``tau << 1``);
      a difference is then a truncation, its size measured at ``at`` (the paper's values,
      notation names to exact decimals).
    - ``evidence``: keys of derived formulas whose values the report shows as the evidence
      of the verdict.
    """

    key: str
    equation: str
    quantity: str
    text: str
    derived: str
    digits: int | None = None
    note: str = ""
    inputs: tuple[str, ...] = ()
    resolution: str = ""
    up_to_factor: bool = False
    approximation: str = ""
    at: tuple[tuple[str, str], ...] = ()
    evidence: tuple[str, ...] = ()


@dataclass(frozen=True)
class Numbered:
    """A numbered equation of the paper that no printed item compares: ``status`` is
    ``"definition"`` (it defines a symbol or states data; nothing to derive) or
    ``"unchecked"``; ``why`` says what it is or why it cannot be checked."""

    equation: str
    status: str
    why: str


class UnknownParameter(KeyError):
    """A name that is not a parameter of the model (e.g. a misspelt gain or delay in a model
    file): a KeyError whose text is the sentence itself."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


@dataclass(frozen=True)
class Certificate:
    """A symbolic fact proven during the derivation (e.g. a minor is positive).

    ``generate`` refuses a derivation in which a certificate does not hold, unless
    ``expected_failure`` gives the reason it is known not to (shown in the report)."""

    equation: str
    claim: str
    holds: bool
    evidence: str
    expected_failure: str = ""


STABILITY_KINDS = DECLARED_KINDS


@dataclass(frozen=True)
class StabilityMethod:
    """How ``stability`` decides for one method, in terms of generated functions.

    Continuous time (roots in the left half-plane):
    kind ``hurwitz``: ``function`` returns polynomial coefficients a0 (leading) .. an;
    kind ``eigenvalues``: ``function`` returns a state matrix ``A``.
    Discrete time (multipliers inside the unit circle):
    kind ``schur``: ``function`` returns the coefficients of the characteristic
    polynomial of a map, leading first (Schur–Cohn test);
    kind ``map``: ``function`` returns the matrix of a map (spectral radius).
    Exact delay (retarded DDE x' = A0 x + Σ A_i x(t − τ_i)):
    kind ``delay``: ``function`` returns the matrices A0, A1, … and ``delays``
    names the parameter τ_i of each A_i (i ≥ 1); roots by :mod:`derive.spectral`.
    A discrete method's map spans ``period`` sampling steps: the name of the
    parameter holding that number, or empty for a one-step map (vibration
    frequencies of a critical multiplier, :func:`derive.discrete.vibration_frequencies`).
    """

    name: str
    kind: str
    function: str
    description: str
    excluded_roots: int = 0
    delays: tuple[str, ...] = ()
    period: str = ""
    approximates: str = ""
    """The method this one approximates (e.g. ``exact``), empty for an exact method; the
    default method of a model is its first exact one."""
    forcing: str = ""
    """The generated function of the loop's inputs and output on the method's states
    (empty: none declared; ``simulate`` then gives the free response only). Its outputs:
    ``bF`` (column: a unit change of the desired force), ``bd`` (column: a unit
    disturbance force), ``cF`` (row: the contact force); for a continuous method they
    enter x' = … + bF u + bd d, for a map z_{j+1} = Φ z_j + bF u_j (the controller's
    held value) while ``bd`` enters the flow ``flow`` inside a sample,
    z' = flow z + bd d in the time of one sample (the held rows of ``flow`` zero), which
    also gives the motion between the samples."""
    force_unit: str = ""
    """For a dimensionless method: the generated function of the dimensional parameters
    whose first output is the force of one dimensionless unit, in N."""

    def __post_init__(self):
        if self.kind not in STABILITY_KINDS:
            raise ValueError(f"stability kind of {self.name} must be one of {sorted(STABILITY_KINDS)}")
        if KINDS[self.kind].delayed != bool(self.delays):
            raise ValueError(f"stability method {self.name}: delays go with kind 'delay' and only with it")
        if self.period and not self.discrete:
            raise ValueError(f"stability method {self.name}: a period goes with a discrete kind only")

    @property
    def discrete(self) -> bool:
        return KINDS[self.kind].discrete


@dataclass(frozen=True)
class Search:
    """A generated search for the upper edge of the stable interval of a gain.

    The function takes the inputs of the verdict function ``test`` (a generated
    :class:`Function` whose first output is > 0.5 where stable) without ``gain``, and
    returns ``<gain>_max``, the largest probed gain that ``test`` calls stable, and
    ``<gain>_unstable``, the smallest probed gain above it that it calls unstable:
    from ``lower`` (which must be stable) the bracket grows as lower + step·2^k for at
    most ``expansions`` steps (both outputs +inf if it never leaves the stable set), then
    ``iterations`` bisection steps at most narrow it (to adjacent doubles, or to the
    bracket width times 2^−iterations): the policy :data:`derive.search.GENERATED`.
    Fixed iteration bounds, no heap.
    It assumes that the stable set has no gap between ``lower`` and the bracket found.
    Rendered in C and Python; CasADi has no loops of this kind and skips it.

    With ``edge`` (a generated function of the other inputs giving ``D0`` = Φ0 − I, ``col`` and
    ``row`` of a map Φ0 + g·col·row that is rank-one in the gain, a sampled loop) the search
    also solves the edge itself on the unit circle from the bracket (:mod:`derive.unit_circle`)
    and returns it as ``<gain>_star``.
    """

    name: str
    test: str
    gain: str
    lower: float
    step: float
    equation: str
    description: str
    expansions: int = search.EXPANSIONS
    iterations: int = search.ITERATIONS
    edge: str = ""

    @property
    def outputs(self) -> tuple[str, ...]:
        return (f"{self.gain}_max", f"{self.gain}_unstable") + ((f"{self.gain}_star",) if self.edge else ())


CROSSING_SYMBOLS = {"gain": tuple(sp.Symbol(n, real=True)
                                  for n in ("g_minus_", "omega_minus_", "g_plus_", "omega_plus_")),
                    "delay": tuple(sp.Symbol(n, real=True) for n in ("tau_margin_", "omega_margin_"))}
"""What the outputs of a :class:`Crossing` may use besides its inputs: for ``solve="gain"``
the nearest crossing gains g- < 0 < g+ of the form at the delay and their frequencies
(ω = 0 for the static crossing); for ``solve="delay"`` the delay margin and its frequency."""


@dataclass(frozen=True)
class GainDelay:
    """A model's characteristic function in the D-subdivision form
    Q(λ) = λ^z (D(λ) + e^{−λτ} (R(λ) + g N(λ))) with g = ``gain`` − ``offset`` and τ = ``delay``
    (model parameters), D, R and N in the model parameters ``parameters``: ``D``, ``R``, ``N``
    the coefficients in ascending powers of λ of D̃ = D/λ^``zeros``, R̃ = R/λ^``zeros`` and N
    (``zeros``: the order of λ that D and R share, R = (0,) for the form D + g e^{−λτ} N),
    ``p``, ``rho``, ``q`` those of |D(iω)|², |R(iω)|², |N(iω)|² in ascending powers of ω²
    (the gain window of :mod:`derive.gain_delay`); ``real`` when R = 0 and D(iω) conj(N(iω))
    is real for every ω; ``lower``: the stability for g → 0+ is checked at run time
    (:func:`derive.gain_delay._lower_stable`; where no certificate proves it, R ≠ 0). Built by
    :func:`derive.symbolic.dsubdivision.gain_delay`, which proves what the searches need. A
    model whose characteristic function is a product of such factors declares a tuple of them."""

    gain: str
    offset: sp.Expr
    delay: str
    parameters: tuple[str, ...]
    D: tuple[sp.Expr, ...]
    N: tuple[sp.Expr, ...]
    p: tuple[sp.Expr, ...]
    q: tuple[sp.Expr, ...]
    real: bool
    R: tuple[sp.Expr, ...] = (sp.Integer(0),)
    rho: tuple[sp.Expr, ...] = (sp.Integer(0),)
    zeros: int = 0
    lower: bool = False


@dataclass(frozen=True)
class Crossing:
    """A generated exact boundary from the model's :class:`GainDelay` form, without an
    eigenvalue solver (:mod:`derive.gain_delay`, rendered in C and Python, CasADi as an
    implicit function where ``casadi_guess`` names an output holding the frequency).

    ``solve="gain"``: at the delay, the nearest crossing gains on both sides of g = 0;
    ``solve="delay"``: at the gain, the delay margin. ``values`` gives the form's
    parameters and then the delay (or the gain g) as expressions of the ``inputs``;
    the ``outputs`` are expressions of the inputs and :data:`CROSSING_SYMBOLS`.
    ``edges`` says which boundary the outputs are, for the run time: ``parameter``
    (the model parameter whose edge they are, e.g. ``kF``) and ``lower``/``upper``
    (the names of the outputs holding the edges). ``accuracy``: the stated relative
    accuracy of the edges."""

    name: str
    inputs: tuple[str, ...]
    solve: str
    values: tuple[sp.Expr, ...]
    outputs: tuple[Output, ...]
    equation: str
    description: str
    edges: dict
    domains: dict = field(default_factory=dict)
    constraints: tuple[Constraint, ...] = ()
    casadi_guess: str = ""
    accuracy: float = gain_delay.ACCURACY

    def __post_init__(self):
        if self.solve not in CROSSING_SYMBOLS:
            raise ValueError(f"crossing {self.name}: solve must be one of {sorted(CROSSING_SYMBOLS)}")
        if set(self.edges) - {"parameter", "lower", "upper"} or "parameter" not in self.edges:
            raise ValueError(f"crossing {self.name}: edges need 'parameter' and 'lower' and/or 'upper'")

    def symbols(self) -> tuple[sp.Symbol, ...]:
        return CROSSING_SYMBOLS[self.solve]


@dataclass(frozen=True)
class Scaling:
    """How a model's dimensional parameters reach its stability methods: the generated
    :class:`Function` ``function`` maps them (its inputs) to the dimensionless
    parameters of the methods (its outputs). ``linear`` pairs (dimensional,
    dimensionless) whose dimensionless value is a factor times the dimensional one, the
    factor free of it (certified by :func:`linear_pairs`); ``time`` the pair of the
    delay, whose factor is the time scale (characteristic roots in 1/s are the
    dimensionless ones times it)."""

    function: str
    linear: tuple[tuple[str, str], ...]
    time: tuple[str, str] | None = None


def linear_pairs(scaling: Scaling, function: Function, spec: ModelSpec) -> Certificate:
    """The certificate that every pair of ``scaling.linear`` is linear and homogeneous:
    the output is its dimensional input times an expression free of it."""
    outputs = {o.name: o.expr for o in function.outputs}
    failed = []
    for dim, dimless in scaling.linear:
        x = spec.parameter(dim).symbol
        expr = outputs[dimless]
        if not is_zero(expr - x * sp.diff(expr, x)) or sp.diff(expr, x, 2) != 0:
            failed.append(f"{dimless}({dim})")
    pairs = ", ".join(f"{b} = c {a}" for a, b in scaling.linear)
    return Certificate(function.equation, f"the dimensionless {pairs} with c free of the dimensional value",
                       not failed, "; ".join(failed) or "d2/dx2 = 0 and expr = x d/dx expr")


@dataclass(frozen=True)
class TestPoints:
    """Valid test points of a model, declared in its file (``TEST_POINTS``) for the
    generic tests of its generated functions: ``values`` gives a valid value of every
    parameter without a default (inside its domain, meeting every requirement);
    ``ranges`` the sampling of random points per parameter, (low, high) uniform or a list
    of values to choose from (a parameter not listed takes its valid value times
    U(0.5, 2)); ``violations`` maps a requirement's text to overrides of the valid point
    that break it."""

    __test__ = False  # not a pytest class

    values: dict = field(default_factory=dict)
    ranges: dict = field(default_factory=dict)
    violations: dict = field(default_factory=dict)


@dataclass(frozen=True)
class ModelSpec:
    """What a model is, cheap to import: name, paper, parameters."""

    name: str
    paper: str
    title: str
    parameters: tuple[Parameter, ...]

    def parameter(self, name: str) -> Parameter:
        for p in self.parameters:
            if p.name == name:
                return p
        raise UnknownParameter(f"{self.name} has no parameter {name!r} (its parameters: "
                               f"{', '.join(p.name for p in self.parameters) or 'none'})")

    def symbols(self, *names: str) -> tuple[sp.Symbol, ...]:
        return tuple(self.parameter(n).symbol for n in names)


@dataclass
class Derivation:
    """Everything derived for one model: declarations only. Report tables and figures
    come from the model's study (:mod:`derive.studies`), which takes a derivation."""

    spec: ModelSpec
    formulas: list[Formula]
    functions: list[Function]
    printed: list[Printed]
    certificates: list[Certificate]
    stability: list[StabilityMethod]
    notation: dict = field(default_factory=dict)
    searches: list[Search] = field(default_factory=list)
    gain_delay: GainDelay | tuple[GainDelay, ...] | None = None
    crossings: list[Crossing] = field(default_factory=list)
    scaling: Scaling | None = None
    numbered: list[Numbered] = field(default_factory=list)

    def factors(self) -> tuple[GainDelay, ...]:
        """The factors of the gain–delay form (one for a single form, none without)."""
        if self.gain_delay is None:
            return ()
        return self.gain_delay if isinstance(self.gain_delay, tuple) else (self.gain_delay,)

    def function(self, name: str) -> Function:
        for f in self.functions:
            if f.name == name:
                return f
        raise KeyError(name)

    def formula(self, key: str) -> Formula:
        for f in self.formulas:
            if f.key == key:
                return f
        raise KeyError(key)
