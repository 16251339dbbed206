"""Regression tests of mechrepro.qft: plants with undamped modes (issue 26, bug 1) and bound checks that do not
depend on the bounds' phase grid (bug 2), on the QFT toolbox's demos ``qftex5`` (ACC benchmark) and ``qftex1``.

Every reference value is a brute-force numpy computation written here: closed loops of each plant from its
numerator and denominator polynomials on a dense frequency grid.
"""

from pathlib import Path

import control
import numpy as np
import pytest
from mechrepro import qft


def db(x):
    with np.errstate(divide="ignore"):
        return 20 * np.log10(np.abs(x))


def brute_t(plants, G, w):
    """|T_i(jω)| [dB] (n_w, n_p) from polynomials: N Gn / (D Gd + N Gn)."""
    s = 1j * w
    Gn, Gd = np.polyval(G.num[0][0], s), np.polyval(G.den[0][0], s)
    out = []
    for p in plants:
        N, D = np.polyval(p.num[0][0], s), np.polyval(p.den[0][0], s)
        out.append(db(N * Gn / (D * Gd + N * Gn)))
    return np.column_stack(out)


def test_qftex5_published_design_verifies_though_each_plant_is_infinite_at_its_mode():
    """The ACC benchmark: every plant k/(s²(s² + 2k)) is infinite at sqrt(2k) rad/s, a frequency verify puts in
    its check grid. The published controller meets |T| <= 2.25 (the worst value is the brute-force one) and
    every violation is finite."""
    pb = qft.qftex5()
    G = pb.published["G"]
    plants = pb.plants.plants_tf
    modes = np.sqrt(2 * np.linspace(0.5, 2.0, 100))
    assert np.isinf(plants[37](1j * modes[37]))  # the plant itself is infinite at its mode
    v = qft.verify(pb.plants, G, specs=pb.specs)
    assert v.passed, v.summary()
    assert v.problems == () and np.all(np.isfinite(v.violations["stability |T| (dB)"]))
    assert "within 0.01 dB" in v.summary()
    w = np.unique(np.concatenate([np.geomspace(1e-3, 1e3, 40001), modes]))
    worst = brute_t(plants, G, w).max() - db(2.25)
    assert worst < 0 and v.worst("stability |T| (dB)")[0] == pytest.approx(worst, abs=0.01)
    # at a plant's mode its closed loop is T = 1 (0 dB): finite, and the curve says so
    T_mode = brute_t([plants[37]], G, modes[37:38])[0, 0]
    assert T_mode == pytest.approx(0.0, abs=1e-9)


def test_qftex5_bounds_at_a_mode_are_computed_or_refused_never_empty():
    pb = qft.qftex5()
    wm = float(np.sqrt(2 * np.linspace(0.5, 2.0, 100)[37]))  # plant 37's mode: that plant is infinite there
    b = qft.stability_bound(pb.plants, 2.25, omega=[wm], phase_step=5.0)
    ph, lo, hi = b.at(wm)
    assert not np.all(np.isnan(lo))  # a real bound, not an all-NaN 'no constraint'
    # brute force on the nominal loop's magnitude axis at each grid phase: forbidden iff some plant exceeds 2.25
    P = np.array([p(1j * wm) if i != 37 else np.inf for i, p in enumerate(pb.plants.plants_tf)])
    m = np.linspace(-40, 40, 1601)
    for k in range(0, ph.size, 8):
        L0 = 10 ** (m / 20) * np.exp(1j * np.radians(ph[k]))
        with np.errstate(all="ignore"):
            L = L0[:, None] * P[None, :] / P[0]
            T = np.abs(L / (1 + L))
        T[:, 37] = 1.0  # L infinite: T = 1
        bad = T.max(axis=1) > 2.25
        ours = np.zeros(m.size, bool)
        for a, c in zip(lo[k], hi[k], strict=True):
            if not np.isnan(a):
                ours |= (m > a) & (m < c)
        edge = np.min(np.abs(m[:, None] - np.r_[lo[k], hi[k]][None, :]), axis=1, initial=np.inf,
                      where=np.isfinite(np.r_[lo[k], hi[k]])[None, :])
        assert np.all((bad == ours) | (edge < 0.05)), ph[k]
    with pytest.raises(ValueError, match="nominal plant's response at omega=1 rad/s"):
        qft.stability_bound(pb.plants, 2.25, omega=[1.0])  # the nominal plant (k = 0.5) is infinite at 1 rad/s


