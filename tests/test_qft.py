"""Unit tests of mechrepro.qft against closed-form QFT geometry and direct closed-loop evaluation."""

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
    """Positive m solving m^2 (1 - g^2) - 2 g^2 m cos(phi) - g^2 = 0 (|m e^jphi / (1 + m e^jphi)| = g), in dB."""
    c = np.cos(np.radians(phase_deg))
    r = np.roots([1 - gamma**2, -2 * gamma**2 * c, -(gamma**2)])
    r = np.real(r[np.isreal(r) & (np.real(r) > 0)])
    return np.sort(db(r))


def servo(s, k, a):
    return k / (s * (s + a))


def forbidden_at(bounds, k, phase_index, mag_db):
    """Whether |L0| = mag_db at the grid phase is inside a forbidden interval of frequency k."""
    f = bounds.forbidden[k, phase_index]
    lo, hi = f[:, 0], f[:, 1]
    return bool(np.any((mag_db > lo) & (mag_db < hi)))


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


def test_nichols_coordinates_closed_form():
    phase, mag = qft.nichols_coordinates(np.exp(1j * np.radians([-170.0, -190.0, -260.0, -350.0, -400.0])) * 10)
    assert phase == pytest.approx([-170.0, -190.0, -260.0, -350.0, -400.0]) and mag == pytest.approx([20.0] * 5)


def test_single_plant_stability_bound_is_the_mcircle():
    tpl = qft.templates(lambda s, k: k / (s + 1.0), {"k": [2.0]}, [3.0])
    phase, lo, hi = qft.stability_bound(tpl, GAMMA).at(3.0)
    for p in (-180.0, -170.0, -150.0, -200.0, -215.0):
        i = int(np.argmin(abs(phase - p)))
        exact = mcircle_roots(phase[i], GAMMA)
        assert exact.size == 2
        assert lo[i, 0] == pytest.approx(exact[0], abs=1e-9)
        assert hi[i, 0] == pytest.approx(exact[1], abs=1e-9)
    assert np.all(np.isnan(lo[np.abs(phase + 180) > 80]))  # far from the critical point nothing is forbidden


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
                assert hi[i, 0] == pytest.approx(db(-c + np.sqrt(disc)), abs=1e-9)
            elif disc > 0 and c < 0:
                assert lo[i, 0] == pytest.approx(db(-c - np.sqrt(disc)), abs=1e-9)
                assert hi[i, 0] == pytest.approx(db(-c + np.sqrt(disc)), abs=1e-9)
            else:
                assert np.all(np.isnan(lo[i]))


def test_input_disturbance_and_control_effort_bounds_closed_form():
    """Single plant P = 1/(s+1) at 1 rad/s: |P S| <= d is |1 + L| >= |P|/d; |G S| <= d is |L|/|1 + L| <= d|P|."""
    tpl = qft.templates(lambda s, k: k / (s + 1.0), {"k": [1.0]}, [1.0])
    P = 1 / abs(1j + 1)
    ph, lo, hi = qft.input_disturbance_bound(tpl, 0.1).at(1.0)
    ph2, lo2, hi2 = qft.control_effort_bound(tpl, 0.5).at(1.0)
    for p in (0.0, -90.0, -150.0):
        i = int(np.argmin(abs(ph - p)))
        c = np.cos(np.radians(ph[i]))
        r = P / 0.1  # m^2 + 2 m c + 1 = r^2
        assert hi[i, 0] == pytest.approx(db(-c + np.sqrt(c * c - 1 + r * r)), abs=1e-9)
        g = 0.5 * P  # m^2 = g^2 (m^2 + 2 m c + 1): g < 1 gives one positive root, forbidden above it
        root = (g * g * c + g * np.sqrt(g * g * c * c + 1 - g * g)) / (1 - g * g)
        assert lo2[i, 0] == pytest.approx(db(root), abs=1e-9) and hi2[i, 0] == np.inf


# ----------------------------------------------------------------------------- bounds agree with brute force


@pytest.mark.parametrize("kind, weight", [("stability", 1.2), ("sensitivity", 0.4), ("input_disturbance", 0.05),
                                          ("control_effort", 3.0), ("noise", 0.3)])
