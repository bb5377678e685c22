"""Code generation: one CSE pass per function over all its outputs, the views the
Jinja2 templates render for each backend (:mod:`.backends`), the shell of a
generated search and of an exact crossing search (:class:`~derive.symbolic.declarations.Crossing`),
whose Python helpers are embedded from :mod:`derive.gain_delay`. Knows no model."""
from __future__ import annotations

import ast
import functools
import hashlib
import inspect
import math
import re
from dataclasses import dataclass, replace
from pathlib import Path

import jinja2
import sympy as sp
from sympy.logic.boolalg import Boolean

from .. import __version__, gain_delay, unit_circle
from ..domains import DOMAINS, domain, number
from ..statuses import Status
from ..symbolic.declarations import Crossing, Derivation, Function, GainDelay, Search
from ..symbolic.scalar import REAL_CONSTANTS
from . import double_double, ordering, records, shares, tails
from .backends import BACKENDS, Backend
from .backends.c import firmware
from .backends.c.printer import C_MATH, work_code
from .backends.python.printer import PYTHON_HELPERS
from .printing import Guarded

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
    if not isinstance(expr, sp.Basic) or expr.is_Atom or (condition == sp.true and not _has_piecewise(expr)):
        return expr
    return _guarded(expr, condition)


@functools.lru_cache(maxsize=1 << 16)
def _has_piecewise(expr) -> bool:
    """Whether ``expr`` holds a Piecewise (remembered per subexpression: :func:`guarded` asks of
    every node; a tree without one is its own guarded form where no branch encloses it)."""
    return isinstance(expr, sp.Piecewise) or any(_has_piecewise(a) for a in expr.args if not a.is_Atom)


@functools.lru_cache(maxsize=1 << 16)
def _guarded(expr, condition):
    """:func:`guarded` of a compound ``expr``, remembered: a subexpression that recurs (in
    every entry of a map, in every branch, in every function of a model) is rebuilt once."""
    if isinstance(expr, sp.Piecewise):
        pieces, previous = [], sp.true
        for value, cond in expr.args:
            safe = guarded(cond, sp.And(condition, previous))
            chosen = sp.And(condition, previous, safe)
            pieces.append((guarded(value, chosen), safe))
            previous = sp.And(previous, sp.Not(safe))
        return sp.Piecewise(*pieces, evaluate=False)
    args = [guarded(a, condition) for a in expr.args]
    if condition != sp.true:
        if expr.is_Pow and not (expr.exp.is_Integer and expr.exp >= 0) and not expr.base.is_positive:
            args[0] = _safe(args[0], condition, 1)
        elif expr.func in GUARD_SAFE:
            args[0] = _safe(args[0], condition, GUARD_SAFE[expr.func])
    if all(new is old for new, old in zip(args, expr.args)):
        return expr
    if isinstance(expr, (sp.Max, sp.Min)) or expr.is_Relational:
        # its arguments compared already (a relation in the tree is one SymPy left undecided); a guarded
        # argument is the same value with no more known of it (Guarded is known real at most), so it
        # compares alike, and the comparison of large polynomials is most of the cost of a rebuild
        return expr.func(*args, evaluate=False)
    return expr.func(*args)


def kernel(function: Function, without_cancellation: bool = False) -> Kernel:
    """One CSE pass over the function's definitions, then one over every scalar of
    every output (which may use the definitions' symbols), every Piecewise
    :func:`guarded`; the temporaries in an order in which each follows what it uses,
    and only those the outputs need. With ``without_cancellation`` (the pencil of a search's
    edge) every sum that cancels at small arguments is first rewritten into Taylor tails
    (:func:`derive.codegen.tails.accurate`)."""
    prepared = (lambda e: guarded(tails.accurate(e))) if without_cancellation else guarded
    flat, sizes = [], []
    for out in function.outputs:
        values = [prepared(v) for v in (list(out.expr) if out.shape else [out.expr])]
        flat.extend(values)
        sizes.append(len(values))
    names = list(function.inputs) + [str(s) for s, _ in function.definitions]
    if any(name.startswith(TEMP_PREFIX) for name in names):
        raise ValueError(f"{function.name}: input and definition names must not start with {TEMP_PREFIX!r}")
    numbered = sp.numbered_symbols(TEMP_PREFIX)
    temporaries = []
    if function.definitions:
        symbols, exprs = zip(*function.definitions)
        exprs = [prepared(e) for e in exprs]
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
    accuracy = test.accuracy.without(search.gain) if test.accuracy is not None else None
    return Function(search.name, tuple(n for n in test.inputs if n != search.gain), (), search.equation,
                    search.description, {n: d for n, d in test.domains.items() if n != search.gain},
                    tuple(c for c in test.constraints if free(c)), accuracy=accuracy)


def checks(function: Function, parameters: dict) -> list[dict]:
    """The requirements and then the accurate-domain conditions of a function, in
    status order (after the inputs): kind, C status, SymPy relation and text in double
    (None for a condition of the float build alone) and in float (``float_relation``,
    ``float_text``; None for one of the double build alone, :meth:`~..model.Accuracy.typed_conditions`)."""
    found = [("requirement", c, c) for c in function.constraints]
    if function.accuracy is not None:
        symbols = {n: parameters[n].symbol for n in function.inputs}
        found += [("accuracy", d, f) for d, f in function.accuracy.typed_conditions(function.inputs, symbols)]
    return [{"kind": kind, "status": len(function.inputs) + k + 1,
             "relation": d.relation if d else None, "text": d.text if d else None,
             "float_relation": f.relation if f else None, "float_text": f.text if f else None}
            for k, (kind, d, f) in enumerate(found)]


