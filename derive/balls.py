"""A generated function evaluated in ball arithmetic (Arb through python-flint): every
output entry a ball that encloses the exact value of the model's expression at the
double inputs (each double is a binary rational, taken exactly). Knows no model.

The generated Python modules (``generated/python/<model>.py``) are straight-line code:
assignments of arithmetic on the inputs, literals (``1/1000``, ``(1/2)``, ints,
floats), ``math`` functions, the guards ``_sqrt``, ``_div``, ``_pow``, ``_exp``,
``_sinh``, ``_cosh``, comparisons and conditional expressions (the cases of a
piecewise expression), and a dict of outputs. :func:`evaluator` reads a function's
source once per model and function and rewrites it with :mod:`ast`:

- every numeric literal becomes an exact ball (so ``1/1000`` is the ball division of
  the integers 1 and 1000, not the double 0.001); an integer exponent stays an integer;
- ``math.sin``, ``math.sqrt``, …, ``math.pi`` and the guards become ball functions;
- a comparison (``zeta < 1``) is decided on the balls; one the balls cannot decide
  raises :class:`Ambiguous` (the caller keeps its other path);
- the input checks (``x = _check(...)``) and the accurate-domain checks
  (``if not (...): raise ValueError``) are dropped: the double call of the same
  function at the same inputs ran them before any escalation.

Anything else (a loop, a call of another helper: the exact crossing searches) is not
straight-line: the evaluation raises NotStraightLine and the caller keeps the declared-accuracy
balls of :mod:`derive.certify`. The source is read and rewritten, and python-flint
imported, only when an evaluation runs.
"""
from __future__ import annotations

import ast
import contextlib
import functools
import re
from collections.abc import Callable

from . import runtime

MATH_FUNCTIONS = ("sin", "cos", "tan", "exp", "log", "sqrt", "sinh", "cosh", "tanh", "atan", "asin", "acos",
                  "log1p", "expm1")
"""The ``math`` functions a rewritten function may call (each an ``arb`` method)."""
GUARDS = ("_sqrt", "_div", "_pow", "_exp", "_sinh", "_cosh")
"""The guards of the generated modules, replaced by their ball versions."""
_COMPARE = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">=", ast.Eq: "==", ast.NotEq: "!="}


class Ambiguous(ArithmeticError):
    """A comparison (a case of a piecewise expression) that the balls do not decide."""


class NotStraightLine(ValueError):
    """A generated function that :func:`evaluator` cannot rewrite."""


def _flint():
    import flint  # noqa: PLC0415 -- only when a decision escalates (the fast path stays light)
    return flint


def _domain_check(statement: ast.stmt) -> bool:
    """``x = _check(...)`` or ``if not (...): raise ...``: ran by the double call."""
    if isinstance(statement, ast.Assign) and isinstance(statement.value, ast.Call):
        return isinstance(statement.value.func, ast.Name) and statement.value.func.id == "_check"
    return (isinstance(statement, ast.If) and not statement.orelse
            and all(isinstance(s, ast.Raise) for s in statement.body))


class _Rewrite(ast.NodeTransformer):
    """Literals to balls, comparisons to :func:`_compare`, ``math.f`` to ``_math_f``;
    NotStraightLine at any construct outside the straight-line subset."""

    ALLOWED = (ast.Expression, ast.Name, ast.Load, ast.BinOp, ast.UnaryOp, ast.Add, ast.Sub, ast.Mult, ast.Div,
               ast.Pow, ast.USub, ast.UAdd, ast.Tuple, ast.Dict, ast.IfExp, ast.BoolOp, ast.And, ast.Or,
               ast.Not)

    def generic_visit(self, node):
        if not isinstance(node, self.ALLOWED):
            raise NotStraightLine(f"{type(node).__name__} is not straight-line arithmetic")
        return super().generic_visit(node)

    def visit_Constant(self, node):
        if isinstance(node.value, str):
            return node  # an output's name
        if isinstance(node.value, bool) or not isinstance(node.value, int | float):
            raise NotStraightLine(f"literal {node.value!r}")
        return ast.Call(ast.Name("_ball", ast.Load()), [node], [])

    def visit_BinOp(self, node):
        if isinstance(node.op, ast.Pow) and _integer(node.right):
            return ast.BinOp(self.visit(node.left), node.op, node.right)  # x**2, x**-1 stay integer powers
        return self.generic_visit(node)

    def visit_Compare(self, node):
        if len(node.ops) != 1 or type(node.ops[0]) not in _COMPARE:
            raise NotStraightLine("a chained or unknown comparison")
        return ast.Call(ast.Name("_compare", ast.Load()),
                        [ast.Constant(_COMPARE[type(node.ops[0])]), self.visit(node.left),
                         self.visit(node.comparators[0])], [])

    def visit_Attribute(self, node):
        if isinstance(node.value, ast.Name) and node.value.id == "math" and node.attr in (*MATH_FUNCTIONS, "pi"):
            return ast.Name(f"_math_{node.attr}", ast.Load())
        raise NotStraightLine(f"attribute {ast.unparse(node)}")

    def visit_Call(self, node):
        name = node.func
        if node.keywords or not (
                (isinstance(name, ast.Name) and name.id in GUARDS)
                or (isinstance(name, ast.Attribute) and isinstance(name.value, ast.Name) and name.value.id == "math"
                    and name.attr in MATH_FUNCTIONS)):
            raise NotStraightLine(f"call of {ast.unparse(name)}")
        func = self.visit(name) if isinstance(name, ast.Attribute) else name
        return ast.Call(func, [self.visit(a) for a in node.args], [])


