"""The errata rule (docs/errata-rule.md) on synthetic cases, with expectations from
decimal arithmetic done here (the decimal module, exact), not from the code under test;
and the reporter's cases of issue 25 in the generated errata.json."""
from __future__ import annotations

import json
from decimal import ROUND_HALF_EVEN, Decimal
from pathlib import Path

import pytest
import sympy as sp

from derive.symbolic import errata
from derive.symbolic.declarations import Printed

GENERATED = Path(__file__).resolve().parents[1] / "generated"


def _round(x: Decimal, digits: int) -> Decimal:
    """``x`` rounded to ``digits`` significant digits, exactly."""
    return x.quantize(Decimal(1).scaleb(x.adjusted() - digits + 1), rounding=ROUND_HALF_EVEN)


def test_double_rounding_is_consistent_with_rounding_not_an_erratum():
    # f = 2.4738 exactly; print f to 4 digits, then y = 3 f from the printed f, to 4 digits.
    f = Decimal("2.4738")
    f_printed = _round(f, 4)
    y_printed = _round(3 * f_printed, 4)
    y_true = 3 * f
    assert _round(y_true, 4) != y_printed          # the synthetic case is a real double rounding
    recomputed = errata.recompute_range(lambda v: 3 * v["f"], {"f": (float(f_printed), 4)})
    verdict = errata.compare_number(float(y_printed), 4, float(y_true), recomputed)
    assert verdict["verdict"] == "rounding"
    assert verdict["recomputed"] == pytest.approx(float(3 * f_printed))
    # Without the provenance the same numbers are an erratum: the rule needs both.
    assert errata.compare_number(float(y_printed), 4, float(y_true))["verdict"] == "erratum"


def test_rounded_intermediate_in_a_nonlinear_relation():
    # rho = 5.7e-2/350 printed to 2 digits; M = 1 + c/rho^2 printed from the printed rho.
    c = Decimal("1.14e-6")
    rho = Decimal("5.7e-2") / Decimal(350)
    rho_printed = _round(rho, 2)
    m_printed = _round(1 + c / rho_printed**2, 3)
    m_true = 1 + c / rho**2
    assert _round(m_true, 3) != m_printed
    recomputed = errata.recompute_range(lambda v: 1 + float(c) / v["rho"] ** 2, {"rho": (float(rho_printed), 2)})
    assert errata.compare_number(float(m_printed), 3, float(m_true), recomputed)["verdict"] == "rounding"


def test_a_number_off_beyond_its_inputs_rounding_stays_an_erratum():
    recomputed = errata.recompute_range(lambda v: v["a"] / 2, {"a": (6.0, 1)})   # a in [5.5, 6.5]
    assert recomputed[1:] == pytest.approx((2.75, 3.25))
    assert errata.compare_number(3.4, 2, 3.0, recomputed)["verdict"] == "erratum"
    assert errata.compare_number(3.2, 2, 3.0, recomputed)["verdict"] == "rounding"
    assert errata.compare_number(3.0, 2, 3.04, recomputed)["verdict"] == "matches"


def test_precision_is_that_of_the_printed_digits():
    # 1.6e-4 at 2 digits covers [1.55e-4, 1.65e-4]: a 1.8 % difference matches; 2.474 at 4 digits does not
    # cover 2.4733 (3e-4 relative).
    assert errata.compare_number(1.6e-4, 2, 1.62857e-4)["verdict"] == "matches"
    assert errata.compare_number(2.474, 4, 2.4733)["verdict"] == "erratum"
    assert errata.half_unit(0.1237, 4) == pytest.approx(5e-5)


def test_measured_values_are_never_errata():
    v = errata.compare_measured(13.0, 0.5, 15.17)
    assert v["verdict"] == "measured" and not v["within_resolution"] and v["difference"] == pytest.approx(2.17)
    assert errata.compare_measured(8.5, 0.5, 8.3375)["within_resolution"]


def _classify(printed, derived, **kw):
    return errata.classify(Printed("x", "(1)", "x", "", "x", **kw), printed, derived, {})


def test_kinds_of_formula_differences():
    a, b, mu, tau = sp.symbols("a b mu tau", positive=True)
    assert _classify(a + b, a + b)["verdict"] == "matches"
    assert _classify(-(a + b), a + b)["verdict"] == "sign"
    # a positive factor common to every entry: normalisation only where the statement allows it
    coeffs = [mu * tau, a * tau + mu, -a * mu]
    scaled = [c / mu**2 for c in coeffs]
    assert _classify(scaled, coeffs, up_to_factor=True) == {"verdict": "normalisation", "factor": "mu**(-2)"}
    assert _classify(scaled, coeffs)["verdict"] == "erratum"
    # a factor -1 is a sign even where the statement allows positive factors; a negative factor is no normalisation
    assert _classify([-c for c in coeffs], coeffs, up_to_factor=True)["verdict"] == "sign"
    assert _classify([-2 * c for c in coeffs], coeffs, up_to_factor=True)["verdict"] == "erratum"
    # only the differing entries of a matrix flipped in sign
    assert _classify(sp.Matrix([[-a, b]]), sp.Matrix([[a, b]]))["verdict"] == "sign"
    # a stated approximation: the dropped terms and their size at the given values
    at = (("a", "1"), ("tau", "0.01"))
    t = errata.classify(Printed("x", "(1)", "x", "", "x", approximation="tau << 1", at=at), a / tau, a / tau + a**2,
                        {"a": a, "tau": tau})
    assert t["verdict"] == "truncation"
    assert t["dropped"] == pytest.approx(1.0) and t["dropped_relative"] == pytest.approx(1 / 101, rel=1e-3)
    # without the declaration the same difference is an erratum (a missing term)
    assert _classify(a / tau, a / tau + a**2)["verdict"] == "erratum"
    assert _classify([a, b], [a, b, a])["verdict"] == "erratum"


