"""Tests of the checks added for the review of paper 01: the pipe design over a plant set, the force-holding
operating point, the loop diagnosis of Sec. 5, the initial value of Eq. (17), Table 1's calibrated friction,
the joint search of Sec. 3.1.2 and the tracking limits of Sec. 4."""

from dataclasses import replace
from pathlib import Path

import control
import numpy as np
import pandas as pd
import pytest
from mechrepro import hydraulics as h
from mechrepro import signal as sg
from mechrepro.sweep import within_threshold_of

DATA = Path(__file__).resolve().parents[1] / "data" / "01-hydraulic-force-control"
TF = h.read_transfer_functions(DATA)
SPECS = h.qft_specs(TF, h.read_design_frequencies(DATA), delta1=1.3)
G36, F37 = TF["g_pipe"], TF["f_pipe"]
BOX = {"f_v": (100.0, 100.0, 3e4), "k_qu": (3.23e-5, 5.4e-5, 5.61e-5), "k_c": (6.42e-13, 6.42e-13, 7e-11),
       "k_h": (2.24e6, 2.24e6, 4.11e6), "omega_nv": (879.0, 1099.0, 1319.0), "xi_v": (0.72, 0.9, 1.08)}


@pytest.fixture(scope="module")
def pipes():
    return h.system_from_tables(DATA, line="pipe", k_s=2e7, f_v=100.0)


# --- design_margins ------------------------------------------------------------------------------------------

def test_design_margins_single_plant_matches_python_control(pipes):
    """One plant: |S| and |T| at the design frequencies against python-control's closed loops."""
    p = replace(pipes.linear_plant(), k_h=replace(pipes, line=None).stiffness())
    box = {n: (getattr(p, n),) * 3 for n in h.UNCERTAIN_PARAMETERS}
    out = h.design_margins(pipes, box, SPECS, controller=G36, prefilter=F37, stiffness="cylinder")
    L = h.open_loop_tf(p)[0] * G36
    S, T = control.feedback(1, L), control.feedback(L, 1)

    def mag(sys, w):
        return np.array([abs(complex(control.evalfr(sys, 1j * x))) for x in w])

    w2, w1 = SPECS.omega_disturbance, SPECS.omega
    sens = np.max(20 * np.log10(mag(S, w2) / mag(SPECS.delta2, w2)))
    stab = np.max(20 * np.log10(mag(T, w1) / SPECS.delta1))
    assert out["sensitivity"] == pytest.approx(sens, abs=1e-9)
    assert out["stability"] == pytest.approx(stab, abs=1e-9)
    assert out["stable"] is True


def test_design_margins_worsen_with_leakage(pipes):
    """More leakage (larger K_c) lowers the loop gain at low frequency: disturbance rejection gets worse."""
    worst = [h.design_margins(pipes, BOX, SPECS, controller=G36, prefilter=F37, k_c_max=k)["sensitivity"]
             for k in (6.42e-13, 2.5e-12, 1e-11, 7e-11)]
    assert np.all(np.diff(worst) > 0)
    assert worst[0] < -10 and worst[-1] > 10  # passes at the null point, fails by > 10 dB at Table 2's top


def test_design_margins_tolerance_is_a_threshold(pipes):
    out0 = h.design_margins(pipes, BOX, SPECS, controller=G36, prefilter=F37, k_c_max=2.5e-12)
    assert 0 < out0["worst"] < 1 and not out0["meets"]
    out1 = h.design_margins(pipes, BOX, SPECS, controller=G36, prefilter=F37, k_c_max=2.5e-12, tolerance=1.0)
    assert out1["meets"] and out1["worst"] == out0["worst"]


def test_design_margins_validation(pipes):
    with pytest.raises(ValueError, match="stiffness"):
        h.design_margins(pipes, BOX, SPECS, controller=G36, stiffness="hose")
    with pytest.raises(ValueError, match="k_c_max"):
        h.design_margins(pipes, BOX, SPECS, controller=G36, k_c_max=1e-14)
    with pytest.raises(ValueError, match="tolerance"):
        h.design_margins(pipes, BOX, SPECS, controller=G36, tolerance=-1.0)


def test_open_loop_coefficients_arrays_match_single_plants(pipes):
    p = pipes.linear_plant()
    k_c = np.array([6e-13, 1e-12, 5e-12])
    many = h.open_loop_coefficients(p, k_c=k_c)
    for i, k in enumerate(k_c):
        one = h.open_loop_coefficients(replace(p, k_c=float(k)))
        assert np.allclose([np.broadcast_to(a, k_c.shape)[i] for a in many.a], one.a, rtol=1e-14)
    with pytest.raises(ValueError, match="unknown"):
        h.open_loop_coefficients(p, k_x=[1.0])
    with pytest.raises(ValueError, match="k_h"):
        h.open_loop_coefficients(p, k_h=[0.0])


