"""The manifest as typed data: what ``generated/manifest.json`` holds about every model
(its parameters, every generated function in every backend with its inputs, outputs,
requirements and accurate domain, the searches and crossings among them, its stability
methods), as frozen dataclasses. The build layer writes the manifest through these
(:mod:`derive.pipeline.outputs`), the run time reads it by attribute
(:func:`derive.runtime.manifest`); ``X.from_json(data)`` reads the JSON and
``x.to_json()`` writes exactly the JSON that was read.

The facts both layers share are defined here once: the backends (:data:`BACKENDS`) and
the kinds of stability method with their properties (:data:`KINDS`). Standard library
only; knows no model."""
from __future__ import annotations

from dataclasses import dataclass, field

BACKENDS = ("c", "python", "casadi")
"""Every backend by name, in the order the build layer renders them and the manifest
lists them: a folder each in :mod:`derive.codegen.backends`, a caller each in
:data:`derive.runtime.CALLERS`."""

POLYNOMIAL, MATRIX, DELAY_SYSTEM = "polynomial", "matrix", "delay system"
"""What the generated function of a stability method returns (:attr:`StabilityKind.data`)."""


@dataclass(frozen=True)
class StabilityKind:
    """A kind of stability method: whether it decides on the multipliers of a map
    (``discrete``: stable inside the unit disk) or on roots in continuous time (stable
    in the open left half-plane); what its generated function returns (``data``:
    :data:`POLYNOMIAL` coefficients a0 (leading) … an, a :data:`MATRIX`, or the matrices
    A0, A1, … of a :data:`DELAY_SYSTEM` whose delays are extra inputs); what decides, in
    words (``decides_by``); and the kind it ``approximates`` (a kind derived from that
    one at run time, which no model declares). The code that decides is
    :data:`derive.decide.DECIDERS`."""

    name: str
    discrete: bool
    data: str
    decides_by: str
    approximates: str = ""

    @property
    def declared(self) -> bool:
        """Whether a model may declare a method of this kind (else it is derived)."""
        return not self.approximates

    @property
    def polynomial(self) -> bool:
        return self.data == POLYNOMIAL

    @property
    def delayed(self) -> bool:
        """Whether the method decides on a delay system (its delays are extra inputs)."""
        return self.data == DELAY_SYSTEM


KINDS: dict[str, StabilityKind] = {k.name: k for k in (
    StabilityKind("hurwitz", False, POLYNOMIAL, "Liénard–Chipart conditions on a characteristic polynomial"),
    StabilityKind("eigenvalues", False, MATRIX, "eigenvalues of a state matrix"),
    StabilityKind("schur", True, POLYNOMIAL, "Schur–Cohn conditions on the polynomial of a map"),
    StabilityKind("map", True, MATRIX, "spectral radius of a map"),
    StabilityKind("delay", False, DELAY_SYSTEM,
                  "rightmost roots of the exact quasi-polynomial (spectral collocation + Newton, argument principle)"),
    StabilityKind("pade", False, DELAY_SYSTEM, "Padé approximation of the delays, eigenvalues", approximates="delay"),
)}
"""Every kind of stability method by name."""
DECLARED_KINDS = tuple(name for name, kind in KINDS.items() if kind.declared)
"""Kinds a model may declare; the others are derived from these at run time (``pade`` from ``delay``)."""


def _optional(**items) -> dict:
    """The items whose value is given (not None)."""
    return {k: v for k, v in items.items() if v is not None}


@dataclass(frozen=True)
class Condition:
    """A requirement between inputs or a condition of the accurate domain: its ``text``,
    its test as a Python expression of the inputs (``python``; None for a condition of
    the float build, which only the C checks) and the C status that reports it."""

    text: str
    c_status: int
    python: str | None = None

    @classmethod
    def from_json(cls, data: dict) -> Condition:
        return cls(data["text"], data["c_status"], data.get("python"))

    def to_json(self) -> dict:
        return {"text": self.text, **_optional(python=self.python), "c_status": self.c_status}


@dataclass(frozen=True)
class Accuracy:
    """The accurate domain of a function: the relative accuracy ``rtol`` of its outputs
    inside it, the ``statement`` in words and its ``conditions``; where the float build
    of the C is accurate in a narrower domain, its statement and conditions."""

    rtol: float
    statement: str
    conditions: tuple[Condition, ...]
    float_statement: str | None = None
    float_conditions: tuple[Condition, ...] | None = None

    def conditions_of(self, real: str) -> tuple[Condition, ...]:
        """The conditions the C compiled for the scalar type ``real`` checks."""
        return self.float_conditions if real == "float" and self.float_conditions is not None else self.conditions

    @classmethod
    def from_json(cls, data: dict) -> Accuracy:
        floats = data.get("float_conditions")
        return cls(data["rtol"], data["statement"], tuple(map(Condition.from_json, data["conditions"])),
                   data.get("float_statement"), None if floats is None else tuple(map(Condition.from_json, floats)))

    def to_json(self) -> dict:
        return {"rtol": self.rtol, "statement": self.statement, "conditions": [c.to_json() for c in self.conditions],
                **({"float_statement": self.float_statement,
                    "float_conditions": [c.to_json() for c in self.float_conditions]}
                   if self.float_conditions is not None else {})}