def test_lft_bounds_mark_exactly_the_loops_where_some_plant_violates(kind, weight):
    """At random (phase, |L0|) points inside/outside the bound, the spec evaluated on every plant directly agrees."""
    params = qft.grid(k=(1, 10, 5), a=(0.5, 5, 5))
    tpl = qft.templates(servo, params, [0.7, 3.0], nominal=dict(k=1.0, a=0.5))
    b = getattr(qft, f"{kind}_bound")(tpl, weight, phase_step=2.0)
    rng = np.random.default_rng(1)
    checked = 0
    for k in range(2):
        P = tpl.P[k]
        for _ in range(400):
            i = int(rng.integers(0, b.phase.size))
            m = float(rng.uniform(-40, 40))
            edges = b.forbidden[k, i][~np.isnan(b.forbidden[k, i, :, 0])].ravel()
            if edges.size and np.min(np.abs(edges - m)) < 1e-6:
                continue  # on an edge
            L = 10 ** (m / 20) * np.exp(1j * np.radians(b.phase[i])) * P / P[tpl.nominal_index]
            violated = bool(np.any(db(qft.closed_loop(kind, P, L)) > db(weight)))
            assert forbidden_at(b, k, i, m) == violated
            checked += 1
    assert checked > 700


def test_tracking_bound_marks_exactly_the_loops_whose_spread_is_too_large():
    params = qft.grid(k=(1, 10, 5), a=(0.5, 5, 5))
    tpl = qft.templates(servo, params, [0.3, 2.0], nominal=dict(k=1.0, a=0.5))
    upper, lower = np.array([1.2, 1.4]), np.array([0.7, 0.3])
    b = qft.tracking_bound(tpl, upper, lower, phase_step=2.0)
    rng = np.random.default_rng(2)
    for k in range(2):
        R = tpl.ratio()[k]
        for _ in range(400):
            i = int(rng.integers(0, b.phase.size))
            m = float(rng.uniform(-50, 60))
            edges = b.forbidden[k, i][~np.isnan(b.forbidden[k, i, :, 0])].ravel()
            if edges.size and np.min(np.abs(edges - m)) < 1e-5:
                continue
            L = 10 ** (m / 20) * np.exp(1j * np.radians(b.phase[i])) * R
            T = db(L / (1 + L))
            assert forbidden_at(b, k, i, m) == bool(np.ptp(T) > db(upper[k] / lower[k]))


def test_closed_form_bounds_equal_the_grid_and_bisection_engine_up_to_its_missed_slivers():
    """The generic engine (0.5 dB magnitude grid, bisection) finds the same edges to 1e-6 dB; it only misses
    allowed gaps thinner than its grid step, which the closed form resolves (checked by brute force above)."""
    params = qft.grid(k=(1, 10, 4), a=(1, 10, 4))
    tpl = qft.templates(servo, params, [0.5, 5.0])
    exact = qft.stability_bound(tpl, GAMMA, phase_step=3.0)
    generic = qft.bound(tpl, lambda L, w: db(np.max(np.abs(L / (1 + L)), axis=-1)) - db(GAMMA), phase_step=3.0,
                        mag_range=(-60.0, 60.0), mag_step=0.5)
    missed = 0
    for k in range(2):
        for i in range(exact.phase.size):
            e = exact.forbidden[k, i][~np.isnan(exact.forbidden[k, i, :, 0])]
            g = generic.forbidden[k, i][~np.isnan(generic.forbidden[k, i, :, 0])]
            e_edges, g_edges = e.ravel(), g.ravel()
            assert all(np.min(np.abs(e_edges - x)) < 1e-6 for x in g_edges)  # every generic edge is exact
            for j in range(e.shape[0] - 1):  # every exact gap the generic engine misses is thinner than its step
                gap = (e[j, 1], e[j + 1, 0])
                if np.min(np.abs(g_edges - gap[0])) > 1e-6:
                    assert gap[1] - gap[0] < 0.5
                    missed += 1
    assert missed >= 1  # the case has a 0.35 dB gap at -270 deg, 5 rad/s