def accuracy_text(function: Function, subject: str = "Accurate") -> str:
    """One sentence on where the function is accurate, for comments and docstrings (``subject`` opens
    it: a search states the accuracy of the verdict it probes)."""
    acc = function.accuracy
    if acc is None:
        return ""
    names = [n for n in function.inputs if n in acc.ranges]
    where = "; ".join([acc.ranges[n].text(n) for n in names] + [c.text for c in acc.bounds])
    relative = f"relative to max({number(acc.scale)}, |value|)" if acc.scale else "relative"
    beyond = f", for values up to {number(acc.beyond)} in modulus (a larger one only says |value| > " \
             f"{number(acc.beyond / 10)})" if math.isfinite(acc.beyond) else ""
    return (f"{subject} to {number(acc.rtol)} {relative}{beyond}" + (f" for {where}" if where else "")
            + (f" ({acc.note})" if acc.note else "") + "; refuses outside.")


def float_domain_text(function: Function) -> str:
    """Where the float build's accurate domain is narrower (a sentence, or empty)."""
    acc = function.accuracy
    if acc is None or not (acc.float_ranges or acc.float_bounds):
        return ""
    names = [n for n in function.inputs if n in acc.float_ranges]
    where = "; ".join([acc.float_ranges[n].text(n) for n in names] + [c.text for c in acc.float_bounds])
    return f"The float build (-DFORCESTAB_REAL=float) refuses unless also {where}."


def search_outputs(search: Search, test: Function, unit: str) -> list[dict]:
    """The outputs of a search (name, description, unit): the bracket, and the edge solved in it
    where the search has one (:attr:`~derive.symbolic.declarations.Search.edge`); the edge is
    optional (a NULL pointer in C skips it)."""
    maximum, unstable = search.outputs[:2]
    found = [{"name": maximum, "description": f"largest probed {search.gain} that {test.name} decides stable",
              "unit": unit, "shape": [], "size": 1},
             {"name": unstable, "description": f"smallest probed {search.gain} above {maximum} that {test.name} "
                                               "decides unstable", "unit": unit, "shape": [], "size": 1}]
    if search.edge:
        found.append({"name": search.outputs[2], "description": f"the edge: the {search.gain} in [{maximum}, "
                      f"{unstable}] at which a multiplier reaches the unit circle", "unit": unit, "shape": [],
                      "size": 1, "optional": True})
    return found


ARRAYS = ("d", "r", "n", "p", "rho", "q")
"""Stems of the local names of the coefficient arrays of D, R, N, p, rho, q of a factor in a
generated crossing search: ``d_``, ``r_``, … for the first factor, ``d1_``, … for the next."""


def array_names(factor: int) -> tuple[str, ...]:
    """The local names of the coefficient arrays of one factor."""
    return tuple(f"{stem}{factor if factor else ''}_" for stem in ARRAYS)
PAIR_HELPERS = ("_dd_add", "_dd_sub", "_dd_mul", "_dd_div", "_dd_sqrt", "_dd_low", "_dd_or")
"""The double-double helpers that printed pair code calls (:mod:`.double_double`)."""
PAIRS_TEXT = (" The crossing found is then polished on the coefficients of D, R, N and the delay (or gain) evaluated "
              "in double-double from their expressions, and the outputs' scaling is evaluated in double-double and "
              "rounded once: the digits the coefficients' rounding to double would cost at a resonance of D are kept "
              "(docs/crossings.md, Digits).")
"""How a crossing search with pair coefficients ends, after :func:`crossing_method` (C header, docstrings)."""
PAIR_PREFIX = TEMP_PREFIX + "d"
"""Prefix of the double-double temporaries of a crossing search (inputs never start with TEMP_PREFIX)."""
AT = "at_"
"""Local name of the delay (``solve="gain"``) or the gain g (``solve="delay"``)."""


@dataclass(frozen=True)
class CrossingKernel:
    """A crossing search after CSE: temporaries and the coefficient arrays and the
    delay or gain before the search; temporaries and outputs after it."""

    before: tuple[tuple[sp.Symbol, sp.Expr], ...]
    arrays: tuple[tuple[tuple[sp.Expr, ...], ...], ...]
    at: sp.Expr
    after: tuple[tuple[sp.Symbol, sp.Expr], ...]
    outputs: tuple[tuple[sp.Expr, ...], ...]
    pairs: tuple[tuple[tuple[sp.Symbol, sp.Expr], ...], tuple[tuple[tuple[sp.Expr, ...], ...], ...], sp.Expr]
    """The coefficients of D, R, N per factor and the delay (or gain) after a CSE of their own (temporaries
    PAIR_PREFIX…), to be printed in double-double (:mod:`.double_double`): (temporaries, arrays, delay)."""
    exact_outputs: tuple[sp.Expr, ...]
    """The outputs as declared (printed in double-double where :mod:`.double_double` can)."""


def crossing_shell(crossing: Crossing) -> Function:
    """The signature of a crossing search as a :class:`Function` without outputs."""
    return Function(crossing.name, crossing.inputs, (), crossing.equation, crossing.description,
                    crossing.domains, crossing.constraints)


def crossing_arrays(crossing: Crossing, forms: tuple[GainDelay, ...], spec):
    """Per factor the coefficients of D, R, N, p, rho, q, and the delay (or gain), in the
    crossing's inputs (the factors share their parameters)."""
    form = forms[0]
    if len(crossing.values) != len(form.parameters) + 1:
        raise ValueError(f"crossing {crossing.name}: values give {', '.join(form.parameters)} and the "
                         f"{'delay' if crossing.solve == 'gain' else 'gain'}")
    if crossing.solve == "delay" and (len(forms) > 1 or form.lower):
        raise ValueError(f"crossing {crossing.name}: a delay margin needs one form D + g e^(-lambda tau) N")
    at = dict(zip(spec.symbols(*form.parameters), crossing.values[:-1]))
    arrays = tuple(tuple(tuple(sp.expand(sp.sympify(c).subs(at, simultaneous=True)) for c in coeffs)
                         for coeffs in (f.D, f.R, f.N, f.p, f.rho, f.q)) for f in forms)
    return arrays, crossing.values[-1]


