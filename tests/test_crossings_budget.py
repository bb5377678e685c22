"""The exact crossing searches within their budget of evaluations (issue 20: "budgets sized so that
the exact functions never exhaust them inside the accurate domain"). The search for the nearest
gains scans the level set where |D(iω)| < G |N(iω)| instead of its hull, raising G in steps that
bound the cells each adds (derive/gain_delay.py); before that, the costliest inputs a search had
found (derive/codegen/measured/firmware.json of commit a16cef2, :data:`PREVIOUS`) ran out of the
2^18 evaluations (status FORCESTAB_EUNDECIDED). The default tier runs them again and counts the
evaluations; the slow tier samples the domain of every exact gain search where the measured record
states that the budget suffices (benchmarks/worst_case.py's box: each input's typical range, else 1e-3
to 1e3, narrowed by BUDGET_BOXES) and reruns every refusal in the generated Python module with the
budget raised 16-fold: a refusal that then answers, or uses more than 2^18 evaluations, was the budget's."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from conftest import ROOT

from derive import api, arguments, lookup, runtime
from derive.decide import Undecided

RECORD = ROOT / "derive" / "codegen" / "measured" / "firmware.json"

PREVIOUS = {
    ("drill", "fstar_exact"): {"alpha": 67.32364206839408, "beta": 0.5823033869139836, "mu": 0.001, "tau": 1000.0},
    ("drill", "kF_star_exact"): {"JG": 7.057873156177619e-07, "M2": 0.03727147552685228, "Mn": 0.14294834943156595,
                                 "Mp": 9.607732277137826, "T": 0.01816872976712832, "Un": 24.54517689839031,
                                 "b": 7244.371032005872, "j": 43.54098431623525, "k": 431.3957843099846,
                                 "m1": 0.15324734423279412, "phi_n": 758.3762694705979, "r": 0.0015918737289504139},
    ("cooperating", "kp_star_exact"): {"C1": 0.0005681696230096046, "C2": 1.507699543341147e-06,
                                       "J": 0.009801976449182749, "M0": 17.331594980189237, "T": 6.769229241449149e-07,
                                       "b": 31.19452226331598, "k": 2090626.8350127188, "kF": 244.753164471432,
                                       "kV": 32.28092529508543, "rho": 3.247876784189531e-05},
}
"""The costliest input of each exact gain search that ran out of its budget before the level sets."""
BOUNDED = 1 << 15
"""Evaluations the previously costliest drill inputs may now take at most (an eighth of the budget)."""
GAINS = [(model, name) for model in lookup.models() for name, fn in api.describe(model).functions.items()
         if name.endswith("_exact") and fn.crossing is not None and fn.crossing.solve == "gain"]


def _counted(model: str, name: str, point: dict, cells: int) -> tuple[object, int]:
    """The generated Python module's outcome at ``point`` (outputs or "Undecided") with the budget
    ``cells``, and the most evaluations one search used."""
    module = runtime._module("python", model)
    module._CELLS = cells
    scan, used = module._scan, [0]

    def counting(*a):
        n = scan(*a)
        used.append(n)
        return n

    module._scan = counting
    try:
        return getattr(module, name)(**point), max(used)
    except module.Undecided:
        return "Undecided", max(used)


@pytest.mark.parametrize(("model", "name"), [k for k in PREVIOUS if k[0] == "drill"])
def test_the_previously_costliest_drill_inputs_answer_within_a_bounded_count(model, name):
    outcome, used = _counted(model, name, PREVIOUS[(model, name)], 1 << 18)
    assert outcome != "Undecided" and 0 < used <= BOUNDED, (outcome, used)


def _stated(model: str, name: str) -> dict[str, tuple[float, float]]:
    """The narrowed box in which the measured record states that the budget never runs out (benchmarks/
    worst_case.py BUDGET_BOXES), else the whole sampled box."""
    row = json.loads(RECORD.read_text(encoding="utf-8"))["worst_case"]["models"][model][name]
    return {k: tuple(v) for k, v in row.get("budget_box", row["box"]).items()}


def test_the_previously_costliest_cooperating_input_refuses_below_the_stated_delay_and_answers_inside():
    spec = lookup._function("cooperating", "kp_star_exact")
    point, low = PREVIOUS[("cooperating", "kp_star_exact")], _stated("cooperating", "kp_star_exact")["T"][0]
    assert point["T"] < low
    try:
        out = runtime.call_c("cooperating", spec, arguments._inputs("cooperating", spec, point))
        assert math.isfinite(out["kp_star_exact"]) and out["kp_star_exact"] > 0.0, out
    except Undecided:
        pass
    out = runtime.call_c("cooperating", spec, arguments._inputs("cooperating", spec, {**point, "T": low}))
    assert math.isfinite(out["kp_star_exact"]) and out["kp_star_exact"] > 0.0, out


def _inside(spec, point: dict) -> bool:
    return all(runtime.holds(c.python, point) for c in spec.constraints)


POINTS = 1000
"""Seeded log-uniform points per function (the C double build; about 20 s in all here)."""


@pytest.mark.slow
@pytest.mark.parametrize(("model", "name"), GAINS)
def test_no_budget_runs_out_inside_the_declared_domain(model, name):
    spec = lookup._function(model, name)
    box, rng, refused, answered = _stated(model, name), np.random.default_rng(20), [], 0
    while answered + len(refused) < POINTS:
        point = {k: math.exp(rng.uniform(math.log(lo), math.log(hi))) for k, (lo, hi) in box.items()}
        if not _inside(spec, point):
            continue
        try:
            runtime.call_c(model, spec, arguments._inputs(model, spec, point))
            answered += 1
        except Undecided:
            refused.append(point)
    for point in refused:
        outcome, used = _counted(model, name, point, 1 << 22)
        assert outcome == "Undecided" and used <= 1 << 18, (point, used)
