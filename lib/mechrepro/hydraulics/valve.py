"""The servovalve: dynamics (Eq. 1), orifice flows with internal leakage (Eqs. 2-5), linearised coefficients (Eqs. 10-12).

A :class:`Valve` holds the valve's coefficients and the supply it works
from; every function takes it first. Written by hand from the paper's
equations (no library models a servovalve); the transfer function is a
python-control object.

Signed square root: every ``sqrt(dp)`` of Eqs. (2)-(5) is evaluated as
``sign(dp) sqrt(|dp|)``, so that a pressure outside ``[p_T, p_S]`` reverses
the flow through that orifice instead of producing NaN (inside the range this
is the paper's equation exactly).

References
----------
Ledezma Perez, De Pieri, De Negri, "Force Control of Hydraulic Actuators using
Additional Hydraulic Compliance", SV-JME 64 (2018) 10, 579-589,
doi:10.5545/sv-jme.2018.5339, Eqs. (1)-(5), (10)-(12), Table 2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np

from ..validation import check_fields, finite, positive, scalar_or_array

__all__ = [
    "Valve",
    "coefficient_ranges",
    "flow_gain",
    "flow_pressure_coefficient",
    "holding_coefficients",
    "load_pressure_for_flow_gain",
    "null_point_coefficients",
    "steady_state_command",
    "valve_derivatives",
    "valve_flows",
    "valve_tf",
]


@dataclass(frozen=True)
class Valve:
    """A symmetric servovalve and the supply it works from (Table 3).

    Parameters
    ----------
    k_vp : float
        Partial flow coefficient ``K_vp`` [m^3/(s Pa^0.5)], > 0.
    k_vinp : float
        Internal partial leakage coefficient ``K_vinp`` [m^3/(s Pa^0.5)], >= 0.
    omega_nv : float
        Natural frequency of the valve dynamics, Eq. (1) [rad/s], > 0.
    xi_v : float
        Damping ratio of the valve dynamics, Eq. (1) [-], > 0.
    p_s : float
        Supply pressure ``p_S`` at port P [Pa].
    p_t : float
        Tank pressure ``p_T`` at port T [Pa], below ``p_s`` (default 0).
    u_n : float
        Nominal control signal ``U_Cn`` [V], > 0 (default 10 V: the signal range is +-10 V).

    Raises
    ------
    ValueError
        When a coefficient is not a positive (``k_vinp``: non-negative) number, a pressure is not finite, or
        ``p_s`` does not exceed ``p_t``.

    Examples
    --------
    A made-up valve:

    >>> v = Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6, p_t=1e5)
    >>> v.dp
    7900000.0
    """

    k_vp: float
    k_vinp: float
    omega_nv: float
    xi_v: float
    p_s: float
    p_t: float = 0.0
    u_n: float = 10.0

    def __post_init__(self):
        check_fields(self, positive_fields=("k_vp", "omega_nv", "xi_v", "u_n"), nonnegative_fields=("k_vinp",),
                     finite_fields=("p_s", "p_t"))
        if not self.p_s > self.p_t:
            raise ValueError(f"Valve.p_s must exceed p_t, got p_s={self.p_s!r}, p_t={self.p_t!r}")

    @property
    def dp(self) -> float:
        """Supply pressure difference ``p_S - p_T`` [Pa]."""
        return self.p_s - self.p_t


def _valve(valve) -> Valve:
    if not isinstance(valve, Valve):
        raise ValueError(f"valve must be a hydraulics.Valve, got {type(valve).__name__}")
    return valve


def _ssqrt(x):
    """Signed square root ``sign(x) sqrt(|x|)`` (the flow reverses with the pressure drop)."""
    return np.sign(x) * np.sqrt(np.abs(x))


def valve_flows(valve: Valve, u_sp, p_a, p_b):
    """Flow rates at the valve ports A and B, Eqs. (2)-(5).

    Parameters
    ----------
    valve : Valve
        The valve and its supply.
    u_sp : array_like
        Spool position as an equivalent voltage ``U_Csp`` [V].
    p_a, p_b : array_like
        Pressures in lines A and B [Pa].

    Returns
    -------
    q_a, q_b : float or numpy.ndarray
        ``q_vA`` [m^3/s], positive *into* chamber A, and ``q_vB`` [m^3/s],
        positive *out of* chamber B (the convention of Eqs. 6-7).

    Raises
    ------
    ValueError
        When ``valve`` is not a :class:`Valve` or an input is not finite.

    References
    ----------
    Eqs. (2)-(5) of Ledezma Perez et al. (2018).

    Examples
    --------
    Fully open with no leakage, at half the supply in both lines, each orifice passes
    ``K_vp sqrt(4e6 Pa)`` = 4e-4 m^3/s; at the null point the leakages cancel:

    >>> v = Valve(k_vp=2e-7, k_vinp=0.0, omega_nv=1000.0, xi_v=0.7, p_s=8e6)
    >>> q_a, q_b = valve_flows(v, 10.0, 4e6, 4e6)
    >>> round(q_a * 1e4, 6), round(q_b * 1e4, 6)
    (4.0, 4.0)
    >>> valve_flows(Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6), 0.0, 4e6, 4e6)
    (0.0, 0.0)
    """
    v = _valve(valve)
    u, pa, pb = finite("u_sp", u_sp), finite("p_a", p_a), finite("p_b", p_b)
    opening = v.k_vp * np.abs(u) / v.u_n + v.k_vinp
    pos = u >= 0
    q_a = np.where(pos, opening * _ssqrt(v.p_s - pa) - v.k_vinp * _ssqrt(pa - v.p_t),
                   -opening * _ssqrt(pa - v.p_t) + v.k_vinp * _ssqrt(v.p_s - pa))
    q_b = np.where(pos, opening * _ssqrt(pb - v.p_t) - v.k_vinp * _ssqrt(v.p_s - pb),
                   -opening * _ssqrt(v.p_s - pb) + v.k_vinp * _ssqrt(pb - v.p_t))
    return scalar_or_array(q_a), scalar_or_array(q_b)


def valve_tf(valve: Valve) -> control.TransferFunction:
    """Servovalve dynamics ``U_Csp(s)/U_C(s) = omega_nv^2 / (s^2 + 2 xi_v omega_nv s + omega_nv^2)``, Eq. (1).

    Parameters
    ----------
    valve : Valve
        Its ``omega_nv`` [rad/s] and ``xi_v`` [-] are used.

    Returns
    -------
    control.TransferFunction
        Unit DC gain [V/V].

    Raises
    ------
    ValueError
        When ``valve`` is not a :class:`Valve`.

    References
    ----------
    Eq. (1) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> import control
    >>> g = valve_tf(Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6))
    >>> float(g.dcgain()), [round(float(z), 6) for z in control.damp(g, doprint=False)[1]]
    (1.0, [0.7, 0.7])
    """
    v = _valve(valve)
    w = v.omega_nv
    return control.tf([w * w], [1.0, 2.0 * v.xi_v * w, w * w])


def valve_derivatives(valve: Valve, u_c, u_sp, du_sp):
    """Time derivatives ``(dU_Csp/dt, d2U_Csp/dt2)`` of the valve, Eq. (1) solved for the second derivative.

    Parameters
    ----------
    valve : Valve
        Its ``omega_nv`` [rad/s] and ``xi_v`` [-] are used.
    u_c : array_like
        Control signal ``U_C`` [V].
    u_sp, du_sp : array_like
        Spool voltage ``U_Csp`` [V] and its rate [V/s].

    Returns
    -------
    (float or ndarray, float or ndarray)
        ``dU_Csp/dt`` [V/s] and ``omega_nv^2 (U_C - U_Csp) - 2 xi_v omega_nv dU_Csp/dt`` [V/s^2].

    Raises
    ------
    ValueError
        When ``valve`` is not a :class:`Valve` or an input is not finite.

    References
    ----------
    Eq. (1) of Ledezma Perez et al. (2018).

    Examples
    --------
    At rest on the command nothing moves; a 1 V step accelerates the spool by ``omega_nv^2`` V/s^2:

    >>> v = Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6)
    >>> valve_derivatives(v, 1.0, 1.0, 0.0), valve_derivatives(v, 1.0, 0.0, 0.0)
    ((0.0, 0.0), (0.0, 1000000.0))
    """
    v = _valve(valve)
    u_c, u, du = finite("u_c", u_c), finite("u_sp", u_sp), finite("du_sp", du_sp)
    w = v.omega_nv
    dd = w * w * (u_c - u) - 2.0 * v.xi_v * w * du
    return scalar_or_array(du * 1.0), scalar_or_array(dd)


def _operating_point(valve, u_sp, p_l):
    v = _valve(valve)
    u, p_l = finite("u_sp", u_sp), finite("p_l", p_l)
    if np.any(np.abs(p_l) >= v.dp):
        raise ValueError(f"p_l must satisfy |p_l| < p_s - p_t = {v.dp!r}, got {p_l!r}")
    return v, u, p_l


def flow_gain(valve: Valve, u_sp, p_l):
    """Flow-voltage gain ``K_qUi`` [m^3/(s V)] at an operating point, Eq. (11).

    ``K_qUi = (K_vp/U_Cn) sqrt((p_S - p_T - sgn(U_Cspi) p_Li)/2)``.

    Parameters
    ----------
    valve : Valve
        The valve and its supply.
    u_sp : array_like
        Spool voltage ``U_Cspi`` of the operating point [V].
    p_l : array_like
        Load pressure ``p_Li = p_A - p_B`` [Pa], ``|p_l| < p_s - p_t``.

    Returns
    -------
    float or numpy.ndarray
        ``K_qUi`` [m^3/(s V)].

    Raises
    ------
    ValueError
        When ``valve`` is not a :class:`Valve`, an input is not finite, or ``|p_l| >= p_s - p_t``.

    Notes
    -----
    ``sgn(0) = 0``: at ``U_Cspi = 0`` the value is ``(K_vp/U_Cn) sqrt((p_S -
    p_T)/2)``, the exact derivative at the null point ``p_L = 0``. Eq. (11) is
    the derivative of the control flow ``(q_vA + q_vB)/2`` of Eqs. (2)-(5) on
    the symmetric steady states ``p_A + p_B = p_S + p_T`` (checked by the
    tests against finite differences).

    References
    ----------
    Eq. (11) of Ledezma Perez et al. (2018).

    Examples
    --------
    ``(2e-7/10) sqrt(8e6/2)`` at the null point; the gain falls as the load pressure rises:

    >>> v = Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6)
    >>> round(flow_gain(v, 0.0, 0.0) * 1e5, 6), round(flow_gain(v, 1.0, 4e6) * 1e5, 6)
    (4.0, 2.828427)
    """
    v, u, p_l = _operating_point(valve, u_sp, p_l)
    return scalar_or_array(v.k_vp / v.u_n * np.sqrt((v.dp - np.sign(u) * p_l) / 2.0))


def flow_pressure_coefficient(valve: Valve, u_sp, p_l):
    """Flow-pressure coefficient ``K_ci`` [m^3/(s Pa)] at an operating point, Eq. (12).

    ``K_ci = K_vp/sqrt(8) |U_Cspi|/U_Cn / sqrt(p_S - p_T - sgn p_Li)
    + K_vinp/sqrt(8) (1/sqrt(p_S - p_T - sgn p_Li) + 1/sqrt(p_S - p_T + sgn p_Li))``
    with ``sgn = sgn(U_Cspi)``.

    Parameters
    ----------
    valve : Valve
        The valve and its supply.
    u_sp : array_like
        Spool voltage of the operating point [V].
    p_l : array_like
        Load pressure [Pa], ``|p_l| < p_s - p_t``.

    Returns
    -------
    float or numpy.ndarray
        ``K_ci`` [m^3/(s Pa)].

    Raises
    ------
    ValueError
        When ``valve`` is not a :class:`Valve`, an input is not finite, or ``|p_l| >= p_s - p_t``.

    Notes
    -----
    At ``U_Cspi = 0`` the first term vanishes and the leakage bracket is
    symmetric in the sign, so ``sgn(0)`` does not matter; at the null point
    ``K_c0 = 2 K_vinp / sqrt(8 (p_S - p_T))``.

    References
    ----------
    Eq. (12) of Ledezma Perez et al. (2018).

    Examples
    --------
    ``2 K_vinp / sqrt(8 dp)`` = ``2e-9 / 8000`` at the null point:

    >>> v = Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6)
    >>> round(flow_pressure_coefficient(v, 0.0, 0.0) * 1e13, 6)
    2.5
    """
    v, u, p_l = _operating_point(valve, u_sp, p_l)
    sgn = np.where(u >= 0, 1.0, -1.0)
    minus = 1.0 / np.sqrt(v.dp - sgn * p_l)
    plus = 1.0 / np.sqrt(v.dp + sgn * p_l)
    k_c = v.k_vp / math.sqrt(8.0) * np.abs(u) / v.u_n * minus + v.k_vinp / math.sqrt(8.0) * (minus + plus)
    return scalar_or_array(k_c)


def null_point_coefficients(valve: Valve) -> tuple[float, float]:
    """``(K_qU0, K_c0)`` at the null point ``U_Csp = 0``, ``p_L = 0``, Eqs. (11)-(12).

    Parameters
    ----------
    valve : Valve
        The valve and its supply.

    Returns
    -------
    (float, float)
        ``K_qU0 = (K_vp/U_Cn) sqrt((p_S - p_T)/2)`` [m^3/(s V)] and
        ``K_c0 = 2 K_vinp / sqrt(8 (p_S - p_T))`` [m^3/(s Pa)].

    Raises
    ------
    ValueError
        When ``valve`` is not a :class:`Valve`.

    References
    ----------
    Eqs. (11)-(12) of Ledezma Perez et al. (2018), Sec. 2.3 (``i = 0``).

    Examples
    --------
    >>> null_point_coefficients(Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6))
    (4e-05, 2.5e-13)
    """
    return float(flow_gain(valve, 0.0, 0.0)), float(flow_pressure_coefficient(valve, 0.0, 0.0))


def coefficient_ranges(valve: Valve, *, p_l_max: float | None = None, points: int = 101) -> dict:
    """Ranges of the linearised coefficients over the operating region of Table 2.

    ``K_qU`` from Eq. (11) with no load (``p_L = 0``, its largest value) and at
    the load pressure of maximum power ``p_L = p_l_max`` (default ``2/3 (p_S -
    p_T)``, its smallest); ``K_c`` from Eq. (12) over a grid of spool voltages
    ``0..U_Cn`` and load pressures ``0..p_l_max``.

    Parameters
    ----------
    valve : Valve
        The valve and its supply.
    p_l_max : float, optional
        Largest load pressure of the operating region [Pa] (default: maximum power, ``2 (p_S - p_T)/3``).
    points : int
        Grid points per axis for the ``K_c`` search (>= 2).

    Returns
    -------
    dict
        ``k_qu_min``, ``k_qu_max`` [m^3/(s V)], ``k_c_min``, ``k_c_max`` [m^3/(s Pa)].

    Raises
    ------
    ValueError
        When ``valve`` is not a :class:`Valve`, ``p_l_max`` is not finite or ``|p_l_max| >= p_s - p_t``, or ``points`` is
        below 2.

    References
    ----------
    Eqs. (11)-(12) and Table 2 of Ledezma Perez et al. (2018).

    Examples
    --------
    At maximum power (``p_L = 2 dp/3``) Eq. (11) keeps ``sqrt(1/3)`` of the no-load gain, and the smallest
    ``K_c`` is the null point's leakage term:

    >>> r = coefficient_ranges(Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6))
    >>> round(r["k_qu_min"] / r["k_qu_max"], 4), r["k_c_min"]
    (0.5774, 2.5e-13)
    """
    v = _valve(valve)
    p_l_max = 2.0 * v.dp / 3.0 if p_l_max is None else float(finite("p_l_max", p_l_max))
    if int(points) < 2:
        raise ValueError(f"points must be >= 2, got {points!r}")
    u, p_l = np.meshgrid(np.linspace(0.0, v.u_n, int(points)), np.linspace(0.0, p_l_max, int(points)))
    k_c = flow_pressure_coefficient(v, u, p_l)
    return {"k_qu_min": float(flow_gain(v, 1.0, p_l_max)), "k_qu_max": float(flow_gain(v, 0.0, 0.0)),
            "k_c_min": float(np.min(k_c)), "k_c_max": float(np.max(k_c))}


def load_pressure_for_flow_gain(valve: Valve, k_qu):
    """The load pressure [Pa] at which Eq. (11) (``U_Csp > 0``) gives the flow gain ``k_qu`` [m^3/(s V)].

    ``p_L = p_S - p_T - 2 (k_qu U_Cn / K_vp)^2`` (Eq. 11 solved for ``p_L``).

    Parameters
    ----------
    valve : Valve
        The valve and its supply.
    k_qu : array_like
        Flow gain [m^3/(s V)], > 0.

    Returns
    -------
    float or numpy.ndarray
        ``p_L`` [Pa].

    Raises
    ------
    ValueError
        When ``valve`` is not a :class:`Valve` or ``k_qu`` is not finite and positive.

    References
    ----------
    Eq. (11) of Ledezma Perez et al. (2018).

    Examples
    --------
    The inverse of :func:`flow_gain`:

    >>> v = Valve(k_vp=2e-7, k_vinp=0.0, omega_nv=1000.0, xi_v=0.7, p_s=8e6)
    >>> round(load_pressure_for_flow_gain(v, flow_gain(v, 1.0, 2e6)) / 1e6, 9)
    2.0
    """
    v = _valve(valve)
    k_qu = positive("k_qu", k_qu)
    return scalar_or_array(v.dp - 2.0 * (k_qu * v.u_n / v.k_vp) ** 2)


def steady_state_command(valve: Valve, p_l):
    """Spool voltage [V] that holds a load pressure ``p_l`` [Pa] with the piston at rest (exact, Eqs. 2-5).

    With ``q_vA = q_vB = 0`` and the symmetric pressures ``p_A = p_T + (dp +
    p_L)/2``, ``p_B = p_T + (dp - p_L)/2`` (``dp = p_S - p_T``), Eqs. (2)-(5)
    give ``U = sgn(p_L) U_Cn K_vinp/K_vp (sqrt((dp + |p_L|)/(dp - |p_L|)) - 1)``.
    Its slope at ``p_L = 0`` is ``K_c0/K_qU0`` (Eqs. 11-12).

    Parameters
    ----------
    valve : Valve
        The valve and its supply.
    p_l : array_like
        Load pressure [Pa], ``|p_l| < p_s - p_t``.

    Returns
    -------
    float or numpy.ndarray
        ``U_Csp`` [V].

    Raises
    ------
    ValueError
        When ``valve`` is not a :class:`Valve`, an input is not finite, or ``|p_l| >= p_s - p_t``.

    References
    ----------
    Eqs. (2)-(5), (10)-(12) of Ledezma Perez et al. (2018).

    Examples
    --------
    At ``p_L = 0.6 dp`` the square root is ``sqrt(1.6/0.4)`` = 2, so ``U = U_Cn K_vinp/K_vp`` = 0.05 V:

    >>> v = Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6)
    >>> steady_state_command(v, 0.0), round(steady_state_command(v, 4.8e6), 12), round(steady_state_command(v, -4.8e6), 12)
    (0.0, 0.05, -0.05)
    """
    v, _, p_l = _operating_point(valve, 0.0, p_l)
    a = np.abs(p_l)
    return scalar_or_array(np.sign(p_l) * v.u_n * v.k_vinp / v.k_vp * (np.sqrt((v.dp + a) / (v.dp - a)) - 1.0))


def holding_coefficients(valve: Valve, force, a_u) -> dict:
    """Eqs. (11)-(12) where a force-controlled piston works: at rest, holding ``force`` against a fixed load.

    A piston pressing on a block barely moves, so the valve sits near the
    :func:`steady_state_command` of the load pressure ``p_L = force/A_u``;
    the linearised coefficients there bound the plant set of a force-holding
    task (Table 2's upper ``K_c`` needs full opening at maximum power, a
    large-flow point such a piston never reaches).

    Parameters
    ----------
    valve : Valve
        The valve and its supply.
    force : float
        Force held [N], ``|force| < A_u (p_S - p_T)``.
    a_u : float
        Useful piston area [m^2], > 0.

    Returns
    -------
    dict
        ``p_l`` [Pa], ``u_sp`` [V] (the holding command), ``k_qu`` [m^3/(s V)] (Eq. 11)
        and ``k_c`` [m^3/(s Pa)] (Eq. 12) at that point.

    Raises
    ------
    ValueError
        When ``a_u`` is not positive, ``force`` is not finite or ``|force/a_u| >= p_s - p_t``, or ``valve``
        is not a :class:`Valve`.

    References
    ----------
    Eqs. (2)-(5), (11), (12) and Table 2 of Ledezma Perez et al. (2018).

    Examples
    --------
    At no force the point is the null point:

    >>> v = Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6)
    >>> out = holding_coefficients(v, 0.0, 1e-3)
    >>> out["u_sp"], round(out["k_c"] / null_point_coefficients(v)[1], 12)
    (0.0, 1.0)

    Holding more force takes a larger opening and a larger ``K_c`` (4.8 kN on 1e-3 m^2 is ``p_L = 0.6 dp``):

    >>> out = holding_coefficients(v, 4.8e3, 1e-3)
    >>> round(out["u_sp"], 12), out["k_c"] > holding_coefficients(v, 2e3, 1e-3)["k_c"]
    (0.05, True)
    """
    a = float(finite("a_u", a_u))
    if not a > 0:
        raise ValueError(f"a_u must be positive, got {a_u!r}")
    p_l = float(finite("force", force)) / a
    u = float(steady_state_command(valve, p_l))
    return {"p_l": p_l, "u_sp": u, "k_qu": float(flow_gain(valve, u, p_l)),
            "k_c": float(flow_pressure_coefficient(valve, u, p_l))}
