"""One registry from a stability kind to the code that decides it. A model's
stability method names a kind and a generated function; the decider takes that
function's outputs (and the delays of a delay system) and returns the verdict with
the roots or multipliers and what decided. Knows no model.

Continuous time (roots in the open left half-plane):
``hurwitz`` polynomial coefficients a0 (leading) … an, Liénard–Chipart;
``eigenvalues`` a state matrix; ``delay`` the matrices A0, A1, … of the retarded
system x' = A0 x + Σ A_i x(t − τ_i), roots by :mod:`derive.spectral`; ``pade`` the
same matrices with every delay replaced by its Padé [m/n] approximant (methods
``padeMN``, derived from a model's ``delay`` method).
Discrete time (multipliers in the open unit disk): ``schur`` polynomial
coefficients (Schur–Cohn), ``map`` the matrix of a map (spectral radius).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from . import pade, polynomials

DECLARED_KINDS = ("hurwitz", "eigenvalues", "schur", "map", "delay")
"""Kinds a model may declare; ``pade`` is derived from ``delay``."""
DISCRETE_KINDS = ("schur", "map")


@dataclass(frozen=True)
class Decision:
    """A verdict, the roots (or multipliers) it rests on, and what decided it."""

    stable: bool
    roots: np.ndarray
    details: dict = field(default_factory=dict)


def _matrix(outputs: list) -> np.ndarray:
    """The first output as a finite matrix (ValueError otherwise)."""
    matrix = np.array(outputs[0], dtype=float)
    if not np.all(np.isfinite(matrix)):
        raise ValueError("the generated matrix is not finite at this point")
    return matrix


def _polynomial(test: Callable) -> Callable:
    def decide(outputs: list, method: dict, values: dict) -> Decision:
        coeffs = polynomials.trimmed(np.ravel(outputs))
        stable, conditions = test(coeffs)
        return Decision(stable, np.roots(coeffs), {"coefficients": coeffs, "conditions": conditions})
    return decide


def _eigenvalues(outputs: list, method: dict, values: dict) -> Decision:
    roots = np.linalg.eigvals(_matrix(outputs))
    return Decision(bool(roots.real.max() < 0), roots)


def _spectral_radius(outputs: list, method: dict, values: dict) -> Decision:
    roots = np.linalg.eigvals(_matrix(outputs))
    return Decision(bool(np.abs(roots).max() < 1), roots)


def _delayed(outputs: list, method: dict, values: dict):
    mats = [np.array(o, dtype=float) for o in outputs]
    return mats[0], list(zip(mats[1:], (values[d] for d in method["delays"])))


def _exact_delay(outputs: list, method: dict, values: dict) -> Decision:
    from . import spectral
    a0, delayed = _delayed(outputs, method, values)
    found = spectral.rightmost(a0, delayed, right_of=0.0)
    return Decision(found.abscissa < 0 and found.unstable() == 0, found.roots,
                    {"converged": found.converged, "accuracy": found.accuracy, "nodes": found.nodes,
                     **({"reason": found.reason} if found.reason else {})})


def _pade(outputs: list, method: dict, values: dict) -> Decision:
    a0, delayed = _delayed(outputs, method, values)
    roots = np.linalg.eigvals(pade.pade_realization(a0, delayed, *method["order"]))
    return Decision(bool(roots.real.max() < 0), roots)


DECIDERS: dict[str, Callable[[list, dict, dict], Decision]] = {
    "hurwitz": _polynomial(polynomials.lienard_chipart),
    "eigenvalues": _eigenvalues,
    "schur": _polynomial(polynomials.schur_cohn),
    "map": _spectral_radius,
    "delay": _exact_delay,
    "pade": _pade,
}


def discrete(method: dict) -> bool:
    """Whether a method decides on multipliers of a map (else on roots in continuous time)."""
    return method["kind"] in DISCRETE_KINDS


DELAY_KINDS = ("delay", "pade")
"""Kinds whose inputs include the delays τ_i of a delay system."""


def delayed(method: dict) -> bool:
    """Whether a method decides on a delay system (its delays are extra inputs)."""
    return method["kind"] in DELAY_KINDS


def derived_methods(methods: dict) -> list[str]:
    """The method families a model has beyond those it declares (``padeMN`` from a delay method)."""
    return ["padeMN (m <= n)"] if any(m["kind"] == "delay" for m in methods.values()) else []


def resolve(model: str, methods: dict, name: str | None) -> dict:
    """The method ``name`` of a model's manifest ``methods`` (None: the first one), or
    ``padeMN`` (digits m <= n) derived from its ``delay`` method; ValueError otherwise."""
    if name is None:
        name = next(iter(methods))
    if name in methods:
        return {**methods[name], "name": name}
    order = pade.pade_order(name)
    exact = next((m for m in methods.values() if m["kind"] == "delay"), None)
    if order and exact and order[0] <= order[1]:
        exact_name = next(n for n, m in methods.items() if m is exact)
        return {**exact, "kind": "pade", "order": list(order), "name": name, "approximates": exact_name,
                "description": f"Padé [{order[0]}/{order[1]}] of every delay of the exact delay system"}
    extra = "".join(f", or {m}" for m in derived_methods(methods))
    raise ValueError(f"unknown method {name!r} for model {model}; known: {', '.join(methods)}{extra}")


def decide(method: dict, outputs: list, values: dict) -> Decision:
    """The verdict of ``method`` from the outputs of its generated function."""
    return DECIDERS[method["kind"]](outputs, method, values)