@dataclass(frozen=True)
class Input:
    """An input of a function: the model parameter it is, with its unit, meaning and
    domain (``domain`` the name in :mod:`derive.domains`, ``domain_text`` in words)."""

    name: str
    unit: str
    description: str
    domain: str
    domain_text: str

    @classmethod
    def from_json(cls, data: dict) -> Input:
        return cls(data["name"], data["unit"], data["description"], data["domain"], data["domain_text"])

    def to_json(self) -> dict:
        return {"name": self.name, "unit": self.unit, "description": self.description, "domain": self.domain,
                "domain_text": self.domain_text}


@dataclass(frozen=True)
class Output:
    """An output of a function: a scalar (``shape`` ()) or a matrix (rows, columns);
    ``optional``: the C caller may pass NULL for it, which skips its computation (a search's edge)."""

    name: str
    shape: tuple[int, ...]
    unit: str
    description: str
    optional: bool = False

    @property
    def size(self) -> int:
        """The number of values it holds (1 for a scalar)."""
        size = 1
        for s in self.shape:
            size *= s
        return size

    @classmethod
    def from_json(cls, data: dict) -> Output:
        return cls(data["name"], tuple(data["shape"]), data["unit"], data["description"], data.get("optional", False))

    def to_json(self) -> dict:
        data = {"name": self.name, "shape": list(self.shape), "unit": self.unit, "description": self.description}
        return data | {"optional": True} if self.optional else data


@dataclass(frozen=True)
class Prepared:
    """The C entry points of a function whose gain-independent part is prepared once
    (``prepare``), then evaluated per ``gain`` (``evaluate``) on the ``prepared`` struct."""

    gain: str
    prepare: str
    evaluate: str
    prepared: str

    @classmethod
    def from_json(cls, data: dict) -> Prepared:
        return cls(data["gain"], data["prepare"], data["evaluate"], data["prepared"])

    def to_json(self) -> dict:
        return {"gain": self.gain, "prepare": self.prepare, "evaluate": self.evaluate, "prepared": self.prepared}


@dataclass(frozen=True)
class Search:
    """A generated search of the stable edge of ``gain`` by the verdict function
    ``test``: from ``lower`` in steps of ``step``, at most ``expansions`` doublings and
    ``iterations`` bisections; how its unstable and undecided ends are reported."""

    test: str
    gain: str
    lower: float
    step: float
    expansions: int
    iterations: int
    unstable_status: str
    undecided_status: str

    @classmethod
    def from_json(cls, data: dict) -> Search:
        return cls(data["test"], data["gain"], data["lower"], data["step"], data["expansions"], data["iterations"],
                   data["unstable_status"], data["undecided_status"])

    def to_json(self) -> dict:
        return {"test": self.test, "gain": self.gain, "lower": self.lower, "step": self.step,
                "expansions": self.expansions, "iterations": self.iterations,
                "unstable_status": self.unstable_status, "undecided_status": self.undecided_status}


@dataclass(frozen=True)
class Edges:
    """Which boundary the outputs of a crossing are: the swept ``parameter`` and the
    names of the outputs holding its ``lower`` and ``upper`` edge (either may be absent)."""

    parameter: str
    lower: str | None = None
    upper: str | None = None

    @classmethod
    def from_json(cls, data: dict) -> Edges:
        return cls(data["parameter"], data.get("lower"), data.get("upper"))

    def to_json(self) -> dict:
        return {"parameter": self.parameter, **_optional(lower=self.lower, upper=self.upper)}


@dataclass(frozen=True)
class CasadiGuess:
    """The start of an exact crossing's implicit function in CasADi: the Python output
    ``from_`` gives the value of its ``input``."""

    input: str
    from_: str

    @classmethod
    def from_json(cls, data: dict) -> CasadiGuess:
        return cls(data["input"], data["from"])

    def to_json(self) -> dict:
        return {"input": self.input, "from": self.from_}


