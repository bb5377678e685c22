"""The edge of critical_gain is the first verdict change (derive.certify_interval): every gain
from the start up to confirmed_stable_at proven stable in balls with the gain as an interval,
checked against numpy roots at random gains inside; a synthetic family with an unstable window
narrower than the search's scan step, which the search jumps over, is not certified and the
window is found; an exact delay method by no root on the imaginary axis for any gain."""
import random

import flint
import numpy as np
import pytest
from conftest import run_cli

from derive import api, balls, certify_interval, search, sweeps


def _drill(seed: int) -> dict:
    rng = random.Random(seed)
    return dict(alpha=10 ** rng.uniform(-1, 1), beta=10 ** rng.uniform(-2, 0), mu=10 ** rng.uniform(-1, 1),
                tau=10 ** rng.uniform(-2, 0))


def _act_and_wait(seed: int) -> dict:
    rng = random.Random(seed)
    return dict(alpha=10 ** rng.uniform(-2, -0.5), zeta=10 ** rng.uniform(-1.3, 0.3), K=rng.randint(1, 4))


def _rightmost(model: str, function: str, gain: str, g: float, params: dict, discrete: bool) -> float:
    """The largest real part (modulus) of the numpy roots of the generated polynomial at ``gain`` = g."""
    out = api.evaluate(model, function, **{gain: g}, **params)
    roots = np.roots([out[k] for k in sorted(out, key=lambda k: int(k[1:]))])
    return float(np.abs(roots).max() if discrete else roots.real.max())


def _holds(model: str, gain: str, method: str, function: str, params: dict, discrete: bool = False,
           start: float = 0.0):
    found = api.critical_gain(model, gain, method=method, certify_interval=True, **params)
    proof = found.first_change
    assert proof["proven"], proof["text"]
    assert proof["lo"] == start and proof["hi"] == found.confirmed_stable_at
    assert proof["text"].startswith(f"proven: stable on [{start!r}, ")
    rng = random.Random(7)
    for g in [start + (proof["hi"] - start) * rng.random() for _ in range(20)] + [proof["hi"]]:
        assert _rightmost(model, function, gain, g, params, discrete) < (1.0 if discrete else 0.0)
    return found


@pytest.mark.parametrize("seed", [3, 4])
def test_the_drill_lag_interval_below_its_edge_is_proven_stable(seed):
    _holds("drill", "f", "lag", "charpoly", _drill(seed))


def test_the_cooperating_lag_interval_is_proven_by_the_routh_column_in_slope_form():
    # degree 8: the wide-ball Hurwitz minors cancel (Delta7 ~ 1e6 beside a scale 1e17); the Routh column in slope form decides
    params = dict(alpha=0.9, beta=0.0, mu=1.0, f=0.6, v=2.0, tau=0.3)
    _holds("cooperating", "s", "lag", "charpoly", params, start=1e-12)


def _routh(coeffs) -> list[float]:
    """The first column of the Routh array in double."""
    upper, lower, column = list(coeffs[0::2]), list(coeffs[1::2]), [coeffs[0]]
    while lower:
        column.append(lower[0])
        ratio = upper[0] / lower[0]
        upper, lower = lower, [upper[j] - ratio * (lower[j] if j < len(lower) else 0.0) for j in range(1, len(upper))]
    return column


def test_the_determinant_slope_encloses_the_change_over_the_piece(monkeypatch):
    rng = np.random.default_rng(8)
    base, rate = rng.normal(size=(5, 5)) + 1j * rng.normal(size=(5, 5)), rng.normal(size=(5, 5))
    base[0, 3] = rate[0, 3] = 0.0  # an exact zero entry is skipped
    monkeypatch.setattr(flint.ctx, "prec", 106)
    box, at = flint.arb(0.2).union(flint.arb(0.3)), 0.25
    rows = [[None if base[i, j] == 0 else (flint.acb(base[i, j].real, base[i, j].imag) + at * flint.arb(rate[i, j]),
                                          flint.acb(rate[i, j])) for j in range(5)] for i in range(5)]
    slope = certify_interval.determinant_slope(rows, box - at)
    middle = np.linalg.det(base + at * rate)
    for g in np.linspace(0.2, 0.3, 11):
        change = np.linalg.det(base + g * rate) - middle
        assert (slope * (g - at)).contains(flint.acb(change.real, change.imag) + flint.acb(flint.arb(0, 1e-13),
                                                                                            flint.arb(0, 1e-13))) \
            or abs(g - at) < 1e-15, g


def test_the_centred_axis_enclosure_holds_the_determinant_on_the_piece(monkeypatch):
    from derive import certify_delay
    monkeypatch.setattr(flint.ctx, "prec", 106)
    a0 = [[flint.arb(x) for x in row] for row in [[0.0, 1.0, 0.0], [-2.0, -0.5, 1.0], [1.0, 0.0, -1.5]]]
    a1 = [[flint.arb(x) for x in row] for row in [[0.0, 0.0, 0.0], [0.3, 0.0, -0.7], [0.0, 0.2, 0.0]]]
    system = certify_delay._System(flint, a0, [a1], [0.4])
    enclosure = certify_interval._on_axis_centred(flint, system, 0.9, 1.1)
    assert enclosure.rad() < 0.5 * abs(system.value(flint.acb(0, 1.0)))
    for omega in np.linspace(0.9, 1.1, 9):
        assert enclosure.contains(system.value(flint.acb(0, float(omega)))), omega


