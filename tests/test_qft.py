"""Tests of mechrepro.qft against closed-form QFT geometry and direct closed-loop evaluation."""

import control
import matplotlib
import numpy as np
import pytest
from mechrepro import qft

matplotlib.use("Agg")

s = control.tf("s")
GAMMA = 1.3  # |T| <= 1.3 (about 2.28 dB)


def db(x):
    return 20 * np.log10(np.abs(x))


def mcircle_roots(phase_deg, gamma):
    """Positive m solving m^2 (1 - g^2) - 2 g^2 m cos(phi) - g^2 = 0 (|m e^jphi / (1 + m e^jphi)| = g)."""
    c = np.cos(np.radians(phase_deg))
    r = np.roots([1 - gamma**2, -2 * gamma**2 * c, -(gamma**2)])
    r = np.real(r[np.isreal(r) & (np.real(r) > 0)])
    return np.sort(db(r))


def servo(s, k, a):
    return k / (s * (s + a))


@pytest.fixture(scope="module")
def servo_case():
    """P = k/(s(s+a)), k, a in [1, 10]; stability and sensitivity bounds; a designed lead controller."""
    params = qft.grid(k=(1, 10, 4), a=(1, 10, 4), log=("k", "a"))
    omega = np.array([0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0])
    tpl = qft.templates(servo, params, omega, nominal=dict(k=1.0, a=1.0))
    stab = qft.stability_bound(tpl, GAMMA, phase_step=2.0)
    sens = qft.sensitivity_bound(tpl, lambda w: w / 1.0, omega=omega[:3], phase_step=2.0)  # |S| <= w (rad/s)
    bounds = qft.intersect(stab, sens)
    design = qft.design_controller(tpl, bounds, "lead", seed=1)
    return tpl, bounds, design


# ----------------------------------------------------------------------------- geometry


def test_mcircle_and_nichols_coordinates_closed_form():
    ph, mag = qft.mcircle(db(GAMMA), [-180.0, -150.0])
    for p in (-180.0, -150.0):
        lo, hi = mcircle_roots(p, GAMMA)
        got = np.sort(mag[ph == p])
        assert got == pytest.approx([lo, hi], abs=1e-9)
    ph, mag = qft.mcircle(-6.0, [-90.0])  # M < 1: one branch, m^2 = M^2 (1 + m^2) at cos = 0
    M = 10 ** (-6 / 20)
    assert mag[0] == pytest.approx(db(M / np.sqrt(1 - M**2)), abs=1e-9)
    phase, mag = qft.nichols_coordinates(np.exp(1j * np.radians([-170.0, -190.0, -260.0, -350.0, -400.0])) * 10)
    assert phase == pytest.approx([-170.0, -190.0, -260.0, -350.0, -400.0]) and mag == pytest.approx([20.0] * 5)


def test_single_plant_stability_bound_is_the_mcircle():
    tpl = qft.templates(lambda s, k: k / (s + 1.0), {"k": [2.0]}, [3.0])
    b = qft.stability_bound(tpl, GAMMA, mag_step=1.0)
    phase, lo, hi = b.at(3.0)
    checked = 0
    for p in (-180.0, -170.0, -150.0, -200.0, -215.0):
        i = int(np.argmin(abs(phase - p)))
        exact = mcircle_roots(phase[i], GAMMA)
        assert exact.size == 2
        assert lo[i, 0] == pytest.approx(exact[0], abs=1e-6)
        assert hi[i, 0] == pytest.approx(exact[1], abs=1e-6)
        checked += 1
    # far from the critical point nothing is forbidden
    assert np.all(np.isnan(lo[np.abs(phase + 180) > 80]))
    assert checked == 5


