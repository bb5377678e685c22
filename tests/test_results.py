"""The result objects of the API (:mod:`derive.results`): ``to_dict()`` is the dict the
policies compute (same keys, same order: the command line's ``--json`` output), the
attributes carry the keys' names, and ``repr``, Markdown and HTML show the verdict or
edge with its method; the examples in the API's docstrings run."""
from __future__ import annotations

import dataclasses
import doctest
import json
import math

import pytest

from derive import api, cli, results, sweeps, verdicts

DRILL = dict(alpha=0.5, beta=0.0, mu=0.3, tau=0.1)
ROBOT = dict(m1=2, k=8e3, b=0, JG=1.14e-6, r=0.057, j=350, Mp=0.0147, Mn=0.0049, phi_n=628, Un=27, M2=0.5)
AND_WAIT = dict(alpha=0.05, zeta=1.57, K=2)

STABILITY = {
    "exact": dict(alpha=0.5, beta=0.0, mu=0.3, f=4.0, tau=0.1),
    "pade22": dict(method="pade22", alpha=0.5, beta=0.0, mu=0.3, f=4.0, tau=0.1),
    "dimensional-lag": dict(method="lag", kF=0.05, T=0.015, **ROBOT),
}
CRITICAL = {
    "search": ("drill", "f", dict(DRILL)),
    "discrete": ("act_and_wait", "P", dict(AND_WAIT)),
    "dimensional-lag": ("drill", "kF", dict(method="lag", T=0.015, **ROBOT)),
}
MARGIN = {
    "exact": ("drill", "tau", dict(alpha=0.5, beta=0.0, mu=0.3, f=2.0)),
    "search": ("drill", "tau", dict(method="lag", alpha=0.5, beta=0.0, mu=0.3, f=2.0)),
}
INTERVALS = {
    "exact": ("drill", "f", 0.0, 20.0, dict(DRILL)),
    "sampled-lag": ("drill", "kF", 0.0, 0.5, dict(method="lag", samples=201, T=0.015, **ROBOT)),
}


def _same(result: results.Result, policy: dict) -> None:
    """``to_dict()`` is the policy's dict: equal, with the keys in the same order, and the
    result is rebuilt from it."""
    assert result.to_dict() == policy
    assert list(result.to_dict()) == list(policy)
    identity = {name: getattr(result, name) for name in result._IDENTITY}
    assert type(result).from_dict(result.to_dict(), **identity) == result


@pytest.mark.parametrize("case", list(STABILITY))
def test_stability_to_dict_is_the_verdict(case):
    params = dict(STABILITY[case])
    method = params.pop("method", None)
    found = api.stability("drill", method=method, **params)
    assert isinstance(found, api.Stability)
    _same(found, verdicts.stability("drill", method=method, **params))


@pytest.mark.parametrize("case", list(CRITICAL))
def test_critical_gain_to_dict_keys_the_edge_by_the_gain(case):
    model, gain, params = CRITICAL[case]
    method = params.pop("method", None)
    found = api.critical_gain(model, gain, method=method, **params)
    policy = sweeps.critical_gain(model, gain, method=method, **params)
    _same(found, policy)
    assert found.gain == gain and found.critical == policy[gain] and list(found.to_dict())[0] == gain


@pytest.mark.parametrize("case", list(MARGIN))
def test_delay_margin_to_dict_keys_the_margin_by_the_delay(case):
    model, delay, params = MARGIN[case]
    method = params.pop("method", None)
    found = api.delay_margin(model, delay, method=method, **params)
    policy = sweeps.delay_margin(model, delay, method=method, **params)
    _same(found, policy)
    assert found.margin == policy[delay]


@pytest.mark.parametrize("case", list(INTERVALS))
def test_stable_intervals_are_a_sequence_with_how_they_were_found(case):
    model, gain, lo, hi, params = INTERVALS[case]
    method, samples = params.pop("method", None), params.pop("samples", 2001)
    found = api.stable_intervals(model, gain, lo, hi, method=method, samples=samples, **params)
    _same(found, sweeps.stable_intervals(model, gain, lo, hi, method=method, samples=samples, **params))
    assert list(found) == found.intervals and len(found) == len(found.intervals) and found[0] == found.intervals[0]
    ((a, b),) = found
    assert a == lo and b == found.intervals[0][1]
    assert isinstance(found, api.Intervals)