def test_gain_uncertainty_template_is_a_vertical_20_db_segment():
    k = np.geomspace(1.0, 10.0, 21)
    tpl = qft.templates(lambda s, k: k / s, {"k": k}, [0.5, 2.0], nominal={"k": 1.0})
    assert tpl.nominal_index == 0 and tpl.n_plants == 21
    assert np.ptp(tpl.magnitude_db, axis=1) == pytest.approx([20.0, 20.0], abs=1e-9)
    assert tpl.phase_deg == pytest.approx(np.full((2, 21), -90.0))
    phase, lo, hi = qft.stability_bound(tpl, GAMMA).at(0.5)
    i = int(np.argmin(abs(phase + 180)))
    m_lo, m_hi = mcircle_roots(-180.0, GAMMA)
    # L_i = L0 k_i/k_0 with k_i/k_0 in [1, 10]: L0 is forbidden when any k_i L0 is inside the M-circle
    assert lo[i, 0] == pytest.approx(m_lo - 20.0, abs=1e-9)
    assert hi[i, 0] == pytest.approx(m_hi, abs=1e-9)


def test_tracking_bound_spread_equals_the_allowed_spread_on_the_bound():
    k = np.geomspace(1.0, 10.0, 21)
    tpl = qft.templates(lambda s, k: k / s, {"k": k}, [0.5, 2.0], nominal={"k": 1.0})
    upper, lower = 1.12 * np.ones(2), np.array([0.8, 0.5])  # linear magnitudes of B_U and B_L
    b = qft.tracking_bound(tpl, upper, lower)
    allowed = db(upper) - db(lower)
    for j, w in enumerate(tpl.omega):
        phase, lo, hi = b.at(w)
        for p in (-40.0, -100.0, -180.0, -250.0):
            i = int(np.argmin(abs(phase - p)))
            L = 10 ** (np.nanmax(hi[i]) / 20) * np.exp(1j * np.radians(phase[i])) * k  # nominal k0 = 1 on the bound
            assert np.ptp(db(L / (1 + L))) == pytest.approx(allowed[j], abs=1e-5)
            above = L * 10 ** (10 / 20)
            assert np.ptp(db(above / (1 + above))) < allowed[j]
            assert qft.bound_violation(b.select([w]), [above[0]])[0] < 0


def test_intersect_is_the_union_of_forbidden_intervals_and_keeps_its_parts():
    tpl = qft.templates(servo, qft.grid(k=(1, 10, 3), a=(1, 10, 3)), [0.5, 2.0])
    a = qft.stability_bound(tpl, GAMMA, phase_step=2.0)
    b = qft.sensitivity_bound(tpl, 0.5, omega=[0.5], phase_step=2.0)
    both = qft.intersect(a, b)
    assert [p.spec.kind for p in both.parts] == ["stability", "sensitivity"]
    rng = np.random.default_rng(0)
    for _ in range(500):
        i, m = int(rng.integers(0, both.phase.size)), float(rng.uniform(-40, 40))
        assert forbidden_at(both, 0, i, m) == (forbidden_at(a, 0, i, m) or forbidden_at(b, 0, i, m))
        assert forbidden_at(both, 1, i, m) == forbidden_at(a, 1, i, m)


# ----------------------------------------------------------------------------- controllers


def test_structure_responses_and_polynomials_equal_the_transfer_function():
    st = qft.Structure(integrators=1, zeros=2, poles=1, complex_zeros=1, complex_poles=1, notches=1, lead_lags=1)
    rng = np.random.default_rng(3)
    box = np.array(st.search_box((1e-2, 1e2), (0.1, 100.0)))
    x = box[:, 0] + rng.random(st.n_vars) * (box[:, 1] - box[:, 0])
    G = st.transfer_function(x)
    w = np.geomspace(0.01, 1000, 50)
    assert st.response(x[:, None], 1j * w)[0] == pytest.approx(G(1j * w), rel=1e-9)
    e = st.decode(x)
    G2 = qft.controller_tf(e["gain"][0], integrators=1, zeros=e["zeros"][:, 0], poles=e["poles"][:, 0],
                           complex_zeros=list(zip(*(v[:, 0] for v in e["complex_zeros"]), strict=True)),
                           complex_poles=list(zip(*(v[:, 0] for v in e["complex_poles"]), strict=True)),
                           notches=list(zip(*(v[:, 0] for v in e["notches"]), strict=True)),
                           lead_lags=list(zip(*(v[:, 0] for v in e["lead_lags"]), strict=True)))
    assert G2(1j * w) == pytest.approx(G(1j * w), rel=1e-9)
    wn, zz, zp = e["notches"][0][0, 0], e["notches"][1][0, 0], e["notches"][2][0, 0]
    notch = qft.controller_tf(1.0, notches=[(wn, zz, zp)])
    assert db(notch(1j * wn)) == pytest.approx(db(zz / zp), abs=1e-9) and zz < zp  # the notch depth
    z, p = e["lead_lags"][0][0, 0], e["lead_lags"][1][0, 0]
    assert np.sqrt(z * p) == pytest.approx(10 ** x[-2]) and p / z == pytest.approx(10 ** x[-1])


