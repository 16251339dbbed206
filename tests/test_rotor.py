"""Tests of mechrepro.rotor: the repaired crack stiffness, the limits of the model, the integrator."""

import math

import numpy as np
import pytest
from mechrepro import rotor as rt


@pytest.mark.parametrize("alpha", [math.pi / 12, math.pi / 6, math.pi / 4])
def test_repaired_eq2_is_continuous_at_its_branch_points(alpha):
    for b in (math.pi / 2 - alpha, math.pi / 2 + alpha, 3 * math.pi / 2 - alpha, 3 * math.pi / 2 + alpha):
        left, right = rt.crack_stiffness(alpha, b - 1e-9), rt.crack_stiffness(alpha, b + 1e-9)
        assert left == pytest.approx(right, abs=1e-7)
    phi = np.linspace(-4 * math.pi, 4 * math.pi, 20001)
    k = rt.crack_stiffness(alpha, phi)
    assert np.max(np.abs(np.diff(k))) < 1e-3  # no jump anywhere (fine grid)
    assert np.allclose(rt.crack_stiffness(alpha, phi + 2 * math.pi), k)  # periodic


def test_eq2_as_extracted_would_jump():
    """With the extracted sin(4 pi) instead of sin(4 phi) the closing branch misses both neighbours."""
    a = math.pi / 6
    start, end = math.pi / 2 - a, math.pi / 2 + a
    assert abs(rt.closing_branch_as_extracted(a, start) - rt.crack_stiffness(a, start - 1e-9)) > 0.03
    assert rt.closing_branch_as_extracted(a, end) - 1.0 == pytest.approx(math.sin(4 * a) / (8 * math.pi))
    inside = np.linspace(start + 0.01, end - 0.01, 7)  # the two forms differ by (sin 4 phi) / (8 pi) inside
    diff = rt.closing_branch_as_extracted(a, inside) - rt.crack_stiffness(a, inside)
    assert np.allclose(diff, np.sin(4 * inside) / (8 * math.pi))


def test_no_crack_no_breathing_and_open_value_is_the_section_moment():
    assert np.allclose(rt.crack_stiffness(0.0, np.linspace(0, 7, 50)), 1.0)
    for a in (0.1, math.pi / 6, 1.0):
        kz_open, ke_open = rt.open_crack_stiffness(a)
        # Eq. (2)'s open value is the second moment of the cracked section about the axis parallel to the crack
        assert rt.crack_stiffness(a, 0.0) == pytest.approx(kz_open, rel=1e-9)
        assert 0 < kz_open < 1 and 0 < ke_open < 1 and ke_open > kz_open  # the crack weakens its own direction more
    assert rt.open_crack_stiffness(1e-6) == pytest.approx((1.0, 1.0), abs=1e-9)


def test_crack_depth_of_pi_over_6():
    assert rt.crack_depth_ratio(math.pi / 6) == pytest.approx((1 - math.sqrt(3) / 2) / 2)


def test_nonlinear_forces_derive_from_the_potential():
    b0, ec, es = 0.1, 0.2, 0.3
    potential = lambda x, y: ec * (x ** 3 + x * y ** 2) + es * (x ** 2 * y + y ** 3) + b0 * (x * x + y * y) ** 2 / 4  # noqa: E731
    x, y, h = 0.7, -0.4, 1e-6
    nx, ny = rt.nonlinear_forces(x, y, b0, ec, es)
    assert nx == pytest.approx((potential(x + h, y) - potential(x - h, y)) / (2 * h), rel=1e-6)
    assert ny == pytest.approx((potential(x, y + h) - potential(x, y - h)) / (2 * h), rel=1e-6)


@pytest.mark.parametrize("omega", [0.5, 0.9, 1.6])
def test_linear_uncracked_rotor_matches_the_unbalance_response(omega):
    r = rt.Rotor(alpha=0.0, beta0=0.0, eps_c=0.0, eps_s=0.0, damping=0.1, unbalance=0.1)
    resp = rt.simulate(r, rt.RunUp(lam=0.0, t_end=400.0, omega0=omega))
    period = 2 * math.pi / omega
    steady = (resp.t >= 300) & (resp.t < 300 + period * int(90 / period))  # whole periods
    amp = r.unbalance * omega ** 2 / math.sqrt((1 - omega ** 2) ** 2 + (r.damping * omega) ** 2)
    assert np.hypot(resp.x[steady] - 1.0, resp.y[steady]).mean() == pytest.approx(amp, rel=2e-3)  # circular whirl
    assert (resp.x[steady] - 1.0).mean() == pytest.approx(0.0, abs=1e-3)  # about the static deflection