@pytest.mark.parametrize("argv", [
    ["critical", "act_and_wait", "P", "alpha=0.05", "zeta=1.57", "K=2", "--json"],
    ["stability", "drill", "alpha=0.5", "beta=0", "mu=0.3", "f=4", "tau=0.1", "--method", "pade22", "--json"],
    ["margin", "drill", "tau", "alpha=0.5", "beta=0", "mu=0.3", "f=2", "--json"],
])
def test_the_command_line_prints_to_dict(argv, capsys):
    """``--json`` is ``to_dict()`` (non-finite numbers as strings)."""
    assert cli.main(argv) == 0
    printed = capsys.readouterr().out
    command, model, *rest = argv
    params = cli._params([p for p in rest if "=" in p])
    method = rest[rest.index("--method") + 1] if "--method" in rest else None
    if command == "stability":
        found = api.stability(model, method=method, **params)
    else:
        call = api.critical_gain if command == "critical" else api.delay_margin
        found = call(model, rest[0], method=method, **params)
    assert printed == json.dumps(cli._strict(found.to_dict()), indent=2, allow_nan=False) + "\n"


def test_reprs_show_the_verdict_and_its_method():
    found = api.stability("drill", method="pade22", **STABILITY["exact"])
    text = repr(found)
    assert text.splitlines()[0] == "Stability of drill by pade22: unstable, abscissa 0.0480749 (5 roots)"
    markdown, page = found._repr_markdown_(), found._repr_html_()
    assert "| agrees_with_exact | True |" in markdown and "| excluded_roots_at_origin | 1 |" in markdown
    assert page.startswith("<table><caption>Stability of drill by pade22: unstable") and "<th" in page
    assert "agrees_with_exact" in page and "0.0480749" in page


def test_reprs_show_the_edge_its_unit_and_the_warning():
    found = api.critical_gain("drill", "kF", method="lag", T=0.015, **ROBOT)
    lines = repr(found).splitlines()
    assert lines[0].startswith("CriticalGain of drill by lag: kF = 0.237182 V/N (unstable at 0.237182), hopf at ")
    assert lines[0].endswith(" Hz")
    assert lines[1] == f"  warning: {found.warning}"
    markdown, page = found._repr_markdown_(), found._repr_html_()
    for key in ("kF", "unstable_at", "exact", "error_vs_exact", "warning"):
        assert f"| {key} |" in markdown and f">{key}</th>" in page
    assert "| unit | V/N |" in markdown and "| exact | 0.0943942 |" in markdown


def test_reprs_of_margins_and_intervals():
    margin = api.delay_margin("drill", "tau", **MARGIN["exact"][2])
    assert repr(margin).startswith("DelayMargin of drill by exact: tau = 0.118309, 2 stable intervals, crossing at ")
    markdown = margin._repr_markdown_()
    assert "| tau | 0.118309 |" in markdown and "| checked_up_to | inf |" in markdown
    assert "| intervals | [[0, 0.118309], [2.14933, 2.63228]] |" in markdown
    assert "| crossing_frequencies | [{omega: 1.53579, first_delay: 2.14933, direction: stabilizing}, {" in markdown
    found = api.stable_intervals("drill", "f", 0, 20, **DRILL)
    assert repr(found) == "StableIntervals of f (drill) by exact: [0, 2.59169]"
    assert "| intervals | [0, 2.59169] |" in found._repr_markdown_()
    assert "| edges | exact crossings of the gain-delay form |" in found._repr_markdown_()
    assert "<caption>StableIntervals of f (drill) by exact: [0, 2.59169]</caption>" in found._repr_html_()


def test_an_undecided_verdict_shows_its_reason():
    found = api.stability("two_dof_sampled", method="schur", P=1.0, tau=0.05)
    assert found.stable is None
    assert repr(found).splitlines() == [found._headline(), f"  reason: {found.reason}"]
    assert "undecided" in found._headline()


def test_results_are_frozen_and_built_from_their_attributes():
    edge = results.CriticalGain(gain="P", critical=2.0, unstable_at=2.5, model="m", method="x", type="fold")
    with pytest.raises(dataclasses.FrozenInstanceError):
        edge.critical = 3.0
    assert edge.to_dict() == {"P": 2.0, "unstable_at": 2.5, "model": "m", "method": "x", "type": "fold"}
    assert results.CriticalGain.from_dict(edge.to_dict(), gain="P") == edge
    page = edge._repr_html_()
    assert "&lt;" not in page and "<td style=\"text-align:left\">2</td>" in page
    inf = results.CriticalGain.from_dict({"P": math.inf, "unstable_at": math.inf, "model": "m", "method": "x",
                                          "type": None}, gain="P")
    assert list(inf.to_dict()) == ["P", "unstable_at", "model", "method", "type"] and inf.type is None
    assert repr(inf) == "CriticalGain of m by x: P = inf (unstable at inf)"


def test_a_key_without_an_attribute_is_refused():
    with pytest.raises(TypeError, match="surprise"):
        results.DelayMargin.from_dict({"tau": 1.0, "model": "m", "method": "x", "surprise": 1}, delay="tau")


def test_the_examples_in_the_api_docstrings_run():
    outcome = doctest.testmod(api)
    assert outcome.attempted >= 10 and outcome.failed == 0