def test_a_closed_loop_that_cannot_be_computed_fails_with_a_message_saying_where():
    s = control.tf("s")
    P = [1 / (s**2 + 1), 2 / (s**2 + 1)]
    G = (s**2 + 1) / (s + 1) ** 2  # cancels the plants' undamped pole: T = 0/0 at 1 rad/s
    v = qft.verify(P, G, stability=1.2, margins=False)
    assert not v.passed
    assert any("not a number at 1 rad/s" in p for p in v.problems), v.problems
    assert "problem: stability |T| (dB)" in v.summary()


def test_automatic_design_of_the_acc_benchmark_verifies_independently():
    pb = qft.qftex5()
    sol = qft.solve(pb, "zero-complex-pole", seed=0, prefilter=None)
    assert sol.success, sol.summary()
    assert "within 0.01 dB" in sol.design.message
    w = np.unique(np.concatenate([np.geomspace(1e-4, 1e4, 40001), np.sqrt(2 * np.linspace(0.5, 2.0, 100))]))
    assert brute_t(pb.plants.plants_tf, sol.design.G, w).max() <= db(2.25) + 0.01
    cl = [control.feedback(p * sol.design.G, 1) for p in pb.plants.plants_tf]
    assert all(np.all(np.real(T.poles()) < 0) for T in cl)
    assert sol.design.cost_db <= db(pb.published["G"](1j * sol.design.omega_hf))


def test_bound_violation_does_not_depend_on_the_phase_grid():
    """qftex1 on the demo's 5 deg grid at 120 frequencies from 1 to 1000 rad/s: read off the grid, the bounds
    put the demo's proper controller several dB inside a bound where every plant meets |T| <= 1.2; checked at
    the loop's own phase, the violation has the sign of the brute-force one at every frequency."""
    pb = qft.qftex1()
    w = np.geomspace(1, 1000, 120)
    tpl = pb.plants.at(w)
    G = pb.published["G_proper"]
    b = qft.stability_bound(tpl, 1.2, phase_step=5.0)
    L0 = qft.nominal_loop(tpl, G, w)
    L = L0[:, None] * tpl.ratio()
    brute = db(L / (1 + L)).max(axis=1) - db(1.2)
    exact = qft.bound_violation(b, L0)
    on_grid = qft.bound_violation(b, L0, grid=True)
    assert np.all((exact > 0) == (brute > 0))
    assert np.any((on_grid > 1.0) & (brute < 0))  # what the grid alone does
    fine = qft.bound_violation(qft.stability_bound(tpl, 1.2, phase_step=0.5), L0)
    assert np.allclose(np.where(np.isfinite(exact), exact, -999), np.where(np.isfinite(fine), fine, -999))
    assert qft.meets_bounds(b, L0) == bool(np.all(brute <= 0))


# ----------------------------------------------------------------------------- disk uncertainty (qftex3)