def _integer(node: ast.expr) -> bool:
    """An integer literal, or its negation."""
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        node = node.operand
    return isinstance(node, ast.Constant) and isinstance(node.value, int) and not isinstance(node.value, bool)


def _rewritten(function: ast.FunctionDef) -> ast.FunctionDef:
    """The ball version of a generated function's definition (NotStraightLine if it is not straight-line)."""
    body = [s for s in function.body if not _domain_check(s)]
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
        body = body[1:]  # the docstring
    if not body or not isinstance(body[-1], ast.Return):
        raise NotStraightLine("no final return")
    statements = []
    for statement in body:
        if isinstance(statement, ast.Assign) and all(isinstance(t, ast.Name) for t in statement.targets):
            statements.append(ast.Assign(statement.targets, _expression(statement.value)))
        elif isinstance(statement, ast.Return) and statement is body[-1] and statement.value is not None:
            statements.append(ast.Return(_expression(statement.value)))
        else:
            raise NotStraightLine(f"statement {type(statement).__name__}")
    args = function.args
    if args.vararg or args.kwarg or args.kwonlyargs or args.defaults:
        raise NotStraightLine("arguments beyond plain positional ones")
    return ast.FunctionDef(function.name, args, statements, [], None, type_params=[])


def _expression(node: ast.expr) -> ast.expr:
    return _Rewrite().visit(ast.Expression(node)).body


def _compare(op: str, a, b) -> bool:
    """``a op b`` decided on the balls; Ambiguous where the balls overlap."""
    flint = _flint()
    a, b = flint.arb(a), flint.arb(b)
    holds = {"<": a < b, "<=": a <= b, ">": a > b, ">=": a >= b, "==": a == b, "!=": a != b}[op]
    fails = {"<": a >= b, "<=": a > b, ">": a <= b, ">=": a < b, "==": a != b, "!=": a == b}[op]
    if holds == fails:
        raise Ambiguous(f"the balls {a.str(5)} and {b.str(5)} do not decide {op}")
    return bool(holds)


def _namespace() -> dict:
    """The ball versions of what a generated function calls."""
    flint = _flint()
    arb = flint.arb

    def power(x, y):
        y = arb(y)
        if y.is_exact() and y.is_integer():
            return arb(x) ** int(y.unique_fmpz())
        return arb(x) ** y

    space = {f"_math_{name}": (lambda f: lambda x: f(arb(x)))(getattr(arb, name)) for name in MATH_FUNCTIONS}
    space.update({"_math_pi": arb.pi(), "_ball": arb, "_compare": _compare, "_sqrt": lambda x: arb(x).sqrt(),
                  "_div": lambda a, b: arb(a) / arb(b), "_pow": power, "_exp": lambda x: arb(x).exp(),
                  "_sinh": lambda x: arb(x).sinh(), "_cosh": lambda x: arb(x).cosh()})
    return space


@functools.cache
def _source(path: str) -> str:
    return open(path, encoding="utf-8").read()  # noqa: PTH123


def _definition(path: str, name: str) -> ast.FunctionDef | None:
    """The top-level definition of ``name`` in the generated module at ``path``: only its
    own lines are parsed where they stand apart (from ``def name(`` to the next two blank
    lines before a top-level statement), else the whole module."""
    text = _source(path)
    start = re.search(rf"^def {re.escape(name)}\(", text, re.MULTILINE)
    if start is None:
        return None
    end = re.compile(r"\n\n\n(?=\S)").search(text, start.end())
    try:
        tree = ast.parse(text[start.start():end.start() if end else len(text)], path)
    except SyntaxError:
        tree = None
    if tree is None or len(tree.body) != 1:
        tree = ast.parse(text, path)
    found = [n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == name]
    return found[0] if found else None


@functools.cache
def _compiled(model: str, name: str, path: str) -> Callable | None:
    """The rewritten function ``name`` of the generated module at ``path`` as code, or None."""
    found = [d for d in (_definition(path, name),) if d is not None]
    if not found:
        return None
    try:
        module = ast.fix_missing_locations(ast.Module([_rewritten(found[0])], []))
    except NotStraightLine:
        return None
    return compile(module, f"<balls of {model}.{name}>", "exec")


