"""Huge finite values of the delay and sampling parameters (issue 21: T = 1e308 gave
"math domain error", then "numeric failure (cannot convert float infinity to integer)"
from cooperating's kp_star_exact): every exact crossing search and gain search answers,
refuses as undecided or names the bad input, in one line, in Python and in C, with
no arithmetic exception inside the crossing helpers; where a dimensional value is far
outside its typical range, the message names it as the likely cause."""
from __future__ import annotations

import math

import pytest
from conftest import run_cli

from derive import gain_delay

ROBOT = dict(m1=2.0, JG=1.14e-6, r=0.057, j=350.0, Mp=0.0147, Mn=0.0049, phi_n=628.0, Un=27.0, M2=0.5, k=8e3, b=0.0)
# The delay (or sampling) parameter of each exact search and a point where it answers.
SEARCHES = [
    ("cooperating", "sstar_exact", "tau", dict(alpha=0.5, beta=0.0, mu=0.5, f=0.5, v=0.5, tau=0.1)),
    ("cooperating", "kp_star_exact", "T", dict(C1=0.01, C2=1e-4, rho=1e-3, J=3.16e-6, k=1e5, M0=500.0, b=5000.0,
                                                kV=5e6, kF=500.0, T=0.01)),
    ("drill", "fstar_exact", "tau", dict(alpha=0.5, beta=0.0, mu=0.3, tau=0.1)),
    ("drill", "kF_star_exact", "T", dict(ROBOT, T=0.015)),
    ("two_dof_delay", "stable_P_exact", "tau", dict(tau=0.01152, m=1759.5, M=0.3813, k=28931.8, ks=7.6308e8)),
    ("act_and_wait", "max_stable_P", "alpha", dict(alpha=0.1, zeta=0.05, K=5.0, R=1.0)),
]
EVERY = SEARCHES + [
    ("cooperating", "max_stable_s", "tau", dict(alpha=0.5, beta=0.0, mu=0.5, f=0.5, v=0.5, tau=0.1)),
    ("drill", "tau_margin_exact", "f", dict(alpha=0.5, beta=0.0, mu=0.3, f=0.5)),
    ("drill", "T_margin_exact", "kF", dict(ROBOT, kF=0.8)),
]
FAILURES = ("Traceback", "math domain", "cannot convert", "numeric failure", "overflow error", "np.float64")


def _line(err: str) -> str:
    lines = [line for line in err.splitlines() if not line.startswith("forcestab: warning:")]
    assert len(lines) == 1, err
    return lines[0]


@pytest.mark.filterwarnings("ignore::derive.plausible.PlausibilityWarning")
@pytest.mark.parametrize("backend", ["python", "c"])
@pytest.mark.parametrize("model, function, delay, point", SEARCHES, ids=lambda v: v if isinstance(v, str) else None)
def test_a_huge_delay_is_refused_in_one_line_naming_it(model, function, delay, point, backend):
    done = run_cli("eval", model, function, *[f"{k}={1e308 if k == delay else v!r}" for k, v in point.items()],
                   "--backend", backend)
    line = _line(done.stderr)
    assert done.returncode in (2, 3) and not any(f in line for f in FAILURES), line
    assert f"{delay} = 1e+308" in line or "undecided" in line, line


def test_a_dimensional_delay_far_outside_its_range_is_named_as_the_cause():
    """cooperating kp_star_exact at T = 1e308: before, exit 2 with "numeric failure (cannot
    convert float infinity to integer) at C1=..., T=1e+308"."""
    point = dict(SEARCHES[1][3], T=1e308)
    for backend in ("python", "c"):
        done = run_cli("eval", "cooperating", "kp_star_exact", *[f"{k}={v!r}" for k, v in point.items()],
                       "--backend", backend)
        line = _line(done.stderr)
        assert done.returncode in (2, 3), line
        assert "T = 1e+308 s (typical 0 … 0.5 s) is outside the accurate domain of kp_star_exact: " in line, line
        assert not any(f in line for f in FAILURES), line


def test_the_real_case_scan_refuses_a_delay_whose_crossing_index_overflows():
    """ω = kπ/τ with k = ceil(bτ/π): math.ceil of an infinite product raised OverflowError."""
    best = [math.inf, math.nan, math.inf, math.nan]
    assert gain_delay._scan_real([1.0, 0.1, 1.0], [1.0], 1e308, 0.5, 10.0, best, 0, None) == -1
    assert gain_delay._scan_real([1.0, 0.1, 1.0], [1.0], math.inf, 0.5, 10.0, best, 0, None) == -1


def test_the_stability_next_to_zero_gain_is_undecided_at_an_overflowing_delay():
    """D = λ + 1, R = 20: |D|² = |R|² at ω² = 399, crossed 2e309/(2π) times below τ = 1e308
    (inf in double: math.floor raised OverflowError); undecided, not an exception. At
    τ = 0.01 (below the first crossing delay) the count is decided: stable."""
    d, r, n, p, rho = [1.0, 1.0], [20.0], [1.0], [1.0, 1.0], [400.0]
    assert gain_delay._lower_stable(d, r, n, 0, p, rho, 1e308) == -1
    assert gain_delay._lower_stable(d, r, n, 0, p, rho, 0.01) == 1


@pytest.mark.slow  # 9 searches, every input, two backends: about 200 calls, some exhaust their budget
@pytest.mark.filterwarnings("ignore::derive.plausible.PlausibilityWarning")
@pytest.mark.parametrize("backend", ["python", "c"])
@pytest.mark.parametrize("model, function, _, point", EVERY, ids=lambda v: v if isinstance(v, str) else None)
def test_every_input_of_every_exact_search_at_1e308_answers_or_refuses_in_one_line(model, function, _, point,
                                                                                   backend):
    for name in point:
        done = run_cli("eval", model, function, *[f"{k}={1e308 if k == name else v!r}" for k, v in point.items()],
                       "--backend", backend)
        if done.returncode:
            line = _line(done.stderr)
            assert done.returncode in (2, 3) and not any(f in line for f in FAILURES), (name, line)