def edge_max(f, r, n=721, levels=3):
    """max over θ of |f(r e^{jθ})| for each row of a batch (f maps (rows, n) Δ values to closed loops), zooming
    in on each row's largest sample (the peak can be narrow when the disk nearly covers a pole)."""
    th = np.linspace(0, 2 * np.pi, n)
    r = np.asarray(r, float)[..., None]
    if not np.any(r):  # disks of radius 0: every sample of the edge is the centre's value, f(0)
        return np.abs(f(np.zeros_like(r, complex)))[:, 0]
    rows = np.arange(r.shape[0])
    best, centre = np.full(r.shape[0], -np.inf), np.zeros(r.shape[0])
    for a in range(0, n, 40):  # all n samples, 40 at a time (arrays that stay in the CPU cache): same max, argmax
        val = np.abs(f(r * np.exp(1j * th[None, a:a + 40])))
        i = val.argmax(axis=1)
        v = val[rows, i]
        better = (v > best) | (np.isnan(v) & ~np.isnan(best))  # the first largest sample, a NaN first (as argmax)
        best, centre = np.where(better, v, best), np.where(better, th[a + i], centre)
    centre = centre[:, None]
    h = 2 * np.pi / (n - 1)
    for _ in range(levels):
        tz = centre + np.linspace(-2 * h, 2 * h, 41)[None, :]
        vz = np.abs(f(r * np.exp(1j * tz)))
        better = vz.max(axis=1) > best
        best = np.maximum(best, vz.max(axis=1))
        centre = np.where(better[:, None], tz[np.arange(tz.shape[0]), vz.argmax(axis=1)][:, None], centre)
        h = h / 10
    return best


def test_disk_worst_case_is_the_largest_value_on_the_disk():
    rng = np.random.default_rng(3)
    P, G = rng.normal(size=50) + 1j * rng.normal(size=50), rng.normal(size=50) + 1j * rng.normal(size=50)
    r = rng.uniform(0, 0.99, 50)
    L, Pc, Gc = (P * G)[:, None], P[:, None], G[:, None]
    brute = {"stability": lambda d: L * (1 + d) / (1 + L * (1 + d)), "sensitivity": lambda d: 1 / (1 + L * (1 + d)),
             "input_disturbance": lambda d: Pc * (1 + d) / (1 + L * (1 + d)),
             "control_effort": lambda d: Gc / (1 + L * (1 + d))}
    covers = np.abs(1 + P * G) <= r * np.abs(P * G)  # a closed-loop pole inside the disk: unbounded
    for kind, f in brute.items():
        ours = qft.disk_worst(kind, P, 1.0, G, 1.0, r)
        assert np.array_equal(np.isinf(ours), covers)
        edge = edge_max(f, r)
        assert np.allclose(db(ours[~covers]), db(edge[~covers]), atol=1e-6), kind


@pytest.fixture(scope="module")
def ex3():
    pb = qft.qftex3()
    return pb, {p.spec.kind: p for p in qft.compute_bounds(pb.plants, pb.specs, phase_step=5.0).parts}


def test_qftex3_disk_bounds_agree_with_brute_force(ex3):
    pb, bounds = ex3
    R = pb.published["R"]
    m = np.linspace(-60, 120, 3601)
    checked = 0
    for kind, b in bounds.items():
        lim = pb.spec(kind).limits(b.omega)[1]
        for k, w in enumerate(b.omega):
            ph, lo, hi = b.at(w)
            r = abs(R(1j * w))
            for j in range(0, ph.size, 6):
                L0 = 10 ** (m / 20) * np.exp(1j * np.radians(ph[j]))
                if kind == "stability":
                    def f(d, L0=L0):
                        return L0[:, None] * (1 + d) / (1 + L0[:, None] * (1 + d))
                else:
                    def f(d, L0=L0):
                        return 1 / (1 + L0[:, None] * (1 + d))
                # the edge holds the largest value unless the disk of loops covers -1 (a closed-loop pole inside)
                bad = (db(edge_max(f, np.full(m.size, r))) > lim[k]) | (np.abs(1 + L0) <= r * np.abs(L0))
                ours = np.zeros(m.size, bool)
                edges = []
                for a, c in zip(lo[j], hi[j], strict=True):
                    if not np.isnan(a):
                        ours |= (m > a) & (m < c)
                        edges += [x for x in (a, c) if np.isfinite(x)]
                near = np.min(np.abs(m[:, None] - np.array(edges)[None, :]), axis=1) if edges else np.inf
                assert np.all((bad == ours) | (near < 0.1)), (kind, w, ph[j])
                checked += 1
    assert checked > 100  # frequencies x phase rows, 3601 magnitudes each


