"""The Python API behind the ``forcestab`` command line, at run time: evaluate a
generated function, decide stability, find stable intervals, critical gains and
delay margins. It reads ``generated/manifest.json`` and the generated evaluators
only (numpy, and scipy or CasADi where a method or backend needs them); deriving and
writing ``generated/`` is the build layer's (:mod:`derive.pipeline.generate`).

Every call takes a model's dimensional parameters as well as its dimensionless ones
(:mod:`derive.units`); the default method is the model's first exact one; an answer
from an approximation (a method that ``approximates`` another) carries its measured
error against the exact answer at that point (:mod:`derive.trust`).

The verdict contract: ``stability`` answers ``stable`` True, False or None
(undecided, with a ``reason``); ``stable_intervals``, ``critical_gain`` and
``delay_margin`` rest on decided verdicts only and raise
:class:`derive.decide.Undecided` (with the decided part in ``partial``) where an
undecided verdict would change the answer. Bad input raises ValueError naming the
parameter. The model, function and gain are positional, the options (``method``,
``backend``, ``samples``, ``lo``, ``hi``) are never taken for model parameters.

The answers are result objects (:mod:`derive.results`) with a ``to_dict()`` for JSON.
This module is the public surface only: the errors and their phrasing are
:mod:`derive.errors`, the checked arguments :mod:`derive.arguments`, the one-point
verdicts :mod:`derive.verdicts` and the sweep policies :mod:`derive.sweeps`.
"""
from __future__ import annotations

from . import runtime, verdicts
from .arguments import _inputs
from .decide import Undecided
from .errors import SWEEPS, MissingParameter, NotAnInput, Requirement, _phrased
from .lookup import _function, _model, models
from .manifest import BACKENDS, Model
from .results import CriticalGain, DelayMargin, Stability, StableIntervals

__all__ = [
    "CONFIRM", "CRITICAL_POLICY", "EDGE_BAND", "INTERVAL_POLICY",  # noqa: F822 (the sweep policies, from __getattr__)
    "SWEEPS", "CriticalGain", "DelayMargin", "Intervals", "MissingParameter", "NotAnInput", "Requirement",
    "Stability", "StableIntervals", "Undecided", "critical_gain", "delay_margin", "describe", "evaluate", "models",
    "simulate", "stability", "stable_intervals", "summary", "tune"]

Intervals = StableIntervals
_SWEEP_POLICIES = ("CONFIRM", "CRITICAL_POLICY", "EDGE_BAND", "INTERVAL_POLICY")