def test_table2_box_reads_every_parameter():
    box = h.table2_box(lambda cid: {"lo": 1.0, "nominal": 2.0, "hi": 3.0}[cid.rsplit(".", 1)[1]])
    assert set(box) == set(h.UNCERTAIN_PARAMETERS)
    with pytest.raises(ValueError, match="callable"):
        h.table2_box({"table2.fv.lo": 1.0})


# --- the force-holding point -----------------------------------------------------------------------------------

def test_holding_point_is_a_static_equilibrium(pipes):
    """At the holding command the valve delivers no flow to either chamber (piston at rest)."""
    out = h.holding_coefficients(pipes.valve, 9e3, pipes.cylinder.a_u)
    dp = pipes.valve.dp
    q_a, q_b = h.valve_flows(pipes.valve, out["u_sp"], (dp + out["p_l"]) / 2, (dp - out["p_l"]) / 2)
    assert abs(q_a) < 1e-12 and abs(q_b) < 1e-12
    assert out["k_c"] > h.null_point_coefficients(pipes.valve)[1]
    with pytest.raises(ValueError, match="a_u"):
        h.holding_coefficients(pipes.valve, 9e3, 0.0)


# --- loop diagnosis, Eq. (17) ---------------------------------------------------------------------------------

def test_loop_diagnosis_dipole(pipes):
    """A PI zero at -k_i/k_p, the slow closed-loop pole next to it, and F T close to F."""
    d = h.loop_diagnosis(pipes.linear_plant(), G36, F37)
    assert d["zero"] == pytest.approx(-0.002 / 0.0005)
    assert abs(d["slow_pole"] - d["zero"]) < 0.1 and d["dipole_residue"] < 0.05
    assert d["prefilter_damping"] == pytest.approx(1.0) and d["f_overshoot"] == 0.0
    # first-order model of Eq. (19): s^2 + (a + b k_p) s + b k_i
    p = pipes.linear_plant()
    b = p.k_qu * p.k_eq / p.a_u
    assert d["eq19_c"] == pytest.approx(b * 0.002) and d["eq19_b"] == pytest.approx(-p.hydraulic_pole + b * 5e-4)
    assert d["crossover"] == pytest.approx(b * 5e-4, rel=0.05)  # |L| ~ b k_p / w above the zero


def test_closed_loop_initial_value_is_the_load_stiffness(pipes):
    """The initial value of Eq. (17)'s disturbance path is K_S for any proper controller."""
    p = pipes.linear_plant()
    for g in (G36, control.tf([1e-4, 1e-3], [1e-3, 1.0])):
        assert h.output_impedance(p, controller=g)["initial_closed_loop"] == pytest.approx(-p.k_s, rel=1e-9)
    with pytest.raises(ValueError, match="proper"):
        h.output_impedance(p, controller=control.tf([1.0, 0.0, 0.0], [1.0, 1.0]))


# --- Table 1 ---------------------------------------------------------------------------------------------------

def test_calibrated_friction_hits_its_target_and_predicts_the_others():
    a = h.system_from_tables(DATA)
    p = replace(a, k_s=9.8e7).linear_plant(k_h=1.5e7)
    out = h.calibrated_mechanical_poles(p, [1.5e7, 1.5e6], real_part=-11.6, rounding=0.05, model="eq16")
    assert out["mech_re"][0] == pytest.approx(-11.6, abs=1e-9)
    assert out["f_v_range"][0] < out["f_v"] < out["f_v_range"][1]
    assert out["mech_re_bound"][0] == pytest.approx(0.05, rel=1e-6)
    assert out["mech_re"][1] > out["mech_re"][0]  # a softer oil spring: less friction-damping in the mode
    study = h.table1_study(p, 1.5e7, real_part=-11.6, real_part_rounding=0.05)
    assert list(study["rows"]) == ["1", "0.1", "0.01"] and study["structure"]["dominant"]


def test_table1_diagnosis_recovers_a_scaled_pole():
    p = replace(h.system_from_tables(DATA), k_s=9.8e7).linear_plant(k_h=1.5e7)
    d = h.table1_diagnosis(p, {"1": 1.5e7}, hydraulic={"1": 0.9 * p.hydraulic_pole}, mech_im={"1": (2930, 2940)})
    assert d["pole_factor"] == pytest.approx(0.9) and d["kc_needed"] == pytest.approx(0.9 * p.k_c)
    assert d["kh_im_lo"] < d["kh_im_hi"]


# --- Sec. 3.1.2 joint search -------------------------------------------------------------------------------------