def test_single_plant_sensitivity_bound_is_the_circle_about_minus_one():
    tpl = qft.templates(lambda s, k: k / (s + 1.0), {"k": [1.0]}, [1.0])
    for delta in (0.5, 2.0):
        phase, lo, hi = qft.sensitivity_bound(tpl, delta).at(1.0)
        for p in (-180.0, -160.0, -120.0, -60.0):
            i = int(np.argmin(abs(phase - p)))
            c = np.cos(np.radians(phase[i]))
            disc = c * c - 1 + 1 / delta**2  # roots of m^2 + 2 m cos + 1 - 1/delta^2 = 0: |1 + L| = 1/delta
            if delta < 1:  # open bound: forbidden from -inf up to the single positive root
                assert lo[i, 0] == -np.inf
                assert hi[i, 0] == pytest.approx(db(-c + np.sqrt(disc)), abs=1e-6)
            elif disc > 0 and c < 0:
                assert lo[i, 0] == pytest.approx(db(-c - np.sqrt(disc)), abs=1e-6)
                assert hi[i, 0] == pytest.approx(db(-c + np.sqrt(disc)), abs=1e-6)
            else:
                assert np.all(np.isnan(lo[i]))


# ----------------------------------------------------------------------------- gain uncertainty k/s


def gain_template():
    k = np.geomspace(1.0, 10.0, 21)
    return qft.templates(lambda s, k: k / s, {"k": k}, [0.5, 2.0], nominal={"k": 1.0}), k


def test_gain_uncertainty_template_is_a_vertical_20_db_segment():
    tpl, k = gain_template()
    assert tpl.nominal_index == 0 and tpl.n_plants == 21
    spread = tpl.magnitude_db.max(axis=1) - tpl.magnitude_db.min(axis=1)
    assert spread == pytest.approx([20.0, 20.0], abs=1e-9)
    assert tpl.phase_deg == pytest.approx(np.full((2, 21), -90.0))


def test_gain_uncertainty_stability_bound_is_the_shifted_mcircle():
    tpl, _ = gain_template()
    phase, lo, hi = qft.stability_bound(tpl, GAMMA).at(0.5)
    i = int(np.argmin(abs(phase + 180)))
    m_lo, m_hi = mcircle_roots(-180.0, GAMMA)
    # L_i = L0 k_i/k_0 with k_i/k_0 in [1, 10]: L0 is forbidden when any k_i L0 is inside the M-circle
    assert lo[i, 0] == pytest.approx(m_lo - 20.0, abs=1e-6)
    assert hi[i, 0] == pytest.approx(m_hi, abs=1e-6)


def test_tracking_bound_spread_equals_the_allowed_spread_on_the_bound():
    tpl, k = gain_template()
    upper = 1.12 * np.ones(2)  # linear magnitudes of B_U and B_L at the two frequencies
    lower = np.array([0.8, 0.5])
    b = qft.tracking_bound(tpl, upper, lower)
    allowed = db(upper) - db(lower)
    for j, w in enumerate(tpl.omega):
        phase, lo, hi = b.at(w)
        for p in (-40.0, -100.0, -180.0, -250.0):
            i = int(np.argmin(abs(phase - p)))
            top = np.nanmax(hi[i])
            L = 10 ** (top / 20) * np.exp(1j * np.radians(phase[i])) * k  # nominal k0 = 1 on the bound
            T = db(L / (1 + L))
            assert T.max() - T.min() == pytest.approx(allowed[j], abs=1e-5)
            L_above = L * 10 ** (10 / 20)
            T = db(L_above / (1 + L_above))
            assert T.max() - T.min() < allowed[j]
            assert qft.bound_violation(qft.Bounds(b.omega[j:j + 1], b.phase, b.forbidden[j:j + 1]),
                                       [L_above[0]])[0] < 0


# ----------------------------------------------------------------------------- controller, prefilter, verification


def test_meets_bounds_good_controller_passes_scaled_down_fails_at_low_frequency(servo_case):
    tpl, bounds, design = servo_case
    G = design.G
    assert qft.meets_bounds(bounds, qft.nominal_loop(tpl, G, bounds.omega))
    v = qft.bound_violation(bounds, qft.nominal_loop(tpl, 0.05 * G, bounds.omega))
    assert v[0] > 0 and not qft.meets_bounds(bounds, qft.nominal_loop(tpl, 0.05 * G, bounds.omega))
    assert qft.bound_violation(bounds, tpl.plants_tf[tpl.nominal_index] * G) == pytest.approx(design.violations)


