"""Verdicts of polynomial criteria in compiled code, for charts and sweeps: where a stability method is a
polynomial criterion (kind ``hurwitz`` or ``schur``) and the model has a generated verdict function of the
same inputs (:func:`derive.lookup.verdict_function`, e.g. act_and_wait ``stable`` beside ``charpoly``), that
function's batch entry point decides many points in one C call (docs/batch-c.md). It carries the error bounds
of the declared accuracy, so where it decides the certified decider decides the same; a point it leaves
undecided (any status) is the caller's to decide in Python. Knows no model."""
from __future__ import annotations

import numpy as np

from . import lookup, runtime
from .manifest import Function, Method


def verdict_function(model: str, method: Method) -> Function | None:
    """The generated verdict function that decides ``method`` in C, or None (not a polynomial criterion,
    or no such function)."""
    if not method.polynomial:
        return None
    return lookup.verdict_function(model, lookup._function(model, method.function))


def decided(model: str, verdict: Function, columns: dict) -> np.ndarray:
    """1 (stable), 0 (unstable) or -1 (undecided: a status) at each point of ``columns`` (every input of
    ``verdict`` as a 1-d array), by one call of ``verdict``'s ``_many`` at the distinct points."""
    table = np.stack([np.asarray(columns[n], dtype=float).ravel() for n in verdict.input_names], axis=1)
    distinct, inverse = np.unique(table, axis=0, return_inverse=True)
    out, statuses = runtime.c_many(model, verdict, dict(zip(verdict.input_names, distinct.T)))
    found = np.where(statuses == 0, np.where(out[verdict.verdict] > 0.5, 1, 0), -1)
    return found[inverse.ravel()]


def compiler_works(model: str) -> bool:
    """Whether the generated C of ``model`` compiles here (then cached; :func:`derive.runtime.compile_c`)."""
    try:
        runtime.compile_c(model)
    except (ValueError, RuntimeError, OSError):
        return False
    return True