def test_compiled_and_python_right_hand_sides_agree():
    from scipy.integrate import solve_ivp
    r = rt.Rotor()
    run = rt.RunUp(lam=0.01, t_end=30.0, omega0=0.2)
    ref = solve_ivp(rt.rhs_python, (0, 30), [1.0, 0.0, 0.0, 0.0], args=(r, run),
                    method="DOP853", rtol=1e-10, atol=1e-12, dense_output=True)
    fast = rt.simulate(r, run, dt=0.002, sample_every=50)
    assert np.allclose(fast.x, ref.sol(fast.t)[0], atol=1e-6) and np.allclose(fast.y, ref.sol(fast.t)[1], atol=1e-6)


def test_halving_the_step_changes_little():
    r = rt.Rotor()
    run = rt.RunUp(lam=0.01, t_end=150.0, omega0=0.2)
    a = rt.simulate(r, run, dt=0.02, sample_every=5)
    b = rt.simulate(r, run, dt=0.01, sample_every=10)
    assert np.max(np.abs(a.x - b.x)) < 1e-5 and np.max(np.abs(a.y - b.y)) < 1e-5


def test_opening_degree_vanishes_on_the_compression_side():
    r = rt.Rotor()
    resp = rt.simulate(r, rt.RunUp(lam=0.0, t_end=50.0, omega0=0.5))
    p = rt.opening_degree(resp, crack_depth=0.05, length=10.0)
    phi = np.mod(resp.breathing + math.pi, 2 * math.pi) - math.pi
    assert np.all(p[np.abs(phi) > math.pi / 2] == 0) and p.max() > 0 and np.all(p >= 0)


def test_bad_input():
    with pytest.raises(ValueError, match="half-angle"):
        rt.crack_stiffness(2.0, 0.0)
    with pytest.raises(ValueError, match="run-up rate"):
        rt.RunUp(lam=-0.01, t_end=10.0)
    with pytest.raises(ValueError, match="t_end"):
        rt.RunUp(lam=0.01, t_end=0.0)
    with pytest.raises(ValueError, match="k_eta"):
        rt.Rotor(k_eta="soft")
    with pytest.raises(ValueError, match="damping"):
        rt.Rotor(damping=-0.1)
    with pytest.raises(ValueError, match="state0"):
        rt.simulate(rt.Rotor(), rt.RunUp(lam=0.0, t_end=1.0), state0=[1.0, 0.0])


def test_adaptive_integrator_agrees_with_the_reference():
    from scipy.integrate import solve_ivp
    r = rt.Rotor()
    run = rt.RunUp(lam=0.01, t_end=200.0, omega0=0.2)
    ref = solve_ivp(rt.rhs_python, (0, 200), [1.0, 0.0, 0.0, 0.0], args=(r, run),
                    method="DOP853", rtol=1e-11, atol=1e-13, dense_output=True)
    fast = rt.simulate(r, run, dt=0.1, sample_every=1, rtol=1e-9)
    assert np.max(np.abs(fast.x - ref.sol(fast.t)[0])) < 1e-6
    tighter = rt.simulate(r, run, dt=0.1, sample_every=1, rtol=1e-10)
    assert np.max(np.abs(tighter.x - fast.x)) < 1e-6  # tightening the tolerance changes little


def test_critical_speed_of_a_midspan_disc():
    # 48 E I / L^3 at midspan and the disc mass: the textbook Jeffcott rotor
    rig = rt.Rig(shaft_diameter=0.01, shaft_length=0.5, disc_diameter=0.1, disc_thickness=0.02, modulus=206e9)
    f = rt.critical_speed(rig)
    k = 48 * 206e9 * math.pi * 0.01 ** 4 / 64 / 0.5 ** 3
    m = 7850 * math.pi * 0.1 ** 2 / 4 * 0.02
    assert f == pytest.approx(math.sqrt(k / m) / (2 * math.pi))
    # a clamped end stiffens the shaft (sqrt of the coefficient ratio); the shaft's own mass lowers it
    assert rt.critical_speed(rig, stiffness_coefficient=768 / 7) == pytest.approx(f * math.sqrt(768 / 7 / 48))
    assert rt.critical_speed(rig, shaft_mass_share=17 / 35) < f
    with pytest.raises(ValueError, match="shaft_length"):
        rt.Rig(shaft_length=0.0)


