"""Code generation: one CSE pass per function over all its outputs, printers for
C99, standalone Python and CasADi, and rendering through the Jinja2 templates
under ``templates/``. Knows no model."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import jinja2
import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.pycode import PythonCodePrinter

from .model import Derivation, Function, Search, domain_text

TEMP_PREFIX = "w"


def _nested_choice(printer, expr: sp.Piecewise, pattern: str) -> str:
    """A Piecewise as nested choices ``pattern.format(c=condition, a=value, b=otherwise)``."""
    *cases, (last, cond) = expr.args
    if cond != sp.true:
        raise ValueError("Piecewise needs a final True branch")
    code = printer._print(last)
    for value, condition in reversed(cases):
        code = pattern.format(c=printer._print(condition), a=printer._print(value), b=code)
    return code


class CPrinter(C99CodePrinter):
    """C99 with small integer powers as products and exact rationals as double quotients."""

    def _print_Pow(self, expr):
        base, exp = expr.args
        if exp == sp.Rational(1, 2):
            return f"sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"(1.0/sqrt({self._print(base)}))"
        if exp.is_Integer and 2 <= abs(int(exp)) <= 4:
            product = "*".join([self.parenthesize(base, 100)] * abs(int(exp)))
            return f"({product})" if exp > 0 else f"(1.0/({product}))"
        if exp == -1:
            return f"(1.0/{self.parenthesize(base, 100)})"
        return f"pow({self._print(base)}, {self._print(sp.Float(exp) if exp.is_Rational else exp)})"

    def _print_Rational(self, expr):
        return f"({expr.p}.0/{expr.q}.0)"

    def _print_Infinity(self, expr):
        return "INFINITY"

    def _print_Pi(self, expr):
        return "3.14159265358979323846"

    def _print_Piecewise(self, expr):
        return _nested_choice(self, expr, "(({c}) ? ({a}) : ({b}))")

    def _print_And(self, expr):
        return " && ".join(f"({self._print(a)})" for a in expr.args)

    def _print_Or(self, expr):
        return " || ".join(f"({self._print(a)})" for a in expr.args)


def _positive_power(base, exp):
    """base**exp unevaluated, or base itself for exp = 1."""
    return base if exp == 1 else sp.Pow(base, exp, evaluate=False)


class PyPrinter(PythonCodePrinter):
    """Python using only ``math``; square roots through the module's ``_sqrt`` (NaN
    for negative arguments) and quotients with a symbolic denominator through ``_div``
    (IEEE ±inf/NaN for a zero denominator), so that a branch not taken cannot raise."""

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.args
        if exp == sp.Rational(1, 2):
            return f"_sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"_div(1, _sqrt({self._print(base)}))"
        if exp.is_Rational and exp.is_negative and not base.is_number:
            return f"_div(1, {self._print(_positive_power(base, -exp))})"
        return super()._print_Pow(expr, rational=rational)

    def _print_Mul(self, expr):
        numerator, denominator = [], []
        for factor in expr.as_ordered_factors():
            if factor.is_Pow and factor.exp.is_Rational and factor.exp.is_negative and not factor.base.is_number:
                denominator.append(_positive_power(factor.base, -factor.exp))
            else:
                numerator.append(factor)
        if not denominator:
            return super()._print_Mul(expr)
        num = self._print(sp.Mul(*numerator, evaluate=False)) if numerator else "1"
        return f"_div({num}, {self._print(sp.Mul(*denominator, evaluate=False))})"


class CasadiPrinter(PythonCodePrinter):
    """Python building CasADi SX expressions (module imported as ``ca``): the math
    functions and constants of the Python printer become CasADi's."""

    def _module_format(self, fqn, register=True):
        if fqn.startswith("math."):
            return "ca." + fqn[len("math."):]
        return super()._module_format(fqn, register)

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.args
        if exp == sp.Rational(1, 2):
            return f"ca.sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"(1/ca.sqrt({self._print(base)}))"
        return f"{self.parenthesize(base, 100)}**{self.parenthesize(exp, 100)}"

    def _print_Infinity(self, expr):
        return "ca.inf"


    def _print_Piecewise(self, expr):
        return _nested_choice(self, expr, "ca.if_else({c}, {a}, {b})")

    def _print_And(self, expr):
        code = self._print(expr.args[0])
        for arg in expr.args[1:]:
            code = f"ca.logic_and({code}, {self._print(arg)})"
        return code

    def _print_Or(self, expr):
        code = self._print(expr.args[0])
        for arg in expr.args[1:]:
            code = f"ca.logic_or({code}, {self._print(arg)})"
        return code

    def _print_Min(self, expr):
        code = self._print(expr.args[0])
        for arg in expr.args[1:]:
            code = f"ca.fmin({code}, {self._print(arg)})"
        return code


PRINTERS = {"c": CPrinter(), "python": PyPrinter(), "casadi": CasadiPrinter()}


@dataclass(frozen=True)
class Kernel:
    """A function after common-subexpression elimination over all its outputs."""

    temporaries: tuple[tuple[sp.Symbol, sp.Expr], ...]
    outputs: tuple[tuple[sp.Expr, ...], ...]