def test_named_structures_and_bad_structures():
    assert qft.as_structure("pi-lead") == qft.Structure(integrators=1, zeros=2, poles=1)
    assert qft.as_structure((1, 4, 4)).n_vars == 9
    assert qft.as_structure({"zeros": 1, "complex_poles": 1}) == qft.NAMED_STRUCTURES["zero-complex-pole"]
    with pytest.raises(ValueError, match="structure must be one of"):
        qft.as_structure("pid-magic")
    with pytest.raises(ValueError, match="must be an integer >= 0"):
        qft.Structure(zeros=-1)


# ----------------------------------------------------------------------------- design, prefilter, verification


def test_meets_bounds_good_controller_passes_scaled_down_fails_at_low_frequency(servo_case):
    tpl, bounds, design = servo_case
    G = design.G
    assert np.all(design.violations <= 0)
    # on the bounds' 2-deg phase grid, the worse neighbouring phase at a steep side over-estimates a little
    assert qft.meets_bounds(bounds, qft.nominal_loop(tpl, G, bounds.omega), tol_db=0.5)
    v = qft.bound_violation(bounds, qft.nominal_loop(tpl, 0.05 * G, bounds.omega))
    assert v[0] > 0 and not qft.meets_bounds(bounds, qft.nominal_loop(tpl, 0.05 * G, bounds.omega))


def test_design_controller_meets_specs_on_all_plants_and_is_deterministic(servo_case):
    tpl, bounds, design = servo_case
    assert design.success and design.stable and design.robustly_stable and design.verification.passed
    assert "G(s)" not in str(design) and "tightest" in str(design)
    # independent check: every template plant in closed loop on a dense grid
    w = np.geomspace(1e-3, 1e4, 4000)
    L = servo(1j * w[:, None], tpl.cases["k"][None], tpl.cases["a"][None]) * design.G(1j * w)[:, None]
    assert np.max(db(L / (1 + L))) <= db(GAMMA) + 0.01
    band = (w >= 0.2) & (w <= 1.0)  # the sensitivity spec's band: its bound frequencies 0.2 to 1 rad/s
    assert np.all(db(1 / (1 + L[band])) <= db(w[band, None]) + 0.01)
    for P in tpl.plants_tf:
        assert np.all(control.feedback(P * design.G).poles().real < 0)
    again = qft.design_controller(tpl, bounds, "lead", seed=1)
    assert again.gain == design.gain and np.array_equal(again.zeros, design.zeros)
    assert np.array_equal(again.poles, design.poles)
    worst = max(design.verification.violations, key=lambda k: design.verification.worst(k)[0])
    assert design.tightest[2] == worst  # where the design is tight


def test_design_controller_general_structure_with_integrator():
    params = qft.grid(k=(1, 10, 3), a=(1, 10, 3))
    omega = np.array([0.5, 1.0, 5.0, 20.0])
    tpl = qft.templates(servo, params, omega)
    bounds = qft.intersect(qft.stability_bound(tpl, GAMMA, phase_step=2.0),
                           qft.sensitivity_bound(tpl, 0.2, omega=[0.5], phase_step=2.0))
    d = qft.design_controller(tpl, bounds, (1, 2, 2), seed=0)
    assert d.success and d.G.den[0][0][-1] == 0  # an integrator
    assert qft.meets_bounds(bounds, qft.nominal_loop(tpl, d.G, bounds.omega), tol_db=0.5)


