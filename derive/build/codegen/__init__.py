"""Code generation: one CSE pass per function over all its outputs, the views the
Jinja2 templates render for each backend (:mod:`.backends`), and the shell of a
generated search. Knows no model."""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import jinja2
import sympy as sp
from sympy.logic.boolalg import Boolean

from ...domains import DOMAINS, domain, number
from ..model import Accuracy, Derivation, Function, Search
from .backends import BACKENDS, Backend
from .printers import C_MATH, PYTHON_HELPERS, REAL_CONSTANTS, Guarded

TEMP_PREFIX = "w"


@dataclass(frozen=True)
class Kernel:
    """A function after common-subexpression elimination over all its outputs."""

    temporaries: tuple[tuple[sp.Symbol, sp.Expr], ...]
    outputs: tuple[tuple[sp.Expr, ...], ...]


GUARD_SAFE = {sp.exp: 0, sp.sinh: 0, sp.cosh: 0, sp.log: 1}
"""Functions whose argument a branch of a Piecewise guards, and the harmless argument
they get where the branch is not chosen (no overflow, no log of 0)."""


def _safe(arg, condition, value):
    return Guarded(arg, condition, sp.Integer(value))


def guarded(expr, condition=sp.true):
    """``expr`` with every branch of every Piecewise made safe to evaluate where it is
    not chosen: code evaluates all branches (CSE hoists them) before choosing, so inside
    a branch (whose choice is ``condition`` and the branch's own condition, and not the
    earlier ones) the argument of a square root, a negative or fractional power with a
    base not known positive, exp, sinh, cosh and log is replaced by itself where the
    branch is chosen and by a harmless value (1, or 0 for exp, sinh, cosh) elsewhere.
    The value is unchanged; no branch raises a floating-point exception or sets errno
    where it is not taken."""
    if not isinstance(expr, sp.Basic) or expr.is_Atom:
        return expr
    if isinstance(expr, sp.Piecewise):
        pieces, previous = [], sp.true
        for value, cond in expr.args:
            chosen = sp.And(condition, previous, cond)
            pieces.append((guarded(value, chosen), guarded(cond, sp.And(condition, previous))))
            previous = sp.And(previous, sp.Not(cond))
        return sp.Piecewise(*pieces, evaluate=False)
    args = [guarded(a, condition) for a in expr.args]
    if condition != sp.true:
        if expr.is_Pow and not (expr.exp.is_Integer and expr.exp >= 0) and not expr.base.is_positive:
            args[0] = _safe(args[0], condition, 1)
        elif expr.func in GUARD_SAFE:
            args[0] = _safe(args[0], condition, GUARD_SAFE[expr.func])
    return expr.func(*args)


def kernel(function: Function) -> Kernel:
    """One CSE pass over the function's definitions, then one over every scalar of
    every output (which may use the definitions' symbols), every Piecewise
    :func:`guarded`; the temporaries in an order in which each follows what it uses,
    and only those the outputs need."""
    flat, sizes = [], []
    for out in function.outputs:
        values = [guarded(v) for v in (list(out.expr) if out.shape else [out.expr])]
        flat.extend(values)
        sizes.append(len(values))
    names = list(function.inputs) + [str(s) for s, _ in function.definitions]
    if any(name.startswith(TEMP_PREFIX) for name in names):
        raise ValueError(f"{function.name}: input and definition names must not start with {TEMP_PREFIX!r}")
    numbered = sp.numbered_symbols(TEMP_PREFIX)
    temporaries = []
    if function.definitions:
        symbols, exprs = zip(*function.definitions)
        exprs = [guarded(e) for e in exprs]
        defined, reduced_defs = sp.cse(list(exprs), symbols=numbered, order="canonical")
        temporaries = _ordered(list(defined), list(zip(symbols, reduced_defs)))
    found, reduced = sp.cse(flat, symbols=numbered, order="canonical")
    temporaries = _needed(temporaries + list(found), reduced)
    outputs, i = [], 0
    for size in sizes:
        outputs.append(tuple(reduced[i:i + size]))
        i += size
    return Kernel(tuple(temporaries), tuple(outputs))


