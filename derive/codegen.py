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

from .model import Derivation, Function, domain_text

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


class PyPrinter(PythonCodePrinter):
    """Python using only ``math``; square roots through the module's ``_sqrt``
    (NaN for negative arguments, so that a branch not taken cannot raise)."""

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.args
        if exp == sp.Rational(1, 2):
            return f"_sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"(1/_sqrt({self._print(base)}))"
        return super()._print_Pow(expr, rational=rational)


class CasadiPrinter(PythonCodePrinter):
    """Python building CasADi SX expressions (module imported as ``ca``); the
    functions of ``math`` (cos, sin, exp, …) are CasADi's of the same name."""

    def _module_format(self, fqn, register=True):
        if fqn.startswith("math."):
            fqn = "ca." + fqn[len("math."):]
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

    def _print_Pi(self, expr):
        return "ca.pi"

    def _print_atan2(self, expr):
        return f"ca.atan2({self._print(expr.args[0])}, {self._print(expr.args[1])})"

    def _print_Piecewise(self, expr):
        return _nested_choice(self, expr, "ca.if_else({c}, {a}, {b})")

    def _print_And(self, expr):
        code = self._print(expr.args[0])
        for arg in expr.args[1:]:
            code = f"ca.logic_and({code}, {self._print(arg)})"
        return code


PRINTERS = {"c": CPrinter(), "python": PyPrinter(), "casadi": CasadiPrinter()}


@dataclass(frozen=True)
class Kernel:
    """A function after common-subexpression elimination over all its outputs."""

    temporaries: tuple[tuple[sp.Symbol, sp.Expr], ...]
    outputs: tuple[tuple[sp.Expr, ...], ...]


def kernel(function: Function) -> Kernel:
    """One CSE pass over every scalar of every output of ``function``."""
    flat, sizes = [], []
    for out in function.outputs:
        values = list(out.expr) if out.shape else [out.expr]
        flat.extend(values)
        sizes.append(len(values))
    if any(name.startswith(TEMP_PREFIX) for name in function.inputs):
        raise ValueError(f"{function.name}: input names must not start with {TEMP_PREFIX!r}")
    temporaries, reduced = sp.cse(flat, symbols=sp.numbered_symbols(TEMP_PREFIX), order="canonical")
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
        model = {"name": spec.name, "title": _text(spec.title, backend), "paper": spec.paper}
        for path, template in templates.items():
            files[path] = env.get_template(template).render(model=model, functions=views)
    return files