def test_design_controller_meets_specs_on_all_plants_and_is_deterministic(servo_case):
    tpl, bounds, design = servo_case
    assert design.success and design.stable and design.robustly_stable
    assert np.all(design.violations <= 0)
    assert "G(s)" in str(design)
    # independent check: every template plant directly in closed loop at the design frequencies
    w = bounds.omega
    L = servo(1j * w[:, None], tpl.cases["k"][None], tpl.cases["a"][None]) * design.G(1j * w)[:, None]
    assert np.max(np.abs(L / (1 + L))) <= GAMMA * 10 ** (0.02 / 20)  # 2-deg phase-grid interpolation tolerance
    assert np.all(np.abs(1 / (1 + L[:3])) <= w[:3, None] * 10 ** (0.02 / 20))
    # plants between the template points (a denser set) miss the specification by little: template discretisation
    dense = qft.grid(k=(1, 10, 9), a=(1, 10, 9), log=("k", "a"))
    L = servo(1j * w[:, None], dense["k"][None], dense["a"][None]) * design.G(1j * w)[:, None]
    assert np.max(np.abs(L / (1 + L))) <= GAMMA * 10 ** (0.5 / 20)
    for P in (servo(s, k, a) for k, a in zip(dense["k"], dense["a"], strict=True)):
        assert np.all(control.feedback(P * design.G).poles().real < 0)
    again = qft.design_controller(tpl, bounds, "lead", seed=1)
    assert again.gain == design.gain and np.array_equal(again.zeros, design.zeros)
    assert np.array_equal(again.poles, design.poles)


def test_design_controller_general_structure_with_integrator():
    params = qft.grid(k=(1, 10, 3), a=(1, 10, 3))
    omega = np.array([0.5, 1.0, 5.0, 20.0])
    tpl = qft.templates(servo, params, omega)
    bounds = qft.intersect(qft.stability_bound(tpl, GAMMA, phase_step=2.0),
                           qft.sensitivity_bound(tpl, 0.2, omega=[0.5], phase_step=2.0))
    d = qft.design_controller(tpl, bounds, (1, 2, 2), seed=0)
    assert d.success and d.G.den[0][0][-1] == 0  # an integrator
    assert qft.meets_bounds(bounds, qft.nominal_loop(tpl, d.G, bounds.omega))


@pytest.fixture(scope="module")
def tracking_case(servo_case):
    tpl, _, _ = servo_case
    upper = control.tf([1 / 3, 1], [1 / 4, 0.6, 1])  # (1 + s/3) / (s^2/4 + 0.6 s + 1)
    lower = 1 / ((1 + s) * (1 + s / 3) * (1 + s / 6))
    w_t = np.array([0.2, 0.5, 1.0, 2.0])
    b = qft.intersect(qft.stability_bound(tpl, GAMMA, phase_step=2.0),
                      qft.tracking_bound(tpl, upper, lower, omega=w_t, phase_step=2.0))
    design = qft.design_controller(tpl, b, (1, 2, 2), seed=0)
    pre = qft.design_prefilter(tpl, design.G, upper, lower, w_t)
    return tpl, upper, lower, w_t, design, pre


def test_design_prefilter_puts_all_plants_inside_the_tracking_envelope(tracking_case):
    tpl, upper, lower, w_t, design, pre = tracking_case
    assert design.success
    assert pre.success and pre.worst_margin >= 0 and pre.F.dcgain() == pytest.approx(1.0)
    T = np.column_stack([(P * design.G / (1 + P * design.G))(1j * w_t) for P in tpl.plants_tf])
    FT = db(pre.F(1j * w_t)[:, None] * T)
    assert np.all(FT <= db(upper(1j * w_t))[:, None] + 1e-9)
    assert np.all(FT >= db(lower(1j * w_t))[:, None] - 1e-9)
    first = qft.design_prefilter(tpl, design.G, upper, lower, w_t, structure="first-order")
    assert first.F.dcgain() == pytest.approx(1.0) and "a" in first.params


