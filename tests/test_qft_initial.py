"""An initial controller that the design search refines, with elements held fixed (``design_controller(...,
initial=G0)``, ``Structure(..., fixed=F)``), against the QFT toolbox's main demo ``qftex1.m``: its
``lpshape(wl, ubdb, L0, G)`` starts from the proper controller ``379 (s/42 + 1)/(s/165 + 1)`` or the strictly
proper one ``379 (s/42 + 1)/(s²/247² + s/247 + 1)``.

Reference values are brute-force numpy closed loops on a dense grid, written here.
"""

import control
import numpy as np
import pytest
from mechrepro import qft

S = control.tf("s")


def db(x):
    return 20 * np.log10(np.abs(x))


W = np.geomspace(1e-2, 1e5, 20000)


def worst(pb, G, w=W):
    """Worst excess [dB] of qftex1's three specs over its 40 plants, brute force."""
    P = np.column_stack([p(1j * w) for p in pb.plants.plants_tf])
    L = P * G(1j * w)[:, None]
    W2 = pb.spec("sensitivity").weight
    t = (db(L / (1 + L)) - db(1.2)).max()
    s = (db(1 / (1 + L)) - db(W2(1j * w))[:, None])[w <= 10].max()
    d = (db(P / (1 + L)) - db(0.01))[w <= 50].max()
    return max(t, s, d)


@pytest.fixture(scope="module")
def qftex1():
    pb = qft.qftex1()
    return pb, qft.compute_bounds(pb.plants, pb.specs, phase_step=5.0)


def test_the_search_refines_the_demos_proper_controller(qftex1):
    pb, bounds = qftex1
    G0 = pb.published["G_proper"]
    assert worst(pb, G0) > 0.1  # the demo's proper controller itself exceeds |T| <= 1.2 on the 40 plants
    d = qft.design_controller(pb.plants, bounds, "lead", initial=G0, n_omega=8, phase_step=2.0, seed=0)
    assert d.success, d.message
    assert worst(pb, d.G) <= 0.01
    x0, x = qft.Structure(zeros=1, poles=1).encode(G0), qft.Structure(zeros=1, poles=1).encode(d.G)
    assert np.max(np.abs(x - x0)) < 0.1  # a refinement: every element within 0.1 decade of the initial one


def test_elements_held_fixed_stay_and_the_rest_is_refined(qftex1):
    pb, bounds = qftex1
    G = pb.published["G"]
    roll_off = 1 / (S ** 2 / 247 ** 2 + S / 247 + 1)  # the published complex pole pair, held fixed
    st = qft.Structure(zeros=1, fixed=roll_off)
    assert st.relative_degree == 1 and "fixed" in st.describe()
    d = qft.design_controller(pb.plants, bounds, st, initial=G, n_omega=8, phase_step=2.0, seed=0)
    assert d.success, d.message
    assert worst(pb, d.G) <= 0.01
    assert np.allclose(np.sort_complex(d.G.poles()), np.sort_complex(roll_off.poles()), rtol=1e-9)
    assert d.cost_db <= db(G(1j * d.omega_hf)) + 1e-9  # no dearer than the published controller it started from


def test_encode_inverts_decode_and_refuses_other_controllers():
    st = qft.Structure(integrators=1, zeros=1, poles=1, complex_poles=1)
    x = np.array([1.3, 0.2, 2.1, 1.5, -0.4])
    assert np.allclose(st.encode(st.transfer_function(x)), x, atol=1e-9)
    with pytest.raises(ValueError, match="right half-plane"):
        qft.Structure(zeros=1).encode(10 * (1 - S))
    with pytest.raises(ValueError, match="structure 1 and 0"):
        qft.Structure(poles=1).encode(1 / ((S + 1) * (S + 2)))
    with pytest.raises(ValueError, match="integrators"):
        qft.Structure(poles=1).encode(1 / (S * (S + 1)))
    with pytest.raises(ValueError, match="no notches"):
        qft.Structure(notches=1).encode(control.tf([1.0], [1.0]))
    with pytest.raises(ValueError, match="fixed must be a python-control system"):
        qft.Structure(fixed="notch")
    with pytest.raises(ValueError, match="initial must be a python-control system"):
        pb = qft.qftex1(n_edge=2)
        qft.design_controller(pb.plants, qft.stability_bound(pb.plants, 1.2, phase_step=10.0), "lead",
                              initial=[1.0])
