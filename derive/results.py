"""The answers of the API as result objects at run time: :class:`Stability` (one-point
verdict), :class:`StableIntervals`, :class:`CriticalGain` and :class:`DelayMargin`.

Each is a frozen dataclass whose attributes carry the names of the keys of the answer
(``stable``, ``abscissa``, ``unstable_at``, ``accuracy``, …; the edge of a critical gain
is ``critical``, a delay margin ``margin``); an attribute an answer does not have (a key
it did not carry) is None. ``to_dict()`` gives the answer as the command line prints it
with ``--json``: the same keys in the same order (the gain or delay by its name), and
``repr`` a line or a few with the verdict or edge and its method; notebooks show a small
table (``_repr_html_``, ``_repr_markdown_``)."""
from __future__ import annotations

import html
import math
from dataclasses import dataclass, field, fields
from typing import ClassVar

SHOWN = 4
"""List entries a table cell shows before it counts the rest."""


def _number(value) -> str:
    """A number for a headline: six significant digits (``inf``, ``nan`` as such)."""
    return f"{value:.6g}" if isinstance(value, float) and math.isfinite(value) else str(value)


def _cell(value, nested: bool = False) -> str:
    """A value for a table cell: numbers by :func:`_number`, long lists cut after
    :data:`SHOWN` entries with their count, mappings as ``key: value`` pairs (in braces
    inside a list)."""
    if isinstance(value, float):
        return _number(value)
    if isinstance(value, dict):
        pairs = ", ".join(f"{k}: {_cell(v, True)}" for k, v in value.items())
        return f"{{{pairs}}}" if nested else pairs
    if isinstance(value, (list, tuple)):
        shown = ", ".join(_cell(v, True) for v in value[:SHOWN])
        more = f", … ({len(value)} in all)" if len(value) > SHOWN else ""
        return f"[{shown}{more}]"
    if hasattr(value, "tolist"):
        return _cell(value.tolist(), nested)
    return str(value)


@dataclass(frozen=True)
class Result:
    """What every result shares: its keys (:meth:`to_dict`) and its reprs.

    A subclass names in ``_IDENTITY`` the attributes that say what was asked (a swept
    parameter's name, the model) rather than what was found; with ``_VALUE`` set, the
    found value of that parameter is the attribute ``_VALUE``, keyed by the parameter's
    name in :meth:`to_dict` (``{"kF": 0.0944, ...}``)."""

    _keys: tuple[str, ...] = field(default=(), kw_only=True, repr=False, compare=False)
    """The attributes the answer carried, in the order of its dict (empty: every
    attribute that is not None)."""

    _IDENTITY: ClassVar[tuple[str, ...]] = ()
    _VALUE: ClassVar[str | None] = None

    @classmethod
    def from_dict(cls, data: dict, **identity):
        """The result of the answer ``data`` (the dict that :meth:`to_dict` gives back),
        with the ``identity`` attributes (e.g. ``gain="kF"``); TypeError for a key it has
        no attribute for."""
        named = identity.get(cls._IDENTITY[0]) if cls._VALUE else None
        keys = tuple(cls._VALUE if key == named else key for key in data)
        values = {attribute: data[named if attribute == cls._VALUE else attribute] for attribute in keys}
        return cls(**identity, **values, _keys=keys)

    def _present(self) -> tuple[str, ...]:
        if self._keys:
            return self._keys
        return tuple(f.name for f in fields(self)
                     if f.name != "_keys" and f.name not in self._IDENTITY and getattr(self, f.name) is not None)

    def to_dict(self) -> dict:
        """The answer as a dict: the keys of the command line's ``--json`` output, in its order."""
        named = getattr(self, self._IDENTITY[0]) if self._VALUE else None
        return {(named if key == self._VALUE else key): getattr(self, key) for key in self._present()}

    def _headline(self) -> str:
        raise NotImplementedError

    def _notes(self) -> list[str]:
        """Lines below the headline: a reason, a warning."""
        return [f"{key}: {getattr(self, key)}" for key in ("reason", "warning", "note")
                if getattr(self, key, None) is not None]

    def __repr__(self) -> str:
        return "\n".join([self._headline(), *(f"  {line}" for line in self._notes())])

    def _rows(self) -> list[tuple[str, str]]:
        return [(key, _cell(value)) for key, value in self.to_dict().items()]

    def _repr_markdown_(self) -> str:
        rows = "\n".join(f"| {key} | {value.replace('|', chr(92) + '|')} |" for key, value in self._rows())
        return f"**{self._headline()}**\n\n| | |\n|---|---|\n{rows}\n"

    def _repr_html_(self) -> str:
        rows = "".join(f"<tr><th style=\"text-align:left\">{html.escape(key)}</th><td style=\"text-align:left\">"
                       f"{html.escape(value)}</td></tr>" for key, value in self._rows())
        return f"<table><caption>{html.escape(self._headline())}</caption>{rows}</table>"


