"""Automatic designs for measured (FRD) plants: closed-loop stability from the Nyquist criterion on the
measured band (``nyquist_stable``, ``design_controller(..., stable_plants=True)``), checked against eigenvalues
of rational plants sampled as measurements, and on the QFT toolbox's measured plant ``qftex11``."""

import control
import numpy as np
import pytest
from mechrepro import qft
from mechrepro.qft.nyquist import nyquist_stable

S = control.tf("s")


def db(x):
    return 20 * np.log10(np.abs(x))


def test_nyquist_count_agrees_with_closed_loop_eigenvalues():
    rng = np.random.default_rng(3)
    w = np.geomspace(1e-3, 1e4, 4000)
    agree = []
    for _ in range(60):  # stable plants of order 2-4 times lead controllers, gains spread over 3 decades
        poles = -10 ** rng.uniform(-1, 1.5, rng.integers(2, 5))
        P = control.tf([1.0], np.poly(poles).real)
        G = 10 ** rng.uniform(-1, 2.5) * (S / 10 ** rng.uniform(-1, 1) + 1) / (S / 10 ** rng.uniform(1, 2.5) + 1)
        L = P * G
        eig = bool(np.all(np.real(control.feedback(L, 1).poles()) < 0))
        agree.append(bool(nyquist_stable(L(1j * w), w)) == eig)
    assert all(agree)
    # an end of the band where 1 + L leaves the right half-plane: undecided, reported not stable
    s = 1j * w
    assert not nyquist_stable(-3.0 / (s + 1), w)
    with pytest.raises(ValueError, match="increasing"):
        nyquist_stable(np.ones(3), [1.0, 3.0, 2.0])


def _measured(plants, w):
    return [control.frd(p(1j * w), w) for p in plants]


def test_a_design_on_measured_plants_is_stable_and_meets_the_specs():
    plants = [k / ((S + 1) * (S + 10)) for k in (5.0, 20.0, 50.0)]
    w = np.geomspace(0.05, 2000, 400)  # the measured band
    tpl = qft.plant_set(_measured(plants, w), w[::20], nominal=0)
    specs = [qft.Spec("stability", 1.3), qft.Spec("sensitivity", 0.3, band=(0.0, 1.0))]
    bounds = qft.compute_bounds(tpl, specs, phase_step=5.0)
    with pytest.raises(ValueError, match="stable_plants=True"):
        qft.design_controller(tpl, bounds, "lead")
    d = qft.design_controller(tpl, bounds, "lead", stable_plants=True, n_omega=None, phase_step=None, seed=0,
                              maxiter=150)
    assert d.success, d.message
    assert "Nyquist" in d.message
    # the rational plants behind the measurements: eigenvalues and a brute-force check of both specs
    for p in plants:
        assert np.all(np.real(control.feedback(p * d.G, 1).poles()) < 0)
    L = np.column_stack([p(1j * w) for p in plants]) * d.G(1j * w)[:, None]
    assert db(L / (1 + L)).max() <= db(1.3) + 0.01
    assert db(1 / (1 + L[w <= 1.0])).max() <= db(0.3) + 0.01


def test_qftex11_automatic_design_on_the_measured_plant():
    """The demo's measured isolator (tests/data/qft/lorddata.mat, from github.com/oygx210/QFT ``QFTDemos/``):
    the search, started from the demo's controller (which exceeds both specs on the measured response) in its
    structure, finds one that meets |T| <= 2 at every measured frequency and |S| <= 0.1 over 75-225 Hz, checked
    here by brute force on the measured data, with the loop stable by the Nyquist count; it costs less gain at
    6000 Hz than the demo's."""
    from pathlib import Path

    from scipy.io import loadmat

    data = loadmat(Path(__file__).parent / "data" / "qft" / "lorddata.mat")
    pb = qft.qftex11(data["frf1"], data["frf2"])
    P, G0 = pb.published["P"], pb.published["G"]
    w = np.asarray(P.omega)
    Pw = np.asarray(P.frdata[0, 0])
    band = pb.spec("sensitivity").band
    in_band = (w >= band[0]) & (w <= band[1])

    def excess(G):
        L = Pw * G(1j * w)
        return (db(L / (1 + L)) - db(2.0)).max(), (db(1 / (1 + L[in_band])) - db(0.1)).max()

    assert max(excess(G0)) > 0.1  # the demo's controller does not meet the specs on the measured response
    assert nyquist_stable(Pw * G0(1j * w), w)
    tpl = qft.plant_set([P], np.unique(np.r_[w[::8], w[in_band]]))
    bounds = qft.compute_bounds(tpl, pb.specs, phase_step=2.0)
    st = qft.Structure(zeros=2, complex_zeros=1, poles=1, complex_poles=2)  # the demo's C0: its elements
    with pytest.raises(ValueError, match="stable_plants=True"):
        qft.design_controller(tpl, bounds, st)
    d = qft.design_controller(tpl, bounds, st, initial=G0, stable_plants=True, seed=0, phase_step=None,
                              n_omega=None, corner_range=(0.1, 1e5), omega_hf=2 * np.pi * 6000, maxiter=60,
                              popsize=10, restarts=0)
    assert d.success, d.message
    assert max(excess(d.G)) <= 0.01
    assert nyquist_stable(Pw * d.G(1j * w), w)
    assert d.cost_db < db(G0(2j * np.pi * 6000))
