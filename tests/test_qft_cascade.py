"""Template arithmetic (the toolbox's multmpl, addtmpl, cltmpl) and the inner stage of the outer-inner cascaded
design ``qftex8`` (QFT toolbox manual ch. 5 Example 8, demo ``qftex8.m``).

The reference values are brute-force numpy computations written here from the block diagram of the demo:
G1 -> G2 -> P2 -> P1, the inner loop closed around P2, the outer around P1 P2, G1 = C10 (1 + G2)/G2.
"""

import control
import numpy as np
import pytest
from mechrepro import qft


def db(x):
    with np.errstate(divide="ignore"):
        return 20 * np.log10(np.abs(x))


S = control.tf("s")


# ----------------------------------------------------------------------------- template arithmetic


def test_products_and_sums_pair_cases_as_the_toolbox_does():
    P1 = [1 / (S + a) for a in (1.0, 2.0, 3.0)]
    P2 = [1.0, 10.0]
    prod = qft.multiply(P1, P2)  # multmpl(P1, P2, 2): P1's index slowest
    assert len(prod) == 6
    assert [float(p.dcgain()) for p in prod] == pytest.approx([1, 10, 1 / 2, 5, 1 / 3, 10 / 3])
    corr = qft.multiply(P1, [2 / (S + 4) for _ in range(3)], correlated=True)
    assert [float(p.dcgain()) for p in corr] == pytest.approx([0.5, 0.25, 1 / 6])
    assert [float(p.dcgain()) for p in qft.add(P1, 1.0, correlated=True)] == pytest.approx([2, 1.5, 4 / 3])
    with pytest.raises(ValueError, match="equal sizes"):
        qft.multiply(P1, P2, correlated=True)
    with pytest.raises(ValueError, match="python-control system or a number"):
        qft.multiply(P1, ["x"])


def test_products_of_templates_are_templates_with_the_paired_nominal_and_added_delays():
    w = [0.5, 2.0]
    a = qft.plant_set([1 / (S + 1), 2 / (S + 1)], w, nominal=1, delay=0.1)
    b = qft.plant_set([1 / S, 3 / S, 5 / S], w, nominal=2)
    p = qft.multiply(a, b)
    assert isinstance(p, qft.Templates) and p.n_plants == 6 and p.nominal_index == 5
    ref = (a.P[:, [0, 0, 0, 1, 1, 1]] * b.P[:, [0, 1, 2, 0, 1, 2]])
    assert np.allclose(p.P, ref, rtol=1e-12)
    assert np.allclose(p.response([7.0]), a.response([7.0])[:, [0, 0, 0, 1, 1, 1]] * b.response([7.0])[:, [0, 1, 2] * 2])
    with pytest.raises(ValueError, match="time delay"):
        qft.add(a, b)


@pytest.mark.parametrize("kind, top", [(1, "PGH"), (2, ""), (3, "P"), (4, "G"), (5, "GH"), (6, "PG"), (8, "H"),
                                       (9, "PH")])
def test_closed_loops_match_python_control(kind, top):
    P = [2 / (S * (S + 1)), 5 / (S * (S + 3))]
    G = [(S + 2) / (S + 10)]
    H = [1 / (0.01 * S + 1)]
    F = 1 / (S / 5 + 1)
    cl = qft.feedback(P, G, H, kind=kind, F=F)
    w = np.geomspace(0.01, 100, 50)
    for p, c in zip(P, cl, strict=True):
        parts = {"P": p, "G": G[0], "H": H[0]}
        num = F
        for k in top:
            num = num * parts[k]
        ref = num / (1 + p * G[0] * H[0])
        assert np.allclose(c(1j * w), ref(1j * w), rtol=1e-9)
        assert np.all(np.real(c.poles()) < 0)  # no spurious orders: the closed loop's own poles
    pos = qft.feedback(P, G, kind="sensitivity", sign=1)
    assert np.allclose(pos[0](1j * w), (1 / (1 - P[0] * G[0]))(1j * w), rtol=1e-9)
    with pytest.raises(ValueError, match="ptype 1-9"):
        qft.feedback(P, G, kind="bogus")
    with pytest.raises(ValueError, match="not a set"):
        qft.feedback(P, G, F=[F, F])


# ----------------------------------------------------------------------------- qftex8, inner stage


def _cascade_brute(pb, G2w, w, which=None):
    """T2, T1, Y/D, Y/V (n_w, n_p) of every case from the block diagram, G1 = C10 (1 + G2)/G2 (or one of them)."""
    cas = pb.published["cascade"]
    wu, back = np.unique(w, return_inverse=True)  # plants evaluated once per distinct frequency
    P1 = np.column_stack([p(1j * wu) for p in cas.outer.systems])[back]
    k = np.array([float(p.dcgain()) for p in cas.inner.systems])[None, :]
    G2 = G2w[:, None]
    G1 = pb.published["C10"](1j * wu)[back][:, None] * (1 + G2) / G2
    T2 = k * G2 / (1 + k * G2)
    if which == 0:
        return T2
    L1 = G1 * P1 * T2
    if which is not None:
        return (None, lambda: L1 / (1 + L1), lambda: 1 / (1 + L1), lambda: P1 * k / ((1 + k * G2) * (1 + L1)))[which]()
    return T2, L1 / (1 + L1), 1 / (1 + L1), P1 * k / ((1 + k * G2) * (1 + L1))


