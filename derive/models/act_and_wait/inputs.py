"""The desired force as the input of the sampled loop and the contact force as its output:
(13), (20) with F_d → F_d + w, held at each sample like the control force, enter (18) as
Bhat e w/k with e = −(1 + g P) (:func:`.physics.desired_force_feed`); the input column of
the map over one period and the flow inside a sample follow from the zero-order hold (19).

Over one act-and-wait period (K ≥ R + 1) from the measuring sample x(0) the feedback
u(0) = D x(0) acts in step R only, so with a constant w,

    x(K) = M x(0) + Σ_{i<K} A^{K−1−i} e_i B w/k,   e_i = e(g = 1) at i = R, else e(g = 0),

and Σ_{i<K} A^{K−1−i} B = ∫_0^K e^{Ahat s} ds Bhat (K unit holds of a constant input are
the continuous integral), which is closed in K like A^K. K = 1 (the continuous
controller Psi on (x, x', u(j−1))): the held input of every step is the active one.
A disturbance force d on the mass (:func:`.physics.disturbance_feed`) enters (18) as
Bhat e_d d/k with e_d independent of the gain (it acts at every instant, the controller
sees it only through x), so a constant d gives e_d ∫_0^K e^{Ahat s} ds Bhat d/k over the
period (e_d B d/k for K = 1, where the held u(j−1) does not see it) and e_d Bhat d/k in the
flow of every sample, acting or waiting.
A ramp of the desired force held at the samples, w(i) = s i, adds the column
Σ_{i<K} i A^{K−1−i} e_i B s/k, whose closed form in K cancels as α → 0 (A → I); the run time
composes it sample by sample from the flows instead, and ``exit`` maps the flow's state at
the period's end back to the monodromy's ((x, x'); the held u is the next period's D x).
The contact force is k x: in units of k times the length unit, the output row picks x."""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...symbolic import discrete
from .maps import Hold, Maps
from .parameters import MODEL
from .physics import desired_force_feed, disturbance_feed


@dataclass(frozen=True)
class Inputs:
    """z(K) = Phi z(0) + bF w/k; inside a sample y' = flow y + g w/k on y = entry z at the
    period's start, the flow ``flow_act`` in step ``act`` of the period, ``flow`` in the others."""

    b_f: sp.Matrix       # the period map's input column (on the states of the monodromy)
    b_d: sp.Matrix       # the period map's column of a constant disturbance force d/k on the mass
    c_f: sp.Matrix       # the contact force row, in units of k times the length unit
    flow: sp.Matrix      # the flow of a waiting step on (x, x', u_held), time in samples
    flow_act: sp.Matrix  # the flow of the acting step
    g: sp.Matrix         # the input column of a waiting step
    g_act: sp.Matrix     # the input column of the acting step
    g_d: sp.Matrix       # the disturbance column of the flow in every step
    entry: sp.Matrix     # y at the start of a period from the monodromy's state z
    exit: sp.Matrix      # the monodromy's state z at the end of a period from y there (K >= R + 1)
    act: sp.Expr         # the acting step in the period: R (K >= R + 1), 0 (K = 1)
    feed: tuple          # e(g = 0), e(g = 1)
    defs: tuple          # the entry symbols of the period integral and their closed forms


def inputs(a_hat: sp.Matrix, b_hat: sp.Matrix, zeta, zoh: Hold, mp: Maps) -> Inputs:
    """The input column of Psi (K = 1) and of the act-and-wait map (K ≥ R + 1) as one
    piecewise column like the monodromy, the flows of a sample, and the contact force row."""
    alpha, P, K, R = MODEL.symbols("alpha", "P", "K", "R")
    g = sp.Symbol("g", real=True)
    feed = desired_force_feed(alpha, zeta, g * P)
    wait, active = feed.subs(g, 0), feed.subs(g, 1)
    _, _, g0, g1 = discrete.modes_2x2(a_hat, zeta - 1)(K)
    s1, s2 = sp.symbols("s1 s2", real=True)
    period_integral = (g0 * sp.eye(2) + g1 * a_hat) * b_hat
    q = sp.Matrix(list(mp.m_entries)[4:6])  # the entry symbols of A^(K-R-1) B
    act_and_wait = wait * sp.Matrix([s1, s2]) + (active - wait) * q
    continuous = active * zoh.b_sym
    b_f = sp.Matrix([sp.Piecewise((c, mp.continuous), (a, True)) for c, a in zip(continuous, act_and_wait)] + [0])
    e_d = disturbance_feed(alpha, zeta, g * P)
    if e_d.has(g):
        raise ValueError(f"the disturbance enters through the switched gain: {e_d}")
    b_d = sp.Matrix([sp.Piecewise((e_d * c, mp.continuous), (e_d * a, True))
                     for c, a in zip(zoh.b_sym, sp.Matrix([s1, s2]))] + [0])
    held = sp.zeros(3, 3)
    held[:2, :2] = a_hat
    flow_act = held.copy()
    flow_act[:2, 2] = b_hat
    entry = sp.Matrix([[1, 0, 0], [0, 1, 0], [sp.Piecewise((0, mp.continuous), (P, True)), 0,
                                              sp.Piecewise((1, mp.continuous), (0, True))]])
    exit_map = sp.diag(1, 1, 0)
    if sp.expand(exit_map * entry.subs(mp.continuous, False) - exit_map) != sp.zeros(3, 3):
        raise ValueError("the period's exit does not keep the monodromy's state (x, x')")
    return Inputs(b_f=b_f, b_d=b_d, c_f=sp.Matrix([[1, 0, 0]]), flow=held, flow_act=flow_act,
                  g=(wait * b_hat).col_join(sp.zeros(1, 1)), g_act=(active * b_hat).col_join(sp.zeros(1, 1)),
                  g_d=(e_d * b_hat).col_join(sp.zeros(1, 1)),
                  entry=entry, exit=exit_map, act=sp.Piecewise((0, mp.continuous), (R, True)), feed=(wait, active),
                  defs=tuple(zip((s1, s2), period_integral)))