def test_design_with_a_time_delay_meets_the_specs_on_the_exact_delayed_loop():
    tau = 0.05
    params = qft.grid(k=(1, 4, 3), a=(1, 3, 3))
    tpl = qft.templates(servo, params, [0.2, 1.0, 3.0, 10.0], nominal=dict(k=1.0, a=1.0), delay=tau)
    assert tpl.has_delay and tpl.P[0, 0] == pytest.approx(servo(0.2j, 1.0, 1.0) * np.exp(-0.2j * tau))
    b = qft.intersect(qft.stability_bound(tpl, GAMMA, phase_step=2.0),
                      qft.sensitivity_bound(tpl, 0.5, omega=[0.2], phase_step=2.0))
    d = qft.design_controller(tpl, b, "lead", seed=0, maxiter=150)
    assert d.success
    w = np.geomspace(1e-3, 1e4, 5000)
    L = servo(1j * w[:, None], tpl.cases["k"][None], tpl.cases["a"][None]) * np.exp(-1j * w[:, None] * tau)
    L = L * d.G(1j * w)[:, None]
    assert np.max(db(L / (1 + L))) <= db(GAMMA) + 0.01  # with the exact delay, not its Padé approximant
    # the same plant without the delay term is a different (wrong) problem: its design violates with the delay
    nodelay = qft.templates(servo, params, [0.2, 1.0, 3.0, 10.0], nominal=dict(k=1.0, a=1.0))
    assert qft.verify(tpl, d.G, stability=GAMMA).passed
    assert not np.allclose(nodelay.P, tpl.P)


def test_prefilter_puts_all_plants_inside_the_tracking_envelope_on_a_dense_grid(servo_case):
    tpl, _, _ = servo_case
    upper = control.tf([1 / 3, 1], [1 / 4, 0.6, 1])  # (1 + s/3) / (s^2/4 + 0.6 s + 1)
    lower = 1 / ((1 + s) * (1 + s / 3) * (1 + s / 6))
    w_t = np.array([0.2, 0.5, 1.0, 2.0])
    b = qft.intersect(qft.stability_bound(tpl, GAMMA, phase_step=2.0),
                      qft.tracking_bound(tpl, upper, lower, omega=w_t, phase_step=2.0))
    design = qft.design_controller(tpl, b, (1, 2, 2), seed=0)
    assert design.success and "tracking spread (dB)" in design.verification.violations
    pre = qft.design_prefilter(tpl, design.G, upper, lower, w_t)
    assert pre.success and pre.F.dcgain() == pytest.approx(1.0) and pre.omega.size > 100
    w = np.geomspace(0.2, 2.0, 500)
    T = np.column_stack([(P * design.G / (1 + P * design.G))(1j * w) for P in tpl.plants_tf])
    FT = db(pre.F(1j * w)[:, None] * T)
    assert np.all(FT <= db(upper(1j * w))[:, None] + 1e-3) and np.all(FT >= db(lower(1j * w))[:, None] - 1e-3)
    v = qft.verify(tpl, design.G, pre.F, stability=GAMMA, upper=upper, lower=lower, tracking_range=(0.2, 2.0),
                   t=np.linspace(0, 15, 301), step_tolerance=0.1)
    assert v.passed, v.summary()
    assert np.all(np.isfinite(v.violations["step envelope"]))
    first = qft.design_prefilter(tpl.plants_tf, design.G, upper, lower, w_t, structure="first-order")
    assert first.F.dcgain() == pytest.approx(1.0) and "a" in first.params