def _verdict(stable: bool | None) -> str:
    return {True: "stable", False: "unstable", None: "undecided"}[stable]


def _with_unit(value, unit: str | None) -> str:
    return _number(value) + (f" {unit}" if unit else "")


@dataclass(frozen=True, repr=False)
class Stability(Result):
    """The stability verdict of a model at one parameter point (:func:`derive.api.stability`).

    Attributes
    ----------
    model : str
        The model.
    method : str
        The stability method that decided.
    stable : bool or None
        True (stable), False (unstable) or None (undecided: a deciding quantity within
        its error bound, the exact engine not converged, or the point outside the
        accurate domain of the method's generated function).
    roots : list of [float, float]
        The roots as [re, im]: for a continuous-time method the characteristic roots by
        decreasing real part (in 1/s for a dimensional call), for a discrete-time method
        the multipliers by decreasing modulus.
    excluded_roots_at_origin : int
        Structural roots at the origin left out of the roots and the abscissa.
    reason : str or None
        Why the verdict is undecided (None if it is decided).
    abscissa : float or None
        The largest real part of the roots (continuous-time methods; NaN without roots).
    spectral_radius : float or None
        The largest modulus of the multipliers (discrete-time methods).
    coefficients : list of float or None
        The characteristic polynomial's coefficients, highest power first (polynomial methods).
    conditions : dict or None
        The quantities that decided (Liénard–Chipart minors or Schur–Cohn margins), by name.
    bounds : dict or None
        The error bound of each condition.
    error_bounds : list of float or None
        The error bound of each eigenvalue (eigenvalue and Padé methods).
    pseudospectral_eps : float or None
        The perturbation the pseudospectral test certified the boundary clear of, where
        the eigenvalue bounds alone left the verdict undecided.
    certified : dict or None
        Where the double path was undecided and ball arithmetic decided (or found the
        point on the boundary): ``bits``, the precision used, and ``enclosures``, each
        deciding quantity as [midpoint, radius] by name (:mod:`derive.certify`).
    root_radii : list of float or None
        Where ball arithmetic decided and enclosed the roots (multipliers): for each entry of
        ``roots``, a bound on the distance of every point of its enclosure from it; the
        entries (and the abscissa or spectral radius) are then the enclosures' midpoints, not
        the double roots the balls overruled.
    converged : bool or None
        Whether the exact delay engine converged (exact delay method).
    accuracy : float or None
        The exact delay engine's achieved accuracy (largest last Newton step or relative residual).
    nodes : int or None
        The exact delay engine's collocation size.
    complete : bool or None
        False where more roots lie right of the imaginary axis than the exact delay engine
        resolves (thousands at a very large delay): ``roots`` are then the rightmost ones,
        every root right of a line the argument principle verified, and the abscissa is
        theirs (converged); the number of unstable roots is not counted.
    counted_unstable : int or None
        Where the exact delay engine did not converge and the argument principle alone
        decided: the number of roots it counted right of the imaginary axis (0: stable).
    exact : dict or None
        For an approximate method: the exact method's ``method``, ``stable``, ``abscissa``
        (and ``converged``) at the same point; None where it could not be compared.
    agrees_with_exact : bool or None
        Whether an approximate method's verdict is the exact one's.
    warning : str or None
        Where an approximation disagrees with the exact method, or could not be compared.
    dimensionless : dict or None
        The method's dimensionless inputs of a dimensional call.
    root_unit : str or None
        ``1/s`` where the roots of a dimensional call are in physical units.
    """

    model: str
    method: str
    stable: bool | None
    roots: list
    excluded_roots_at_origin: int
    reason: str | None = None
    abscissa: float | None = None
    spectral_radius: float | None = None
    coefficients: list | None = None
    conditions: dict | None = None
    bounds: dict | None = None
    error_bounds: list | None = None
    pseudospectral_eps: float | None = None
    certified: dict | None = None
    root_radii: list | None = None
    converged: bool | None = None
    accuracy: float | None = None
    nodes: int | None = None
    complete: bool | None = None
    counted_unstable: int | None = None
    exact: dict | None = None
    agrees_with_exact: bool | None = None
    warning: str | None = None
    dimensionless: dict | None = None
    root_unit: str | None = None

    def _headline(self) -> str:
        if self.spectral_radius is not None:
            measure = f"spectral radius {_number(self.spectral_radius)}"
        else:
            measure = f"abscissa {_with_unit(self.abscissa, self.root_unit)}"
        count = f"{len(self.roots)} {'multipliers' if self.spectral_radius is not None else 'roots'}"
        return f"Stability of {self.model} by {self.method}: {_verdict(self.stable)}, {measure} ({count})"