def _ordered(first: list, second: list) -> list:
    """Two lists of (symbol, expression), each in dependency order, merged so that
    every expression follows the symbols of both lists that it uses."""
    pending = {s for s, _ in first + second}
    merged, queues = [], [list(first), list(second)]
    while any(queues):
        for queue in queues:
            if queue and not (queue[0][1].free_symbols & pending):
                symbol, expr = queue.pop(0)
                pending.discard(symbol)
                merged.append((symbol, expr))
                break
        else:
            raise ValueError("definitions refer to each other in a cycle")
    return merged


def _needed(temporaries: list, outputs: list) -> list:
    """The temporaries that the outputs use, directly or through other temporaries."""
    used = set().union(*(e.free_symbols for e in outputs)) if outputs else set()
    keep = []
    for symbol, expr in reversed(temporaries):
        if symbol in used:
            keep.append((symbol, expr))
            used |= expr.free_symbols
    return keep[::-1]


def search_shell(search: Search, test: Function) -> Function:
    """The signature of a search as a :class:`Function` without outputs: the inputs,
    domains and requirements of its verdict function ``test`` that do not involve the
    gain."""
    if search.gain not in test.inputs:
        raise ValueError(f"search {search.name}: {search.gain} is not an input of {test.name}")
    free = lambda c: search.gain not in {s.name for s in c.relation.free_symbols}  # noqa: E731
    accuracy = None
    if test.accuracy is not None:
        accuracy = Accuracy(test.accuracy.rtol, {n: r for n, r in test.accuracy.ranges.items() if n != search.gain},
                            tuple(c for c in test.accuracy.bounds if free(c)), test.accuracy.note)
    return Function(search.name, tuple(n for n in test.inputs if n != search.gain), (), search.equation,
                    search.description, {n: d for n, d in test.domains.items() if n != search.gain},
                    tuple(c for c in test.constraints if free(c)), accuracy=accuracy)


def checks(function: Function, parameters: dict) -> list[dict]:
    """The requirements and then the accurate-domain conditions of a function, in
    status order (after the inputs): kind, SymPy relation, text and C status."""
    found = [("requirement", c) for c in function.constraints]
    if function.accuracy is not None:
        symbols = {n: parameters[n].symbol for n in function.inputs}
        found += [("accuracy", c) for c in function.accuracy.conditions(function.inputs, symbols)]
    return [{"kind": kind, "relation": c.relation, "text": c.text, "status": len(function.inputs) + k + 1}
            for k, (kind, c) in enumerate(found)]


def accuracy_text(function: Function) -> str:
    """One sentence on where the function is accurate, for comments and docstrings."""
    acc = function.accuracy
    if acc is None:
        return ""
    names = [n for n in function.inputs if n in acc.ranges]
    where = "; ".join([acc.ranges[n].text(n) for n in names] + [c.text for c in acc.bounds])
    relative = f"relative to max({number(acc.scale)}, |value|)" if acc.scale else "relative"
    beyond = f", for values up to {number(acc.beyond)} in modulus (a larger one only says |value| > " \
             f"{number(acc.beyond / 10)})" if math.isfinite(acc.beyond) else ""
    return (f"Accurate to {number(acc.rtol)} {relative}{beyond}" + (f" for {where}" if where else "")
            + (f" ({acc.note})" if acc.note else "") + "; refuses outside.")


def search_outputs(search: Search, test: Function, unit: str) -> list[dict]:
    """The two outputs of a search (name, description, unit)."""
    maximum, unstable = search.outputs
    return [{"name": maximum, "description": f"largest probed {search.gain} that {test.name} decides stable",
             "unit": unit, "shape": [], "size": 1},
            {"name": unstable, "description": f"smallest probed {search.gain} above {maximum} that {test.name} decides "
                                              "unstable", "unit": unit, "shape": [], "size": 1}]


