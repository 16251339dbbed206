"""Tests of mechrepro.cracked_rotor: the run-up analyses against textbook limits, the statements' plumbing."""

import math

import numpy as np
import pandas as pd
import pytest
from mechrepro import cracked_rotor as cr
from mechrepro import rotor as rt
from mechrepro.sweep import Choice, Uniform, central_readings, deciding_inputs, sweep_plans

LINEAR = rt.Rotor(alpha=0.0, beta0=0.0, eps_c=0.0, eps_s=0.0)


def test_order_track_of_a_slow_run_up_follows_the_steady_unbalance_response():
    """Away from resonance a slow run-up is quasi-steady: order 1 reads e w^2 / |1 - w^2 + j c w|."""
    tr = cr.order_tracks(LINEAR, rt.RunUp.to_speed(0.002, 2.6), bandwidth=0.01)
    for w in (0.5, 2.2):
        i = np.argmin(np.abs(tr["omega"] - w))
        steady = 0.1 * w * w / math.hypot(1 - w * w, 0.1 * w)
        assert tr[1.0][i] == pytest.approx(steady, rel=0.03)
        assert tr[2.0][i] < 1e-2 * tr[1.0][i]  # a linear healthy rotor has no super-harmonic (filter leakage only)


def test_the_crack_puts_energy_into_order_2_and_the_linear_healthy_rotor_has_none():
    run = rt.RunUp.to_speed(0.01, 2.5)
    healthy, cracked = cr.run_up_spectra(LINEAR, run), cr.run_up_spectra(replace_alpha(LINEAR), run)
    ratio = [s.band("hhms", "order", 2.0, 0.1) / s.band("hhms", "order", 1.0, 0.1) for s in (healthy, cracked)]
    assert ratio[0] < 1e-3 < ratio[1]
    frame = cracked.to_frame()
    assert list(frame.columns)[:2] == ["bin", "hhms_order"] and len(frame) == cr.ORDER_EDGES.size - 1


def replace_alpha(r, alpha=math.pi / 6):
    from dataclasses import replace
    return replace(r, alpha=alpha)


def test_openings_follow_the_revolutions_of_a_synchronous_whirl():
    """Below the resonance the whirl is synchronous: the crack opens once per revolution."""
    run = rt.RunUp(lam=0.002, t_end=300.0, omega0=0.2)
    rec = cr.opening_record(rt.Rotor(), run)
    revolutions = float(run.rotation(run.t_end) / (2 * math.pi))
    assert abs(rec.openings() - revolutions) <= 2
    assert rec.openings(level=0.99) < rec.openings() and rec.openings(level=2.0) == 0  # gravity: p ~ R_static
    assert rec.peak() == pytest.approx(rec.p_max, rel=1e-9)


def test_run_up_rate_effect_is_calibrated_on_fig_6a():
    out = cr.run_up_rate_effect(rotor=rt.Rotor(), pmax_a=0.027, span_a=1600.0, span_b=160.0, span_c=100.0)
    rec = cr.opening_record(rt.Rotor(), rt.RunUp(lam=0.001, t_end=1600.0))
    assert out["scale"] * rec.p_max == pytest.approx(0.027)
    assert out["pmax_c"] < out["pmax_b"] < 0.027  # a faster run-up passes the resonance with less build-up
    held = cr.run_up_rate_effect(rotor=rt.Rotor(), pmax_a=0.027, span_a=1600.0, span_b=160.0, span_c=100.0,
                                 scale_range=(0.001, out["scale"] / 2))
    assert held["scale_held"] == out["scale"] / 2 and held["pmax_c_held"] == pytest.approx(out["pmax_c"] / 2)


def test_crack_detection_thresholds_act_monotonically():
    kw = dict(rotor=rt.Rotor(), omega_end=2.2, samples_per_rev=24)
    low, high = cr.crack_detection(presence=0.001, **kw), cr.crack_detection(presence=0.5, **kw)
    assert low["share_hhms_cracked_slow_2"] == high["share_hhms_cracked_slow_2"]  # thresholds do not move the physics
    assert low["crack_super_appears"] and not high["crack_super_appears"]
    assert high["crack_sub_vanishes"] or not low["crack_sub_vanishes"]
    assert cr.crack_detection(alike=10.0, **kw)["wavelet_alike_slow"]
    with pytest.raises(ValueError, match="axis"):
        cr.crack_detection(axis="time", **kw)