def __getattr__(name: str):
    """The sweep policies of :mod:`derive.sweeps`, re-exported without importing the
    sweeps (and their searches) at start-up: ``eval`` and ``stability`` need none."""
    if name in _SWEEP_POLICIES:
        from . import sweeps

        return getattr(sweeps, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
"""The former name of :class:`~derive.results.StableIntervals` (a list of (lo, hi) pairs
with ``details``; the result is still a sequence of the pairs)."""


@_phrased
def evaluate(model: str, function: str, /, *, backend: str = "python", sensitivities: bool = False,
             **params) -> dict[str, float]:
    """Evaluate a generated function of a model.

    Parameters
    ----------
    model : str
        The model.
    function : str
        One of its generated functions (``forcestab models MODEL`` lists them).
    backend : {"python", "c", "casadi"}, optional
        The generated evaluator to call (one the function has).
    sensitivities : bool, optional
        With ``backend="casadi"``: add the derivative of every output with respect to
        every input as ``d<output>_d<input>`` (by AD).
    **params : float
        The function's inputs; one left out takes its declared default.

    Returns
    -------
    dict of str to float
        The outputs by name; matrix outputs appear as ``name[i,j]``.

    Raises
    ------
    ValueError
        For an unknown function, backend or parameter, a missing one, a value outside
        its domain or a broken requirement (the message names it);
        :class:`derive.runtime.OutsideAccuracy` (a ValueError) outside the function's
        accurate domain.

    Examples
    --------
    >>> from derive import api
    >>> round(api.evaluate("drill", "fstar", alpha=0.5, beta=0.0, mu=0.3, tau=0.1)["fstar"], 4)
    2.7738
    """
    spec = _function(model, function)
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; known: {', '.join(BACKENDS)}")
    if backend not in spec.backends:
        raise ValueError(f"{function} has no {backend} backend; it has: {', '.join(spec.backends)}")
    if sensitivities and backend != "casadi":
        raise ValueError("sensitivities need backend casadi")
    values = _inputs(model, spec, params)
    result = runtime.call(model, spec, backend, values)
    if sensitivities:
        result.update(runtime.sensitivities(model, spec, values))
    return result


def stability(model: str, /, *, method: str | None = None, **params) -> Stability:
    """Stability verdict of ``model`` at one parameter point.

    Parameters
    ----------
    model : str
        The model (``forcestab models`` lists them).
    method : str, optional
        The stability method (default: the model's first exact one), or ``padeMN``.
    **params : float
        The model's parameters, dimensionless or in physical units; a parameter left
        out takes its declared default.

    Returns
    -------
    Stability
        ``stable`` is True, False or None (undecided: a deciding quantity within its
        error bound, the exact engine not converged, or the point outside the accurate
        domain of the method's generated function), and an undecided verdict says why
        in ``reason``. The ``roots`` as [re, im]: for a continuous-time method the
        characteristic roots by decreasing real part and their ``abscissa`` (largest
        real part; structural roots at the origin excluded), for a discrete-time method
        the multipliers by decreasing modulus and their ``spectral_radius``. Polynomial
        methods add the coefficients and the ``conditions`` that decided
        (Liénard–Chipart or Schur–Cohn). The exact delay method (kind ``delay``) returns
        every root right of the imaginary axis and at least six rightmost ones, with
        ``converged``, the achieved ``accuracy`` (largest last Newton step or relative
        residual) and the collocation size ``nodes``; a result that did not converge
        says why in ``reason``. An approximation adds the exact verdict (``exact``,
        ``agrees_with_exact`` and a ``warning`` where they differ).

    Raises
    ------
    ValueError
        For an unknown model, method or parameter, a missing one, or a value outside
        its domain (the message names it).

    Examples
    --------
    >>> from derive import api
    >>> verdict = api.stability("drill", alpha=0.5, beta=0.0, mu=0.3, f=4.0, tau=0.1)
    >>> verdict.stable, round(verdict.abscissa, 4)
    (False, 0.0481)
    >>> api.stability("drill", method="lag", alpha=0.5, beta=0.0, mu=0.3, f=4.0, tau=0.1).agrees_with_exact
    True
    """
    return Stability.from_dict(verdicts.stability(model, method=method, **params))


def stable_intervals(model: str, gain: str, lo: float, hi: float, /, *, method: str | None = None,
                     samples: int = 2001, **params) -> StableIntervals:
    """Maximal sub-intervals of [lo, hi] of the parameter ``gain`` (dimensional or not)
    in which the model is stable.

    With the exact method, where ``gain`` is the gain of the model's gain–delay form
    (or its dimensional partner), the edges are the exact crossing gains at the delay
    (:mod:`derive.boundaries`) and one exact verdict labels each piece between them.
    Otherwise the verdict is sampled at ``samples`` equidistant points and every change
    is bisected to 1e-9 relative: an interval shorter than (hi − lo)/samples can be
    missed. An approximate method's answer carries its error against the exact edges
    (also when those come from the form).

    Only decided verdicts make an interval: a change of verdict whose undecided band is
    no wider than the bisection's tolerance is an edge; a band up to :data:`EDGE_BAND`
    between a stable and an unstable run is the uncertainty of its edge (the interval
    ends where the band begins).

    Parameters
    ----------
    model : str
        The model.
    gain : str
        The swept parameter (a method input, or a dimensional parameter of the model's scaling).
    lo, hi : float
        The range searched, lo < hi.
    method : str, optional
        The stability method (default: the model's first exact one).
    samples : int, optional
        Equidistant verdicts where the edges are not exact crossings (at least 2).
    **params : float
        The other parameters.

    Returns
    -------
    StableIntervals
        The (lo, hi) pairs (a sequence: ``len``, indexing and unpacking work on it) and
        how they were found (``method``, ``edges``, an approximation's error).

    Raises
    ------
    ValueError
        For bad input, e.g. lo >= hi or a value given to the swept parameter.
    derive.decide.Undecided
        Where an undecided part is not the band of an edge; its ``partial`` holds
        ``intervals`` (the decided-stable ones) and ``undecided`` (the ranges of
        undecided verdicts).

    Examples
    --------
    >>> from derive import api
    >>> found = api.stable_intervals("drill", "f", 0, 20, alpha=0.5, beta=0.0, mu=0.3, tau=0.1)
    >>> [(a, round(b, 4)) for a, b in found]
    [(0.0, 2.5917)]
    >>> found.edges
    'exact crossings of the gain-delay form'
    """
    from . import sweeps

    found = sweeps.stable_intervals(model, gain, lo, hi, method=method, samples=samples, **params)
    return StableIntervals.from_dict(found, model=model, gain=gain)


def critical_gain(model: str, gain: str, /, *, method: str | None = None, certify_interval: bool = False,
                  **params) -> CriticalGain:
    """Upper edge of the stable interval of ``gain`` that contains small positive gains.

    ``gain`` and the parameters may be dimensional (e.g. ``kF`` in V/N with ``m1``, ``k``,
    ``T``, …): the edge is in the unit of ``gain`` (``unit``), roots in 1/s. From gain 0
    (or 1e-12 for a positive gain) the step doubles until the model is unstable (up to
    1e12; beyond it the edge is +inf); the range up to that first probe not decided
    stable is then scanned at 200 points, so that an unstable gap wider than 1/200 of it
    is not jumped over, and the first change is bisected to 1e-12 relative
    (:data:`CRITICAL_POLICY` of :mod:`derive.search`). Where the first probe is
    undecided, the exact delay method takes the edge of the model's generated exact
    crossing function of ``gain``, confirmed by the exact engine (:data:`CONFIRM`).

    Parameters
    ----------
    model : str
        The model.
    gain : str
        The gain (a method input, or a dimensional parameter of the model's scaling).
    method : str, optional
        The stability method (default: the model's first exact one).
    certify_interval : bool, optional
        Also prove that every gain from the start up to the edge is stable
        (``first_change``; the search decides that range at finitely many probes): the
        generated function in balls with the gain as an interval, for polynomial, matrix and
        exact delay methods (:mod:`derive.certify_interval`; python-flint; about the call's
        CPU for a degree-4 polynomial or the drill's exact delay, seconds where it reaches a cap).
    **params : float
        The other parameters.

    Returns
    -------
    CriticalGain
        ``critical`` is the largest probed gain decided stable, ``unstable_at`` the
        smallest decided unstable above it and ``accuracy`` their distance (the true edge
        lies between; ``undecided_from`` is the first undecided gain above the edge where
        the verdicts between could not be decided); for a discrete method ``type`` is
        ``hopf`` (complex pair: secondary Hopf), ``flip`` (real −1) or ``fold`` (real +1)
        of the largest multiplier at ``unstable_at``, and ``f_vib_over_fs`` the vibration
        frequencies (26) below twice the sampling frequency, lowest first, with the period
        of the method (``period`` parameter, else 1); for a continuous-time method
        ``type`` is ``hopf`` or ``fold`` of the rightmost root and ``frequency`` its
        imaginary part over 2π (in Hz for a dimensional call). An approximate method adds
        ``exact``, ``error_vs_exact`` and, beyond 5 %, a ``warning``. ``to_dict()`` keys
        the edge by the gain's name (``{gain: edge, "unstable_at": ..., ...}``).

    Raises
    ------
    ValueError
        If small positive gains are unstable, or for bad input.
    derive.decide.Undecided
        If the verdict at small gains is undecided or no decided-unstable gain follows
        an undecided one (``partial`` holds what was decided).

    Examples
    --------
    >>> from derive import api
    >>> edge = api.critical_gain("drill", "f", alpha=0.5, beta=0.0, mu=0.3, tau=0.1)
    >>> round(edge.critical, 4), edge.type
    (2.5917, 'hopf')
    >>> robot = dict(m1=2, k=8e3, b=0, JG=1.14e-6, r=0.057, j=350, Mp=0.0147, Mn=0.0049, phi_n=628, Un=27, M2=0.5)
    >>> edge = api.critical_gain("drill", "kF", T=0.015, **robot)
    >>> round(edge.critical, 4), edge.unit
    (0.0944, 'V/N')
    >>> list(edge.to_dict())[:3]
    ['kF', 'unstable_at', 'model']
    """
    from . import sweeps

    return CriticalGain.from_dict(sweeps.critical_gain(model, gain, method=method, certify_interval=certify_interval,
                                                       **params), gain=gain)


def delay_margin(model: str, delay: str, /, *, method: str | None = None, **params) -> DelayMargin:
    """The delay margin at a given gain, and the stable delay intervals: ``critical_gain``'s
    twin over the delay ``delay`` (the method's delay, e.g. ``tau``, or its dimensional
    partner, e.g. ``T`` in s with the dimensional parameters).

    With the exact method and a gain–delay form (:mod:`derive.boundaries`): the exact
    crossing delays τ0 + 2πk/ω at the gain split the delay axis, one exact verdict
    labels each piece, and the walk ends where no stable interval can follow
    (``checked_up_to`` = inf) or after a bound. Without a form, or for an approximate
    method, the margin is the critical value of the delay by the search policy
    (:func:`critical_gain` with the delay as the gain); an approximation adds its error
    against the exact margin.

    Parameters
    ----------
    model : str
        The model.
    delay : str
        The delay (the method's, or its dimensional partner).
    method : str, optional
        The stability method (default: the model's first exact one).
    **params : float
        The other parameters, the gain among them.

    Returns
    -------
    DelayMargin
        ``margin`` (stable for 0 < delay < margin; 0 if small delays are unstable; inf if
        every delay is stable), ``intervals``, ``frequency`` of the root crossing at the
        margin (Hz for a dimensional call, else ω/2π), ``crossing_frequencies`` and
        ``unit``. ``to_dict()`` keys the margin by the delay's name.

    Raises
    ------
    ValueError
        For bad input.
    derive.decide.Undecided
        Where an undecided verdict would change the margin.

    Examples
    --------
    >>> from derive import api
    >>> margin = api.delay_margin("drill", "tau", alpha=0.5, beta=0.0, mu=0.3, f=2.0)
    >>> round(margin.margin, 4), len(margin.intervals)
    (0.1183, 2)
    """
    from . import sweeps

    return DelayMargin.from_dict(sweeps.delay_margin(model, delay, method=method, **params), delay=delay)


def describe(model: str) -> Model:
    """The manifest entry of a model (parameters, functions, stability methods), typed
    (:class:`derive.manifest.Model`).

    Examples
    --------
    >>> from derive import api
    >>> api.describe("drill").parameters["tau"].domain
    'nonnegative'
    """
    return _model(model)


def summary(model: str) -> dict:
    """What a user needs to know about a model: parameters (meaning, unit, domain,
    default, typical range), functions (inputs, outputs, units, equation, exact or
    approximation) and stability methods (what each needs, exact or approximation);
    see :mod:`derive.describe`.

    Examples
    --------
    >>> from derive import api
    >>> sorted(api.summary("drill"))
    ['functions', 'methods', 'model', 'paper', 'parameters', 'physical_units', 'title']
    """
    from . import describe as describing
    return describing.summary(model, _model(model))


def simulate(model: str, /, *, method: str | None = None, offset: dict | None = None, duration: float | None = None,
             steps: int = 8, input: str | None = None, amplitude: float = 1.0, disturbance: float = 0.0,
             inside: int = 16, **params):
    """The time response of the closed loop of ``model`` at one parameter point, from
    its own declarations (:mod:`derive.simulate`): the deviation from the equilibrium
    before t = 0 after an ``offset`` of the named states (default: 1 in the first state
    without an input, none with one), a step or ramp of the desired force and a constant
    disturbance where the method declares them, with the contact force as output; by the
    method of steps for the exact delay (``steps`` per delay; the error is estimated by a
    run with half the step), the matrix exponential for a state matrix and the exact map
    at the samples for a sampled model, with the exact motion between the samples.

    Parameters
    ----------
    model : str
        The model.
    method : str, optional
        A method of kind ``delay``, ``eigenvalues`` or ``map`` (default: the first exact one).
    offset : dict of str to float, optional
        The initial offsets by state name (the history before 0 for a delay system).
    duration : float, optional
        Simulated time (s for a dimensional call, samples for a map); default: the
        rightmost mode changes by e^8 (at most 2000 delays).
    steps : int, optional
        Method-of-steps steps per (smallest) delay, 4 to 1000.
    input : {"step", "ramp"}, optional
        A step of the desired force of ``amplitude``, or a ramp of slope ``amplitude``
        per time unit, from t = 0 (N, N/s for a dimensional call or a physical model;
        the model's force unit otherwise). ValueError where the method declares no input.
    amplitude : float, optional
        The step or the slope (default 1).
    disturbance : float, optional
        A constant disturbance force from t = 0, where the model's physics puts it (default 0).
    inside : int, optional
        Points per sample of a sampled model's motion between the samples (1: the samples only).
    **params : float
        The model's parameters, dimensionless or in physical units.

    Returns
    -------
    derive.simulate.Simulation
        ``t``, ``states``, ``x``, ``fitted_rate`` (from the response) and ``root_rate``
        (rightmost real part, or log ρ per sample over the method's period), ``error``;
        ``force`` (the contact force, in ``force_unit``; None where not declared),
        ``equilibrium_force`` (of a step), ``sample_t`` (a map's samples);
        ``write_csv``, ``write_png``.

    Examples
    --------
    >>> from derive import api
    >>> run = api.simulate("drill", alpha=0.5, beta=0.0, mu=0.3, f=2.0, tau=0.1, duration=200)
    >>> round(run.root_rate, 4), abs(run.fitted_rate - run.root_rate) < 1e-3
    (-0.0178, True)
    """
    from . import simulate as simulating
    return simulating.simulate(model, method=method, offset=offset, duration=duration, steps=steps, input=input,
                               amplitude=amplitude, disturbance=disturbance, inside=inside, **params)


def tune(model: str, gain: str, lo: float, hi: float, /, *, method: str | None = None, points: int = 201,
         **params):
    """The gain in [lo, hi] that makes the loop decay fastest: the smallest spectral
    abscissa (continuous time) or spectral radius (a map) of ``method`` (default: the
    first exact one), found without derivatives (:mod:`derive.tune`: a grid of
    ``points`` exact verdicts, then golden-section search in the best grid gain's
    bracket to 1e-7 of the range), with the critical gain, the gain margin
    critical/best and the delay margin at the best gain (delay methods). A polynomial
    method whose coefficients are affine in the gain is solved as a value instead
    (:mod:`derive.tune_poly`: the best of the ends, multiple roots, level and stationary
    points, ``kind`` says which, confirmed by the certified verdict ``verdict``).

    Returns
    -------
    derive.tune.Tuning
        ``best``, ``measure``, ``bracket``, ``spacing``, ``critical``, ``gain_margin``,
        ``delay_margin``, the scanned ``grid`` and ``values`` (and for a solved polynomial
        loop ``kind``, ``gain_error``, ``measure_error``, ``candidates``, ``verdict``);
        ``to_dict()`` keys the gain by its name.

    Raises
    ------
    ValueError
        For bad input (lo >= hi, a value given to the gain, ...).
    derive.decide.Undecided
        If no gain of the grid could be decided.

    Examples
    --------
    >>> from derive import api
    >>> found = api.tune("two_dof_sampled", "P", 0.0, 1.4, tau=0.01, points=41)
    >>> round(found.best, 4), found.measure < 1
    (0.3083, True)
    """
    from . import tune as tuning
    return tuning.tune(model, gain, lo, hi, method=method, points=points, **params)


def tune_pair(model: str, first: tuple, second: tuple, /, *, method: str | None = None, points: int = 21,
              **params):
    """The two gains ``first`` = (name, lo, hi) and ``second`` that make the loop decay
    fastest (smallest abscissa or spectral radius; per sample when one is the map's
    period), by a ``points`` × ``points`` grid of exact verdicts (every integer of an
    integer parameter) and a compass search from its best point
    (:func:`derive.tune_goals.tune_pair`).

    Returns
    -------
    derive.tune_goals.Goal
        ``gains``, ``measure``, ``accuracy``; ``to_dict()`` keys the gains by name.

    Examples
    --------
    >>> from derive import api
    >>> found = api.tune_pair("act_and_wait", ("P", -1, 1), ("K", 1, 4), alpha=0.05, zeta=0.02, R=1, points=9)
    >>> found.gains["K"], found.measure < 0.95
    (1.0, True)
    """
    from . import tune_goals
    return tune_goals.tune_pair(model, first, second, method=method, points=points, **params)


def largest_gain(model: str, gain: str, lo: float, hi: float, /, *, margin: float, delay: str | None = None,
                 method: str | None = None, points: int = 41, **params):
    """The largest ``gain`` in [lo, hi] that keeps the loop stable for every delay in
    [0, ``margin``] (its exact delay margin at least ``margin``): a grid of ``points``
    delay margins, then bisection to 1e-7 of the range (:func:`derive.tune_goals.largest_gain`).

    Examples
    --------
    >>> from derive import api
    >>> found = api.largest_gain("drill", "f", 0.05, 3.0, margin=0.3, alpha=0.5, beta=0.0, mu=0.3, points=11)
    >>> round(found.gains["f"], 4)
    0.5369
    """
    from . import tune_goals
    return tune_goals.largest_gain(model, gain, lo, hi, margin=margin, delay=delay, method=method, points=points,
                                   **params)


def tune_robust(model: str, gain: str, lo: float, hi: float, /, *, tolerances: dict, method: str | None = None,
                points: int = 101, samples: int = 0, **params):
    """The gain in [lo, hi] with the best worst case over the box ``tolerances``
    {name: (lo, hi)}: the largest abscissa or spectral radius over its corners, centre
    and ``samples`` Halton points, minimized by grid and golden-section search; the
    verdicts of every box point at the tuned gain tallied
    (:func:`derive.tune_goals.tune_robust`).

    Examples
    --------
    >>> from derive import api
    >>> found = api.tune_robust("two_dof_sampled", "P", 0.0, 1.4, tolerances={"tau": (0.008, 0.012)}, points=41)
    >>> found.details["verdicts_at_best"]["stable"], found.details["box_points"]
    (3, 3)
    """
    from . import tune_goals
    return tune_goals.tune_robust(model, gain, lo, hi, tolerances=tolerances, method=method, points=points,
                                  samples=samples, **params)