def _view(model: str, function: Function, parameters: dict, backend: Backend, kern: Kernel) -> dict:
    """What the templates need of one function in one backend."""
    printer = backend.printer
    inputs = []
    for k, name in enumerate(function.inputs, start=1):
        p = parameters[name]
        dom = function.domains.get(name, p.domain)
        inputs.append({"name": name, "description": backend.text(p.description), "unit": p.unit,
                       "domain": dom, "domain_text": domain(dom).text(name),
                       "check": domain(dom).c.format(x=name), "status": k})
    outputs = []
    for out, values in zip(function.outputs, kern.outputs):
        outputs.append({"name": out.name, "description": backend.text(out.description), "unit": out.unit,
                        "shape": list(out.shape), "size": len(values),
                        "size_macro": f"{BACKENDS['c'].function_symbol(model, function.name)}_{out.name}_size".upper(),
                        "code": [printer.doprint(v) for v in values]})
    found = checks(function, parameters)
    constraints = [{"code": printer.doprint(c["relation"]), "text": backend.text(c["text"]), "status": c["status"],
                    "kind": c["kind"], "symbols": {s.name for s in c["relation"].free_symbols}} for c in found]
    view = {"name": function.name, "symbol": BACKENDS["c"].function_symbol(model, function.name),
            "equation": function.equation, "description": backend.text(function.description),
            "accuracy": backend.text(accuracy_text(function)),
            "inputs": inputs, "outputs": outputs, "constraints": constraints, "verdict": function.verdict,
            "temporaries": [(str(s), printer.doprint(e)) for s, e in kern.temporaries],
            "ints": _booleans(kern.temporaries), "prepared": None,
            "float_accuracy": ""}
    view["checks"] = [_input_check(i) for i in inputs] + constraints
    if function.gain:
        view["prepared"] = _prepared(view, function, kern, printer)
    return view


def _prepared(view: dict, function: Function, kern: Kernel, printer) -> dict:
    """The split of a function with a ``gain`` into the terms free of it (computed once by
    ``<symbol>_prepare`` into a caller-owned struct) and the rest (``<symbol>_evaluate``):
    which temporaries, inputs and checks go where, and which values the struct stores."""
    gain = function.gain
    dependent = {gain}
    for symbol, expr in kern.temporaries:
        if {s.name for s in expr.free_symbols} & dependent:
            dependent.add(str(symbol))
    before = [(n, c) for n, c in view["temporaries"] if n not in dependent]
    after = [(n, c) for n, c in view["temporaries"] if n in dependent]
    used = set()
    for symbol, expr in kern.temporaries:
        if str(symbol) in dependent:
            used |= {s.name for s in expr.free_symbols}
    for values in kern.outputs:
        used |= {s.name for v in values for s in v.free_symbols}
    fixed = [i for i in view["inputs"] if i["name"] != gain]
    stored = [i["name"] for i in fixed if i["name"] in used] + [n for n, _ in before if n in used]
    symbol = view["symbol"]
    return {"struct": f"{symbol}_prepared", "prepare": f"{symbol}_prepare", "evaluate": f"{symbol}_evaluate",
            "gain": next(i for i in view["inputs"] if i["name"] == gain), "inputs": fixed,
            "stored": stored, "before": before, "after": after,
            "ints": view["ints"],
            "checks_before": [_input_check(i) for i in fixed] + [c for c in view["constraints"]
                                                                  if gain not in c["symbols"]],
            "checks_after": [_input_check(i) for i in view["inputs"] if i["name"] == gain]
                            + [c for c in view["constraints"] if gain in c["symbols"]]}


def _booleans(temporaries) -> list[str]:
    """The temporaries that hold a truth value (C int): a relation, a logical
    combination, or another such temporary."""
    found = set()
    for symbol, expr in temporaries:
        if (isinstance(expr, Boolean) and not isinstance(expr, sp.Expr)) or (expr.is_Symbol and expr.name in found):
            found.add(str(symbol))
    return sorted(found)


def _input_check(i: dict) -> dict:
    """The C check of one input: finite and inside its domain."""
    return {"code": f"isfinite({i['name']})" + (f" && {i['check']}" if i["check"] else ""), "status": i["status"]}