def test_the_characteristic_polynomial_in_slope_form_encloses_it_over_the_piece(monkeypatch):
    rng = np.random.default_rng(2)
    base, rate = rng.normal(size=(4, 4)), rng.normal(size=(4, 4))
    monkeypatch.setattr(flint.ctx, "prec", 106)
    box, at = flint.arb(0.2).union(flint.arb(0.3)), 0.25
    rows = [[(flint.arb(base[i, j]) + at * flint.arb(rate[i, j]), flint.arb(rate[i, j])) for j in range(4)]
            for i in range(4)]
    found = certify_interval._charpoly_slopes(rows, box - at)
    assert [float(c.mid()) for c, _ in found] == pytest.approx(np.poly(base + at * rate), rel=1e-12)
    for g in np.linspace(0.2, 0.3, 11):
        for (value, slope), reference in zip(found, np.poly(base + g * rate)):
            enclosure = value + slope * (box - at)
            assert float(enclosure.lower()) - 1e-12 <= reference <= float(enclosure.upper()) + 1e-12, g


def test_the_routh_column_in_slope_form_encloses_it_over_the_piece(monkeypatch):
    base, rate = np.poly([-0.5, -1.0, -1.5 + 2j, -1.5 - 2j, -3.0]).real, np.array([0.0, 0.3, -0.2, 1.0, 0.5, -0.1])
    monkeypatch.setattr(flint.ctx, "prec", 106)
    box, at = flint.arb(0.2).union(flint.arb(0.3)), 0.25
    pairs = [(flint.arb(c) + at * flint.arb(r), flint.arb(r)) for c, r in zip(base, rate)]
    column = certify_interval._routh_column(pairs, box - at)
    assert len(column) == len(base) and all(r > 0 for r in column)
    for g in np.linspace(0.2, 0.3, 11):
        for enclosure, value in zip(column, _routh(base + g * rate)):
            slack = 1e-12 * abs(value)  # the double Routh's rounding
            assert float(enclosure.lower()) - slack <= value <= float(enclosure.upper()) + slack, (g, value)
    unstable = [(flint.arb(c), flint.arb(0)) for c in np.poly([0.1, -1.0, -2.0])]
    assert not all(r > 0 for r in certify_interval._routh_column(unstable, flint.arb(0)))


def test_the_cooperating_default_method_is_proven_past_its_root_at_the_origin():
    # exact delay: as s -> 0+ a root approaches lambda = 0 (det Delta(0) ~ c s); geometric pieces at s0 and at omega = 0
    params = dict(alpha=1.991796786826326, beta=0.0, mu=0.8541864760721152, f=0.45918513679933554,
                  v=2.1329633786894355, tau=0.4507606181429935)
    found = api.critical_gain("cooperating", "s", method="exact", certify_interval=True, **params)
    proof = found.first_change
    assert proof["proven"] and proof["lo"] == 1e-12 and proof["hi"] == found.confirmed_stable_at, proof["text"]
    rng = random.Random(3)
    for g in [proof["hi"] * rng.random() for _ in range(6)]:  # the exact engine, independent of the balls
        assert api.stability("cooperating", method="exact", s=g, **params).stable is True


@pytest.mark.slow  # an 8-state matrix: Faddeev-LeVerrier in slope form on ~200 pieces, about 4 s
def test_the_cooperating_state_matrix_is_proven_by_its_characteristic_polynomial_in_slope_form():
    params = dict(alpha=1.991796786826326, beta=0.0, mu=0.8541864760721152, f=0.45918513679933554,
                  v=2.1329633786894355, tau=0.4507606181429935)
    found = api.critical_gain("cooperating", "s", method="eig", certify_interval=True, **params)
    assert found.first_change["proven"] and found.first_change["lo"] == 1e-12, found.first_change["text"]
    for g in np.linspace(1e-12, found.first_change["hi"], 9):
        entries = api.evaluate("cooperating", "state_matrix", s=float(g), **params)  # "A[i,j]": value
        size = round(len(entries) ** 0.5)
        state = np.array([[entries[f"A[{i},{j}]"] for j in range(size)] for i in range(size)])
        assert np.linalg.eigvals(state).real.max() < 0, g


@pytest.mark.parametrize("seed", [2, 6])
def test_the_act_and_wait_default_method_interval_is_proven_stable(seed):
    _holds("act_and_wait", "P", "jury", "charpoly", _act_and_wait(seed), discrete=True)


def test_a_dimensional_call_is_proven_through_the_scaling_in_balls():
    robot = dict(m1=2, k=8e3, T=0.015, b=0, JG=1.14e-6, r=0.057, j=350, Mp=0.0147, Mn=0.0049, phi_n=628, Un=27,
                 M2=0.5)
    found = api.critical_gain("drill", "kF", method="lag", certify_interval=True, **robot)
    assert found.first_change["proven"] and found.first_change["hi"] == found.confirmed_stable_at