def test_normalisation_of_the_marginal_spectrum_moves_only_the_comparisons_of_rates():
    """Eq. (11)'s time integral is the record average times the record's length: shares within one spectrum
    do not change, the comparison of a slow and a fast run-up does (the slow record is longer)."""
    kw = dict(rotor=rt.Rotor(), omega_end=2.2, samples_per_rev=24)
    avg, integral = cr.crack_detection(**kw), cr.crack_detection(normalisation="time integral", **kw)
    for k in ("share_hhms_cracked_slow_2", "share_hhms_healthy_fast_1/2", "contrast_slow", "alike_fast"):
        assert integral[k] == pytest.approx(avg[k])
    cases = cr.detection_spectra(**kw)
    slow, fast = cases[(0.01, "cracked")], cases[(0.1, "cracked")]
    assert slow.duration == pytest.approx(10 * fast.duration, rel=0.01)  # the same speeds, ten times slower
    assert integral["crack_main_reduced"]  # a record ten times shorter integrates to less
    with pytest.raises(ValueError, match="normalisation"):
        cr.crack_detection(normalisation="peak", **kw)


def test_crack_angle_readings_and_rig():
    one = cr.crack_angle_effect(rotor=rt.Rotor(), lam=0.05, reading="lower at pi/2 than at 0")
    assert one["reduces"] == (one["p_ratio_end"] < 1)
    with pytest.raises(ValueError, match="reading"):
        cr.crack_angle_effect(rotor=rt.Rotor(), reading="any")
    rig = cr.rig_covers_critical()
    assert rig["rpm_crit"] == pytest.approx(60 * rt.critical_speed(rt.Rig()))
    assert not cr.rig_covers_critical(rpm_high=600.0)["covers"]
    omega_n = 2 * math.pi * rig["f_crit"]  # 500 rpm/min in rad/s^2 over omega_n^2
    assert rig["lam"] == pytest.approx(500 * 2 * math.pi / 60 / 60 / omega_n ** 2)
    assert cr.rig_covers_critical(simulated_rates=(rig["lam"] / 2, 1.0))["rate_simulated"]
    with pytest.raises(ValueError, match="simulated_rates"):
        cr.rig_covers_critical(simulated_rates=(0.1, 0.001))


def test_sweep_plans_and_central_readings():
    table = pd.DataFrame([
        {"sweep": "a", "name": "x", "kind": "input", "low": 0, "high": 2, "central": 1, "log": "", "options": "",
         "why": "demo"},
        {"sweep": "a", "name": "t", "kind": "threshold", "low": 0.1, "high": 1, "central": "", "log": "true",
         "options": "", "why": "demo"},
        {"sweep": "a", "name": "m", "kind": "choice", "low": "", "high": "", "central": "", "log": "",
         "options": "u | v", "why": "demo"},
        {"sweep": "a", "name": "r", "kind": "reading", "low": "", "high": "", "central": "q", "log": "",
         "options": "p | q", "why": "demo"},
    ])
    plan = sweep_plans(table)["a"]
    assert [type(i) for i in plan.inputs] == [Uniform, Uniform, Choice, Choice] and plan.readings == ("r",)
    assert plan.inputs[1].threshold and plan.inputs[1].log and plan.inputs[3].central == "q"
    assert list(plan.table()["kind"]) == ["input", "threshold", "choice", "reading"]
    out = central_readings(lambda x, t, m, r: {"v": (x, m, r)}, plan)
    assert out == {"v": {"central": (1.0, "u", "q"), "r = p": (1.0, "u", "p")}}
    with pytest.raises(ValueError, match="kind"):
        sweep_plans(table.assign(kind="guess"))


def test_track_summary_and_longest_stretch():
    w = np.linspace(0.2, 2.5, 500)
    tracks = {"omega": w, 1.0: 1.0 / np.hypot(1 - w ** 2, 0.1 * w), 2.0: 0.2 * np.exp(-((w - 0.55) / 0.03) ** 2)}
    s = cr.track_summary(tracks)
    assert s["super_omega"] == pytest.approx(0.55, abs=0.01) and s["super_peak"] == pytest.approx(0.02, rel=0.05)
    t = np.arange(10.0)
    a = cr.OpeningRecord(t, np.array([0, 1, 1, 0, 1, 1, 1, 0, 0, 1.0]), t, t, 1.0, 1.0)
    b = cr.OpeningRecord(t, np.full(10, 0.5), t, t, 1.0, 1.0)
    assert cr.longest_stretch_above(a, b) == (4.0, 6.0)
    assert all(math.isnan(v) for v in cr.longest_stretch_above(b, b))


