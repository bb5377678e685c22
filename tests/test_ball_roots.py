"""Roots reported from the balls (issue 26): where ball arithmetic decided a verdict that the
double path left undecided, ``Stability.roots`` and ``spectral_radius`` are the midpoints of
the enclosures the balls decided on, with ``root_radii``, not the double roots they overruled.
Expectations from mpmath at 50 digits."""
import mpmath as mp
import pytest

from derive import api, certify

# clustered multipliers of two_dof_sampled (small ωτ, P ≈ 0): the double roots of the
# characteristic polynomial put the largest at 1.000006, the truth is 1 + 6.1e-13
CLUSTER = dict(m=1135.67, M=41727.5, k=3216.62, ks=4107.46, tau=0.0027173, P=-9.15e-13)


def _reference_radius() -> mp.mpf:
    """The spectral radius of the generated map matrix (its double entries) at 50 digits."""
    values = list(api.evaluate("two_dof_sampled", "map_matrix", **CLUSTER).values())
    with mp.workdps(50):
        a = mp.matrix(6, 6)
        for i in range(6):
            for j in range(6):
                a[i, j] = mp.mpf(values[6 * i + j])
        return max(abs(e) for e in mp.eig(a, left=False, right=False))


@pytest.mark.parametrize("method", ["schur", pytest.param("map", marks=pytest.mark.slow)])  # map: a 6x6 ball eig
def test_the_clustered_spectral_radius_is_the_enclosures(method):
    found = api.stability("two_dof_sampled", method=method, **CLUSTER)
    assert found.stable is False
    excess = float(_reference_radius() - 1)
    assert 5e-13 < excess < 7e-13
    assert abs((found.spectral_radius - 1) - excess) <= 1e-3 * excess, found.spectral_radius
    assert found.root_radii is not None and len(found.root_radii) == len(found.roots)
    assert max(found.root_radii) < 1e-15  # the enclosures, and the rounding of their midpoints to double
    assert abs(complex(*found.roots[0])) == pytest.approx(found.spectral_radius, rel=1e-15)


def test_polynomial_root_enclosures_hold_the_50_digit_roots():
    import flint
    coeffs = [1.0, -3.999951654830393, 5.999902946267414, -3.9999512914294217, 1.0000003634009706,
              -3.634085711483075e-07]
    saved = flint.ctx.prec
    flint.ctx.prec = 212
    try:
        found = certify._polynomial_roots(flint, [flint.arb(c) for c in coeffs], 212)
    finally:
        flint.ctx.prec = saved
    with mp.workdps(50):
        truth = mp.polyroots([mp.mpf(c) for c in coeffs], maxsteps=500, extraprec=500)
        for z in truth:
            mid, radius = min(found, key=lambda e: abs(e[0] - complex(z)))
            assert abs(mp.mpc(mid) - z) <= radius
            assert radius < 1e-15