def evaluator(model: str, spec, values: dict) -> Callable[[int], list]:
    """The outputs of the generated function ``spec`` of ``model`` at the double inputs
    ``values`` as balls at a given precision: ``evaluate(bits)`` returns one entry per
    output of ``spec.outputs``, a ball or a nested list of balls. Nothing is read or
    imported until it is called (the fast path stays light); it raises NotStraightLine
    where the function cannot be rewritten, and Ambiguous where a case of the function
    is not decided by the balls. An input given as a ball (:func:`is_ball`, e.g. a gain
    interval [g1, g2]) stays that ball: every output then encloses the expression's values
    for every input in it, and a case the ball straddles raises Ambiguous."""
    inputs = {n: values[n] if is_ball(values[n]) else float(values[n]) for n in spec.input_names}

    def evaluate(bits: int) -> list:
        out = _called(model, spec, bits, _namespace, lambda flint: {n: flint.arb(x) for n, x in inputs.items()})
        return [_nested(out[o.name]) for o in spec.outputs]

    return evaluate


def _called(model: str, spec, bits: int, namespace: Callable[[], dict], given: Callable[[object], dict]) -> dict:
    """The outputs of the rewritten generated function ``spec`` of ``model`` run at ``bits``
    in ``namespace()`` (balls or duals of balls) on the inputs ``given(flint)``, both made
    at that precision; NotStraightLine where the function cannot be rewritten."""
    path = runtime.folder(model) / "python" / f"{model}.py"
    code = _compiled(model, spec.name, str(path)) if path.is_file() else None
    if code is None:
        raise NotStraightLine(f"{model}.{spec.name} is not straight-line code")
    flint = _flint()
    with precision(bits):
        space = namespace()
        exec(code, space)  # noqa: S102 -- the rewritten generated function
        return space[spec.name](**given(flint))


@contextlib.contextmanager
def precision(bits: int):
    """Arb's working precision ``bits`` inside, the caller's again after: a result made
    inside does not depend on the precision the caller has set."""
    flint = _flint()
    saved = flint.ctx.prec
    flint.ctx.prec = bits
    try:
        yield
    finally:
        flint.ctx.prec = saved


def _dual_namespace() -> dict:
    """The dual-number (:mod:`derive.duals`) versions of what a generated function calls."""
    from . import duals
    flint = _flint()
    arb = flint.arb
    rules = duals.functions()

    def power(x, y):
        if not isinstance(y, duals.Dual):
            y = arb(y)
            if y.is_exact() and y.is_integer():
                return duals.lift(x) ** int(y.unique_fmpz())
        return duals.lift(x) ** duals.lift(y)

    space = {f"_math_{name}": rules[name] for name in MATH_FUNCTIONS}
    space.update({"_math_pi": arb.pi(), "_ball": arb, "_sqrt": rules["sqrt"], "_exp": rules["exp"],
                  "_sinh": rules["sinh"], "_cosh": rules["cosh"], "_pow": power,
                  "_div": lambda a, b: duals.lift(a) / b,
                  "_compare": lambda op, a, b: _compare(op, duals.value_of(a), duals.value_of(b))})
    return space


def slope_evaluator(model: str, spec, values: dict, name: str) -> Callable[[int, object], list]:
    """The outputs of ``spec`` with their derivatives in the input ``name``:
    ``evaluate(bits, at)``, ``at`` a ball for ``name`` (the other inputs the doubles of
    ``values``, exact, or balls where ``values`` holds balls; every slope 0 where ``name``
    is no input of ``spec``), returns one
    entry per output, a :class:`derive.duals.Dual` or a nested list of them, each
    enclosing the value and the derivative over the whole ball.
    NotStraightLine and Ambiguous as for :func:`evaluator`."""
    inputs = {n: values[n] if is_ball(values[n]) else float(values[n]) for n in spec.input_names if n != name}

    def evaluate(bits: int, at) -> list:
        from . import duals
        out = _called(model, spec, bits, _dual_namespace,
                      lambda flint: {**{n: flint.arb(x) for n, x in inputs.items()},
                                     **({name: duals.Dual(at, 1)} if name in spec.input_names else {})})
        return [_dual_nested(out[o.name]) for o in spec.outputs]

    return evaluate


def is_ball(value) -> bool:
    """Whether ``value`` is an Arb ball (python-flint's ``arb``), without importing flint."""
    return type(value).__module__.startswith("flint") and type(value).__name__ == "arb"


def _dual_nested(value):
    from . import duals
    if isinstance(value, tuple | list):
        return [_dual_nested(v) for v in value]
    return duals.lift(value)


def _nested(value):
    flint = _flint()
    if isinstance(value, tuple | list):
        return [_nested(v) for v in value]
    return flint.arb(value)
