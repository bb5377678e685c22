"""Where the generated functions are accurate (declared domains, tolerances, the float
build's ranges) and the valid points of the generic tests."""
from __future__ import annotations

from dataclasses import replace

from ...domains import Range
from ...symbolic.declarations import Accuracy, Function, TestPoints

TEST_POINTS = TestPoints(
    # a stable dimensionless point (omega = 1 crosses on both branches of both factors), the data of 3.2
    # with J = 6.96e-6 kg m^2, and two different manipulators of that size
    values=dict(alpha=0.5, beta=0.1, mu=0.5, f=0.5, v=0.5, tau=0.2, s=1.0, omega=1.0,
                C1=2.64e-3, C2=6e-5, rho=2.94e-4, J=6.96e-6, k=1e5, M0=10.0, b=0.0, kV=5e4, kF=1.0,
                kp=1e5, T=0.01, M1=80.0, M2=60.0, k1=1e5, k2=8e4, b1=0.0, b2=20.0, d11=9.0, d12=8.0,
                d21=700.0, d22=600.0, kp1=1e3, kp2=2e3, kV1=5.0, kV2=4.0, kF1=1e-3, kF2=2e-3,
                T1=1e-3, T2=2e-3),
    ranges=dict(alpha=(0.05, 3.0), beta=(0.0, 1.0), mu=(0.05, 3.0), f=(0.0, 10.0), v=(0.0, 10.0),
                tau=(0.01, 3.0), s=(0.01, 50.0), omega=(0.01, 30.0), b=(0.0, 50.0), T=(1e-4, 0.1),
                b1=(0.0, 50.0), b2=(0.0, 50.0)),
)

# Where the double results are accurate (tests/test_differential.py checks it against 50 digits):
# the groups of (17) over six decades (beta, f, v, tau from 0), the frequency over eight, the table's
# quantities of 3.2 over two decades either side of their values (J as read, 6.96e-6), the delay T
# from 0.1 ms to 100 s, and two different manipulators over the decades of tests/test_cooperating.py.
_TABLE_VALUES = {"C1": 2.64e-3, "C2": 6e-5, "rho": 2.94e-4, "J": 6.96e-6, "k": 1e5, "M0": 10.0, "kV": 5e4,
                 "kF": 1.0, "kp": 1e5}
RANGES = {"alpha": Range(1e-3, 1e3), "beta": Range(0.0, 1e3), "mu": Range(1e-3, 1e3), "f": Range(0.0, 1e3),
          "v": Range(0.0, 1e3), "tau": Range(0.0, 1e3), "s": Range(1e-12, 1e8), "omega": Range(1e-4, 1e4),
          **{n: Range(1e-2 * x, 1e2 * x) for n, x in _TABLE_VALUES.items()},
          "kV": Range(0.0, 5e6), "kF": Range(0.0, 1e2), "kp": Range(1e-2, 1e8), "b": Range(0.0, 1e4),
          "T": Range(1e-4, 1e2),
          "M0": Range(1e-2, 1e4), "M1": Range(1e-1, 1e4), "M2": Range(1e-1, 1e4), "k1": Range(1e2, 1e7),
          "k2": Range(1e2, 1e7), "b1": Range(0.0, 1e4), "b2": Range(0.0, 1e4), "d11": Range(1e-1, 1e3),
          "d12": Range(1e-1, 1e3), "d21": Range(1.0, 1e4), "d22": Range(1.0, 1e4), "kp1": Range(0.0, 1e9),
          "kp2": Range(0.0, 1e9), "kV1": Range(0.0, 1e4), "kV2": Range(0.0, 1e4), "kF1": Range(0.0, 10.0),
          "kF2": Range(0.0, 10.0), "T1": Range(1e-5, 1.0), "T2": Range(1e-5, 1.0)}