def test_qftex3_published_design_meets_its_bounds_and_verifies_against_brute_force(ex3):
    pb, bounds = ex3
    G = pb.published["G"]
    for kind, b in bounds.items():
        assert np.all(qft.bound_violation(b, qft.nominal_loop(pb.plants, G, b.omega)) <= 0), kind
    v = qft.verify(pb.plants, G, specs=pb.specs)
    assert v.passed, v.summary()
    w = np.geomspace(1e-3, 5e6, 6000)
    L = (pb.plants.plants_tf[0](1j * w) * G(1j * w))[:, None]
    r = np.abs(pb.published["R"](1j * w))
    assert np.all(np.abs(1 + L[:, 0]) > r * np.abs(L[:, 0]))  # no disk of loops covers -1
    worst_t = db(edge_max(lambda d: L * (1 + d) / (1 + L * (1 + d)), r)).max() - db(1.2)
    low = w <= 5
    worst_s = (db(edge_max(lambda d: 1 / (1 + L[low] * (1 + d)), r[low])) - db(0.089 * w[low] ** 2)).max()
    assert v.worst("stability |T| (dB)")[0] == pytest.approx(worst_t, abs=0.01)
    assert v.worst("sensitivity |S| (dB)")[0] == pytest.approx(worst_s, abs=0.01)
    # without the disk, the nominal plant alone meets |T| <= 1.2 by a wider margin: the disk is checked
    nominal_only = qft.verify(pb.plants, G, specs=[qft.Spec("stability", 1.2)])
    assert nominal_only.worst("stability |T| (dB)")[0] < v.worst("stability |T| (dB)")[0] - 0.1


def test_nichols_chart_wraps_a_loop_that_leaves_the_sheet():
    import matplotlib

    matplotlib.use("Agg")
    s = control.tf("s")
    L = 1 / (s / 10 + 1) ** 14  # phase down to -1260 deg
    ax = qft.plot_nichols(loop=L, omega=np.geomspace(0.1, 1e4, 400), mcircles=())
    x = np.concatenate([ln.get_xdata() for ln in ax.get_lines()]).astype(float)
    x = x[np.isfinite(x)]
    assert x.min() >= -360 and x.max() <= 0
    ax2 = qft.plot_nichols(loop=L, omega=np.geomspace(0.1, 1e4, 400), mcircles=(), wrap=False)
    x2 = np.concatenate([ln.get_xdata() for ln in ax2.get_lines()]).astype(float)
    assert np.nanmin(x2) < -1200


# ----------------------------------------------------------------------------- hardware, per-plant weights (qftex6)