def kernel(function: Function) -> Kernel:
    """One CSE pass over the function's definitions, then one over every scalar of
    every output (which may use the definitions' symbols)."""
    flat, sizes = [], []
    for out in function.outputs:
        values = list(out.expr) if out.shape else [out.expr]
        flat.extend(values)
        sizes.append(len(values))
    names = list(function.inputs) + [str(s) for s, _ in function.definitions]
    if any(name.startswith(TEMP_PREFIX) for name in names):
        raise ValueError(f"{function.name}: input and definition names must not start with {TEMP_PREFIX!r}")
    numbered = sp.numbered_symbols(TEMP_PREFIX)
    temporaries = []
    if function.definitions:
        symbols, exprs = zip(*function.definitions)
        defined, reduced_defs = sp.cse(list(exprs), symbols=numbered, order="canonical")
        temporaries = list(defined) + list(zip(symbols, reduced_defs))
    found, reduced = sp.cse(flat, symbols=numbered, order="canonical")
    temporaries += list(found)
    outputs, i = [], 0
    for size in sizes:
        outputs.append(tuple(reduced[i:i + size]))
        i += size
    return Kernel(tuple(temporaries), tuple(outputs))


def _text(text: str, backend: str) -> str:
    """Prose made safe for a comment (C) or a docstring (Python) of ``backend``."""
    if backend == "c":
        return text.replace("*/", "* /")
    return text.replace("\\", "/").replace('"' * 3, "'" * 3)


def _view(model: str, function: Function, parameters: dict, backend: str, kern: Kernel) -> dict:
    """What the templates need of one function in one backend."""
    printer = PRINTERS[backend]
    inputs = []
    for name in function.inputs:
        p = parameters[name]
        domain = function.domains.get(name, p.domain)
        inputs.append({"name": name, "description": _text(p.description, backend), "unit": p.unit,
                       "domain": domain,
                       "domain_text": domain_text(name, domain)})
    outputs = []
    for out, values in zip(function.outputs, kern.outputs):
        outputs.append({"name": out.name, "description": _text(out.description, backend), "unit": out.unit,
                        "shape": list(out.shape), "size": len(values),
                        "code": [printer.doprint(v) for v in values]})
    constraints = [{"code": printer.doprint(c.relation), "text": _text(c.text, backend), "status": len(inputs) + k + 1}
                   for k, c in enumerate(function.constraints)]
    return {"name": function.name, "symbol": f"forcestab_{model}_{function.name}",
            "equation": function.equation, "description": _text(function.description, backend),
            "inputs": inputs, "outputs": outputs, "constraints": constraints,
            "temporaries": [(str(s), printer.doprint(e)) for s, e in kern.temporaries]}


def search_inputs(search: Search, test: Function) -> tuple[str, ...]:
    """Inputs of a search: those of its verdict function without the gain."""
    if search.gain not in test.inputs:
        raise ValueError(f"search {search.name}: {search.gain} is not an input of {test.name}")
    return tuple(n for n in test.inputs if n != search.gain)


def search_constraints(search: Search, test: Function) -> tuple:
    """The requirements of the verdict function that do not involve the gain."""
    return tuple(c for c in test.constraints if search.gain not in {s.name for s in c.relation.free_symbols})


def _search_view(model: str, search: Search, test: Function, parameters: dict, backend: str) -> dict:
    """What the templates need of one search in one backend."""
    shell = Function(search.name, search_inputs(search, test), (), search.equation, search.description,
                     {n: d for n, d in test.domains.items() if n != search.gain}, search_constraints(search, test))
    view = _view(model, shell, parameters, backend, Kernel((), ()))
    gain = parameters[search.gain]
    maximum, unstable = search.outputs
    view["outputs"] = [
        {"name": maximum, "description": f"largest probed {search.gain} that {test.name} calls stable", "unit": gain.unit},
        {"name": unstable, "description": f"smallest probed {search.gain} above {maximum} that {test.name} calls "
                                          "unstable", "unit": gain.unit}]
    view.update({"test": test.name, "test_symbol": f"forcestab_{model}_{test.name}",
                 "test_output": test.outputs[0].name, "gain": search.gain,
                 "call": ", ".join("@" if n == search.gain else n for n in test.inputs),
                 "lower": repr(float(search.lower)), "step": repr(float(search.step)),
                 "expansions": search.expansions, "iterations": search.iterations})
    return view


def environment(templates: Path) -> jinja2.Environment:
    return jinja2.Environment(loader=jinja2.FileSystemLoader(str(templates)), undefined=jinja2.StrictUndefined,
                              keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True,
                              autoescape=False)


def render_model(derivation: Derivation, env: jinja2.Environment) -> dict[str, str]:
    """Generated C header and source, Python module and CasADi module of one model."""
    spec = derivation.spec
    parameters = {p.name: p for p in spec.parameters}
    kernels = [kernel(fn) for fn in derivation.functions]
    files = {}
    for backend, templates in (("c", {f"c/{spec.name}.h": "c/header.h.j2", f"c/{spec.name}.c": "c/source.c.j2"}),
                               ("python", {f"python/{spec.name}.py": "python/module.py.j2"}),
                               ("casadi", {f"casadi/{spec.name}.py": "casadi/module.py.j2"})):
        views = [_view(spec.name, fn, parameters, backend, k) for fn, k in zip(derivation.functions, kernels)]
        searches = [] if backend == "casadi" else [
            _search_view(spec.name, s, derivation.function(s.test), parameters, backend) for s in derivation.searches]
        model = {"name": spec.name, "title": _text(spec.title, backend), "paper": spec.paper}
        for path, template in templates.items():
            files[path] = env.get_template(template).render(model=model, functions=views, searches=searches)
    return files