def crossing_kernel(crossing: Crossing, forms: tuple[GainDelay, ...], spec) -> CrossingKernel:
    """One CSE pass over the arrays and the delay (or gain), one over the outputs."""
    names = set(crossing.inputs) | {o.name for o in crossing.outputs}
    arrays_named = {n for k in range(len(forms)) for n in array_names(k)}
    clash = names & (arrays_named | {AT} | {str(s) for s in crossing.symbols()})
    if clash or any(n.startswith(TEMP_PREFIX) for n in crossing.inputs):
        raise ValueError(f"{crossing.name}: inputs and outputs must not be named {sorted(clash)}, inputs not start "
                         f"with {TEMP_PREFIX!r}")
    arrays, at = crossing_arrays(crossing, forms, spec)
    numbered = sp.numbered_symbols(TEMP_PREFIX)
    flat = [c for factor in arrays for coeffs in factor for c in coeffs] + [at]
    before, reduced = sp.cse(flat, symbols=numbered, order="canonical")
    split, i = [], 0
    for factor in arrays:
        part = []
        for coeffs in factor:
            part.append(tuple(reduced[i:i + len(coeffs)]))
            i += len(coeffs)
        split.append(tuple(part))
    allowed = set(spec.symbols(*crossing.inputs)) | set(crossing.symbols())
    for o in crossing.outputs:
        if not o.expr.free_symbols <= allowed:
            raise ValueError(f"{crossing.name}: output {o.name} uses {o.expr.free_symbols - allowed}")
    after, outputs = sp.cse([o.expr for o in crossing.outputs], symbols=numbered, order="canonical")
    exact = [c for factor in arrays for coeffs in factor[:3] for c in coeffs] + [at]
    pair_before, pair_reduced = sp.cse(exact, symbols=sp.numbered_symbols(PAIR_PREFIX), order="canonical")
    pair_split, i = [], 0
    for factor in arrays:
        part = []
        for coeffs in factor[:3]:
            part.append(tuple(pair_reduced[i:i + len(coeffs)]))
            i += len(coeffs)
        pair_split.append(tuple(part))
    return CrossingKernel(tuple(before), tuple(split), reduced[-1], tuple(after), tuple((e,) for e in outputs),
                          (tuple(pair_before), tuple(pair_split), pair_reduced[-1]),
                          tuple(o.expr for o in crossing.outputs))


def crossing_method(crossing: Crossing, forms: tuple[GainDelay, ...]) -> str:
    """How a crossing search finds its edge, in words (C header, docstrings, manifest)."""
    form = forms[0]
    if form.lower:
        product = (f"over the {len(forms)} factors of the characteristic function (the nearest crossing of any), "
                   if len(forms) > 1 else "")
        return ("the nearest gains g- < 0 < g+ of D(lambda) + e^(-lambda tau) (R(lambda) + g N(lambda)) with a root "
                "on the imaginary axis at the delay, " + product + "over every branch k: a scan of the phase of "
                "(D(i omega) e^(i omega tau) + R(i omega)) conj N(i omega) in cells with a bounded turn, each crossing "
                "refined by the Illinois method, over the set of omega where abs D^2 - 2 abs R^2 - 2 G^2 abs N^2 <= 0 "
                "(between the positive roots of that polynomial in omega^2; it holds every omega with abs D <= abs R + "
                "G abs N), G raised in steps that bound the cells each adds until the nearest crossing of each sign "
                "lies below it; first the stability for g -> 0+ by Routh's array at zero delay and the "
                "crossing delays of D + e^(-lambda tau) R (0 if it is unstable there).")
    if crossing.solve == "delay":
        return ("the smallest delay at which a root of D(lambda) + g e^(-lambda tau) N(lambda) reaches the imaginary "
                "axis: the positive roots of |D(i omega)|^2 - g^2 |N(i omega)|^2 in omega^2, isolated between the "
                "roots of its derivatives; stable at zero delay by Routh's array.")
    how = ("the crossings omega tau = k pi (D(i omega) conj N(i omega) is real)" if form.real else
           "a scan of the phase of D(i omega) conj N(i omega) e^(i omega tau) in cells with a bounded turn, each "
           "crossing refined by the Illinois method")
    return ("the nearest gains g- < 0 < g+ of D(lambda) + g e^(-lambda tau) N(lambda) with a root on the imaginary "
            "axis at the delay, over every branch k: " + how + ", over the set of omega where "
            "|D(i omega)| <= G |N(i omega)| (between the positive roots of |D(i omega)|^2 - G^2 |N(i omega)|^2 in "
            "omega^2), G raised in steps that bound the cells each adds until the nearest crossing of each sign lies "
            "below it.")


