"""Non-uniform phase grids for the bounds (the toolbox's ``sisobnds(..., phs)``, e.g. ``phase = 0:-5:-360`` in
``qftex9.m``), checked against the uniform grid and by hand-computed readings of the grid."""

import numpy as np
import pytest
from mechrepro import qft


@pytest.fixture(scope="module")
def pb():
    return qft.qftex1(n_edge=4)


def _fine_near_180():
    return np.unique(np.r_[np.arange(-360.0, -200.0, 10.0), np.arange(-200.0, -160.0, 1.0),
                           np.arange(-160.0, 0.0, 10.0), 0.0])


def test_a_toolbox_phase_vector_gives_the_uniform_grids_bounds(pb):
    toolbox = np.arange(0.0, -360.0 - 1e-9, -5.0)  # qftex9.m: phase = 0:-5:-360
    a = qft.compute_bounds(pb.plants, pb.specs, phase_step=toolbox)
    b = qft.compute_bounds(pb.plants, pb.specs, phase_step=5.0)
    assert np.array_equal(a.phase, b.phase)
    assert np.array_equal(np.nan_to_num(a.forbidden, nan=7.0), np.nan_to_num(b.forbidden, nan=7.0))


def test_a_non_uniform_grid_holds_the_exact_bounds_at_its_phases_and_reads_between_them(pb):
    grid = _fine_near_180()
    nu = qft.compute_bounds(pb.plants, pb.specs, phase_step=grid)
    fine = qft.compute_bounds(pb.plants, pb.specs, phase_step=1.0)
    assert np.allclose(nu.phase, grid)
    at = np.searchsorted(fine.phase, grid)  # every grid phase is on the 1 deg grid: same closed-form bounds
    assert np.array_equal(np.nan_to_num(nu.forbidden, nan=7.0, posinf=9e9, neginf=-9e9)[:, :, :2],
                          np.nan_to_num(fine.forbidden[:, at], nan=7.0, posinf=9e9, neginf=-9e9)[:, :, :2])
    # between two grid phases the reading is the larger of the two neighbours' (conservative) violations
    rng = np.random.default_rng(1)
    for k, w in enumerate(nu.omega):
        ph = rng.uniform(-360, 0, 40)
        mag = rng.uniform(-20, 60, 40)
        got = nu.violation(ph, mag, index=np.full(40, k))
        j = np.clip(np.searchsorted(grid, ph) - 1, 0, grid.size - 2)
        F = nu.forbidden[k]  # (n_phi, K, 2) intervals: the distance to the nearer edge of the best interval

        def dist(i, m, F=F):
            d = np.minimum(m[:, None] - F[i, :, 0], F[i, :, 1] - m[:, None])
            return np.max(np.where(np.isnan(F[i, :, 0]), -np.inf, d), axis=1)

        assert np.allclose(got, np.maximum(dist(j, mag), dist(j + 1, mag))), w
        # and, off the grid, a phase one turn away reads the same
        assert np.allclose(nu.violation(ph - 360.0, mag, index=np.full(40, k)), got, equal_nan=True)


def test_phase_grids_that_are_not_one_turn_are_refused(pb):
    with pytest.raises(ValueError, match="one turn"):
        qft.stability_bound(pb.plants, 1.2, phase_step=np.linspace(-300, 0, 31))
    with pytest.raises(ValueError, match="at least 5"):
        qft.stability_bound(pb.plants, 1.2, phase_step=[-360.0, -180.0, 0.0])


def test_a_design_on_a_non_uniform_grid_is_verified(pb):
    grid = _fine_near_180()
    bounds = qft.compute_bounds(pb.plants, pb.specs, phase_step=grid)
    d = qft.design_controller(pb.plants, bounds, "zero-complex-pole", seed=0, n_omega=8, phase_step=None,
                              maxiter=150)
    assert d.success, d.message
    assert np.allclose(d.bounds.phase, grid)
