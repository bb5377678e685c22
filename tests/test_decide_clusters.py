"""Clustered eigenvalues keep their own conditions in every eigenvalue decider: two
multipliers that agree to six digits, one outside the unit circle, must not be taken
for stable (the condition of the outside one was once overwritten by the inside one's,
as both were keyed by their printed value)."""
import numpy as np
import pytest

from derive import decide

CLUSTERS = {
    # discrete: |mu| = 1 + 1.5e-7 outside, 1 - 4.8e-7 inside (both print as (1+0j) to six digits)
    True: np.diag([1.0 + 1.5e-7, 1.0 - 4.8e-7]),
    # continuous: Re lambda = +1.5e-7 and -4.8e-7 beside a common imaginary part
    False: np.array([[1.5e-7, -1.0, 0.0, 0.0], [1.0, 1.5e-7, 0.0, 0.0],
                     [0.0, 0.0, -4.8e-7, -1.0], [0.0, 0.0, 1.0, -4.8e-7]]),
}


@pytest.mark.parametrize("discrete", [True, False])
def test_a_root_outside_in_a_cluster_is_unstable(discrete):
    matrix = CLUSTERS[discrete]
    truth = np.abs(np.diag(matrix)).max() > 1 if discrete else matrix.diagonal().max() > 0
    assert truth  # the reference: a diagonal (block) matrix's eigenvalues are read off its entries
    decision = decide._matrix_decision(matrix, 1e-15, discrete)
    assert decision.stable is False


def test_every_root_is_a_condition_of_its_own():
    roots = np.array([1.0 + 1.5e-7, 1.0 - 4.8e-7, 1.0 - 4.8e-7])
    decision = decide._eigen_decision(roots, np.full(3, 1e-12), True)
    assert decision.stable is False


def test_the_pade_decider_keeps_clustered_roots_apart():
    """padeMN: the refined roots of a Padé realization are decided one by one as well
    (the delayed term is negligible: the roots are those of the block matrix A0)."""
    from derive import api
    method = decide.resolve("two_dof_delay", api.describe("two_dof_delay").stability, "pade22")
    a0 = CLUSTERS[False]
    delayed = np.zeros_like(a0)
    delayed[0, 0] = 1e-300
    decision = decide.DECIDERS["pade"]([a0, delayed], method, {"tau": 1.0}, 1e-15)
    assert decision.stable is False


@pytest.mark.parametrize("discrete", [True, False])
def test_the_certified_spectrum_keeps_clustered_roots_apart(discrete):
    from derive import certify
    assert certify.spectrum(CLUSTERS[discrete], 1e-15, discrete).stable is False