def refusal_text(crossing: Crossing) -> str:
    """Where an exact crossing function refuses (its checked accurate domain, :mod:`derive.gain_delay`)."""
    g = gain_delay
    common = (f"a result whose first-order error bound {g.CONDITION:g} eps K exceeds {g.ACCURACY:g} (eps the machine "
              "epsilon of double, in either build: the search computes in double), K its relative condition")
    if crossing.solve == "delay":
        return (f"{common} (from delta log tau0 = -(Im eta_D - Im eta_N)/theta - sigma (Re eta_D - Re eta_N) for "
                "relative perturbations eta of D(i omega) and N(i omega), sigma = (omega theta'/theta - 1)/s and "
                "s = omega d log(|D|/|g N|)/d omega the slope that fixes the crossing frequency: the rounding of "
                "each coefficient of D and N by its own effect, which at a sharp resonance of D moves the resonance "
                "rather than deepening it, and the error of the compensated evaluation of D(i omega) and N(i omega), "
                "about eps |D| + (2 len)^2 eps^2 Sum |d_k| omega^k), for any crossing that could be the first; a "
                "scaled input or coefficient that is not finite; a value of |D(i omega)|^2 - g^2 |N(i omega)|^2 "
                "that could overflow on the bracket of its roots")
    return (f"{common} (from delta log g = Re eta - rho Im eta for relative perturbations eta of W = D e^(i omega "
            "tau) + R and of N, rho = (d log g/d omega)/(du/d omega), u the phase that fixes the crossing: the "
            "rounding of each coefficient of D, R, N and of omega tau by its own effect, which at a sharp "
            "resonance of D, where Im D cancels, moves the resonance rather than deepening it, and the error of the "
            "compensated evaluation of D, R, N on the axis, about eps |D| + (2 len)^2 eps^2 Sum |d_k| omega^k, "
            "through magnitude and phase), for any crossing that could be the nearest; a scaled input or "
            f"coefficient that is not finite; more than {g.CELLS} evaluations. At zero delay every crossing is a "
            "real point of the polynomial D + R + g N within Fujiwara's bounds on the roots of "
            "Im((D + R) conj N)(i omega), scanned once (+-inf where a side has none)")


def edges_text(crossing: Crossing) -> str:
    """Which edge the outputs of a crossing search are, e.g. ``upper edge kF_star_exact of kF``."""
    parts = [f"{side} edge {crossing.edges[side]}" for side in ("lower", "upper") if side in crossing.edges]
    return f"{' and '.join(parts)} of the stable interval of {crossing.edges['parameter']}"


def casadi_guess(crossing: Crossing) -> tuple[str, sp.Symbol, sp.Expr] | None:
    """For CasADi: the output named ``casadi_guess`` and the crossing frequency as an
    expression of that output's value (symbol ``<output>_guess``) and the inputs."""
    if not crossing.casadi_guess:
        return None
    out = next(o for o in crossing.outputs if o.name == crossing.casadi_guess)
    omega = next(s for s in crossing.symbols()[1::2] if out.expr.has(s))
    guess = sp.Symbol(f"{out.name}_guess", real=True)
    return guess.name, omega, _solved(out.expr, omega, guess)


@functools.lru_cache(maxsize=64)
def _solved(expr: sp.Expr, omega: sp.Symbol, value: sp.Symbol) -> sp.Expr:
    """The one solution of expr = value for omega (once per process: the CasADi code and the
    manifest both ask)."""
    (solution,) = sp.solve(sp.Eq(expr, value), omega)
    return solution


def crossing_guess(crossing: Crossing, forms: tuple[GainDelay, ...]) -> tuple[str, sp.Symbol, sp.Expr] | None:
    """:func:`casadi_guess` where the crossing has a CasADi form (an implicit function of one
    form D + g e^(-lambda tau) N that is not in the real case), else None."""
    return casadi_guess(crossing) if not forms[0].real and not forms[0].lower else None


def _crossing_view(model: str, crossing: Crossing, forms: tuple[GainDelay, ...], spec, parameters: dict,
                   backend: Backend, kern: CrossingKernel) -> dict:
    """What the templates need of one crossing search in one backend."""
    printer = backend.printer
    view = _view(model, crossing_shell(crossing), parameters, backend, Kernel((), ()))
    view["outputs"] = [{"name": o.name, "description": backend.text(o.description), "unit": o.unit, "shape": [],
                        "size": 1, "code": [printer.doprint(v[0])]} for o, v in zip(crossing.outputs, kern.outputs)]
    symbols = [str(s) for s in crossing.symbols()]
    pairs = {"minus": crossing.symbols()[:2], "plus": crossing.symbols()[2:]} if crossing.solve == "gain" else {}
    sides = [s for s, pair in pairs.items() if any(o.expr.has(*pair) for o in crossing.outputs)]
    referenced = set().union(*[e.free_symbols for _, e in kern.after], *[v[0].free_symbols for v in kern.outputs])
    used = [(str(s), i) for i, s in enumerate(crossing.symbols()) if s in referenced]
    mask = sum(bit for side, bit in (("minus", 1), ("plus", 2)) if side in sides)
    form = forms[0]
    view.update({"solve": crossing.solve, "real": form.real, "symbols": symbols, "sides": sides, "used": used,
                 "side_mask": mask,
                 "method_text": backend.text(crossing_method(crossing, forms)),
                 "edges_text": backend.text(edges_text(crossing)),
                 "refusal_text": backend.text(refusal_text(crossing)),
                 "before": [(str(a), printer.doprint(e)) for a, e in kern.before],
                 "factors": [{"arrays": [_array_view(backend, stem, name, c, crossing.solve)
                                         for stem, name, c in zip(ARRAYS, array_names(k), factor)],
                              "zeros": f.zeros, "real": f.real, "lower": f.lower}
                             for k, (f, factor) in enumerate(zip(forms, kern.arrays))],
                 "at": printer.doprint(kern.at), "at_name": AT,
                 "after": [(str(a), printer.doprint(e)) for a, e in kern.after],
                 "accuracy": repr(crossing.accuracy), "edges": crossing.edges,
                 "delay": form.delay, "gain": form.gain,
                 "worst_case": backend.text(firmware.worst_text(model, crossing.name, _measured()[1],
                                                                gain_delay.CELLS)),
                 "track_cost": backend.text(firmware.track_text(("real",) if form.real else ("gain", "delay"),
                                                                _measured()[1])),
                 "casadi": None})
    view["pairs"] = _pairs_view(model, backend, kern, crossing.solve, view["factors"])
    view["method_text"] += backend.text(PAIRS_TEXT) if view["pairs"] else ""
    for o, exact in zip(view["outputs"], kern.exact_outputs):
        o["pair_code"] = _pair_code(model, backend, exact, o["code"][0])
    guess = crossing_guess(crossing, forms) if backend.name == "casadi" else None
    if guess is not None:
        name, omega, solution = guess
        side = "plus" if crossing.solve == "gain" and "plus" in sides else "minus"
        unknowns = pairs[side] if crossing.solve == "gain" else crossing.symbols()
        view["casadi"] = {"guess": name, "omega_code": printer.doprint(solution), "side": side,
                          "unknowns": [str(u) for u in unknowns]}
    return view