@dataclass(frozen=True, repr=False)
class StableIntervals(Result):
    """The stable intervals of a swept parameter (:func:`derive.api.stable_intervals`): a
    sequence of (lo, hi) pairs (``len``, indexing and unpacking go to ``intervals``) with
    how they were found.

    Attributes
    ----------
    model : str
        The model.
    gain : str
        The swept parameter, as the call named it.
    intervals : list of (float, float)
        The maximal stable sub-intervals of the range searched, in order.
    method : str
        The stability method whose verdicts label the intervals.
    edges : str
        How the edges were found (exact crossings of the gain–delay form, or the
        verdict sampled and its changes bisected).
    enclosures : list or None
        [lo, hi] of every edge between a stable and an unstable range that was solved as
        a value (:mod:`derive.edges`): decided stable on one side, decided unstable on
        the other; the intervals' edges are those values.
    proofs : list of str or None
        For an exact delay method, one per entry of ``enclosures``: how that edge was
        proven (the crossing pair solved and proven unique in a Krawczyk box, transversal,
        between the bracket's decided verdicts; :mod:`derive.edge_proof`), or why it was not
        (then the enclosure is the verdicts', as for other methods).
    confirmations : list of dict or None
        For an exact delay method, one per entry of ``enclosures``: for a proven edge the
        certified verdicts beside its enclosure (``stable_at``, ``unstable_at``, ``by``, as
        ``confirmed_stable_at``, ``unstable_at`` and ``confirmed_by`` of
        :class:`CriticalGain`), None for an edge that was not proven.
    certified : str or None
        A range next to 0 certified stable by the model's generated exact crossing
        function and the exact engine, where the sampled verdicts were undecided.
    exact : dict or None
        For an approximate method: the exact stability at the lower end of the range
        (``stable_at_lo``) and the upper edge of the exact stable interval from it
        (``edge``); None where there is no fast exact reference or it failed.
    error_vs_exact : float or None
        The first edge's relative error against the exact one.
    agrees_with_exact : bool or None
        Whether an approximation agrees with the exact stability at the lower end.
    warning : str or None
        Where the approximation is off by more than 5 %, disagrees, or could not be compared.
    note : str or None
        Why an approximation has no exact reference here.
    """

    model: str
    gain: str
    intervals: list
    method: str
    edges: str
    enclosures: list | None = None
    proofs: list | None = None
    confirmations: list | None = None
    certified: str | None = None
    exact: dict | None = None
    error_vs_exact: float | None = None
    agrees_with_exact: bool | None = None
    warning: str | None = None
    note: str | None = None

    _IDENTITY: ClassVar[tuple[str, ...]] = ("gain", "model")

    def __iter__(self):
        return iter(self.intervals)

    def __len__(self) -> int:
        return len(self.intervals)

    def __getitem__(self, index):
        return self.intervals[index]

    def _found(self) -> str:
        return ", ".join(f"[{_number(a)}, {_number(b)}]" for a, b in self.intervals) or "no stable interval"

    def _headline(self) -> str:
        return f"StableIntervals of {self.gain} ({self.model}) by {self.method}: {self._found()}"

    def _rows(self) -> list[tuple[str, str]]:
        return [(key, self._found() if key == "intervals" else value) for key, value in super()._rows()]


