"""Tests of mechrepro.signal.steps: step inputs and step-response measures, against python-control and closed forms."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from mechrepro import signal as sg
from mechrepro.signal import steps
from mechrepro.sweep import within_threshold


def test_reexported_from_signal():
    for name in steps.__all__:
        assert getattr(sg, name) is getattr(steps, name)


def test_step_and_filtered_step_inputs():
    t = np.array([0.0, 0.99, 1.0, 2.0])
    assert sg.step_input(t, t0=1.0, amplitude=4e3).tolist() == [0.0, 0.0, 4e3, 4e3]
    assert sg.step_input(0.5) == 1.0
    x = sg.filtered_step_input(np.array([2.0, 3.0, 3.0 + 0.05, 100.0]), t0=3.0, amplitude=5e-3, tau=0.05)
    assert x[0] == 0.0 and x[1] == 0.0
    assert x[2] == pytest.approx(5e-3 * (1 - math.exp(-1)))  # one time constant: 63.2 %
    assert x[3] == pytest.approx(5e-3)
    with pytest.raises(ValueError, match="tau"):
        sg.filtered_step_input(1.0, tau=0.0)
    with pytest.raises(ValueError, match="t"):
        sg.step_input([0.0, np.nan])


def test_scalar_inputs_equal_the_array_evaluation_and_are_still_checked():
    """A scalar time (as an ODE solver passes it) takes a fast path: the same values, bit for bit."""
    t = np.concatenate([np.linspace(2.9, 3.5, 601), [3.0, np.nextafter(3.0, 0.0)]])
    for f, kw in ((sg.step_input, dict(t0=3.0, amplitude=4e3)),
                  (sg.filtered_step_input, dict(t0=3.0, amplitude=5e-3, tau=0.05))):
        scalar = [f(float(x), **kw) for x in t] + [f(np.float64(x), **kw) for x in t]
        assert all(type(v) is float for v in scalar)
        assert scalar == f(t, **kw).tolist() * 2
    assert sg.step_input(1, t0=1, amplitude=2) == 2.0
    for bad in (dict(t=math.nan), dict(t=1.0, t0=math.inf), dict(t=1.0, amplitude=math.nan)):
        with pytest.raises(ValueError, match="must be finite"):
            sg.step_input(**bad)
    with pytest.raises(ValueError, match="tau"):
        sg.filtered_step_input(1.0, tau=-1.0)


def test_step_metrics_matches_control_step_info():
    sys2 = control.tf([4.0], [1.0, 1.2, 4.0])
    t = np.linspace(0, 15, 15001)
    y = np.asarray(control.step_response(sys2, t).outputs).ravel()
    info = control.step_info(y, t, yfinal=1.0, SettlingTimeThreshold=0.01)
    m = sg.step_metrics(t, y, t0=0.0, final=1.0, initial=0.0)
    assert m["overshoot"] == pytest.approx(info["Overshoot"], rel=1e-12)
    assert m["settling_time"] == pytest.approx(info["SettlingTime"], rel=1e-12)
    # shifted in time and offset: same numbers
    m2 = sg.step_metrics(t + 2.0, 500 + 1000 * y, t0=2.0, final=1500.0)
    assert m2["overshoot"] == pytest.approx(m["overshoot"], rel=1e-9)
    assert m2["settling_time"] == pytest.approx(m["settling_time"], rel=1e-9)
    # a downward step mirrors an upward one
    m3 = sg.step_metrics(t, -y, t0=0.0, final=-1.0, initial=0.0)
    assert m3["overshoot"] == pytest.approx(m["overshoot"], rel=1e-12)
    # analytic overshoot of a second-order system
    z = 0.3
    assert m["overshoot"] == pytest.approx(100 * math.exp(-math.pi * z / math.sqrt(1 - z * z)), rel=1e-3)


def test_step_metrics_first_order_settling_is_tau_ln_100():
    tau = 0.05
    t = np.linspace(0, 1, 200001)
    m = sg.step_metrics(t, 1 - np.exp(-t / tau), t0=0.0, final=1.0)
    assert m["overshoot"] == 0.0
    assert m["settling_time"] == pytest.approx(tau * math.log(100), abs=1e-5)


def test_step_metrics_refuses_what_step_info_cannot_measure():
    t = np.linspace(0, 1, 11)
    with pytest.raises(ValueError, match="90 %"):
        sg.step_metrics(t, 0.5 * t, t0=0.0, final=1.0)
    with pytest.raises(ValueError, match="differ"):
        sg.step_metrics(t, t, t0=0.0, final=0.0)
    with pytest.raises(ValueError, match="after the last"):
        sg.step_metrics(t, t, t0=2.0, final=1.0)
    with pytest.raises(ValueError, match="same length"):
        sg.step_metrics(t, t[:-1], t0=0.0, final=1.0)
    # never settles inside the samples: NaN, not an error
    assert math.isnan(sg.step_metrics(t, np.where(t > 0.5, 1.2, 0.0), t0=0.0, final=1.0)["settling_time"])


def test_max_step_difference_of_a_fast_extra_pole():
    g = control.tf([1.0], [1.0, 1.0])
    t = np.linspace(0, 8, 8001)
    fast = g * control.tf([1.0], [0.01, 1.0])
    d = sg.max_step_difference(g, fast, t)
    # exact difference of 1 - e^-t and the two-pole response: about the extra time constant
    assert d == pytest.approx(0.01, rel=0.1)
    assert sg.max_step_difference(g, g, t) == 0.0
    assert sg.step_responses_agree(g, fast, t=t, threshold=0.02)
    assert not sg.step_responses_agree(g, fast, t=t, threshold=0.005)
    with pytest.raises(ValueError, match="DC gain"):
        sg.max_step_difference(control.tf([1.0, 0.0], [1.0, 1.0]), g, t)
    with pytest.raises(ValueError, match="starting at 0"):
        sg.max_step_difference(g, g, t + 1.0)


def test_max_bode_difference_detects_gain_and_delay():
    g = control.tf([1.0], [1.0, 1.0])
    db, deg = sg.max_bode_difference(g, 2 * g, [0.1, 1.0, 10.0])
    assert db == pytest.approx(20 * math.log10(2)) and deg == pytest.approx(0.0, abs=1e-12)
    db, deg = sg.max_bode_difference(g, -g, [1.0])
    assert deg == pytest.approx(180.0)
    # a first-order lag against a pure gain: 3.01 dB and 45 deg at the corner
    db, deg = sg.max_bode_difference(g, control.tf([1.0], [1.0]), [1.0])
    assert db == pytest.approx(10 * math.log10(2)) and deg == pytest.approx(45.0)


def test_step_info_table_is_step_info():
    g = control.tf([4.0], [1.0, 1.2, 4.0])
    t = np.linspace(0, 15, 3001)
    table = sg.step_info_table({"g": g}, t=t, threshold=0.01)
    info = control.step_info(g, T=t, SettlingTimeThreshold=0.01)
    for col in ("Overshoot", "SettlingTime", "RiseTime", "Peak"):
        assert table.loc["g", col] == pytest.approx(info[col])


def test_within_threshold_agrees_with_step_responses_agree():
    g = control.tf([1.0], [1.0, 1.0])
    t = np.linspace(0, 8, 2001)
    fast = g * control.tf([1.0], [0.01, 1.0])
    d = sg.max_step_difference(g, fast, t)
    for threshold in (0.5 * d, 2 * d):
        assert within_threshold([d], threshold=threshold) == sg.step_responses_agree(g, fast, t=t,
                                                                                        threshold=threshold)
    assert sg.step_responses_agree([g, g], [g, fast], t=t, threshold=2 * d)
    with pytest.raises(ValueError, match="pair"):
        sg.step_responses_agree([g], [g, g], t=t, threshold=0.1)