def _spelling(model: str, backend: Backend) -> double_double.Spelling | None:
    """How ``backend`` writes double-double pairs (None for one without them, CasADi)."""
    if backend.name == "python":
        return double_double.python_spelling(backend.printer)
    if backend.name == "c":
        return double_double.c_spelling(backend.printer, crossing_prefix(model))
    return None


def _pair_code(model: str, backend: Backend, expr: sp.Expr, fallback: str) -> str | None:
    """An output of a crossing search in double-double, rounded once to double, its double code ``fallback``
    where the pair is not finite (an infinite edge, an overflow); None where a kind is not printed in pairs."""
    spell = _spelling(model, backend)
    try:
        code = double_double.code(expr, spell) if spell else None
    except double_double.Unsupported:
        return None
    if code is None:
        return None
    rounded = "_dd_or" if backend.name == "python" else crossing_prefix(model) + "dd_or"
    return f"{rounded}({code}, {fallback})"


def _pairs_view(model: str, backend: Backend, kern: CrossingKernel, solve: str, factors: list) -> dict | None:
    """The low parts of a crossing search's coefficients of D, R, N and of its delay (or gain), from their
    expressions in double-double relative to the doubles the search takes (:func:`derive.gain_delay._dd_low`),
    for the polish of its crossings (:func:`derive.gain_delay._polish_factors`,
    :func:`derive.gain_delay._polish_margin`); None for a backend without pairs or a kind
    :mod:`.double_double` does not print."""
    spell = _spelling(model, backend)
    if spell is None:
        return None
    before, arrays, at = kern.pairs
    spell = replace(spell, pairs=frozenset(a for a, _ in before))
    low = "_dd_low" if backend.name == "python" else crossing_prefix(model) + "dd_low"
    try:
        temps = [(str(a), double_double.code(e, spell)) for a, e in before]
        lows = [[{"name": f"{view['name'].removesuffix('_')}l_", "used": view["used"],
                  "arg": f"{view['name'].removesuffix('_')}l_" if view["used"] else view["arg"], "size": view["size"],
                  "code": [f"{low}({double_double.code(e, spell)}, {view['name']}[{k}])" for k, e in enumerate(c)]}
                 for view, c in zip(f["arrays"][:3], coeffs)] for f, coeffs in zip(factors, arrays)]
        at_low = f"{low}({double_double.code(at, spell)}, {AT})"
    except double_double.Unsupported:
        return None
    return {"before": temps, "factors": lows, "at": at_low, "at_name": "atl_"}


def _array_view(backend: Backend, stem: str, name: str, coeffs: tuple[sp.Expr, ...], solve: str) -> dict:
    """One coefficient array of a crossing search: declared (``used``) unless it is R or
    rho of a form without R (then passed empty: ``()`` in Python, a null pointer of length 0 in C, which
    the helpers read as the zero polynomial) or not needed by a delay margin."""
    absent = stem in ("r", "rho") and (solve == "delay" or all(c == 0 for c in coeffs))
    empty = "()" if backend.name == "python" else "(const forcestab_work *)0"
    return {"name": name, "size": 0 if absent else len(coeffs), "used": not absent, "arg": empty if absent else name,
            "code": [backend.printer.doprint(e) for e in coeffs]}


def _helper_names(entries: tuple[str, ...]) -> list[str]:
    """The helpers of :mod:`derive.gain_delay` the ``entries`` need (their closure under
    references), in the module's order."""
    tree = _module_tree()
    nodes = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            nodes[node.name] = node
        elif isinstance(node, ast.Assign):
            for target in node.targets:
                for name in ast.walk(target):
                    if isinstance(name, ast.Name):
                        nodes[name.id] = node
    wanted, todo = set(), list(entries)
    while todo:
        name = todo.pop()
        if name in wanted:
            continue
        if name not in gain_delay.GENERATED:
            raise ValueError(f"derive.gain_delay.{name} is not in GENERATED")
        wanted.add(name)
        todo += [n.id for n in ast.walk(nodes[name]) if isinstance(n, ast.Name) and n.id in gain_delay.GENERATED]
    return [n for n in gain_delay.GENERATED if n in wanted]


@functools.cache
def _module_tree() -> ast.Module:
    """The syntax tree of :mod:`derive.gain_delay` (parsed once per process)."""
    return ast.parse(inspect.getsource(gain_delay))


@functools.cache
def python_helpers(entries: tuple[str, ...]) -> str:
    """Source of the helpers the ``entries`` need: constants by value, functions verbatim
    (once per process and ``entries``: every model with crossing searches embeds them)."""
    chunks = []
    for name in _helper_names(entries):
        value = getattr(gain_delay, name)
        if callable(value):
            chunks.append("\n\n" + inspect.getsource(value).rstrip("\n"))
        else:
            chunks.append(f"{name} = {value!r}")
    return "\n".join(chunks)


