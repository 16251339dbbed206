"""Tests of mechrepro.hydraulics.valve (Ledezma Perez, De Pieri, De Negri, SV-JME 64 (2018) 10, 579-589).

The Appendix (Table 3) inputs are defined here, locally; published *results*
(Table 2) are not used as expected values: Eqs. (11)-(12) are checked as the
derivatives of the flow of Eqs. (2)-(5), by finite differences.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from mechrepro import hydraulics as h
from mechrepro.hydraulics._kernels import valve_flows as _valve_flows_scalar

P_S, P_T = 7e6, 0.0
K_VP, K_VINP, U_N = 3e-7, 2.405e-9, 10.0
W_NV, XI_V = 1099.0, 0.9
VALVE = h.Valve(k_vp=K_VP, k_vinp=K_VINP, omega_nv=W_NV, xi_v=XI_V, p_s=P_S, p_t=P_T, u_n=U_N)


def q_control(u, p_l, valve=VALVE):
    """Control flow (q_A + q_B)/2 of Eqs. (2)-(5) on the symmetric states p_A + p_B = p_S + p_T."""
    p_a = P_T + (P_S - P_T + p_l) / 2
    p_b = P_T + (P_S - P_T - p_l) / 2
    q_a, q_b = h.valve_flows(valve, u, p_a, p_b)
    return (np.asarray(q_a) + np.asarray(q_b)) / 2


def test_valve_flows_vectorised_matches_scalar_and_branches_join_at_null():
    rng = np.random.default_rng(1)
    u = rng.uniform(-10, 10, 200)
    pa, pb = rng.uniform(-1e6, 8e6, 200), rng.uniform(-1e6, 8e6, 200)
    qa, qb = h.valve_flows(VALVE, u, pa, pb)
    for i in range(0, 200, 17):
        sa, sb = _valve_flows_scalar(u[i], pa[i], pb[i], P_S, P_T, K_VP, K_VINP, U_N)
        assert qa[i] == pytest.approx(sa, rel=1e-12) and qb[i] == pytest.approx(sb, rel=1e-12)
    # Eqs. (2)-(3) and (4)-(5) agree at U = 0 (continuity of the flow in U)
    for p in (1e6, 3.5e6, 6e6):
        lo = h.valve_flows(VALVE, -1e-12, p, P_S - p)
        hi = h.valve_flows(VALVE, 0.0, p, P_S - p)
        assert lo == pytest.approx(hi, rel=1e-6, abs=1e-15)


def test_valve_flow_sign_convention_and_reversal():
    # positive spool: supply -> A (into chamber A), B -> tank (out of chamber B)
    qa, qb = h.valve_flows(VALVE, 5.0, 3e6, 3e6)
    assert qa > 0 and qb > 0
    qa, qb = h.valve_flows(VALVE, -5.0, 3e6, 3e6)
    assert qa < 0 and qb < 0
    # chamber A above supply: the signed square root reverses the flow (A -> supply), no NaN
    qa, _ = h.valve_flows(VALVE, 5.0, 8e6, 3e6)
    assert np.isfinite(qa) and qa < 0
    # chamber B below tank: flow from tank into B (q_B negative), finite
    _, qb = h.valve_flows(VALVE, 5.0, 3e6, -2e5)
    assert np.isfinite(qb) and qb < 0
    # fully open, p_A = p_T, p_B = p_S: the printed orifice law
    tight = h.Valve(k_vp=K_VP, k_vinp=0.0, omega_nv=W_NV, xi_v=XI_V, p_s=P_S)
    qa, _ = h.valve_flows(tight, 10.0, 0.0, P_S)
    assert qa == pytest.approx(K_VP * math.sqrt(P_S))


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(k_vp=-1.0), "k_vp"),
        (dict(k_vinp=-1e-9), "k_vinp"),
        (dict(u_n=0.0), "u_n"),
        (dict(p_s=0.0), "p_s"),
        (dict(p_s=float("nan")), "p_s"),
        (dict(xi_v="0.9x"), "xi_v"),
        (dict(omega_nv=[1.0, 2.0]), "omega_nv"),
    ],
)
def test_valve_validates_its_fields(kwargs, name):
    args = dict(k_vp=K_VP, k_vinp=K_VINP, omega_nv=W_NV, xi_v=XI_V, p_s=P_S)
    with pytest.raises(ValueError, match=name):
        h.Valve(**{**args, **kwargs})


def test_functions_validate_their_inputs():
    with pytest.raises(ValueError, match="p_a"):
        h.valve_flows(VALVE, 1.0, np.inf, 3e6)
    with pytest.raises(ValueError, match="Valve"):
        h.valve_flows({"k_vp": 3e-7}, 1.0, 3e6, 3e6)
    with pytest.raises(TypeError):
        h.flow_gain(VALVE, 1.0, 0.0, 7e6)  # no positional list of floats any more


def test_valve_tf_and_derivatives():
    g = h.valve_tf(VALVE)
    poles = np.sort_complex(g.poles())
    assert poles[0] == pytest.approx(complex(-XI_V * W_NV, -W_NV * math.sqrt(1 - XI_V**2)))
    assert float(g.dcgain()) == pytest.approx(1.0)
    # the derivative helper is Eq. (1) solved for the second derivative
    u_sp = 0.7
    du, dd = h.valve_derivatives(VALVE, 2.0, u_sp, 10.0)
    assert du == 10.0 and dd == pytest.approx(W_NV**2 * (2.0 - u_sp) - 2 * XI_V * W_NV * 10.0)


@pytest.mark.parametrize("u", [-10.0, -4.0, -0.5, 0.5, 3.0, 10.0])
@pytest.mark.parametrize("p_l", [-4e6, -1e6, 0.0, 2e6, 2 * P_S / 3])
def test_eq11_eq12_are_derivatives_of_the_control_flow(u, p_l):
    du, dp = 1e-4, 1e2
    k_qu_fd = (q_control(u + du, p_l) - q_control(u - du, p_l)) / (2 * du)
    k_c_fd = -(q_control(u, p_l + dp) - q_control(u, p_l - dp)) / (2 * dp)
    assert h.flow_gain(VALVE, u, p_l) == pytest.approx(k_qu_fd, rel=1e-6)
    assert h.flow_pressure_coefficient(VALVE, u, p_l) == pytest.approx(k_c_fd, rel=1e-5)


def test_null_point_coefficients():
    k_qu0, k_c0 = h.null_point_coefficients(VALVE)
    assert k_c0 == pytest.approx(K_VINP / math.sqrt(8) * 2 / math.sqrt(P_S - P_T))
    assert k_qu0 == pytest.approx(K_VP / U_N * math.sqrt((P_S - P_T) / 2))
    du, dp = 1e-6, 1e1
    assert k_qu0 == pytest.approx((q_control(du, 0.0) - q_control(-du, 0.0)) / (2 * du), rel=1e-6)
    assert k_c0 == pytest.approx(-(q_control(0.0, dp) - q_control(0.0, -dp)) / (2 * dp), rel=1e-6)
    # K_c at U = 0 does not depend on the sign convention and is the exact derivative for p_L != 0
    for p_l in (-3e6, 2e6):
        fd = -(q_control(0.0, p_l + dp) - q_control(0.0, p_l - dp)) / (2 * dp)
        assert h.flow_pressure_coefficient(VALVE, 0.0, p_l) == pytest.approx(fd, rel=1e-6)
    # Eq. (11) is largest without load and smaller at the maximum-power point
    assert h.flow_gain(VALVE, 1.0, 2 * P_S / 3) < k_qu0
    with pytest.raises(ValueError, match="p_l"):
        h.flow_gain(VALVE, 1.0, P_S)


def test_coefficient_ranges_bracket_every_operating_point():
    r = h.coefficient_ranges(VALVE)
    # at maximum power p_L = 2 p_S / 3 the flow gain is sqrt(1/3) of the no-load gain, whatever K_vp
    assert r["k_qu_min"] / r["k_qu_max"] == pytest.approx(math.sqrt(1 / 3), rel=1e-12)
    rng = np.random.default_rng(3)
    u, p_l = rng.uniform(0, U_N, 500), rng.uniform(0, 2 * P_S / 3, 500)
    k_c = h.flow_pressure_coefficient(VALVE, u, p_l)
    assert np.all(k_c >= r["k_c_min"] * (1 - 1e-12)) and np.all(k_c <= r["k_c_max"] * (1 + 1e-12))
    # the smallest K_c is the null point's, the largest at full opening and maximum power
    assert r["k_c_min"] == pytest.approx(h.null_point_coefficients(VALVE)[1])
    assert r["k_c_max"] == pytest.approx(h.flow_pressure_coefficient(VALVE, U_N, 2 * P_S / 3))
    # Eq. (11) solved for the load pressure
    assert h.load_pressure_for_flow_gain(VALVE, r["k_qu_min"]) == pytest.approx(2 * P_S / 3)
    with pytest.raises(ValueError, match="points"):
        h.coefficient_ranges(VALVE, points=1)


def test_steady_state_command_inverts_the_flow_balance():
    p_l = np.array([-3e6, -1e5, 0.0, 5e5, 4e6])
    u = h.steady_state_command(VALVE, p_l)
    assert np.allclose(q_control(u, p_l), 0.0, atol=1e-15)
    k_qu0, k_c0 = h.null_point_coefficients(VALVE)
    slope = h.steady_state_command(VALVE, 1.0)
    assert slope == pytest.approx(k_c0 / k_qu0, rel=1e-6)
