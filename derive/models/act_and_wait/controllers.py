"""Numeric forms of the generated functions for the numbers compared with print and for
the study: the verdicts and maps of both controllers at the experiment's damping, the
act-and-wait boundary gains, the transition from secondary Hopf to flip (III.C) and the
predicted critical gains and vibration frequencies (26) of Table I."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp
from scipy.optimize import brentq

from ... import classify, polynomials, search
from ...symbolic.declarations import Formula
from .accuracy import CHARPOLY_RTOL
from .parameters import MODEL
from .printed import FREQ_PRINTED, ZETA

CONTROLLERS = (("continuous", 1), ("act_and_wait", 2))
"""The two controllers of the paper and their period K: continuous (K = 1), act-and-wait (K = 2)."""


@dataclass(frozen=True)
class Controllers:
    """Numeric forms of the generated functions at zeta = 1.57, R = 1, for the numbers
    compared with print and for the study: per controller (:data:`CONTROLLERS`) the
    verdict ``(alpha, P) -> bool`` and the map ``(alpha, P) -> stack of matrices``
    (broadcast arrays), and the act-and-wait (K = 2) boundary gains ``alpha -> P``."""

    verdicts: dict
    maps: dict
    gains: dict

    def edge(self, name: str, alphas, step: float = 1.0):
        """Last stable and first unstable P from P = 0 in the direction of ``step``."""
        alphas = np.asarray(alphas, dtype=float)
        return search.first_edge_vectorized(lambda p: self.verdicts[name](alphas, p), 0.0, step, alphas.shape)

    def critical(self, name: str, alphas, gains):
        """The critical multiplier (largest modulus) at the gains, and its kind."""
        roots = np.linalg.eigvals(self.maps[name](alphas, gains))
        pick = np.abs(roots).argmax(axis=-1)
        mu = np.take_along_axis(roots, pick[..., None], axis=-1)[..., 0]
        return mu, classify.multiplier_kind(mu)


def controllers(functions: dict) -> Controllers:
    """:class:`Controllers` from the declared functions: the entries (the functions'
    definitions) as closed forms in alpha, then the characteristic polynomial of
    ``charpoly`` decided by the Schur–Cohn recursion of :mod:`derive.polynomials` on
    arrays (the algorithm of ``stable``; an undecided point counts as not stable), and
    the maps ``continuous_map`` / ``act_and_wait_map`` in terms of the entries."""
    alpha, zeta, P, K, R = MODEL.symbols("alpha", "zeta", "P", "K", "R")
    at = {zeta: ZETA}
    charpoly = functions["charpoly"]
    verdicts, maps = {}, {}
    for (name, kk), source in zip(CONTROLLERS, ("continuous_map", "act_and_wait_map")):
        fn = functions[source]
        defs = dict(fn.definitions)
        symbols = tuple(defs)
        # xreplace: the symbols at numbers at once (what subs gives here, without a pass per symbol)
        values = sp.lambdify(alpha, [e.xreplace({**at, K: sp.Integer(kk), R: sp.S.One}) for e in defs.values()],
                             "numpy")
        coeffs = [c for c in (o.expr.subs({K: kk, R: 1}) for o in charpoly.outputs) if c != 0]
        polynomial = sp.lambdify(symbols + (P,), coeffs, "numpy")
        mat = sp.lambdify(symbols + (P,), fn.outputs[0].expr.tolist(), "numpy")

        def shaped(a, p, values=values, polynomial=polynomial):
            a, p = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(p, dtype=float))
            cs = [np.broadcast_to(c, a.shape) for c in polynomial(*[np.broadcast_to(v, a.shape) for v in values(a)], p)]
            steps = polynomials.schur_cohn_steps(cs, CHARPOLY_RTOL, polynomials.ARRAYS)
            return polynomials.schur_cohn_verdict(steps, polynomials.ARRAYS) > 0.5

        def stacked(a, p, values=values, mat=mat):
            a, p = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(p, dtype=float))
            return stack(mat, *[np.broadcast_to(v, a.shape) for v in values(a)], p)
        verdicts[name], maps[name] = shaped, stacked
    boundary = functions["boundary_gains"]
    outputs = [o for o in boundary.outputs if o.name != "P_crit"]
    chained = _chained(boundary.definitions, [o.expr for o in outputs], (alpha, zeta, K, R), (float(ZETA), 2, 1))
    gains = {o.name[2:]: evaluate for o, evaluate in zip(outputs, chained)}
    return Controllers(verdicts, maps, gains)


def _chained(definitions, exprs: list, arguments: tuple, fixed: tuple) -> list:
    """Each of ``exprs`` after their ``definitions`` as a numeric function of the first of
    ``arguments``, the others at ``fixed``: each definition lambdified on its own (once for
    all ``exprs``) and evaluated in order, as the generated code does (no symbolic
    substitution: a Piecewise's conditions, e.g. :func:`.maps._affine_root`'s, are never
    re-evaluated on the substituted expressions)."""
    names = tuple(t for t, _ in definitions)
    steps = [sp.lambdify(arguments + names[:i], e, "numpy") for i, (_, e) in enumerate(definitions)]

    def chained(final):
        def evaluate(x):
            values = (x, *fixed)
            with np.errstate(invalid="ignore", divide="ignore"):  # a Piecewise's branches not taken
                for step in steps:
                    values += (step(*values),)
                return final(*values)
        return evaluate
    return [chained(sp.lambdify(arguments + names, expr, "numpy")) for expr in exprs]


def stack(f, *args):
    """A lambdified matrix function evaluated on arrays, as a stack (..., n, n)."""
    rows = f(*args)
    shape = np.broadcast(*args).shape
    return np.moveaxis(np.array([[np.broadcast_to(np.asarray(e, dtype=float), shape) for e in row]
                                 for row in rows]), (0, 1), (-2, -1))


def transition(ctrl: Controllers) -> float:
    """alpha where the act-and-wait (K = 2) boundary turns from secondary Hopf to flip."""
    return brentq(lambda a: ctrl.gains["hopf"](a) - ctrl.gains["flip"](a), 0.1, 0.2, xtol=1e-15, rtol=1e-15)


def predictions(ctrl: Controllers, alphas) -> dict:
    """Per controller: the critical gain, the kind of the critical multiplier and the
    vibration frequencies (26) at each alpha."""
    table = {}
    for name, kk in CONTROLLERS:
        lo, hi = ctrl.edge(name, alphas)
        mu, kind = ctrl.critical(name, np.asarray(alphas, dtype=float), hi)
        table[name] = [{"P": float(p), "type": str(t), "frequencies": classify.vibration_frequencies(complex(m), kk)}
                       for p, t, m in zip(lo, np.atleast_1d(kind), mu)]
    return table


def prediction_formulas(ctrl: Controllers, alpha_a: float) -> list[Formula]:
    """The formulas compared with the printed transition, critical gains and frequencies of test a."""
    at_a = predictions(ctrl, [alpha_a])
    return [
        Formula("transition", "III.C", "alpha where the act-and-wait (K = 2) boundary turns from secondary Hopf "
                "to flip (zeta = 1.57)", sp.Float(transition(ctrl), 15)),
        *(Formula(f"P_{c}_a", "Table I", f"predicted critical gain of the {c.replace('_', '-')} controller, test a",
                  sp.Float(at_a[c][0]["P"], 15)) for c, _ in CONTROLLERS),
        *(Formula(f"f_{c}_{i}", "(26)", f"{c.replace('_', '-')} controller, test a: frequency {i + 1} in Hz",
                  sp.Float(100 * f, 15))
          for c, _ in CONTROLLERS for i, f in enumerate(at_a[c][0]["frequencies"][:len(FREQ_PRINTED[c])])),
    ]