@dataclass(frozen=True)
class Crossing:
    """A generated crossing: what it ``solve``\\ s for (the gain or the delay), its
    ``edges``, their stated relative ``accuracy``, how it finds them (``method``, in
    words) and, for CasADi, the guess of its implicit function."""

    solve: str
    edges: Edges
    accuracy: float
    method: str
    casadi_guess: CasadiGuess | None = None

    @classmethod
    def from_json(cls, data: dict) -> Crossing:
        guess = data.get("casadi_guess")
        return cls(data["solve"], Edges.from_json(data["edges"]), data["accuracy"], data["method"],
                   None if guess is None else CasadiGuess.from_json(guess))

    def to_json(self) -> dict:
        return {"solve": self.solve, "edges": self.edges.to_json(), "accuracy": self.accuracy, "method": self.method,
                **({"casadi_guess": self.casadi_guess.to_json()} if self.casadi_guess is not None else {})}


@dataclass(frozen=True)
class Function:
    """A generated function (``kind`` function, search or crossing): its source
    ``equation`` and ``description``, what it approximates (``approximation``, empty
    if exact), its symbol in each backend (``backends``) and the files holding it
    (``files``: a path, or several), its inputs and outputs, its requirements
    (``constraints``) and accurate domain (``accuracy``, None if it declares none);
    for a verdict function the output that is the ``verdict`` and how an undecided one
    is reported; the C entry points of a ``prepared`` gain; a search's or a crossing's
    own part (``search``, ``crossing``)."""

    name: str
    kind: str
    equation: str
    description: str
    backends: dict[str, str]
    files: dict[str, str | tuple[str, ...]]
    inputs: tuple[Input, ...]
    outputs: tuple[Output, ...]
    constraints: tuple[Condition, ...]
    accuracy: Accuracy | None
    approximation: str = ""
    verdict: str = ""
    undecided_status: str = ""
    prepared: Prepared | None = None
    search: Search | None = None
    crossing: Crossing | None = None

    @property
    def input_names(self) -> list[str]:
        return [i.name for i in self.inputs]

    @classmethod
    def from_json(cls, data: dict) -> Function:
        return cls(
            data["name"], data["kind"], data["equation"], data["description"], dict(data["backends"]),
            {b: (p if isinstance(p, str) else tuple(p)) for b, p in data["files"].items()},
            tuple(map(Input.from_json, data["inputs"])), tuple(map(Output.from_json, data["outputs"])),
            tuple(map(Condition.from_json, data["constraints"])),
            None if data["accuracy"] is None else Accuracy.from_json(data["accuracy"]),
            data.get("approximation", ""), data.get("verdict", ""), data.get("undecided_status", ""),
            *(None if data.get(part) is None else kind.from_json(data[part])
              for part, kind in (("prepared", Prepared), ("search", Search), ("crossing", Crossing))))

    def to_json(self) -> dict:
        return {
            "name": self.name, "kind": self.kind, "equation": self.equation, "description": self.description,
            **({"approximation": self.approximation} if self.approximation else {}),
            "backends": dict(self.backends),
            "files": {b: (p if isinstance(p, str) else list(p)) for b, p in self.files.items()},
            "inputs": [i.to_json() for i in self.inputs], "outputs": [o.to_json() for o in self.outputs],
            "constraints": [c.to_json() for c in self.constraints],
            "accuracy": None if self.accuracy is None else self.accuracy.to_json(),
            **({"verdict": self.verdict, "undecided_status": self.undecided_status} if self.verdict else {}),
            **{part: value.to_json() for part, value in (("prepared", self.prepared), ("search", self.search),
                                                         ("crossing", self.crossing)) if value is not None},
        }


@dataclass(frozen=True)
class Method:
    """A stability method: its ``kind`` (:data:`KINDS`), the generated ``function``
    whose outputs it decides on, the roots at the origin it excludes, the delays of a
    delay system, the ``period`` parameter of a discrete one (empty if none) and the
    method it ``approximates`` (empty if exact), the generated function of its inputs and
    contact force (``forcing``, see :class:`derive.symbolic.declarations.StabilityMethod`)
    and of a dimensionless method's force unit in N (``force_unit``); empty if none.
    ``name`` is its key in the model's
    ``stability``; ``order`` (m, n) is set for a Padé method derived at run time
    (:func:`derive.decide.resolve`), which the manifest does not hold."""

    name: str
    kind: str
    function: str
    description: str
    excluded_roots: int
    delays: tuple[str, ...]
    period: str
    approximates: str = ""
    order: tuple[int, int] | None = None
    forcing: str = ""
    force_unit: str = ""

    @property
    def discrete(self) -> bool:
        """Whether it decides on multipliers of a map (else on roots in continuous time)."""
        return KINDS[self.kind].discrete

    @property
    def delayed(self) -> bool:
        """Whether it decides on a delay system (its delays are extra inputs)."""
        return KINDS[self.kind].delayed

    @property
    def polynomial(self) -> bool:
        return KINDS[self.kind].polynomial

    @property
    def exact_delay(self) -> bool:
        """Whether it is a declared method on the exact delay system (not an approximation of it)."""
        return KINDS[self.kind].delayed and KINDS[self.kind].declared

    @classmethod
    def from_json(cls, name: str, data: dict) -> Method:
        return cls(name, data["kind"], data["function"], data["description"], data["excluded_roots"],
                   tuple(data["delays"]), data["period"], data.get("approximates", ""),
                   forcing=data.get("forcing", ""), force_unit=data.get("force_unit", ""))

    def to_json(self) -> dict:
        return {"kind": self.kind, "function": self.function, "description": self.description,
                "excluded_roots": self.excluded_roots, "delays": list(self.delays), "period": self.period,
                **({"approximates": self.approximates} if self.approximates else {}),
                **{key: value for key, value in (("forcing", self.forcing), ("force_unit", self.force_unit))
                   if value}}