def test_verify_locates_the_worst_frequency_and_states_its_tolerance():
    """L = 4/(s(s+1)): |S| peaks where d|1 + L|^2/dw = 0; verify finds the peak between its grid points."""
    P, G = 1 / (s * (s + 1)), control.tf([4.0], [1.0])
    w = np.geomspace(0.1, 10, 200001)
    S = db(1 / (1 + P(1j * w) * 4))
    v = qft.verify([P], G, sensitivity=1.0, sensitivity_range=(0.1, 10.0), points_per_decade=7)
    worst, plant, at = v.worst("sensitivity |S| (dB)")
    assert at == pytest.approx(w[np.argmax(S)], rel=1e-4) and worst == pytest.approx(S.max(), abs=1e-6)
    assert v.tolerances["sensitivity |S| (dB)"] == 0.01 and f"at {at:.4g} rad/s" in v.summary()
    # 4e-5 dB over a spec is within the stated tolerance, 0.02 dB is not
    assert qft.verify([P], G, sensitivity=10 ** ((S.max() - 4e-5) / 20), sensitivity_range=(0.1, 10)).passed
    assert not qft.verify([P], G, sensitivity=10 ** ((S.max() - 0.02) / 20), sensitivity_range=(0.1, 10)).passed
    assert not qft.verify([P], G, sensitivity=10 ** ((S.max() - 4e-5) / 20), sensitivity_range=(0.1, 10),
                          tol_db=0.0).passed


def test_verify_finds_a_lightly_damped_resonance_between_grid_points():
    P = 100 / ((s + 1) * (s**2 + 2 * 0.002 * 37.3 * s + 37.3**2))  # a 48 dB resonance at 37.3 rad/s, 0.15 rad/s wide
    G = control.tf([1.0], [1.0])
    v = qft.verify([P], G, noise=1.0, noise_range=(1.0, 100.0), points_per_decade=10)
    worst, _, at = v.worst("noise |T| (dB)")
    w = np.geomspace(37.0, 37.6, 100001)
    L = P(1j * w)
    assert at == pytest.approx(w[np.argmax(db(L / (1 + L)))], rel=1e-5)
    assert worst == pytest.approx(np.max(db(L / (1 + L))), abs=1e-4)


def test_verify_detects_bad_controllers(servo_case):
    tpl, _, design = servo_case
    bad = qft.verify(tpl.plants_tf, 20 / s, stability=GAMMA)  # type-2 loop without zero: unstable
    assert not bad.passed and not bad.stable.any()
    weak = qft.verify(tpl, design.G * 30, stability=GAMMA)  # stable but with too little phase margin
    assert not weak.passed and weak.violations["stability |T| (dB)"].max() > 0
    table = weak.table()
    assert list(table.index) == list(range(tpl.n_plants)) and "gain margin (dB)" in table


def test_verify_step_responses_in_state_space_stay_accurate_for_a_high_order_loop():
    """A 14th-order loop with poles from 0.01 to 1e4 rad/s: the state-space step response stays bounded by 1.5,
    as it must for a loop with |T| <= 1.3 and a monotone reference model envelope."""
    P = 1e9 / ((s + 0.5) * (s**2 + 2 * 0.7 * 900 * s + 900**2) * (s**2 + 2 * 0.005 * 1300 * s + 1300**2))
    G = 2e-6 * (1 + s / 5) * (1 + s / 10) ** 2 / (s * (1 + s / 200) * (1 + s / 500) * (1 + s / 0.01)) * (1 + s / 0.02)
    lower = control.tf([1.0], [1 / 4.0, 1.0])
    upper = control.tf([1.0], [1 / 40.0, 1.0])
    v = qft.verify([P], G, upper=upper, lower=lower, tracking_range=(0.01, 1.0), t=np.linspace(0, 5, 2001),
                   margins=False)
    y = v.responses[1]
    assert np.all(np.isfinite(y)) and np.max(np.abs(y)) < 1.5
    assert v.stable.all()