@dataclass(frozen=True, repr=False)
class CriticalGain(Result):
    """The critical gain: the upper edge of the stable interval of a gain that contains
    small positive gains (:func:`derive.api.critical_gain`).

    Attributes
    ----------
    gain : str
        The gain, as the call named it (the key of the edge in :meth:`to_dict`).
    critical : float
        The edge as a value: the generated exact crossing function's edge or the zero of
        the rightmost root's margin, confirmed by decided verdicts on both sides
        (``enclosure``); where no value is confirmed, the largest probed gain decided
        stable (inf if every gain up to 1e12 is stable).
    unstable_at : float
        The smallest gain decided unstable above the edge; the true edge lies below.
    model : str
        The model.
    method : str
        The stability method.
    unit : str or None
        The unit of the gain (and the edge) of a dimensional call.
    accuracy : float or None
        The width of ``enclosure`` where there is one, else ``unstable_at`` − ``critical``.
    undecided_from : float or None
        The first undecided gain above the edge, where the verdicts between could not be decided.
    enclosure : list of float or None
        [lo, hi], the edge between: for an exact delay method whose edge was proven
        (``proof``), the g-interval of the Krawczyk box (relative width about 1e-15 to
        1e-12 where the crossing is simple); otherwise decided stable at lo, decided
        unstable at hi (= ``confirmed_stable_at``, ``unstable_at``), where the edge was
        computed as a value (the zero of the rightmost root's margin, or the generated exact
        crossing function's edge) and confirmed by the verdicts on both sides (:mod:`derive.edges`).
    type : str or None
        The kind of the critical root at ``unstable_at``: ``hopf`` (complex pair),
        ``fold`` (real +1 or 0) or ``flip`` (real −1, discrete methods); None for an
        infinite edge.
    critical_root : [float, float] or None
        The critical root (in 1/s for a dimensional call) or multiplier as [re, im].
    f_vib_over_fs : list of float or None
        The vibration frequencies over the sampling frequency, lowest first (discrete methods).
    multiplier_modulus : float or None
        The modulus of the critical multiplier (discrete methods).
    frequency : float or None
        The critical root's imaginary part over 2π (Hz for a dimensional call; continuous methods).
    frequency_unit : str or None
        ``Hz`` for a dimensional call.
    edge : str or None
        The generated exact crossing function whose value is the edge (confirmed by the
        exact engine's verdicts on both sides, or the search's own bracket around it).
    confirmed_stable_at : float or None
        The gain below that edge at which the exact engine confirmed stability; for a
        proven edge the certified verdict at the enclosure's lower end·(1 − δ), δ from
        2.5e-13 (so that [``confirmed_stable_at``, ``unstable_at``] is about 1e-12 relative
        wide), or the search's bracket where that verdict stayed undecided.
    confirmed_by : list of str or None
        For a proven edge: how the verdicts at [``confirmed_stable_at``, ``unstable_at``]
        were decided, ``double`` (the exact engine) or ``balls, N bits``
        (:mod:`derive.certify_delay` at N bits), or the bracket's verdict where the
        certified ones were undecided.
    proof : str or None
        For an exact delay method: how the edge was proven (the crossing pair
        det Δ(iω; g) = 0 solved and proven unique in a Krawczyk box whose g-interval is
        ``enclosure``, transversal in the direction of the verdict change, between the
        decided verdicts at ``confirmed_stable_at`` and ``unstable_at``;
        :mod:`derive.edge_proof`), or why it was not (then ``enclosure`` is the verdicts').
    first_change : dict or None
        With ``certify_interval=True``: whether every gain from the small start (0, or
        1e-12) up to ``confirmed_stable_at`` is proven stable, so that the edge is the first
        verdict change (:mod:`derive.certify_interval`): ``proven``, ``lo``, ``hi``, the
        ``pieces`` of the cover and its ``depth``, ``text`` ("proven: stable on [lo, hi] …"
        or "not proven: why"), and ``unstable`` (a sub-interval on which no gain is stable:
        an unstable window the search jumped over) or ``undecided`` (the piece left at a cap).
    exact : float or None
        For an approximate method: the exact edge (None where it could not be compared).
    error_vs_exact : float or None
        The relative error of the edge against the exact one.
    warning : str or None
        Where the approximation is off by more than 5 %, or could not be compared.
    """

    gain: str
    critical: float
    unstable_at: float
    model: str
    method: str
    unit: str | None = None
    accuracy: float | None = None
    undecided_from: float | None = None
    enclosure: list | None = None
    type: str | None = None
    critical_root: list | None = None
    f_vib_over_fs: list | None = None
    multiplier_modulus: float | None = None
    frequency: float | None = None
    frequency_unit: str | None = None
    edge: str | None = None
    confirmed_stable_at: float | None = None
    confirmed_by: list | None = None
    proof: str | None = None
    first_change: dict | None = None
    exact: float | None = None
    error_vs_exact: float | None = None
    warning: str | None = None

    _IDENTITY: ClassVar[tuple[str, ...]] = ("gain",)
    _VALUE: ClassVar[str] = "critical"

    def _headline(self) -> str:
        kind = f", {self.type}" if self.type else ""
        at = f" at {_with_unit(self.frequency, self.frequency_unit)}" if self.frequency is not None else ""
        return (f"CriticalGain of {self.model} by {self.method}: {self.gain} = {_with_unit(self.critical, self.unit)}"
                f" (unstable at {_number(self.unstable_at)}){kind}{at}")