_LIGHT = Range(1e-9, 1e3)
WIDER = {"charpoly": {"mu": _LIGHT}, "factors": {"mu": _LIGHT}, "minors": {"tau": Range(1e-6, 1e3), "mu": _LIGHT},
         "stable": {"tau": Range(1e-6, 1e3), "mu": _LIGHT}, "state_matrix": {"tau": Range(1e-6, 1e3), "mu": _LIGHT},
         "dde_matrices": {"mu": _LIGHT}, "sstar": {"tau": Range(1e-6, 1e3)},
         "sstar_small_tau": {"tau": Range(1e-6, 1e3), "f": Range(1e-6, 1e3)}, "sstar_kF0": {"tau": Range(1e-6, 1e3)},
         "kp_star": {"M0": Range(1e-8, 1e10), "T": Range(1e-4, 1e6)},
         "dimensionless": {"M0": Range(1e-8, 1e10), "T": Range(1e-8, 1e6), "kp": Range(1e-6, 1e12)}}
"""Inputs whose accurate range differs from :data:`RANGES`: a delay that must stay positive; the
polynomial forms down to a load of 1e-9 of the manipulator's mass (the singular limit M0 -> 0 of
3.2); k_p* from a nearly massless to a very heavy load and up to T = 1e6 s (its limits)."""
RTOL = {"charpoly": 1e-14, "factors": 1e-14, "minors": 1e-12, "stable": 1e-14, "sstar": 1e-10,
        "sstar_small_tau": 1e-13, "sstar_kF0": 1e-12, "kp_star": 1e-11, "kp_star_small_T": 1e-12,
        "kp_star_limits": 1e-14, "dimensionless": 1e-14, "state_matrix": 1e-14, "dde_matrices": 1e-14,
        "dsubdivision_antisymmetric": 1e-9, "dsubdivision_symmetric": 1e-9, "charpoly_unequal": 1e-13,
        "state_matrix_unequal": 1e-14, "dde_matrices_unequal": 1e-14, "forcing": 1e-14, "force_unit": 1e-14}
"""Declared with a margin of 3 to 1000 over the worst errors of ``python benchmarks/accuracy.py --points 300``
and of the 1e5-point slow run (``pytest -m slow``; sstar 1.04e-11, sstar_small_tau 2.2e-14 there;
REPORT.md shows the measured figures)."""
JOINT = ("charpoly", "factors", "minors", "charpoly_unequal")
"""Functions whose outputs are accurate together (coefficients of one polynomial, its minors)."""


FLOAT = {"kp_star": {**{n: Range(x / 3, 3 * x) for n, x in _TABLE_VALUES.items() if n in ("C1", "C2", "rho", "J", "k")},
                     "kV": Range(0.0, 1.5e5), "kF": Range(0.0, 3.0), "M0": Range(1.0, 1e2), "T": Range(1e-3, 0.1)},
         "dsubdivision_symmetric": {"omega": Range(1e-4, 1e2), "mu": Range(1e-3, 1e2), "f": Range(0.0, 1e2),
                                    "v": Range(0.0, 1e2)}}
"""The float build's narrower ranges (measured by calling the float build over candidate ranges
at 300 seeded points and every corner): k_p* of (20) expanded in the dimensional quantities
divides by J^6 and overflows float beyond a factor 3 about the table's data (at a factor 10 20 of
300 points raise; in float, take ``dimensionless`` and ``sstar``, whose groups stay in range, and
k_p* = S* rho k / C1); the symmetric D-curve has powers of omega up to 8 times mu^2 (none of 4096
corners raises within these, 16 do with f, v up to 1e3)."""


def accurate(fn: Function) -> Function:
    """``fn`` with its accurate domain: :data:`RTOL` within :data:`RANGES` (:data:`WIDER`),
    in float within :data:`FLOAT`."""
    ranges = {n: WIDER.get(fn.name, {}).get(n, RANGES[n]) for n in fn.inputs}
    note = "the verdict is decided correctly or undecided" if fn.verdict else ""
    return replace(fn, accuracy=Accuracy(RTOL[fn.name], ranges, joint=fn.name in JOINT, note=note,
                                         float_ranges=FLOAT.get(fn.name, {})))