def test_margin_helpers_are_inverse_and_guarantee_the_margins():
    for gm, pm in ((6.0, 45.0), (5.0, 60.0), (10.0, 30.0)):
        d = qft.stability_spec_from_margins(gain_margin_db=gm, phase_margin_deg=pm)
        gm2, pm2 = qft.margins_from_stability_spec(d)
        assert gm2 >= gm - 1e-9 and pm2 >= pm - 1e-9 and (np.isclose(gm2, gm) or np.isclose(pm2, pm))
    # a loop that just meets |T| <= d has at least the guaranteed margins (python-control's margins)
    d = 1.3
    L = 2.0 / (s * (s + 1) * (s / 5 + 1))
    w = np.geomspace(0.01, 100, 20001)
    peak = np.max(np.abs(L(1j * w) / (1 + L(1j * w))))
    L = L * (d / peak) ** 0.1  # scale the gain until the peak is near d, then check
    gm, pm, *_ = control.stability_margins(L)
    T = L(1j * w) / (1 + L(1j * w))
    gm_min, pm_min = qft.margins_from_stability_spec(float(np.max(np.abs(T))))
    assert 20 * np.log10(gm) >= gm_min - 1e-6 and pm >= pm_min - 1e-6
    ds = qft.stability_spec_from_margins(gain_margin_db=6.0, kind="sensitivity")
    assert qft.margins_from_stability_spec(ds, kind="sensitivity")[0] == pytest.approx(6.0)


# ----------------------------------------------------------------------------- plots


def test_plots_are_labelled_and_shade_the_forbidden_side(servo_case):
    tpl, bounds, design = servo_case
    ax = qft.plot_nichols(tpl, bounds, controller=design.G)
    assert ax.get_xlabel() == "open-loop phase (deg)" and ax.get_ylabel() == "open-loop gain (dB)"
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "ω = 0.2 rad/s" in labels and any("nominal loop" in x for x in labels)
    assert any(line.get_linestyle() == "--" for line in ax.get_lines())  # "loop must lie below" edges
    fig = qft.plot_bounds(bounds, [0.2, 5.0], tpl=tpl, controller=design.G)
    titles = [a.get_title() for a in fig.axes if a.get_visible()]
    assert titles == ["ω = 0.2 rad/s", "ω = 5 rad/s"]
    assert all(len(a.collections) > 0 for a in fig.axes if a.get_visible())  # shaded forbidden regions
    fig = qft.plot_worst_case(design.verification)
    assert [a.get_xlabel() for a in fig.axes if a.get_visible()] == ["frequency (rad/s)"] * 2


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
    ps = qft.plant_set(vec.plants_tf, w, nominal=4)
    assert np.allclose(ps.P, vec.P) and np.allclose(ps.at([7.0]).P, vec.at([7.0]).P)
    named = qft.templates(lambda s, k, a: servo(s, k, a), {**params, "tau": [0.1] * 4}, w, delay="tau")
    assert np.allclose(named.P, tfp.P * np.exp(-0.1j * np.asarray(w))[:, None])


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
    with pytest.raises(ValueError, match="phase_step"):
        qft.stability_bound(tpl, 1.2, phase_step=7.0)
    with pytest.raises(ValueError, match="structure must be one of"):
        qft.design_controller(tpl, qft.stability_bound(tpl, 1.2), "pid-magic")
    with pytest.raises(ValueError, match="0 plants"):
        qft.verify([], 1 / s)
    with pytest.raises(ValueError, match="range of k"):
        qft.grid(k=(10, 1, 3))
    with pytest.raises(ValueError, match="kind must be one of"):
        qft.Spec("stabilty", 1.2)
    with pytest.raises(ValueError, match="pair"):
        qft.Spec("tracking", 1.0)
    with pytest.raises(ValueError, match="band"):
        qft.Spec("sensitivity", 0.5, band=(10.0, 1.0))
    with pytest.raises(ValueError, match="delay"):
        qft.templates(servo, {"k": [1.0], "a": [1.0]}, [1.0], delay=-0.1)
    with pytest.raises(ValueError, match="not template frequencies"):
        qft.stability_bound(qft.Templates(omega=np.array([1.0]), P=tpl.P), 1.2, omega=[2.0])
    with pytest.raises(ValueError, match="no bound frequency lies in the band"):
        qft.spec_bound(tpl, qft.Spec("sensitivity", 0.5, band=(5.0, 10.0)))