@dataclass(frozen=True)
class Parameter:
    """A model parameter: meaning, unit, domain (a name in :mod:`derive.domains`), the
    ``default`` taken where a call leaves it out (None: none) and the ``typical``
    (lo, hi) range of a machine of the model's kind (None: not declared)."""

    name: str
    description: str
    unit: str
    domain: str
    default: float | None = None
    typical: tuple[float, float] | None = None

    @classmethod
    def from_json(cls, name: str, data: dict) -> Parameter:
        typical = data.get("typical")
        return cls(name, data["description"], data["unit"], data["domain"], data.get("default"),
                   None if typical is None else tuple(typical))

    def to_json(self) -> dict:
        return {"description": self.description, "unit": self.unit, "domain": self.domain,
                **_optional(default=self.default, typical=None if self.typical is None else list(self.typical))}


@dataclass(frozen=True)
class GainDelay:
    """The model's gain–delay form: the generated ``function`` that gives its numbers,
    the names of its ``gain`` and ``delay``, the gain's ``offset`` and whether the
    gain is ``real``."""

    function: str
    gain: str
    offset: float
    delay: str
    real: bool

    @classmethod
    def from_json(cls, data: dict) -> GainDelay:
        return cls(data["function"], data["gain"], data["offset"], data["delay"], data["real"])

    def to_json(self) -> dict:
        return {"function": self.function, "gain": self.gain, "offset": self.offset, "delay": self.delay,
                "real": self.real}


@dataclass(frozen=True)
class Scaling:
    """The model's physical units: the generated ``function`` from the dimensional
    parameters to the dimensionless ones, the ``linear`` pairs (dimensional ->
    dimensionless) among them and the pair of the delay (``time``: dimensional,
    dimensionless), whose factor is the time scale; None if the model has none."""

    function: str
    linear: dict[str, str]
    time: tuple[str, str] | None = None

    @classmethod
    def from_json(cls, data: dict) -> Scaling:
        time = data.get("time")
        return cls(data["function"], dict(data["linear"]), None if time is None else tuple(time))

    def to_json(self) -> dict:
        return {"function": self.function, "linear": dict(self.linear),
                **({"time": list(self.time)} if self.time else {})}


@dataclass(frozen=True)
class Model:
    """The manifest of one model: its paper and title, its parameters, every generated
    function (searches and crossings among them) and its stability methods, each by
    name; its gain–delay form and scaling where it has them."""

    name: str
    paper: str
    title: str
    parameters: dict[str, Parameter]
    functions: dict[str, Function]
    stability: dict[str, Method]
    gain_delay: GainDelay | None = None
    scaling: Scaling | None = None

    @classmethod
    def from_json(cls, name: str, data: dict) -> Model:
        return cls(name, data["paper"], data["title"],
                   {n: Parameter.from_json(n, p) for n, p in data["parameters"].items()},
                   {n: Function.from_json(f) for n, f in data["functions"].items()},
                   {n: Method.from_json(n, m) for n, m in data["stability"].items()},
                   None if data.get("gain_delay") is None else GainDelay.from_json(data["gain_delay"]),
                   None if data.get("scaling") is None else Scaling.from_json(data["scaling"]))

    def to_json(self) -> dict:
        return {"paper": self.paper, "title": self.title,
                "parameters": {n: p.to_json() for n, p in self.parameters.items()},
                "functions": {n: f.to_json() for n, f in self.functions.items()},
                "stability": {n: m.to_json() for n, m in self.stability.items()},
                **{part: value.to_json() for part, value in (("gain_delay", self.gain_delay),
                                                             ("scaling", self.scaling)) if value is not None}}


@dataclass(frozen=True)
class Manifest:
    """Every model by name, and the line that says the file is generated."""

    generated_by: str
    models: dict[str, Model] = field(default_factory=dict)

    @classmethod
    def from_json(cls, data: dict) -> Manifest:
        return cls(data["generated_by"], {n: Model.from_json(n, m) for n, m in data["models"].items()})

    def to_json(self) -> dict:
        return {"generated_by": self.generated_by, "models": {n: m.to_json() for n, m in self.models.items()}}