def test_static_deflection_balances_gravity():
    linear = rt.Rotor(beta0=0.0, eps_c=0.0, eps_s=0.0)
    assert rt.static_deflection(linear) == pytest.approx((1.0, 0.0))  # delta = m g / k is the length unit
    r = rt.Rotor(alpha=0.0, unbalance=0.0)
    x0, y0 = rt.static_deflection(r)
    assert y0 < 0  # eps_s x^2 pushes the shaft towards -y
    resp = rt.simulate(r, rt.RunUp(lam=0.0, t_end=20.0), state0="static")
    assert np.max(np.abs(resp.x - x0)) < 1e-9 and np.max(np.abs(resp.y - y0)) < 1e-9  # at rest it stays there


def test_opening_events_and_revolution_envelope():
    p = np.array([0, 0.1, 0.2, 0, 0, 0.3, 0, 0.1])
    assert list(rt.opening_events(p)) == [1, 5, 7]
    resp = rt.simulate(rt.Rotor(), rt.RunUp(lam=0.0, t_end=20 * math.pi, omega0=1.0))
    t0, peaks = rt.revolution_envelope(resp, resp.x)
    assert t0.size == 10 and np.all(np.diff(t0) == pytest.approx(2 * math.pi, abs=0.02))  # one per revolution


def test_claimed_opening_degree_maximum_converges():
    """Fig. 6's claimed quantity, the largest R cos(phi) of a run-up, moves far less than its printed
    precision (half a unit of 0.016 relative to 0.027, about 2 %) when the step is halved."""
    r = rt.Rotor()
    x0, y0 = rt.static_deflection(r)
    peaks = []
    for dt in (0.01, 0.005):
        resp = rt.simulate(r, rt.RunUp(lam=0.1, t_end=100.0), dt=dt, sample_every=int(round(0.01 / dt)),
                           state0=[x0, y0, 0, 0])
        peaks.append(rt.opening_degree(resp, 1.0, 1e9).max())
    assert abs(peaks[1] / peaks[0] - 1) < 1e-6


def test_printed_tangential_sign_only_matters_while_the_rate_acts():
    """The two signs of Eq. (4)'s tangential term differ by 2 e lambda cos(Phi) in y: nothing at constant speed."""
    steady = rt.RunUp(lam=0.0, t_end=60.0, omega0=0.7)
    a = rt.simulate(rt.Rotor(), steady)
    b = rt.simulate(rt.Rotor(tangential="printed"), steady)
    assert np.array_equal(a.y, b.y)
    ramp = rt.RunUp(lam=0.05, t_end=60.0, omega0=0.2)
    c, d = rt.simulate(rt.Rotor(), ramp), rt.simulate(rt.Rotor(tangential="printed"), ramp)
    assert 1e-4 < np.max(np.abs(c.y - d.y)) < 0.1


def test_rigid_k_eta_weakens_the_crack_direction_only():
    kz, ke = rt.Rotor(k_eta="rigid").stiffness_open()
    assert ke == 1.0 and kz == pytest.approx(rt.open_crack_stiffness(math.pi / 6)[0])


def test_response_frame_and_summary():
    resp = rt.simulate(rt.Rotor(alpha=0.0), rt.RunUp.to_speed(0.02, 2.0))
    frame = resp.to_frame()
    assert list(frame.columns) == ["t", "x", "y", "omega", "rotation", "breathing"] and len(frame) == resp.t.size
    s = resp.summary()
    assert s["omega_end"] == pytest.approx(2.0) and 0.9 < s["omega_at_max_radius"] < 1.6  # the main resonance


def test_crack_half_angle_inverts_the_depth_and_run_downs_are_run_ups_reversed():
    for alpha in (0.0, 0.3, math.pi / 6, 1.2):
        assert rt.crack_half_angle(rt.crack_depth_ratio(alpha)) == pytest.approx(alpha, abs=1e-12)
    with pytest.raises(ValueError, match="depth ratio"):
        rt.crack_half_angle(0.5)
    down = rt.RunUp.to_speed(-0.01, 0.5, omega0=2.0)
    assert down.t_end == pytest.approx(150.0) and down.speed(down.t_end) == pytest.approx(0.5)
    with pytest.raises(ValueError, match="below omega0"):
        rt.RunUp.to_speed(-0.01, 2.5, omega0=2.0)
    with pytest.raises(ValueError, match="reverse the rotation"):
        rt.RunUp(lam=-0.1, t_end=30.0, omega0=2.0)
    # the integrator takes the signed rate: the speed falls as omega0 + lam t
    resp = rt.simulate(rt.Rotor(), rt.RunUp(lam=-0.01, t_end=20.0, omega0=1.0))
    assert np.all(np.isfinite(resp.x)) and resp.omega[-1] == pytest.approx(0.8)