@pytest.mark.slow  # a matrix: the determinant of a wide ball matrix on the axis, hundreds of pieces
@pytest.mark.parametrize("seed", [3, 4])
def test_the_matrix_methods_interval_is_proven_stable(seed):
    found = api.critical_gain("act_and_wait", "P", method="eig", certify_interval=True, **_act_and_wait(seed))
    assert found.first_change["proven"], found.first_change["text"]
    # the drill's state matrix: its characteristic polynomial in slope form (the ball charpoly reached the caps)
    found = api.critical_gain("drill", "f", method="eig", certify_interval=True, **_drill(seed))
    assert found.first_change["proven"], found.first_change["text"]


def test_without_the_option_there_is_no_certificate():
    assert api.critical_gain("drill", "f", method="lag", **_drill(3)).first_change is None


def test_an_exact_delay_method_interval_is_proven_stable():
    params = dict(alpha=0.5, beta=0.0, mu=0.3, tau=0.1)
    found = api.critical_gain("drill", "f", method="exact", certify_interval=True, **params)
    proof = found.first_change
    assert proof["proven"] and proof["hi"] == found.confirmed_stable_at, proof["text"]
    rng = random.Random(3)
    for g in [proof["hi"] * rng.random() for _ in range(10)]:  # the exact engine, independent of the balls
        assert api.stability("drill", method="exact", f=g, **params).stable is True


def test_a_swept_delay_is_not_covered():
    found = sweeps.critical_gain("drill", "tau", method="exact", certify_interval=True, alpha=0.5, beta=0.0, mu=0.3,
                                 f=2.0)
    assert found["first_change"]["text"] == "not proven: the swept parameter is a delay of the method"


# p(lambda; g) = lambda^2 + c(g) lambda + (3/2 - g): stable iff c(g) > 0 and g < 3/2, with
# c(g) = (g - 0.3037)^2 - 1e-8 < 0 on the window (0.3036, 0.3038), 2e-4 wide, between the
# scan's probes (multiples of 0.01): the search from 0 finds the edge 3/2 and jumps over it.
WINDOW = (0.3037 - 1e-4, 0.3037 + 1e-4)


def _family(g, window: bool = True):
    centre, depth = 0.3037, (1e-8 if window else -1e-8)
    return [1, (g - centre) ** 2 - depth, 1.5 - g]


def _verdict(g: float, window: bool = True) -> bool:
    return bool(np.roots(_family(g, window)).real.max() < 0)


def _in_balls(window: bool):
    def evaluate(g, bits):
        return [[flint.arb(c) for c in _family(g, window)]]
    return evaluate


def test_the_search_jumps_over_a_narrow_unstable_window():
    edge = search.first_edge(_verdict, 0.0, 1.0, sweeps.CRITICAL_POLICY)
    assert edge.stable == pytest.approx(1.5, rel=1e-9)
    assert not _verdict(0.3037)  # the window the probes missed


def test_a_narrow_unstable_window_below_the_edge_is_found_not_certified():
    proof = certify_interval.cover(_in_balls(window=True), "hurwitz", 0.0, 1.5 * (1 - 1e-12))
    assert not proof.proven and proof.unstable is not None
    a, b = proof.unstable
    assert WINDOW[0] <= a < b <= WINDOW[1]
    assert not any(_verdict(g) for g in np.linspace(a, b, 7))
    assert proof.text().startswith(f"not proven: no gain in [{a!r}, {b!r}] is stable")
    low, high = proof.undecided  # the window's lower edge: the verdict changes inside
    assert low <= WINDOW[0] <= high and high - low <= 1e-15


def test_without_the_window_the_same_family_is_certified():
    proof = certify_interval.cover(_in_balls(window=False), "hurwitz", 0.0, 1.5 * (1 - 1e-12))
    assert proof.proven and proof.depth < certify_interval.MAX_DEPTH


def test_a_cap_is_said():
    proof = certify_interval.cover(_in_balls(window=False), "hurwitz", 0.0, 1.5 * (1 - 1e-12), max_pieces=10)
    assert not proof.proven and proof.undecided is not None
    assert "at the piece count cap" in proof.reason


def test_a_wide_ball_across_a_branch_point_refuses_rather_than_picks_a_branch(monkeypatch):
    monkeypatch.setattr(flint.ctx, "prec", 106)  # restored after the test: later tests run at the default
    with pytest.raises(balls.Ambiguous):
        balls._compare("<", flint.arb(0).union(flint.arb(2)), 1)
    assert balls._compare("<", flint.arb(0).union(flint.arb(0.5)), 1) is True


def test_the_command_line_proves_the_interval():
    done = run_cli("critical", "act_and_wait", "P", "alpha=0.05", "zeta=1.57", "K=2", "--prove-interval")
    assert done.returncode == 0 and "first_change" in done.stdout and "'proven': True" in done.stdout
