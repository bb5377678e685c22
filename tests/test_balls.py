"""Verdicts on the generated function itself evaluated in ball arithmetic (derive.balls,
derive.certify.*_exact): the rewrite of a generated function encloses the exact values
of its expression; clustered multipliers and wide-ranging state matrices that the
declared-accuracy balls left undecided are decided, against 50-digit references built
with mpmath from the physics (tests/physics.py, tests/two_dof_physics.py), independent
of the generated code and of Arb."""
import mpmath
import numpy as np
import pytest

from derive import api, balls, certify, decide, runtime

mpmath.mp.dps = 50
mp = mpmath.mpf

TOY = '''import math


def _div(a, b):
    return a / b


def _sqrt(x):
    return math.sqrt(x)


def toy(x, y):
    """a docstring"""
    x = _check("x", x, "positive")
    if not ((x <= 1000)):
        raise ValueError("toy: outside its accurate domain")
    w0 = (1/1000)*x + 0.1
    w1 = (x < 1)
    w2 = ((math.sin(w0) + _sqrt(y)) if w1 else _div(math.pi, y))
    return {
        "v": w2,
        "A": ((w0, 2, ), (-w2, y**2, ), (x**-1, -y**3, ), ),
    }


def loop(x):
    s = 0
    for i in range(3):
        s = s + x
    return {"v": s}
'''


def _toy(tmp_path, name):
    path = tmp_path / "toy.py"
    path.write_text(TOY, encoding="utf-8")
    return balls._compiled("toy", name, str(path))


def _run(code, name, bits, **inputs):
    import flint
    saved = flint.ctx.prec
    flint.ctx.prec = bits
    try:
        space = balls._namespace()
        exec(code, space)  # noqa: S102
        return space[name](**{k: flint.arb(v) for k, v in inputs.items()})
    finally:
        flint.ctx.prec = saved


def _contains(ball, value) -> bool:
    """Whether the ball encloses the 50-digit value (a margin of 1e-45 relative for its rounding)."""
    mid, rad = mp(ball.mid().str(60, radius=False)), mp(ball.rad().str(60, radius=False))
    return abs(value - mid) <= rad + abs(value) * mp("1e-45")


@pytest.mark.parametrize("x, y", [(0.3, 2.0), (7.0, 0.1)])
def test_the_rewrite_encloses_the_exact_expression(tmp_path, x, y):
    code = _toy(tmp_path, "toy")
    out = _run(code, "toy", 212, x=x, y=y)
    w0 = mp(x) / 1000 + mp(0.1)  # 1/1000 exactly, the literal 0.1 as the double it is
    w2 = mpmath.sin(w0) + mpmath.sqrt(y) if x < 1 else mpmath.pi / y
    assert _contains(out["v"], w2)
    assert _contains(out["A"][0][0], w0) and _contains(out["A"][1][1], mp(y) ** 2)
    assert _contains(out["A"][2][0], 1 / mp(x)) and _contains(out["A"][2][1], -mp(y) ** 3)
    assert out["A"][0][1] == 2 and out["v"].rad() < 1e-60


def test_a_function_with_a_loop_is_not_rewritten(tmp_path):
    assert _toy(tmp_path, "loop") is None


def test_a_case_the_balls_do_not_decide_is_ambiguous():
    with pytest.raises(balls.Ambiguous):
        balls._compare("<", __import__("flint").arb(1, 0.5), 1)


def _zoh(tau, P, m, M, k, ks):
    """The map of one sampling period (tests/two_dof_physics.zoh_map) by mpmath expm at 50 digits."""
    tau, P, m, M, k, ks = map(mp, (tau, P, m, M, k, ks))
    aug = mpmath.zeros(6, 6)
    aug[0, 2] = aug[1, 3] = 1
    aug[2, 0], aug[2, 1], aug[3, 0], aug[3, 1] = -(k + ks) / m, ks / m, ks / M, -ks / M
    aug[3, 4], aug[3, 5] = -(1 - P) * ks / M, (1 - P) * ks / M
    e = mpmath.expm(aug * tau)
    result = mpmath.zeros(6, 6)
    for i in range(4):
        for j in range(4):
            result[i + 2, j + 2] = e[i, j]
        for j in range(2):
            result[i + 2, j] = e[i, 4 + j]
    result[0, 2] = result[1, 3] = 1
    return result


CLUSTER = dict(m=1135.67, M=41727.5, k=3216.62, ks=4107.46, tau=0.0027173, P=-9.15e-13)
"""Small ωτ, P ≈ 0: multipliers 1 + 6.1e-13, 1 − 4.8e-7, 0.99997 ± 0.0069i cluster at 1 (issue 26)."""


def test_the_clustered_multipliers_point_is_outside_the_circle_by_50_digits():
    radius = max(abs(z) for z in mpmath.eig(_zoh(**CLUSTER), left=False, right=False))
    assert mp("5e-13") < radius - 1 < mp("7e-13")