def test_deciding_inputs_finds_the_input_that_flips_a_predicate():
    from mechrepro.sweep import sweep
    res = sweep(_flip_demo, [Uniform("x", 0.0, 1.0, "decides"), Uniform("z", 0.0, 1.0, "irrelevant"),
                             Choice("c", ("a", "b"), "irrelevant")], samples=32, processes=1)
    table = deciding_inputs(res, "holds")
    assert table["input"][0] == "x" and table["spread"][0] > 0.9 and table["spread"].iloc[-1] < 0.3


def _flip_demo(x, z, c):
    return {"holds": x > 0.5}


def test_a_slow_run_down_of_the_linear_rotor_passes_the_resonance_as_a_slow_run_up_does():
    """Linear and healthy: passed slowly (lambda well below zeta^2), the whirl peaks near the steady resonance
    amplitude e/c = 1 both ways; passed fast, well below it."""
    down = cr.run_down_record(LINEAR, rt.RunUp.to_speed(-0.0005, 0.3, omega0=2.0))
    up = cr.opening_record(LINEAR, rt.RunUp.to_speed(0.0005, 2.0, omega0=0.3))
    assert down.r_static == pytest.approx(1.0) and down.r_max - down.r_static == pytest.approx(1.0, rel=0.05)
    assert down.r_max == pytest.approx(up.r_max, rel=0.03)
    fast = cr.run_down_record(LINEAR, rt.RunUp.to_speed(-0.1, 0.3, omega0=2.0))
    assert fast.r_max < down.r_max - 0.2
    with pytest.raises(ValueError, match="negative rate"):
        cr.run_down_record(LINEAR, rt.RunUp.to_speed(0.01, 2.0))


def test_run_down_rate_effect_readings():
    kw = dict(rotor=rt.Rotor(), lams=(0.01, 0.03, 0.1), omega_start=1.8)
    every, ends = (cr.run_down_rate_effect(**kw, reading=r) for r in ("falls at every step", "fastest below slowest"))
    assert every["reduces"] == (every["p_slow"] > every["p_mid"] > every["p_fast"])
    assert ends["reduces"] == (ends["p_fast"] < ends["p_slow"]) and every["p_fast"] == ends["p_fast"]
    with pytest.raises(ValueError, match="reading"):
        cr.run_down_rate_effect(**kw, reading="any")


def test_the_super_harmonic_of_the_hhms_grows_with_the_crack_depth():
    """A shallower crack weakens the shaft less: less order 2 in the slow run-up's HHMS, none without a crack."""
    out = cr.small_crack_detection(rotor=rt.Rotor(), small_alpha=rt.crack_half_angle(0.03))
    assert out["share_hhms_healthy_slow_2"] < out["small_share_hhms_cracked_slow_2"] < out["share_hhms_cracked_slow_2"]
    assert out["crack_detected"] == (out["crack_sub_appears"] or out["crack_super_appears"])


def test_the_vibration_amplitude_statement_uses_the_same_run_ups():
    one = cr.crack_angle_effect(rotor=rt.Rotor(), lam=0.05, reading="lower at pi/2 than at 0")
    assert one["amplitude_reduces"] == (one["r_ratio_end"] < 1)
    with pytest.raises(ValueError, match="quantity"):
        cr.crack_angle_profile(rotor=rt.Rotor(), quantity="x_max")


def _never(x, r):
    return {"never": False, "often": x > 0.2 or r == "b"}


def test_check_swept_searches_only_the_rows_that_no_point_reaches(tmp_path):
    from mechrepro.book.claims import Claims
    from mechrepro.book.evidence import Conventions
    from mechrepro.sweep import Choice

    csv = tmp_path / "claims.csv"
    csv.write_text("id,quantity,published,unit,source,tolerance,basis,expect,passage,note\n"
                   "a.never,never holds,true,-,Fig. 1,,reconstruction,discrepancy,f1,a robust disagreement\n"
                   "a.often,often holds,true,-,Fig. 1,,reconstruction,reproduce,f1,\n", encoding="utf-8")
    ins = (Uniform("x", 0.0, 1.0, "demo"), Choice("r", ("a", "b"), "demo", reading=True))
    res = cr.crossed_sweep(_never, ins, crossed=("r",), samples=8, processes=1)
    claims = Claims("demo", csv, None, conventions=Conventions())
    claims.check_swept(res, {"a.never": "never", "a.often": "often"}, in_process=("r",))  # as paper 03 does
    assert claims["a.never"].robustness.search is not None and claims["a.never"].status == "discrepancy"
    assert claims["a.often"].robustness.search is None and claims["a.often"].status == "reproduced"
    assert claims["a.often"].reading == "r = b" and claims["a.often"].share == 1.0  # every point, in one reading
