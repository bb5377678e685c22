"""Run-time answers do not depend on the Arb precision a caller has set (``flint.ctx.prec``):
every ball evaluation sets its own. A notebook that works at 300 bits, or one left at 30,
gets the same verdicts, edges and enclosures as one at the default 53."""
import flint
import pytest

from derive import api

DRILL = dict(T=0.015, m1=2, k=8e3, b=0, JG=1.14e-6, r=0.057, j=350, Mp=0.0147, Mn=0.0049, phi_n=628, Un=27, M2=0.5)

CALLS = {
    "drill kF, exact, dimensional (the README's first answer)": lambda: api.critical_gain("drill", "kF", **DRILL),
    "cooperating s, exact": lambda: api.critical_gain("cooperating", "s", method="exact", alpha=0.5, beta=0.1,
                                                      mu=0.5, f=0.5, v=0.5, tau=0.2),
    "two_dof_sampled P, intervals": lambda: api.stable_intervals("two_dof_sampled", "P", -2, 20, tau=0.001),
    "act_and_wait P": lambda: api.critical_gain("act_and_wait", "P", alpha=0.05, zeta=1.57, K=2),
}


@pytest.mark.parametrize("name", list(CALLS))
def test_the_answer_is_the_same_at_any_ambient_precision(name, monkeypatch):
    answers = []
    for bits in (30, 53, 300):
        monkeypatch.setattr(flint.ctx, "prec", bits)
        answers.append(CALLS[name]().to_dict())
        assert flint.ctx.prec == bits
    assert answers[0] == answers[1] == answers[2]