@dataclass(frozen=True, repr=False)
class DelayMargin(Result):
    """The delay margin at a given gain and the stable delay intervals
    (:func:`derive.api.delay_margin`).

    Attributes
    ----------
    delay : str
        The delay, as the call named it (the key of the margin in :meth:`to_dict`).
    margin : float
        Stable for 0 < delay < margin; 0 if small delays are unstable, inf if every delay is.
    model : str
        The model.
    method : str
        The stability method.
    unit : str or None
        The unit of the delay of a dimensional call.
    intervals : list of (float, float) or None
        The stable delay intervals (exact crossing delays of the gain–delay form).
    verified : list of bool or None
        Whether an exact verdict at its middle confirmed each stable interval.
    checked_up_to : float or None
        The delay up to which the walk checked (inf: no stable interval can follow).
    frequency : float or None
        The frequency of the root crossing at the margin (Hz for a dimensional call,
        else ω/2π); None where none crosses there.
    crossing_frequencies : list of dict or None
        Each crossing frequency ``omega`` with its ``first_delay`` and ``direction``
        (``destabilizing``, ``stabilizing`` or ``tangent``).
    enclosure : list of float or None
        [lo, hi] of a margin found by the search policy and solved as a value: for an
        exact delay method the proven enclosure of the crossing (``proof``), else decided
        stable at lo, decided unstable at hi (:mod:`derive.edges`).
    confirmed_stable_at, unstable_at : float or None
        For a margin solved as a value: the delays beside it decided stable and unstable
        (for a proven margin the certified verdicts beside its enclosure, as for
        :class:`CriticalGain`; None on a side they left undecided).
    confirmed_by : list of str or None
        How those two verdicts were decided (as for :class:`CriticalGain`).
    proof : str or None
        How the margin was proven, or why it was not (as for :class:`CriticalGain`).
    edges : str
        How the margin was found.
    exact : float or None
        For an approximate method: the exact margin (None where it could not be compared).
    error_vs_exact : float or None
        The relative error of the margin against the exact one.
    warning : str or None
        Where the approximation is off by more than 5 %, or could not be compared.
    """

    delay: str
    margin: float
    model: str
    method: str
    unit: str | None = None
    intervals: list | None = None
    verified: list | None = None
    checked_up_to: float | None = None
    frequency: float | None = None
    crossing_frequencies: list | None = None
    enclosure: list | None = None
    confirmed_stable_at: float | None = None
    unstable_at: float | None = None
    confirmed_by: list | None = None
    proof: str | None = None
    edges: str | None = None
    exact: float | None = None
    error_vs_exact: float | None = None
    warning: str | None = None

    _IDENTITY: ClassVar[tuple[str, ...]] = ("delay",)
    _VALUE: ClassVar[str] = "margin"

    def _headline(self) -> str:
        count = f", {len(self.intervals)} stable intervals" if self.intervals is not None else ""
        hz = "Hz" if self.unit else None
        at = f", crossing at {_with_unit(self.frequency, hz)}" if self.frequency is not None else ""
        return (f"DelayMargin of {self.model} by {self.method}: {self.delay} = {_with_unit(self.margin, self.unit)}"
                f"{count}{at}")