@pytest.mark.parametrize("disks", [False, True])
def test_qftex6_bounds_with_hardware_and_per_plant_weights_agree_with_brute_force(disks):
    """Each plant i of the loop P_i H must meet its own weight; the input-disturbance spec holds P_i alone,
    |P_i/(1 + P_i H G)| <= W3_i, computed here from P_i and H apart (and over each disk's edge)."""
    pb = qft.qftex6(disks=disks)
    b = {p.spec.kind: p for p in qft.compute_bounds(pb.plants, pb.specs, phase_step=5.0).parts}
    H, P = pb.published["H"], pb.published["P"]
    R = np.array([0.1, 0.05, 0.075]) if disks else np.zeros(3)
    m = np.linspace(-80, 60, 1401)
    checked = 0
    for kind, W in (("stability", np.array([1.3, 1.2, 1.25])), ("input_disturbance", np.array([0.04, 0.036, 0.038]))):
        for w in b[kind].omega:
            ph, lo, hi = b[kind].at(w)
            h = H(1j * w)
            Pi = np.array([p(1j * w) for p in P])
            for j in range(0, ph.size, 9):
                G = 10 ** (m / 20) * np.exp(1j * np.radians(ph[j])) / (Pi[0] * h)  # L0 = P_0 H G on the chart
                bad = np.zeros(m.size, bool)
                for i in range(3):
                    Li = Pi[i] * h * G
                    if kind == "stability":
                        def f(d, Li=Li):
                            return Li[:, None] * (1 + d) / (1 + Li[:, None] * (1 + d))
                    else:
                        def f(d, Li=Li, p=Pi[i]):
                            return p * (1 + d) / (1 + Li[:, None] * (1 + d))
                    bad |= (edge_max(f, np.full(m.size, R[i])) > W[i]) | (np.abs(1 + Li) <= R[i] * np.abs(Li))
                ours = np.zeros(m.size, bool)
                edges = []
                for a, c in zip(lo[j], hi[j], strict=True):
                    if not np.isnan(a):
                        ours |= (m > a) & (m < c)
                        edges += [x for x in (a, c) if np.isfinite(x)]
                near = np.min(np.abs(m[:, None] - np.array(edges)[None, :]), axis=1) if edges else np.inf
                assert np.all((bad == ours) | (near < 0.15)), (kind, w, ph[j])
                checked += 1
    assert checked > 60


def test_qftex6_published_design_meets_its_bounds_and_verifies_against_brute_force():
    for disks in (False, True):
        pb = qft.qftex6(disks=disks)
        G = pb.published["G"]
        for p in qft.compute_bounds(pb.plants, pb.specs, phase_step=5.0).parts:
            assert np.all(qft.bound_violation(p, qft.nominal_loop(pb.plants, G, p.omega)) <= 0), p.spec.kind
        v = qft.verify(pb.plants, G, specs=pb.specs)
        assert v.passed, v.summary()
        assert v.stable.all()  # an unstable controller (a pole at +16.8) stabilises all three missiles
        if not disks:  # brute force without the disks (the demo's own check)
            w = np.geomspace(1e-3, 2e3, 20000)
            L = np.column_stack([p(1j * w) for p in pb.plants.plants_tf]) * G(1j * w)[:, None]
            worst_t = (db(L / (1 + L)) - db([1.3, 1.2, 1.25])).max()
            band = (w >= 1) & (w <= 10)
            Pw = np.column_stack([p(1j * w[band]) for p in pb.published["P"]])
            worst_d = (db(Pw / (1 + L[band])) - db([0.04, 0.036, 0.038])).max()
            assert v.worst("stability |T| (dB)")[0] == pytest.approx(worst_t, abs=0.01)
            assert v.worst("input disturbance |PS| (dB)")[0] == pytest.approx(worst_d, abs=0.01)


# ----------------------------------------------------------------------------- a measured plant (qftex11)


@pytest.fixture(scope="module")
def ex11():
    """The demo's measured frequency responses, ``QFTDemos/lorddata.mat`` of github.com/oygx210/QFT (commit
    2a9278b), copied unchanged to tests/data/qft/lorddata.mat."""
    from scipy.io import loadmat

    data = loadmat(Path(__file__).parent / "data" / "qft" / "lorddata.mat")
    return qft.qftex11(data["frf1"], data["frf2"])