def crossing_prefix(model: str) -> str:
    """The prefix of the C helpers of a model's crossing searches."""
    return f"forcestab_{model}_crossing_"


def crossing_code(derivation: Derivation, model: str) -> dict | None:
    """What the templates need to emit the helpers of a model's crossing searches once
    (in the work type, double in either build: the same resolution and accuracy)."""
    if not derivation.crossings:
        return None
    forms = derivation.factors()
    solves = {c.solve for c in derivation.crossings}
    lower = any(f.lower for f in forms)
    entries = tuple(e for solve, e in (("gain", "_nearest_factors"), ("gain", "_polish_factors"),
                                       ("delay", "_delay_margin"), ("delay", "_polish_margin"))
                    if solve in solves) + PAIR_HELPERS
    return {"prefix": crossing_prefix(model),
            "maxlen": max(max(len(f.D), len(f.R), len(f.p), len(f.rho)) for f in forms) + 1,
            "gain": "gain" in solves, "delay": "delay" in solves, "lower": lower, **crossing_constants(),
            "python": python_helpers(entries)}


def crossing_constants() -> dict:
    """The constants of :mod:`derive.gain_delay` the C scan (gain_delay_scan.j2) renders by value."""
    return {"expansions": gain_delay.EXPANSIONS, "iterations": gain_delay.ITERATIONS, "cells": gain_delay.CELLS,
            "bisections": gain_delay.BISECTIONS, "condition": repr(gain_delay.CONDITION),
            "accuracy": repr(gain_delay.ACCURACY), "split_limit": repr(gain_delay.SPLIT_LIMIT),
            "polish": gain_delay.POLISH, "polish_below": repr(gain_delay.POLISH_BELOW),
            "pi_low": repr(gain_delay.PI_LOW),
            "phase": repr(gain_delay.PHASE), "resolution": repr(gain_delay.RESOLUTION),
            "retries": gain_delay.RETRIES, "level_cells": gain_delay.LEVEL_CELLS,
            "level_step": repr(gain_delay.LEVEL_STEP), "level_growth": repr(gain_delay.LEVEL_GROWTH),
            "level_margin": repr(gain_delay.LEVEL_MARGIN)}


@functools.cache
def _measured() -> tuple[dict, dict]:
    """The measured accuracy and firmware records (:mod:`.records`)."""
    return records.read(records.ACCURACY), firmware.read_measured()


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
    constraints = []
    for c in checks(function, parameters):
        both = [r for r in (c["relation"], c["float_relation"]) if r is not None]
        constraints.append({"code": printer.doprint(c["relation"]) if c["relation"] is not None else None,
                            "text": backend.text(c["text"]) if c["text"] else None, "status": c["status"],
                            "float_code": (printer.doprint(c["float_relation"])
                                           if c["float_relation"] is not None else None),
                            "float_text": backend.text(c["float_text"]) if c["float_text"] else None,
                            "kind": c["kind"], "symbols": {s.name for r in both for s in r.free_symbols}})
    double = [c for c in constraints if c["code"] is not None]
    view = {"name": function.name, "symbol": BACKENDS["c"].function_symbol(model, function.name),
            "equation": function.equation, "description": backend.text(function.description),
            "accuracy": backend.text(accuracy_text(function)),
            "float_domain": backend.text(float_domain_text(function)),
            "approximation": backend.text(function.approximation),
            "inputs": inputs, "outputs": outputs, "constraints": double, "typed_constraints": constraints,
            "verdict": function.verdict,
            "temporaries": [(str(s), printer.doprint(e)) for s, e in kern.temporaries],
            "ints": _booleans(kern.temporaries), "prepared": None,
            "float_accuracy": backend.text(firmware.float_text(model, function.name,
                                                               "verdict" if function.verdict else "value",
                                                               *_measured())),
            "measured": backend.text(shares.double_text(model, function.name,
                                                        "verdict" if function.verdict else "value", _measured()[0]))}
    view["checks"] = _chain([_input_check(i) for i in inputs] + constraints)
    view["vector"] = _vectorizable(view)
    view["used_inputs"] = _used_inputs(view)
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
            "checks_before": _chain([_input_check(i) for i in fixed] + [c for c in view["typed_constraints"]
                                                                         if gain not in c["symbols"]]),
            "checks_after": _chain([{"code": f"prepared->status == {Status.OK.c_name}", "status": "prepared->status"}]
                                   + [_input_check(i) for i in view["inputs"] if i["name"] == gain]
                                   + [c for c in view["typed_constraints"] if gain in c["symbols"]])}


VECTOR_MATH = frozenset({"sqrt", "fabs"})
"""The libm functions a compiler computes in vector registers bit for bit as the scalar call (correctly
rounded or exact); any other call (``exp``, ``cos``, ...) stays a scalar library call."""


def _vectorizable(view: dict) -> bool:
    """Whether the batch entry point of a closed form gains by the branch-free loop (templates/c/many.j2,
    ``vector_definition``): scalar outputs only (a matrix's strided stores cost more than they save) and no
    libm call but :data:`VECTOR_MATH`."""
    code = " ".join([c for _, c in view["temporaries"]] + [c for o in view["outputs"] for c in o["code"]])
    calls = set(re.findall(r"FORCESTAB_([A-Z0-9]+)\(", code)) - {"R", "IS_ZERO"}
    return not any(o["shape"] for o in view["outputs"]) and calls <= {n.upper() for n in VECTOR_MATH}


def _used_inputs(view: dict) -> list[str]:
    """The inputs that the temporaries or the outputs of a function name (the others are only checked)."""
    code = " ".join([c for _, c in view["temporaries"]] + [c for o in view["outputs"] for c in o["code"]])
    names = set(re.findall(r"[A-Za-z_]\w*", code))
    return [i["name"] for i in view["inputs"] if i["name"] in names]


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