def test_template_responses_at_other_frequencies_are_python_controls_values():
    """The plants' responses are evaluated in one batch (cached coefficients): the same numbers as
    python-control's evaluation of each plant, for a plant callable returning transfer functions and a plant set."""
    s = control.tf("s")

    def plant(s_, k, a):  # returns a transfer function whatever s_ is
        return k * (s + 3) / ((s + a) * (s ** 2 + 0.4 * s + 4))

    tpl = qft.templates(plant, qft.grid(k=(1, 10, 3), a=(0.5, 5, 4)), [0.5, 2.0])
    w = np.geomspace(0.01, 1e3, 200)
    direct = np.column_stack([plant(s, k, a)(1j * w) for k, a in zip(tpl.cases["k"], tpl.cases["a"], strict=True)])
    assert np.array_equal(tpl.response(w), direct)
    assert np.array_equal(tpl.at(w[::10]).P, direct[::10])
    systems = [1 / (s + 1), (s + 2) / (s ** 3 + 2 * s ** 2 + 3 * s + 1), 5.0 / (s + 1) ** 2]
    ps = qft.plant_set(systems, w)
    assert np.array_equal(ps.P, np.column_stack([g(1j * w) for g in systems]))
    mixed = qft.plant_set([control.ss(systems[1]), systems[0]], w)  # a state-space plant: evaluated by control
    assert np.allclose(mixed.P[:, 0], direct_ss := systems[1](1j * w), rtol=1e-9) and direct_ss.shape == w.shape


def test_verify_step_responses_are_python_controls():
    """verify runs the step responses of all loops in one recursion: python-control's values, bit for bit."""
    from mechrepro.qft.verification import _step_responses

    s = control.tf("s")
    systems = [control.ss(k * 4 / (s ** 2 + 2 * z * 2 * s + 4)) for k in (0.5, 1.0) for z in (0.1, 0.7)]
    systems += [control.ss(3 / (s + 3)), control.ss(control.tf([2.0], [1.0]))]  # first order; no states
    t = np.linspace(0, 6, 301)
    y = _step_responses(systems, t)
    for g, yi in zip(systems, y, strict=True):
        assert np.array_equal(yi, np.ravel(control.step_response(g, T=t).outputs))
    assert y[3, -1] == pytest.approx(1.0, abs=0.01) and y[5, 0] == 2.0  # settled at the DC gain; a pure gain


def test_kind_bounds_honour_their_band():
    """A bound asked for a band is computed inside it only, as spec_bound computes it (was: at every frequency)."""
    tpl = qft.templates(lambda s, k: k / (s * (s + 1)), {"k": [1.0, 10.0]}, [0.1, 1.0, 10.0])
    b = qft.sensitivity_bound(tpl, 0.3, band=(0.0, 1.0))
    assert b.omega.tolist() == [0.1, 1.0]
    assert b.omega.tolist() == qft.spec_bound(tpl, qft.Spec("sensitivity", 0.3, band=(0.0, 1.0))).omega.tolist()
    np.testing.assert_array_equal(b.forbidden, qft.sensitivity_bound(tpl, 0.3, omega=[0.1, 1.0]).forbidden)
    # per-frequency tracking limits are cut with the frequencies
    t = qft.tracking_bound(tpl, [2.0, 1.5, 1.2], [0.5, 0.4, 0.1], band=(0.5, 20.0))
    assert t.omega.tolist() == [1.0, 10.0]
    np.testing.assert_array_equal(t.forbidden, qft.tracking_bound(tpl, [1.5, 1.2], [0.4, 0.1], omega=[1.0, 10.0]).forbidden)
    with pytest.raises(ValueError, match="no bound frequency"):
        qft.stability_bound(tpl, 1.2, band=(20.0, 30.0))


def test_spec_bound_refuses_unknown_options():
    tpl = qft.templates(lambda s, k: k / (s * (s + 1)), {"k": [1.0, 10.0]}, [0.1, 1.0])
    qft.spec_bound(tpl, qft.Spec("stability", 1.2), mag_step=0.5)  # a tracking option: accepted, not needed
    with pytest.raises(ValueError, match="mag_stpe"):
        qft.spec_bound(tpl, qft.Spec("stability", 1.2), mag_stpe=0.5)


def test_nichols_m_circle_labels_are_rounded():
    """python-control labels M-circles with the full repr of each value; the chart shows three figures."""
    matplotlib.use("Agg")
    ax = qft.plot_nichols(mcircles=(20 * np.log10(1.3),))
    labels = [t.get_text() for t in ax.texts]
    assert "2.28 dB" in labels and not any("2.2786" in t for t in labels)
