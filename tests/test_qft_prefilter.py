"""The prefilter in specifications other than tracking (``Spec(prefiltered=True)``) and prefilter design for
them (``shape_prefilter``, the toolbox's ``pfshape(ptype, ...)``), against the QFT toolbox: the manual's
ch. 3 prefilter example (``pfshape(1, wl, 1.1, P, 0, G)``, "a pole at 140 will do the job") and the demo
``qftex9.m`` (``pfshape(4, ...)``: a control-effort limit met with the prefilter ``F0 = 1/(s/477 + 1)``).

Reference values are brute-force numpy evaluations on dense grids written here.
"""

import control
import numpy as np
import pytest
from mechrepro import qft


def db(x):
    return 20 * np.log10(np.abs(x))


def qftex9_plants():
    """The 22 plants of qftex9.m (Philips servomechanism), transcribed from the demo."""
    j1 = j2 = 1.45e-6
    km, ds, dm1, dm2 = 34.5e-2, 5e-6, 0.45e-6, 0.45e-6
    kgen, kt, ka = 0.05, 0.1333 / 10, 20.0
    cs = np.arange(1.11, 1.95 + 1e-9, 0.04) / 100
    return [control.tf(kgen * kt * ka * km * np.array([ds, c]),
                       [j1 * j2, j1 * (ds + dm1) + j2 * (ds + dm1), c * (j1 + j2) + dm1 * dm2, c * (dm1 + dm2)])
            for c in cs]


def brute(plants, G, F, w, kind):
    P = np.column_stack([p(1j * w) for p in plants])
    Gw = G(1j * w)[:, None]
    Fw = 1.0 if F is None else F(1j * w)[:, None]
    X = {"stability": P * Gw / (1 + P * Gw), "control_effort": Gw / (1 + P * Gw)}[kind]
    return db(Fw * X)


def test_qftex9_control_effort_needs_the_prefilter_and_shape_prefilter_finds_one():
    P = qftex9_plants()
    assert len(P) == 22
    tpl = qft.plant_set(P, [1.0], nominal=21)
    C0 = control.tf(0.0416 * np.array([1 / 80 ** 2, 2 * 0.3 / 80, 1]), [1 / 750 ** 2, 2 * 0.5 / 750, 1])
    F0 = control.tf([1.0], [1 / 477, 1.0])
    sp = qft.Spec("control_effort", 3.3, prefiltered=True)  # |U/R| = |F G/(1 + P G)| <= 3.3, all frequencies
    w = np.geomspace(1e-2, 1e6, 6000)
    v1, v0 = (qft.verify(tpl, C0, F, specs=[sp], margins=False) for F in (None, F0))
    assert not v1.passed and v0.passed  # without the prefilter |G S| exceeds 3.3 above the loop's bandwidth
    for v, F in ((v1, None), (v0, F0)):
        assert v.worst(sp.name)[0] == pytest.approx((brute(P, C0, F, w, "control_effort") - db(3.3)).max(), abs=0.01)
    pre = qft.shape_prefilter(tpl, C0, [sp], np.geomspace(1e-2, 1e5, 300))
    assert pre.success and pre.structure == "first-order"
    ours = (brute(P, C0, pre.F, w, "control_effort") - db(3.3)).max()
    assert ours <= 0.01
    # the widest such prefilter: a slightly faster pole breaks the limit
    faster = control.tf([1.05 * pre.params["a"]], [1.0, 1.05 * pre.params["a"]])
    assert (brute(P, C0, faster, w, "control_effort") - db(3.3)).max() > 0
    assert pre.params["a"] >= 477.0  # at least as fast as the demo's F0 (which meets the limit)
    assert qft.verify(tpl, C0, pre.F, specs=[sp], margins=False).passed


def test_manual_ch3_prefilter_on_the_margins_loop():
    pb = qft.qftex1()
    G = pb.published["G"]
    sp = qft.Spec("stability", 1.1, prefiltered=True)  # |F P G/(1 + P G)| <= 1.1
    wl = np.logspace(-2, 3, 100)
    F140 = control.tf([140.0], [1.0, 140.0])
    assert not qft.verify(pb.plants, G, specs=[sp], margins=False, omega=wl).passed
    assert qft.verify(pb.plants, G, F140, specs=[sp], margins=False, omega=wl).passed
    pre = qft.shape_prefilter(pb.plants, G, [sp], wl)
    assert pre.success
    w = np.geomspace(1e-2, 1e4, 8000)
    plants = pb.plants.plants_tf
    assert (brute(plants, G, pre.F, w, "stability") - db(1.1)).max() <= 0.01
    assert (brute(plants, G, F140, w, "stability") - db(1.1)).max() <= 0.0
    assert pre.params["a"] >= 140.0


def test_prefiltered_specs_and_shape_prefilter_refuse_what_they_cannot_mean():
    with pytest.raises(ValueError, match="always involves the prefilter"):
        s = control.tf("s")
        qft.Spec("tracking", (1 / (s + 1), 1 / (s + 2)), prefiltered=True)
    with pytest.raises(ValueError, match="True or False"):
        qft.Spec("stability", 1.2, prefiltered="yes")
    pb = qft.qftex1(n_edge=3)
    with pytest.raises(ValueError, match="no specification involves the prefilter"):
        qft.shape_prefilter(pb.plants, pb.published["G"], [qft.Spec("stability", 1.2)], [1.0, 10.0])
    with pytest.raises(ValueError, match="structure"):
        qft.shape_prefilter(pb.plants, pb.published["G"], [qft.Spec("stability", 1.1, prefiltered=True)], [1.0, 10.0],
                            structure="third")


def test_shape_prefilter_with_tracking_is_the_tracking_design():
    pb = qft.qftex2()
    sp = pb.spec("tracking")
    w = pb.omega[sp.applies(pb.omega)]
    a = qft.shape_prefilter(pb.plants, pb.published["G"], [sp], w, structure="second-order")
    b = qft.design_prefilter(pb.plants, pb.published["G"], *sp.weight, w, structure="second-order")
    assert a.params == pytest.approx(b.params, rel=1e-9) and a.success == b.success