def test_verify_passes_good_design_and_detects_bad_controller(servo_case, tracking_case):
    tpl, upper, lower, w_t, design, pre = tracking_case
    w_dense = np.geomspace(0.05, 200, 300)
    good = qft.verify(tpl.plants_tf, design.G, pre.F, stability=GAMMA * 10 ** (1.0 / 20), upper=upper, lower=lower,
                      tracking_range=(0.2, 2.0), omega=w_dense, t=np.linspace(0, 15, 301), step_tolerance=0.1)
    table = good.table()
    assert good.passed, good.summary()
    assert list(table.index) == list(range(tpl.n_plants)) and table["passed"].all()
    assert np.all(np.isfinite(table["step envelope"]))
    bad = qft.verify(tpl.plants_tf, 20 / s, stability=GAMMA, omega=w_dense)  # type-2 loop without zero: unstable
    assert not bad.passed and not bad.stable.any()
    # a stable loop that violates the stability spec |T| <= 1.3 (too little phase margin)
    _, _, lead = servo_case
    weak = qft.verify(tpl.plants_tf, lead.G * 30, stability=GAMMA, omega=w_dense)
    assert not weak.passed and weak.violations["stability |T| (dB)"].max() > 0


def test_plot_nichols_draws_labelled_chart(servo_case):
    tpl, bounds, design = servo_case
    ax = qft.plot_nichols(tpl, bounds, controller=design.G)
    assert ax.get_xlabel() == "open-loop phase (deg)" and ax.get_ylabel() == "open-loop gain (dB)"
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "ω = 0.2 rad/s" in labels and any("nominal loop" in x for x in labels)


# ----------------------------------------------------------------------------- templates and validation


def test_templates_of_transfer_function_plants_equal_the_vectorised_ones():
    params = qft.grid(k=[1.0, 4.0], a=(1, 3, 2), vertices=True)
    assert len(params["k"]) == 4
    w = [0.3, 3.0]
    vec = qft.templates(servo, params, w, nominal=dict(k=2.0, a=2.0))
    tfp = qft.templates(lambda s, k, a: control.tf([k], [1, a, 0]), params, w)
    assert vec.n_plants == 5 and vec.nominal_index == 4  # the nominal case is appended
    assert np.allclose(vec.P[:, :4], tfp.P)
    assert len(vec.plants_tf) == 5 and np.allclose(vec.plants_tf[0](1j * 0.3), vec.P[0, 0])


def test_input_validation_names_the_problem():
    tpl = qft.templates(servo, {"k": [1.0, 2.0], "a": [1.0, 1.0]}, [1.0])
    with pytest.raises(ValueError, match="omega must be positive"):
        qft.templates(servo, {"k": [1.0], "a": [1.0]}, [1.0, -2.0])
    with pytest.raises(ValueError, match="equal lengths"):
        qft.templates(servo, {"k": [1.0, 2.0], "a": [1.0]}, [1.0])
    with pytest.raises(ValueError, match="0 plants"):
        qft.templates(servo, {"k": [], "a": []}, [1.0])
    with pytest.raises(ValueError, match="delta must be positive"):
        qft.stability_bound(tpl, 0.0)
    with pytest.raises(ValueError, match="delta must be positive"):
        qft.sensitivity_bound(tpl, -1.0)
    with pytest.raises(ValueError, match="upper must exceed lower"):
        qft.tracking_bound(tpl, 0.5, 1.0)
    with pytest.raises(ValueError, match="not a template frequency"):
        qft.stability_bound(tpl, 1.2, omega=[2.0])
    with pytest.raises(ValueError, match="phase_step"):
        qft.stability_bound(tpl, 1.2, phase_step=7.0)
    with pytest.raises(ValueError, match="structure"):
        qft.design_controller(tpl, qft.stability_bound(tpl, 1.2), "pid-magic")
    with pytest.raises(ValueError, match="0 plants"):
        qft.verify([], 1 / s)
    with pytest.raises(ValueError, match="range of k"):
        qft.grid(k=(10, 1, 3))