def _search_view(model: str, search: Search, test: Function, parameters: dict, backend: Backend) -> dict:
    """What the templates need of one search in one backend."""
    if test.gain != search.gain:
        raise ValueError(f"search {search.name}: its test {test.name} must declare gain={search.gain!r}")
    view = _view(model, search_shell(search, test), parameters, backend, Kernel((), ()))
    view["outputs"] = search_outputs(search, test, parameters[search.gain].unit)
    view.update({"test": test.name, "test_symbol": BACKENDS["c"].function_symbol(model, test.name),
                 "test_output": test.outputs[0].name, "gain": search.gain,
                 "call": ", ".join("@" if n == search.gain else n for n in test.inputs),
                 "fixed": ", ".join(n for n in test.inputs if n != search.gain),
                 "test_outputs": [{"name": o.name, "size": len(o.expr) if o.shape else 1} for o in test.outputs],
                 "lower": repr(float(search.lower)), "step": repr(float(search.step)),
                 "expansions": search.expansions, "iterations": search.iterations})
    return view


SCALAR = {"math": sorted(C_MATH),
          "constants": [{"name": n, "double": repr(d), "float": repr(f), "meaning": meaning}
                        for n, (d, f, meaning) in REAL_CONSTANTS.items()]}
"""What the C source needs to define its scalar macros (:data:`~.printers.C_MATH`,
:data:`~.printers.REAL_CONSTANTS`)."""


def python_domains(width: int = 100) -> str:
    """The ``_DOMAINS`` table of the generated Python module, from :data:`derive.domains.DOMAINS`
    (predicate and text per domain), wrapped at ``width`` columns."""
    entries = [f'"{d.name}": (lambda x: {d.python}, "{d.relation}")' for d in DOMAINS.values()]
    lines, line = [], "_DOMAINS = {"
    indent = " " * len(line)
    for k, entry in enumerate(entries):
        piece = entry + ("}" if k == len(entries) - 1 else ",")
        if line.strip() not in ("_DOMAINS = {", "") and len(line) + 1 + len(piece) > width:
            lines.append(line)
            line = indent + piece
        else:
            line = line + ("" if line.endswith("{") else " ") + piece
    return "\n".join(lines + [line])


def environment(templates: Path) -> jinja2.Environment:
    return jinja2.Environment(loader=jinja2.FileSystemLoader(str(templates)), undefined=jinja2.StrictUndefined,
                              keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True,
                              autoescape=False)


def render_model(derivation: Derivation, env: jinja2.Environment) -> dict[str, str]:
    """Every generated file of one model, in every backend: relative path -> text."""
    spec = derivation.spec
    parameters = {p.name: p for p in spec.parameters}
    kernels = [kernel(fn) for fn in derivation.functions]
    files = {}
    for backend in BACKENDS.values():
        views = [_view(spec.name, fn, parameters, backend, k) for fn, k in zip(derivation.functions, kernels)]
        searches = [_search_view(spec.name, s, derivation.function(s.test), parameters, backend)
                    for s in derivation.searches] if backend.searches else []
        model = {"name": spec.name, "title": backend.text(spec.title), "paper": spec.paper,
                 "verdicts": any(fn.verdict for fn in derivation.functions)}
        helpers = used_helpers(views)
        for (pattern, template), path in zip(backend.files, backend.paths(spec.name)):
            files[path] = env.get_template(template).render(model=model, functions=views, searches=searches,
                                                            domains=python_domains(), helpers=helpers,
                                                            scalar=SCALAR)
    return files


def used_helpers(views: list[dict]) -> list[str]:
    """The Python helpers (:data:`~.printers.PYTHON_HELPERS`) that the printed code calls."""
    code = "\n".join(c for v in views for c in [e for _, e in v["temporaries"]] + [x for o in v["outputs"]
                                                                                     for x in o["code"]]
                     + [c["code"] for c in v["constraints"]])
    return [h for h in PYTHON_HELPERS if f"{h}(" in code]