def test_equation_labels():
    assert errata.equation_numbers("(11)-(12)") == [11, 12]
    assert errata.equation_numbers("(7), (17)") == [7, 17]
    assert errata.equation_numbers("IV, Fig. 6") == []
    assert errata.equation_numbers("(14)–(15)") == [14, 15]


# ---------------------------------------------------------------- the reporter's cases, as generated

def _generated():
    return json.loads((GENERATED / "errata.json").read_text(encoding="utf-8"))


def _entries(model):
    return [e for e in _generated()["entries"] if e["model"] == model]


def test_act_and_wait_table_i_alpha_is_matches_or_consistent_with_rounding():
    alpha = {e["quantity"].split()[3]: e["verdict"] for e in _entries("act_and_wait") if e["equation"] == "Table I"}
    assert {t for t, v in alpha.items() if v == "rounding"} == {"c", "d", "i"}
    assert all(v == "matches" for t, v in alpha.items() if t not in "cdi")
    # every printed alpha is 2.474 Hz x dt rounded to 4 digits (decimal arithmetic here)
    for e, ms in zip((e for e in _entries("act_and_wait") if e["equation"] == "Table I"), range(10, 101, 10)):
        assert Decimal(e["printed"]) == _round(Decimal("2.474") * Decimal(ms) / 1000, 4)


def test_measurements_are_measured_not_errata():
    aw = _entries("act_and_wait")
    assert sum(e["verdict"] == "measured" for e in aw) == 14
    assert {e["equation"] for e in aw if e["verdict"] in errata.ERRATA} == {"(8)", "(26)"}


def test_drill_table_follows_from_printed_rho():
    table = {e["quantity"].split()[0]: e for e in _entries("drill") if e["equation"] == "3.2"}
    assert table["rho"]["verdict"] == "matches"
    assert table["d2"]["verdict"] == "rounding" and table["M1"]["verdict"] == "rounding"
    # d2 = (Mp - Mn)/phi_n/rho^2, M1 = m1 + JG/rho^2 at the printed rho = 1.6e-4 (decimal arithmetic)
    rho = Decimal("1.6e-4")
    assert _round((Decimal("0.0147") - Decimal("0.0049")) / 628 / rho**2, 2) == Decimal("6.1e2")
    assert _round(1 + Decimal("1.14e-6") / rho**2, 3) == Decimal("45.5")
    assert table["d1"]["verdict"] == "erratum"


def test_cooperating_t_min_is_compared_as_a_number_and_j_states_its_evidence():
    co = {e["quantity"]: e for e in _entries("cooperating")}
    t_min = next(e for q, e in co.items() if q.startswith("delay T at the minimum"))
    assert t_min["verdict"] == "erratum" and t_min["derived"] in ("oo", "inf")
    j = co["J in kg m^2"]
    masses = next(x["value"] for x in j["evidence"] if x["key"] == "table_M")
    assert masses == pytest.approx([6.96e6 / 2.94e-4**2, 6.96e-6 / 2.94e-4**2], rel=1e-2)


def test_every_numbered_equation_is_classified():
    numbered = _generated()["numbered"]
    assert set(numbered) >= {"act_and_wait", "cooperating", "drill", "two_dof_delay", "two_dof_sampled"}
    for model, rows in numbered.items():
        assert [r["equation"] for r in rows] == [f"({n})" for n in range(1, len(rows) + 1)], model
        assert not [r["equation"] for r in rows if r["status"] == "unclassified"], model
        assert all(r["why"] for r in rows if r["status"] != "compared"), model
    last = {"act_and_wait": 26, "cooperating": 23, "drill": 27, "two_dof_delay": 26, "two_dof_sampled": 26}
    assert {m: len(numbered[m]) for m in last} == last
    # act-and-wait: every numbered equation is compared or a definition; (4), (15), (17) are derived and compared
    assert not [r["equation"] for r in numbered["act_and_wait"] if r["status"] not in ("compared", "definition")]


def test_the_common_factor_is_skipped_only_where_it_cannot_be_simple():
    """errata._may_factor_simply: False only where sympy.factor of the cancelled ratio is no
    product of numbers, symbols and powers (a sum to the first power is left)."""
    from derive.symbolic import errata

    x, y, z = sp.symbols("x y z", positive=True)
    ratios = [2 * x / y, (x + y)**2 / z, x * (x + y) / (x + 2 * y), (x**2 - y**2) / (x - y), x**3 * y / 7,
              (x + y)**2 * (x - y) / ((x + 2 * y)**3 * z), sp.Integer(3), (x + 1) / (x + 1)**3, sp.exp(x) / (1 + x)]
    for ratio in ratios:
        ratio = sp.cancel(ratio)
        if not errata._may_factor_simply(ratio):
            assert not errata._simple(sp.factor(ratio)), ratio
    assert not errata._may_factor_simply(sp.cancel(x * (x + y) / (x + 2 * y)))
    assert errata._may_factor_simply(sp.cancel((x + y)**2 / z)) and errata._simple(sp.factor((x + y)**2 / z))