def test_qftex11_measured_plant_bounds_agree_with_brute_force(ex11):
    pb = ex11
    b = {p.spec.kind: p for p in qft.compute_bounds(pb.plants, pb.specs, phase_step=5.0).parts}
    m = np.linspace(-60, 60, 2401)
    for kind, b_k in b.items():
        lim = pb.spec(kind).limits(b_k.omega)[1]
        for k, w in enumerate(b_k.omega[::6]):
            ph, lo, hi = b_k.at(w)
            for j in range(0, ph.size, 4):
                L = 10 ** (m / 20) * np.exp(1j * np.radians(ph[j]))  # one plant: L is the nominal loop itself
                bad = db(L / (1 + L) if kind == "stability" else 1 / (1 + L)) > lim[6 * k]
                ours = np.zeros(m.size, bool)
                for a, c in zip(lo[j], hi[j], strict=True):
                    if not np.isnan(a):
                        ours |= (m > a) & (m < c)
                edges = np.r_[lo[j], hi[j]]
                edges = edges[np.isfinite(edges)]
                near = np.min(np.abs(m[:, None] - edges[None, :]), axis=1) if edges.size else np.inf
                assert np.all((bad == ours) | (near < 0.06)), (kind, w, ph[j])


def test_qftex11_published_design_checked_on_the_measured_frequencies(ex11):
    """verify checks a measured plant at its own frequencies and says it could not analyse stability; the
    demo's controller, checked so, exceeds |T| <= 2 near 505 Hz and |S| <= 0.1 at the top of the demo's check
    range, as the brute-force computation on the measured response finds."""
    pb = ex11
    G, P = pb.published["G"], pb.published["P"]
    full = qft.plant_set([P], P.omega)
    v = qft.verify(full, G, specs=pb.specs)
    assert not v.stability_checked and "stability not analysed" in v.verdict
    wl = np.asarray(P.omega)
    L = np.asarray(P.frdata[0, 0]) * G(1j * wl)
    worst_t = (db(L / (1 + L)) - db(2.0)).max()
    band = pb.spec("sensitivity").applies(wl)
    worst_s = (db(1 / (1 + L[band])) - db(0.1)).max()
    assert v.worst("stability |T| (dB)")[0] == pytest.approx(worst_t, abs=1e-9)
    assert v.worst("sensitivity |S| (dB)")[0] == pytest.approx(worst_s, abs=1e-9)
    assert v.passed == bool(worst_t <= 0.01 and worst_s <= 0.01)
    with pytest.raises(ValueError, match="known only at its own frequencies"):
        full.response([1000.0])
    with pytest.raises(ValueError, match="time responses need rational plants"):
        qft.verify(full, G, specs=pb.specs, t=np.linspace(0, 1, 50))


# ----------------------------------------------------------------------------- general-form specifications (qftex8)


def test_a_general_spec_of_a_table_1_form_gives_the_same_bounds_and_checks():
    pb = qft.qftex1()
    W2 = pb.spec("sensitivity").weight
    gen = qft.Spec("general", W2, band=(0.0, 10.0),
                   coefficients=lambda P, w: (np.ones_like(P), np.zeros_like(P), np.ones_like(P), P))
    a = qft.spec_bound(pb.plants, gen, phase_step=5.0)
    b = qft.spec_bound(pb.plants, pb.spec("sensitivity"), phase_step=5.0)
    assert np.allclose(np.nan_to_num(a.forbidden, nan=7.0, posinf=9e9, neginf=-9e9),
                       np.nan_to_num(b.forbidden, nan=7.0, posinf=9e9, neginf=-9e9), atol=1e-9)
    G = pb.published["G"]
    va = qft.verify(pb.plants, G, specs=[gen], margins=False)
    vb = qft.verify(pb.plants, G, specs=[pb.spec("sensitivity")], margins=False)
    assert np.allclose(va.violations[gen.name], vb.violations["sensitivity |S| (dB)"], atol=1e-9)