def test_joint_search_finds_a_pair_that_exists():
    """Targets computed at a known point of the box are found again (distance within the tolerance)."""
    p = h.system_from_tables(DATA).linear_plant()
    e = h.reduced_model_error(p, k_h=5e6, w_max=3e3)
    out = h.reduced_model_joint_search(p, mag_db=e["mag_db"], phase_deg=e["phase_deg"],
                                       mag_tol=0.05 * e["mag_db"], phase_tol=0.05 * e["phase_deg"],
                                       box={"k_h": (1e6, 2e7), "w_max": (1e3, 1e4)})
    assert out["distance"] <= 1.0


# --- Sec. 4 tracking limits ------------------------------------------------------------------------------------

def test_tracking_limits_second_order_overshoot_is_the_textbook_one():
    lim = h.tracking_limits(TF, overshoot_max=1.0)
    z = lim["zeta_upper"]
    assert z == pytest.approx(73.6 / (2 * 46.0))
    textbook = 100 * np.exp(-np.pi * z / np.sqrt(1 - z * z))
    assert lim["info"].loc["tr_upper_2nd", "Overshoot"] == pytest.approx(textbook, rel=1e-3)
    assert lim["upper_overshoot_within"] == {"as printed": False, "its second-order part": False}
    assert 100 * np.exp(-np.pi * lim["zeta_for_overshoot"] / np.sqrt(1 - lim["zeta_for_overshoot"] ** 2)) \
        == pytest.approx(1.0)
    assert lim["lower_no_overshoot"]


def test_step_figure_changes_and_threshold_readings():
    info = pd.DataFrame({"Overshoot": [1.0, 1.5, 0.0, 0.2], "SettlingTime": [0.1, 0.11, 0.3, 0.3]},
                        index=["a", "a2", "b", "b2"])
    assert sg.step_figure_changes(info, "a", "a2") == pytest.approx({"Overshoot": 0.5, "SettlingTime": 0.1})
    assert sg.step_figure_changes(info, "b", "b2")["Overshoot"] == np.inf
    with pytest.raises(ValueError, match="row"):
        sg.step_figure_changes(info, "a", "c")
    table = {"x": [0.2], "y": [0.01]}
    assert within_threshold_of(table, reading="y", threshold=0.05) and not within_threshold_of(
        table, reading="x", threshold=0.05)
    with pytest.raises(ValueError, match="reading"):
        within_threshold_of(table, reading="z", threshold=0.1)


# --- Sec. 3.3 ---------------------------------------------------------------------------------------------------

def test_hose_size_gain_readings_and_inverse():
    chosen = h.next_hose_size(DATA, h.hose_diameter(1.6e-4, 2.0))
    assert float(chosen.inside_diameter_mm) == pytest.approx(12.7)
    with pytest.raises(ValueError, match="no hose size"):
        h.next_hose_size(DATA, 1.0)
    hoses = h.system_from_tables(DATA, k_s=2e7)
    kp = h.proportional_gain_readings({"a": hoses}, 2.24e6, tau_d=0.05, k_h_rounding=5e3)
    slope = (h.proportional_gain_for_stiffness(hoses, 2.25e6, tau_d=0.05)
             - h.proportional_gain_for_stiffness(hoses, 2.23e6, tau_d=0.05)) / 2e4
    assert kp["bounds"]["a"] == pytest.approx(abs(slope) * 5e3, rel=1e-3)
    inv = h.hose_inputs_for_stiffness(hoses, 2.24e6)
    again = replace(hoses, line=replace(hoses.line, eps=inv["eps_at_beta0"])).stiffness()
    assert again == pytest.approx(2.24e6, rel=1e-9)


# --- Fig. 8 scenario and study -----------------------------------------------------------------------------------

def test_scenario_from_appendix_and_study_inputs(pipes):
    sc = h.ForceStepScenario.from_appendix(h.read_appendix(DATA), step_force=1e3, t_start=1.9)
    assert sc.step_time == 2.0 and sc.disturbance_time == 3.0
    with pytest.raises(ValueError, match="appendix"):
        h.ForceStepScenario.from_appendix({"step_time": 2.0}, step_force=1e3)
    kw = dict(controller=G36, prefilter=F37, overshoot_max=1.0, settling_range=(0.1, 0.3), window=0.4)
    with pytest.raises(ValueError, match="x_p0"):
        h.step_response_study(pipes, sc, x_p0=0.3, **kw)
    base = h.step_response_study(pipes, sc, **kw)
    assert h.step_response_study(pipes, sc, delay=0.0, **kw) == base
    end = h.step_response_study(pipes, sc, x_p0=0.24, **kw)  # stiffer chambers near the stroke end
    assert end["settling_time"] != base["settling_time"]


