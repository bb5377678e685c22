"""Lagrangian mechanics: equations of motion from energies, stationary motions
and deviation equations. Knows no model."""
from __future__ import annotations

import functools

import sympy as sp
from sympy.core.function import AppliedUndef

TIME = sp.Symbol("t", real=True)


def coordinates(names: str):
    """Generalized coordinates as functions of :data:`TIME` (one for one name, a list for
    several, as ``sympy.physics.mechanics.dynamicsymbols`` gives them), without changing
    SymPy's global time symbol of ``dynamicsymbols``."""
    functions = sp.symbols(names, cls=sp.Function)
    if isinstance(functions, (tuple, list)):
        return [f(TIME) for f in functions]
    return functions(TIME)


def generalized_forces(virtual_work: sp.Expr, variations: list[sp.Symbol]) -> list[sp.Expr]:
    """Generalized forces Q_v as the coefficients of the variations δq_v in the virtual work."""
    work = sp.expand(virtual_work)
    forces = [work.coeff(dq) for dq in variations]
    rest = sp.expand(work - sum(q * dq for q, dq in zip(forces, variations)))
    if rest != 0:
        raise ValueError(f"virtual work is not linear in the variations: remainder {rest}")
    return forces


def lagrange_equations(kinetic, coords, potential=0, rayleigh=0, forces=None, t=TIME) -> list[sp.Expr]:
    """Lagrange's equations of the second kind, each as an expression equal to zero:

    d/dt ∂T/∂q̇ − ∂T/∂q + ∂V/∂q + ∂R/∂q̇ − X = 0,

    with kinetic energy T, potential energy V, Rayleigh dissipation function R and
    the non-conservative generalized forces X.
    """
    forces = forces if forces is not None else [0] * len(coords)
    equations = []
    for q, x in zip(coords, forces):
        qd = q.diff(t)
        lhs = (sp.diff(kinetic, qd).diff(t) - sp.diff(kinetic, q)
               + sp.diff(potential, q) + sp.diff(rayleigh, qd) - x)
        equations.append(sp.expand(lhs))
    return equations


def coefficient_matrix(equations, signals) -> sp.Matrix:
    """Matrix of the coefficients of ``signals`` (signals or their derivatives) in
    equations that are linear in them: entry (i, j) is the coefficient of signal j in
    equation i."""
    return sp.Matrix([[sp.expand(eq).coeff(s) for s in signals] for eq in equations])


def delayed(expr: sp.Expr, delay: sp.Expr, t=TIME) -> sp.Expr:
    """The signal ``expr`` evaluated at t − delay."""
    return expr.subs(t, t - delay)


def advanced(expr: sp.Expr, shift: sp.Expr, order: int, t=TIME) -> sp.Expr:
    """The Taylor polynomial of ``expr`` at t + shift to ``order`` in the shift,
    Σ_{n ≤ order} shiftⁿ/n! dⁿexpr/dtⁿ: a signal ahead of time truncated to a
    differential expression (order 1: expr + shift · d expr/dt)."""
    return sum((shift**n / sp.factorial(n) * expr.diff(t, n) for n in range(1, order + 1)), expr)


def apply_signals(expr: sp.Expr, signals: dict, t=TIME) -> sp.Expr:
    """Replace every signal q(·) by the function of time ``signals[q]`` (also at delayed
    arguments and inside derivatives) and evaluate the derivatives."""
    for q, value in signals.items():
        expr = expr.replace(q.func, sp.Lambda(t, value))
    return expr.doit()


def stationary_motion(equations, ansatz: dict, unknowns, t=TIME) -> dict:
    """Solve for the constants of a stationary motion ``ansatz`` (signal -> function of t)
    so that every equation holds for all t. Raises ValueError if there is none."""
    conditions = []
    for eq in equations:
        residual = sp.expand(apply_signals(eq, ansatz, t))
        conditions.extend(sp.Poly(residual, t).all_coeffs())
    solutions = sp.solve(conditions, unknowns, dict=True)
    if len(solutions) != 1:
        raise ValueError(f"stationary motion: {len(solutions)} solutions for {unknowns}")
    return solutions[0]


def deviation_equations(equations, motion: dict, t=TIME) -> list[sp.Expr]:
    """Equations in deviations from a stationary motion, keeping the former names:
    every signal q is replaced by q* + q and the equations of q* are subtracted."""
    result = []
    for eq in equations:
        # The motion of the signals the equation holds (the others leave it as it is).
        present = {f.func for f in eq.atoms(AppliedUndef)}
        result.append(_deviation_equation(eq, tuple((q, v) for q, v in motion.items() if q.func in present), t))
    return result


@functools.lru_cache(maxsize=256)
def _deviation_equation(eq, motion: tuple, t) -> sp.Expr:
    """One equation of :func:`deviation_equations`, remembered: a model's equations of motion
    go with the first-order model, with the exact delay and with the inputs. A pure function
    of the (structurally compared) equation and motion."""
    shifted = {q: value + sp.Function(f"_dev_{q.func.__name__}")(t) for q, value in motion}
    back = {sp.Function(f"_dev_{q.func.__name__}"): q.func for q, _ in motion}
    motion = dict(motion)
    e = sp.expand(apply_signals(eq, shifted, t) - apply_signals(eq, motion, t))
    for tmp, func in back.items():
        e = e.replace(tmp, func)
    return sp.expand(e)
