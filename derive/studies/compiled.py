"""The exact crossing scan of :mod:`derive.gain_delay` compiled for the studies of one ``generate``:
:func:`nearest_factors` is :func:`derive.gain_delay._nearest_factors` on the same coefficient arrays,
in C where a compiler is at hand, in Python otherwise, with the same bits either way.

The C is rendered in this process from the templates of the generated C (``gain_delay_scan.j2``, the
helpers every generated model embeds, with the one exported entry of ``study_scan.c.j2``), written into
a private temporary folder (``tempfile.mkdtemp``: mode 0700, removed after the build) and compiled there
with the run time's flags (:data:`derive.runtime.C_FLAGS`, ``-ffp-contract=off``: no fused multiply-adds)
and ``-fno-builtin`` for sin and cos (no merging into sincos); the library is kept in the user's private,
verified cache for compiled code (:func:`derive.cache.library`, keyed by the rendered source, the compiler
and the flags, as the run time keeps the generated C), so a later ``generate`` loads it instead of
compiling again (about 1.2 CPU s of cc). Nothing is loaded from a path another user could write (no
private cache folder: the Python scan), and no generated/ file is needed (a cold ``generate`` renders the
studies before it writes). The coefficients are computed once, in Python, by the study, and handed to either scan.

Why the bits are the same (tests/test_scan_identity.py checks it over each crossing function's domain):
both scans use only IEEE basic operations, correctly rounded in either language, in the same order
(:func:`derive.gain_delay._power` and ``_hypot`` written out, x·x for squares, Python's max/min as
comparisons), and the C library's cos, sin, atan2 and pow, which Python's math.cos, math.sin,
math.atan2 and float ``**`` call (the same library, loaded into this process: the compiled scan links
to it). Where ``FLT_EVAL_METHOD`` of the build is not 0 (x87 excess precision), or
``FORCESTAB_STUDY_C=0``, or no compiler runs, the studies keep the Python scan: the same values."""
from __future__ import annotations

import ctypes
import functools
import hashlib
import os
import shutil
import tempfile
from pathlib import Path

from .. import cache, gain_delay, locations, runtime

ENV = "FORCESTAB_STUDY_C"
"""Set to 0 to keep the Python scan (the output is the same; only the run time differs)."""
LONGEST = 24
"""Coefficient arrays of the compiled scan hold at most LONGEST − 1 entries (longer: the Python scan)."""
PREFIX = "forcestab_study_scan_"
FLAGS = ("-fno-builtin-sin", "-fno-builtin-cos")
"""Beyond :data:`derive.runtime.C_FLAGS`: sin and cos called as Python calls them, never merged into sincos."""


def source(templates: Path | None = None) -> str:
    """The C of the compiled scan, rendered from ``templates`` (the package's by default)."""
    from ..codegen import SCALAR, crossing_constants, environment
    env = environment(Path(templates or locations.templates()))
    helpers = {"prefix": PREFIX, "maxlen": LONGEST, "gain": True, "delay": True, "lower": True, "pairs": [],
               **crossing_constants()}
    return env.get_template("c/study_scan.c.j2").render(h=helpers, scalar=SCALAR)


@functools.cache
def _library():
    """The compiled scan's entry points, or None where the Python scan is kept."""
    if os.environ.get(ENV, "1") == "0":
        return None
    compiler = os.environ.get("CC", "cc")
    if shutil.which(compiler) is None:
        return None
    text = source()
    command = [compiler, *runtime.C_FLAGS, *FLAGS, "-shared", "-fPIC"]
    key = hashlib.sha256(text.encode() + "\0".join(command).encode()).hexdigest()[:16]

    def build(partial: Path) -> None:
        folder = Path(tempfile.mkdtemp(prefix="forcestab-study-"))
        try:
            path = folder / "study_scan.c"
            path.write_text(text, encoding="utf-8")
            cache.compile_shared([*command, str(path), "-o", str(partial), "-lm"], str(path))
        finally:
            shutil.rmtree(folder, True)

    try:
        library = ctypes.CDLL(str(cache.library(key, "libstudy_scan.so", build)))
    except ValueError:   # the compiler failed, or no private cache folder: the Python scan, the same values
        return None
    if library.forcestab_study_eval_method() != 0:
        return None
    double_p, int_p = ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_int)
    library.forcestab_study_nearest_factors.restype = ctypes.c_int
    library.forcestab_study_nearest_factors.argtypes = [ctypes.c_int, ctypes.POINTER(double_p), int_p, int_p, int_p,
                                                        ctypes.c_double, ctypes.c_int, ctypes.c_int, double_p]
    library.forcestab_study_delay_margin.restype = ctypes.c_int
    library.forcestab_study_delay_margin.argtypes = [double_p, ctypes.c_int] * 4 + [ctypes.c_double, double_p]
    return library