def _chain(found: list[dict]) -> list[dict]:
    """The C checks in order as one if/else-if chain in each scalar type: per check the
    code in double and in float (``float_code``; the same where the check has none;
    None where a type has no such check) and whether it opens the chain there
    (``first``, ``float_first``), so that the first failing condition sets the status
    and none after it is evaluated."""
    chained, opened = [], {"double": False, "float": False}
    for c in found:
        entry = {"status": c["status"], "code": c["code"], "float_code": c.get("float_code", c["code"])}
        for real, key in (("double", "code"), ("float", "float_code")):
            entry[f"{real}_first"] = entry[key] is not None and not opened[real]
            opened[real] = opened[real] or entry[key] is not None
        chained.append(entry)
    return chained


def _search_view(model: str, search: Search, test: Function, parameters: dict, backend: Backend,
                 functions=()) -> dict:
    """What the templates need of one search in one backend."""
    if test.gain != search.gain:
        raise ValueError(f"search {search.name}: its test {test.name} must declare gain={search.gain!r}")
    shell = search_shell(search, test)
    view = _view(model, shell, parameters, backend, Kernel((), ()))
    view["accuracy"] = backend.text(accuracy_text(shell, f"The verdict {test.name} it probes is accurate"))
    view["float_accuracy"] = backend.text(firmware.float_text(model, search.name, "search", *_measured()))
    view["outputs"] = search_outputs(search, test, parameters[search.gain].unit)
    view["measured"] = backend.text(shares.double_text(model, search.name, "search", _measured()[0], search.gain,
                                                       tuple(o["name"] for o in view["outputs"])))
    view.update({"test": test.name, "test_symbol": BACKENDS["c"].function_symbol(model, test.name),
                 "test_output": test.outputs[0].name, "gain": search.gain,
                 "call": ", ".join("@" if n == search.gain else n for n in test.inputs),
                 "fixed": ", ".join(n for n in test.inputs if n != search.gain),
                 "test_outputs": [{"name": o.name, "size": len(o.expr) if o.shape else 1} for o in test.outputs],
                 "lower": repr(float(search.lower)), "step": repr(float(search.step)),
                 "expansions": search.expansions, "iterations": search.iterations, "edge": None})
    if search.edge:
        pencil = next(f for f in functions if f.name == search.edge)
        view["edge"] = {"name": pencil.name, "symbol": BACKENDS["c"].function_symbol(model, pencil.name),
                        "dim": pencil.outputs[1].expr.shape[1], "prefix": edge_prefix(model),
                        "text": backend.text(EDGE_TEXT.format(gain=search.gain, star=search.outputs[2],
                                                              pencil=pencil.name))}
    return view


EDGE_TEXT = ("{star} is the {gain} at which a multiplier of the map Phi0 + {gain} c r^T ({pencil}) reaches the unit "
             "circle, solved inside the bracket: z = 1 or z = -1 with {gain} = 1/w(z), w(z) = r^T (zI - Phi0)^-1 c by "
             "complex elimination on (z - 1)I - D0 (D0 = Phi0 - I from the pencil, z - 1 = -2 sin^2(theta/2) + "
             "i sin theta: nothing of size 1 subtracted where Phi0 is near I), or z = e^(i theta) where Im w = 0, "
             "found as a sign change of Im w near "
             "the angle of the multiplier of the map at the bracket's midpoint closest to the circle (Durand-Kerner "
             "on its characteristic polynomial) and narrowed by Illinois steps to adjacent doubles, some 20 "
             "evaluations of w; where that yields no crossing in the bracket, as a sign change on "
             f"{unit_circle.EDGE_CELLS} cells log-uniform in theta from pi*{unit_circle.EDGE_LOWEST!r} to pi, "
             "narrowed alike (about 1100 evaluations; derive/unit_circle.py). The smallest such {gain} in the "
             f"bracket (widened by {unit_circle.EDGE_SLACK!r} relative) is the edge. Accurate to about 1e-12 "
             "relative where the map is (checked against 50-digit spectral radii in tests/test_own_sampled.py and "
             "tests/test_act_and_wait_edge.py).")
"""How a search with an edge solves it, in words (C header, docstrings)."""


def edge_prefix(model: str) -> str:
    """The prefix of the C helpers of the unit-circle edge of a model's searches."""
    return f"forcestab_{model}_edge_"


def edge_code(derivation: Derivation, model: str) -> dict | None:
    """What the templates need to emit the helpers of the unit-circle edge once: constants by value,
    functions verbatim (:mod:`derive.unit_circle`)."""
    edges = [derivation.function(s.edge) for s in derivation.searches if s.edge]
    if not edges:
        return None
    chunks = []
    for name in unit_circle.GENERATED:
        value = getattr(unit_circle, name)
        chunks.append("\n\n" + inspect.getsource(value).rstrip("\n") if callable(value) else f"{name} = {value!r}")
    return {"prefix": edge_prefix(model), "dim": max(f.outputs[1].expr.shape[1] for f in edges),
            "cells": unit_circle.EDGE_CELLS, "lowest": repr(unit_circle.EDGE_LOWEST),
            "refine": unit_circle.EDGE_REFINE, "slack": repr(unit_circle.EDGE_SLACK),
            "root_steps": unit_circle.EDGE_ROOT_STEPS, "spread": repr(unit_circle.EDGE_SPREAD),
            "widenings": unit_circle.EDGE_WIDENINGS,
            "python": "\n".join(chunks)}