def test_qftex8_general_bounds_published_check_and_automatic_design_against_brute_force():
    pb = qft.qftex8()
    k = pb.published["k"]
    bounds = qft.compute_bounds(pb.plants, pb.specs, phase_step=5.0)
    gen = next(p for p in bounds.parts if p.spec.kind == "general")
    W2 = pb.spec("general").weight
    P_nom = pb.plants.nominal
    m = np.linspace(-40, 80, 2401)
    for w in gen.omega:
        ph, lo, hi = gen.at(w)
        P = pb.plants.P[pb.plants.index(w)]
        for j in range(0, ph.size, 4):
            G = 10 ** (m / 20) * np.exp(1j * np.radians(ph[j])) / P_nom[pb.plants.index(w)]
            bad = db(1 / (1 + G[:, None] * P[None, :] * k[None, :])).max(axis=1) > db(W2(1j * w))
            ours = np.zeros(m.size, bool)
            for a, c in zip(lo[j], hi[j], strict=True):
                if not np.isnan(a):
                    ours |= (m > a) & (m < c)
            edges = np.r_[lo[j], hi[j]]
            edges = edges[np.isfinite(edges)]
            near = np.min(np.abs(m[:, None] - edges[None, :]), axis=1) if edges.size else np.inf
            assert np.all((bad == ours) | (near < 0.06)), (w, ph[j])
    # the published outer controller, checked by verify and by brute force
    G = pb.published["G"]
    v = qft.verify(pb.plants, G, specs=pb.specs)
    w = np.geomspace(1e-3, 10, 8000)
    P = np.column_stack([p(1j * w) for p in pb.plants.plants_tf])
    worst = (db(1 / (1 + P * k * G(1j * w)[:, None])) - db(W2(1j * w))[:, None]).max()
    assert v.worst(pb.spec("general").name)[0] == pytest.approx(worst, abs=0.01)
    # the design search honours the general spec: its success is verified, and an independent check agrees
    d = qft.design_controller(pb.plants, bounds, "zero-complex-pole", seed=0)
    assert d.success, d.message
    L = P * d.G(1j * w)[:, None]
    assert (db(1 / (1 + L * k)) - db(W2(1j * w))[:, None]).max() <= 0.01
    wt = np.geomspace(1e-3, 1e5, 20000)
    Lt = np.column_stack([p(1j * wt) for p in pb.plants.plants_tf]) * d.G(1j * wt)[:, None]
    assert db(Lt / (1 + Lt)).max() <= db(1.2) + 0.01
    assert d.cost_db <= db(G(1j * d.omega_hf))


def test_the_design_search_honours_disk_uncertainty():
    """qftex1's plants (12 of them) with a disk |Delta| <= 0.2 on the margins spec: the automatic design
    succeeds, and a brute-force check over each disk's edge agrees; the published controller, designed
    without the disk, does not meet it."""
    pb = qft.qftex1(n_edge=3)
    specs = [qft.Spec("stability", 1.2, radius=0.2), pb.specs[1], pb.specs[2]]
    bounds = qft.compute_bounds(pb.plants, specs, phase_step=2.0)
    d = qft.design_controller(pb.plants, bounds, "zero-complex-pole", seed=0, n_omega=12, phase_step=2.0)
    assert d.success, d.message
    w = np.geomspace(1e-2, 1e5, 3000)
    L = np.column_stack([p(1j * w) for p in pb.plants.plants_tf]) * d.G(1j * w)[:, None]
    L = L.ravel()
    assert np.all(np.abs(1 + L) > 0.2 * np.abs(L))
    worst = db(edge_max(lambda dl: L[:, None] * (1 + dl) / (1 + L[:, None] * (1 + dl)), np.full(L.size, 0.2)))
    assert worst.max() <= db(1.2) + 0.01
    v = qft.verify(pb.plants, pb.published["G"], specs=specs)
    assert not v.passed and v.worst("stability |T| (dB)")[0] > 1.0


def test_a_generic_bound_refuses_a_margin_that_is_not_a_number():
    tpl = qft.templates(lambda s, k: k / (s + 1.0), {"k": [1.0, 2.0]}, [1.0])
    with pytest.raises(ValueError, match="spec returned NaN at omega=1 rad/s"):
        qft.bound(tpl, lambda L, w: np.full(L.shape[:-1], np.nan))