@pytest.mark.parametrize("method", ["map", "schur"])
def test_clustered_multipliers_are_decided_unstable(method):
    result = api.stability("two_dof_sampled", method=method, **CLUSTER)
    assert result.stable is False
    if method == "map":
        margins = [mid for mid, _ in result.certified["enclosures"].values()]
        assert min(margins) == pytest.approx(-6.1e-13, rel=1e-3)


def test_the_declared_accuracy_alone_does_not_decide_the_cluster():
    spec = runtime.manifest().models["two_dof_sampled"].functions["map_matrix"]
    values = {k: CLUSTER[k] for k in spec.input_names}
    matrix = np.array(runtime.call("two_dof_sampled", spec, "python", values, flatten=False)["A"], dtype=float)
    assert certify.spectrum(matrix, spec.accuracy.rtol, discrete=True).stable is None


def _drill(alpha, beta, mu, f, tau):
    """tests/physics.dimensionless (M1 = k = d1 = 1) in mpmath: the state matrix on (e, v1, v2, z)."""
    alpha, beta, mu, f, tau = map(mp, (alpha, beta, mu, f, tau))
    return mpmath.matrix([[0, 1, -1, 0], [-1, -alpha - beta, beta, -f], [1 / mu, beta / mu, -beta / mu, 0],
                          [1 / tau, beta / tau, -beta / tau, -1 / tau]])


DRILL = dict(alpha=2.794760340774567, beta=43.924163421803954, mu=0.19939666700258218, f=130051.5282310069,
             tau=1.2555370547605984e-05)
"""f ~ 1e5: entries f/tau ~ 1e10 beside eigenvalues of 1e-4, which rtol x the largest entry swamps."""


def test_a_drill_eig_point_with_a_large_gain_is_decided_right():
    abscissa = max(mpmath.re(z) for z in mpmath.eig(_drill(**DRILL), left=False, right=False))
    assert abscissa < 0
    spec = runtime.manifest().models["drill"].functions["state_matrix"]
    method = runtime.manifest().models["drill"].stability["eig"]
    matrix = runtime.call("drill", spec, "python", DRILL, flatten=False)["A"]
    assert decide.decide(method, [matrix], DRILL, spec.accuracy.rtol).stable is None  # without the balls
    result = api.stability("drill", method="eig", **DRILL)
    assert result.stable is True and result.certified["bits"] == 106
    assert result.stable is api.stability("drill", method="lag", **DRILL).stable


def test_an_exact_multiplier_on_the_circle_is_undecided_on_the_boundary():
    # P = 0: no force feedback, the rigid-body multiplier is exactly 1
    result = api.stability("two_dof_sampled", method="map", **{**CLUSTER, "P": 0.0})
    assert result.stable is None and "on the boundary" in result.reason


TINY = dict(alpha=19.468457613235547, beta=2.2086695175515736, mu=4.11298838986884e-08, f=409.21735092093127,
            v=200.67934551132782, tau=0.00031600098379558643, s=1.1200652885472747e-11)
"""cooperating: an eigenvalue −5.1e-14 beside one of −1.1e8 (entries up to 1.1e8); at 106 bits its
enclosure still contains 0, at 212 bits it is decided."""


def test_a_tiny_eigenvalue_escalates_instead_of_stopping_on_the_boundary():
    spec = runtime.manifest().models["cooperating"].functions["state_matrix"]
    space = {}
    exec((runtime.folder("cooperating") / "python" / "cooperating.py").read_text(encoding="utf-8"), space)  # noqa: S102
    space.update(_div=lambda a, b: mp(a) / b, _check=lambda n, v, d: mp(v))
    matrix = mpmath.matrix([list(row) for row in space[spec.name](**{k: mp(v) for k, v in TINY.items()})["A"]])
    values = sorted(mpmath.re(z) for z in mpmath.eig(matrix, left=False, right=False))
    assert values[-1] < 0 and abs(values[-1] + mp("5.08779e-14")) < mp("1e-18")
    found = {}
    for name in ("eig", "lag"):  # the decider alone (api.stability also runs the exact delay engine here)
        method = runtime.manifest().models["cooperating"].stability[name]
        function = runtime.manifest().models["cooperating"].functions[method.function]
        out = runtime.call("cooperating", function, "python", TINY, flatten=False)
        found[name] = decide.decide(method, [out[o.name] for o in function.outputs], TINY, function.accuracy.rtol,
                                    balls.evaluator("cooperating", function, TINY))
    assert found["eig"].stable is True and found["eig"].details["certified"]["bits"] >= 212
    assert found["lag"].stable is True


def test_a_function_that_is_not_straight_line_keeps_the_declared_accuracy_path():
    def not_rewritable(bits):
        raise balls.NotStraightLine("a loop")

    spec = runtime.manifest().models["two_dof_sampled"].functions["map_matrix"]
    method = runtime.manifest().models["two_dof_sampled"].stability["map"]
    values = {k: CLUSTER[k] for k in spec.input_names}
    matrix = runtime.call("two_dof_sampled", spec, "python", values, flatten=False)["A"]
    fallback = decide.decide(method, [matrix], values, spec.accuracy.rtol, not_rewritable)
    assert fallback.stable is decide.decide(method, [matrix], values, spec.accuracy.rtol).stable is None