def compiled() -> bool:
    """Whether :func:`nearest_factors` runs the compiled scan (for arrays shorter than LONGEST)."""
    return _library() is not None


def nearest_factors(factors, tau: float, sides: int, lower: bool) -> tuple[float, float, float, float, int]:
    """:func:`derive.gain_delay._nearest_factors` (g-, ω-, g+, ω+, status) for factors (d, r, n, m, p, rho,
    q, real) of float sequences: by the compiled scan where there is one, else by the Python scan."""
    return Factors(factors).nearest(tau, sides, lower)


class Factors:
    """Factors (d, r, n, m, p, rho, q, real) as floats, with their C arguments built once, for the scans of
    one form at many delays (:meth:`nearest` is :func:`nearest_factors` on them)."""

    def __init__(self, factors):
        self.factors = tuple((*(tuple(float(v) for v in a) for a in f[:3]), int(f[3]),
                              *(tuple(float(v) for v in a) for a in f[4:7]), bool(f[7])) for f in factors)
        polynomials = [a for f in self.factors for a in (*f[:3], *f[4:7])]
        self.arrays = None
        if _library() is not None and all(len(a) < LONGEST for a in polynomials):
            held = [_array(a) for a in polynomials]
            self.arrays = ((ctypes.POINTER(ctypes.c_double) * len(held))(*held),
                           (ctypes.c_int * len(polynomials))(*[len(a) for a in polynomials]),
                           (ctypes.c_int * len(self.factors))(*[f[3] for f in self.factors]),
                           (ctypes.c_int * len(self.factors))(*[1 if f[7] else 0 for f in self.factors]), held)

    def nearest(self, tau: float, sides: int, lower: bool) -> tuple[float, float, float, float, int]:
        """(g-, ω-, g+, ω+, status) at the delay ``tau`` (:func:`nearest_factors`)."""
        if self.arrays is None:
            return gain_delay._nearest_factors(self.factors, tau, sides, lower)
        out = (ctypes.c_double * 4)()
        status = _library().forcestab_study_nearest_factors(len(self.factors), *self.arrays[:4], float(tau),
                                                            int(sides), 1 if lower else 0, out)
        return out[0], out[1], out[2], out[3], gain_delay.OK if status == 0 else gain_delay.LIMIT


def delay_margin(d, n, p, q, g: float) -> tuple[float, float, int]:
    """:func:`derive.gain_delay._delay_margin` (τ_m, ω_m, status): by the compiled scan where there is one."""
    d, n, p, q = ([float(v) for v in a] for a in (d, n, p, q))
    library = _library()
    if library is None or any(len(a) >= LONGEST for a in (d, n, p, q)):
        return gain_delay._delay_margin(d, n, p, q, float(g))
    out = (ctypes.c_double * 2)()
    arguments = [x for a in (d, n, p, q) for x in (_array(a), len(a))]
    status = library.forcestab_study_delay_margin(*arguments, float(g), out)
    return out[0], out[1], status


def _array(values):
    """A C array of the doubles ``values`` (one zero for none: the C never reads it), as a pointer."""
    return ctypes.cast((ctypes.c_double * max(1, len(values)))(*values), ctypes.POINTER(ctypes.c_double))