def test_valve_inputs_span_the_printed_digit_and_table2():
    valve = h.system_from_tables(DATA, line="pipe", k_s=2e7, f_v=100.0).valve
    box = {"omega_nv": (0.8 * valve.omega_nv, valve.omega_nv, 1.2 * valve.omega_nv),
           "xi_v": (0.8 * valve.xi_v, valve.xi_v, 1.2 * valve.xi_v)}
    k_vp, w, xi = h.valve_inputs(valve, box)
    # every K_vp of the range prints as Table 3's one-digit value, and none outside it would
    assert f"{k_vp.low * (1 + 1e-9):.0e}" == f"{valve.k_vp:.0e}" == f"{k_vp.high * (1 - 1e-9):.0e}"
    assert k_vp.central == valve.k_vp and (w.low, w.high) == (box["omega_nv"][0], box["omega_nv"][2])
    assert xi.central == valve.xi_v
    with pytest.raises(ValueError, match="xi_v"):
        h.valve_inputs(valve, {"omega_nv": box["omega_nv"]})


def test_review_refusals_name_the_problem():
    pipes = h.system_from_tables(DATA, line="pipe", k_s=2e7, f_v=100.0)
    with pytest.raises(ValueError, match="k_qu"):
        h.load_pressure_for_flow_gain(pipes.valve, -3e-5)
    with pytest.raises(ValueError, match="crossover"):  # a loop far below 1 everywhere has no crossover
        h.loop_diagnosis(pipes.linear_plant(), control.tf([1e-9, 1e-9], [1.0, 0.0]))


def test_table1_common_friction_brackets_the_calibration():
    """The frictions whose Eq. (16) roots print as row 1 contain the calibrated one; the common interval of all
    rows lies inside each row's interval (made-up printed values: the roots at one friction, rounded)."""
    p = h.LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
                      xi_v=0.6)
    exact = h.table1_study(p, 1e7, real_part=-8.0)["poles"]["mech_re_16"].round(1).tolist()
    printed = {lab: (v, 0.05) for lab, v in zip(("1", "0.1", "0.01"), exact, strict=True)}
    t1 = h.table1_study(p, 1e7, real_part=exact[0], real_part_rounding=0.05, printed_real_parts=printed)
    lo, hi = t1["common_f_v"]
    assert lo <= hi
    for a, b in t1["f_v_per_row"].values():
        assert a <= lo <= hi <= b
    assert t1["f_v_per_row"]["1"][0] <= t1["calibration"]["eq16"]["f_v"] <= t1["f_v_per_row"]["1"][1]
    with pytest.raises(ValueError, match="lacks the rows"):
        h.table1_study(p, 1e7, real_part=-8.0, printed_real_parts={"1": (-8.0, 0.05)})


def test_reduced_model_gain_phase_ratio_is_of_order_one():
    """Eqs. (16) and (18) share their end gains and are minimum phase: magnitude and phase differences go
    together (Bode's gain-phase relation), whatever the stiffness."""
    p = h.LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
                      xi_v=0.6)
    for k_h in (1e6, 1e7):
        e = h.reduced_model_error(p, k_h=k_h, printed={"mag_db": 1.0, "mag_tol": 0.05, "phase_deg": 1e-3,
                                                        "phase_tol": 5e-4})
        assert 0.05 < e["np_per_rad"] < 20 and e["pair_within"] is False
    with pytest.raises(ValueError, match="printed lacks"):
        h.reduced_model_error(p, printed={"mag_db": 0.2})


def _fast_to(k):
    return control.tf([k], [1e-3, 1.0])


def test_step_response_tube_reading():
    """The tube test of Sec. 4: a response inside a wide tube leaves it by nothing; one below a lower limit that
    rises to twice the step leaves it by more than the step."""
    pipes = h.system_from_tables(DATA, line="pipe", k_s=2e7, f_v=100.0)
    sc = h.ForceStepScenario(step_force=4e3, step_time=2.0, t_start=1.5, t_end=3.0)
    common = dict(controller=control.tf([0.0005, 0.002], [1.0, 0.0]), prefilter=control.tf([484.0], [1.0, 44.0, 484.0]),
                  overshoot_max=1.0, settling_range=(0.1, 0.3), f_v=3e4, window=0.4)
    wide = h.step_response_study(pipes, sc, tube=(_fast_to(2.0), control.tf([0.0], [1.0])), reading="tube", **common)
    assert wide["tube_excess"] == 0.0 and wide["misses_specs"] is False  # all three start at 0
    high = h.step_response_study(pipes, sc, tube=(_fast_to(3.0), _fast_to(2.0)), reading="tube", **common)
    assert high["tube_excess"] > 100 and high["misses_specs"] is True  # at least the gap between 2 and 1
    lenient = h.step_response_study(pipes, sc, tube=(_fast_to(3.0), _fast_to(2.0)), reading="tube",
                                    tube_tolerance=250.0, **common)
    assert lenient["misses_specs"] is False
    with pytest.raises(ValueError, match="needs the tracking limits"):
        h.step_response_study(pipes, sc, reading="tube", **common)