SCALAR = {"math": sorted(C_MATH),
          "constants": [{"name": n, "double": repr(d), "float": repr(f), "meaning": meaning}
                        for n, (d, f, meaning) in REAL_CONSTANTS.items()]}
"""What the C source needs to define its scalar macros (:data:`~.backends.c.printer.C_MATH`,
:data:`~derive.symbolic.scalar.REAL_CONSTANTS`)."""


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


def c_statuses() -> list[dict]:
    """The entries of the C ``forcestab_status`` enum (:class:`~derive.statuses.Status`):
    ``NAME = value`` with the separating comma, padded to one width, and the meaning."""
    entries = [f"{s.c_name} = {s.value}" + ("," if k < len(Status) - 1 else "") for k, s in enumerate(Status)]
    width = max(map(len, entries))
    return [{"entry": entry.ljust(width), "meaning": s.meaning} for entry, s in zip(entries, Status, strict=True)]


def environment(templates: Path) -> jinja2.Environment:
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(templates)), undefined=jinja2.StrictUndefined,
                             keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True,
                             autoescape=False)
    env.filters["work"] = work_code
    return env


def render_model(derivation: Derivation, env: jinja2.Environment) -> dict[str, str]:
    """Every generated file of one model, in every backend: relative path -> text (SymPy's
    canonical order counting nodes once, :func:`.ordering.remembered_node_counts`)."""
    with ordering.remembered_node_counts():
        return _render_model(derivation, env)


def _render_model(derivation: Derivation, env: jinja2.Environment) -> dict[str, str]:
    spec = derivation.spec
    parameters = {p.name: p for p in spec.parameters}
    edges = {s.edge for s in derivation.searches}
    kernels = [kernel(fn, fn.name in edges) for fn in derivation.functions]
    crossing_kernels = [crossing_kernel(c, derivation.factors(), spec) for c in derivation.crossings]
    crossing_helpers = crossing_code(derivation, spec.name)
    edge_helpers = edge_code(derivation, spec.name)
    files = {}
    for backend in BACKENDS.values():
        views = [_view(spec.name, fn, parameters, backend, k) for fn, k in zip(derivation.functions, kernels)]
        searches = [_search_view(spec.name, s, derivation.function(s.test), parameters, backend,
                                 derivation.functions) for s in derivation.searches] if backend.searches else []
        crossings = [_crossing_view(spec.name, c, derivation.factors(), spec, parameters, backend, k)
                     for c, k in zip(derivation.crossings, crossing_kernels)]
        if backend.name == "casadi":
            crossings = [c for c in crossings if c["casadi"]]
        helpers_here = {**crossing_helpers, "pairs": pair_helpers(crossings, crossing_prefix(spec.name))} \
            if crossing_helpers else None
        model = {"name": spec.name, "title": backend.text(spec.title), "paper": spec.paper,
                 "verdicts": any(fn.verdict for fn in derivation.functions)}
        approximations = [v for v in views if v["approximation"]]
        for (_pattern, template), path in zip(backend.files, backend.paths(spec.name)):
            text = env.get_template(template).render(model=model, functions=views, searches=searches,
                                                     crossings=crossings, crossing_helpers=helpers_here,
                                                     edge_helpers=edge_helpers if backend.searches else None,
                                                     helpers=used_helpers(views + crossings),
                                                     approximations=approximations, domains=python_domains(),
                                                     scalar=SCALAR, statuses=c_statuses(),
                                                     version=__version__)
            files[path] = with_content_hash(backend.laid_out(text), spec.name)
    return files


def with_content_hash(text: str, model: str) -> str:
    """``text`` with the zeros of its ``FORCESTAB_<MODEL>_HASH`` macro (a C header) replaced by
    the first 16 hex digits of the SHA-256 of the text holding the zeros; other text unchanged."""
    marker = f'#define FORCESTAB_{model.upper()}_HASH "{"0" * 16}"'
    if marker not in text:
        return text
    digest = hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]
    return text.replace(marker, marker.replace("0" * 16, digest), 1)


def pair_helpers(crossings: list[dict], prefix: str) -> list[str]:
    """The double-double helpers of the C scan (gain_delay_scan.j2) that the printed pair code of the crossing
    searches calls, by name without the prefix (``dd_add``, …), and ``polish`` (``polish_margin``) where a gain
    (delay) search polishes its crossings (C warns of an unused static function)."""
    code = "\n".join([o["pair_code"] or "" for c in crossings for o in c["outputs"]]
                     + [x for c in crossings if c["pairs"] for x in
                        [e for _, e in c["pairs"]["before"]] + [c["pairs"]["at"]]
                        + [y for f in c["pairs"]["factors"] for a in f for y in a["code"]]])
    names = [n for n in ("dd_add", "dd_sub", "dd_mul", "dd_div", "dd_sqrt", "dd_of", "dd_low", "dd_or")
             if f"{prefix}{n}(" in code]
    return names + [name for name, solve in (("polish", "gain"), ("polish_margin", "delay"))
                    if any(c["pairs"] and c["solve"] == solve for c in crossings)]


def used_helpers(views: list[dict]) -> list[str]:
    """The Python helpers (:data:`~.backends.python.printer.PYTHON_HELPERS`) that the printed code of
    functions and crossing searches calls."""
    def printed(v: dict) -> list[str]:
        steps = v["temporaries"] + v.get("before", []) + v.get("after", [])
        return ([e for _, e in steps] + [x for o in v["outputs"] for x in o["code"]]
                + [c["code"] for c in v["constraints"]] + [x for a in v.get("arrays", []) for x in a["code"]]
                + ([v["at"]] if "at" in v else []))
    code = "\n".join(c for v in views for c in printed(v))
    return [h for h in PYTHON_HELPERS if f"{h}(" in code]