def test_qftex8_inner_published_design_verifies_and_the_cascade_is_stable():
    pb = qft.qftex8_inner()
    G2 = pb.published["G"]
    cas = pb.published["cascade"]
    G1 = pb.published["G1"]  # the demo's comment: "should be similar to nc1=51220; dc1=[1,130]"
    assert np.allclose(G1(1j * np.geomspace(1, 1e5, 9)), (51220 / (S + 130))(1j * np.geomspace(1, 1e5, 9)), rtol=1e-6)
    v = qft.verify(pb.plants, G2, specs=pb.specs, margins=False)
    assert v.passed, v.summary()
    # brute force on a dense grid, every case
    w = np.geomspace(1e-3, 1e7, 6000)
    T2, T1, Sd, Sv = _cascade_brute(pb, G2(1j * w), w)
    W2 = pb.specs[2].weight
    ref = {0: db(T2).max() - db(1.2), 1: db(T1).max() - db(1.2),
           2: (db(Sd) - db(W2(1j * w))[:, None])[w <= 10].max(), 3: (db(Sv) - db(0.01))[w <= 50].max()}
    for i, sp in enumerate(pb.specs):
        assert v.worst(sp.name)[0] == pytest.approx(ref[i], abs=0.01), sp.name
    # stability of the whole cascade: python-control's interconnection, every case
    for p1, p2 in zip(cas.outer.systems, cas.inner.systems, strict=True):
        loop = control.feedback(G1 * control.feedback(p2 * G2, 1) * p1, 1)
        assert np.all(np.real(loop.poles()) < 0)
    assert cas.stable(G2).all() and v.stable.all()
    # an inner controller that destabilises the cascade is caught by the equivalent plants' stability test
    bad = -0.5 * G2
    assert not cas.stable(bad).all()
    vb = qft.verify(pb.plants, bad, specs=pb.specs[:1], margins=False)
    assert not np.array_equal(vb.stable, np.ones(pb.plants.n_plants, bool)) or not vb.passed


def test_qftex8_inner_bounds_agree_with_brute_force():
    pb = qft.qftex8_inner(omega=(0.1, 5.0, 15.0, 500.0))
    bounds = qft.compute_bounds(pb.plants, pb.specs, phase_step=10.0)
    W2 = pb.specs[2].weight
    limits = {0: lambda w: 1.2, 1: lambda w: 1.2, 2: lambda w: abs(W2(1j * w)), 3: lambda w: 0.01}
    m = np.linspace(-60, 120, 901)
    n_checked = 0
    for i, part in enumerate(bounds.parts):
        for w in part.omega:
            ph, lo, hi = part.at(w)
            G2 = 10 ** (m[:, None] / 20) * np.exp(1j * np.radians(ph))[None, :]  # P20 = 1: L0 = G2
            cl = _cascade_brute(pb, G2.ravel(), np.full(G2.size, w), which=i)
            bad = (np.abs(cl) > limits[i](w)).any(axis=1).reshape(G2.shape)
            for j in range(ph.size):
                ours = np.zeros(m.size, bool)
                for a, c in zip(lo[j], hi[j], strict=True):
                    if not np.isnan(a):
                        ours |= (m > a) & (m < c)
                edges = np.r_[lo[j], hi[j]]
                edges = edges[np.isfinite(edges)]
                near = np.min(np.abs(m[:, None] - edges[None, :]), axis=1) if edges.size else np.inf
                assert np.all((bad[:, j] == ours) | (near < 0.06)), (part.spec.name, w, ph[j])
                n_checked += 1
    assert n_checked >= 4 * 36


def test_qftex8_inner_automatic_design_with_the_outer_controller_held():
    """Minimising G2's gain alone makes G1 = C10 (1 + G2)/G2 grow without limit; with |G1| <= 1.1 |C10| up to
    the cost frequency (a general-form spec of the cascade) the search finds a cheaper G2, checked here by
    brute force and python-control's interconnection."""
    pb = qft.qftex8_inner()
    cas = pb.published["cascade"]
    C10 = pb.published["C10"]
    specs = [*pb.specs, cas.spec("outer_controller", 1.1 * C10, band=(0.0, 5000.0))]
    assert qft.verify(pb.plants, pb.published["G"], specs=specs, margins=False).passed
    bounds = qft.compute_bounds(pb.plants, specs, phase_step=5.0)
    d = qft.design_controller(pb.plants, bounds, qft.Structure(poles=2), seed=0, n_omega=12, phase_step=2.0,
                              hf_decades=3.0, corner_range=(1.0, 1e6), omega_hf=5000.0)
    assert d.success, d.message
    w = np.geomspace(1e-3, 1e7, 6000)
    T2, T1, Sd, Sv = _cascade_brute(pb, d.G(1j * w), w)
    W2 = pb.specs[2].weight
    assert db(T2).max() <= db(1.2) + 0.01 and db(T1).max() <= db(1.2) + 0.01
    assert (db(Sd) - db(W2(1j * w))[:, None])[w <= 10].max() <= 0.01
    assert (db(Sv) - db(0.01))[w <= 50].max() <= 0.01
    G1 = cas.outer_controller(d.G)
    for p1, p2 in zip(cas.outer.systems, cas.inner.systems, strict=True):
        loop = control.feedback(G1 * control.feedback(p2 * d.G, 1) * p1, 1)
        assert np.all(np.real(loop.poles()) < 0)
    # the costs at 5000 rad/s: G2 below the published one, G1 within its 0.83 dB allowance over C10
    assert d.cost_db < db(pb.published["G"](5000j))
    assert db(G1(5000j)) <= db(C10(5000j)) + db(1.1) + 0.01
