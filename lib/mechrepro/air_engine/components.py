"""Components of a piston compressed-air engine (CAE): air power, kinematics, cam, flow.

Equation numbers are those of the four-valve CAE paper of SV-JME 64 (2018)
10. Pressures are absolute [Pa], temperatures [K], lengths [m] and angles
[rad] unless a name ends in ``_deg`` or says otherwise. Written by hand: the
formulas are textbook (Heywood, *Internal Combustion Engine Fundamentals*,
1988, ch. 2 and App. C; ISO 6358 for the flow through a restriction; Cai,
Kawashima and Kagawa, "Power assessment of flowing compressed air",
J. Fluids Eng. 128 (2006) 402-405, for air power) and no maintained package
offers them in this form.
"""

from __future__ import annotations

import math

import numpy as np

from ..validation import nonnegative, positive, scalar_or_array

__all__ = [
    "KAPPA_AIR", "P_ATM", "R_AIR", "air_power", "cam_lift", "clearance_volume", "critical_pressure_ratio",
    "cylinder_volume", "displacement_volume", "flow_function", "ideal_work", "kinetic_share", "mass_flow",
    "piston_displacement", "polydyne_coefficients", "polydyne_exponents", "polytropic_loss", "series_area",
    "valve_area",
]

R_AIR = 287.1  #: gas constant of air [J/(kg K)]
KAPPA_AIR = 1.4  #: ratio of specific heats of air [-]
P_ATM = 101325.0  #: standard atmosphere [Pa]


# -- air power, Eqs. (1)-(5) -----------------------------------------------------------------------------------------

def ideal_work(p_supply, volume_supply, p_ambient=P_ATM):
    """Maximum work of a volume of compressed air expanded isothermally to ambient, Eq. (1).

    Parameters
    ----------
    p_supply : float or array_like
        Absolute pressure of the air [Pa].
    volume_supply : float or array_like
        Its volume at ``p_supply`` [m^3].
    p_ambient : float
        Absolute ambient pressure [Pa].

    Returns
    -------
    float or numpy.ndarray
        ``p_s V_s ln(p_s / p_a)`` [J].

    Raises
    ------
    ValueError
        If a pressure or the volume is not finite and positive.

    References
    ----------
    Eq. (1) of the paper.

    Examples
    --------
    >>> round(ideal_work(1e6, 1e-3, 1e5), 1)  # one litre at 10 bar
    2302.6
    """
    ps, vs, pa = positive("p_supply", p_supply), positive("volume_supply", volume_supply), positive("p_ambient", p_ambient)
    return scalar_or_array(ps * vs * np.log(ps / pa))


def air_power(p_supply, volume_flow_ambient, p_ambient=P_ATM):
    """Air power of a stream, Eq. (2) (Eq. (5) with the exhaust pressure).

    Parameters
    ----------
    p_supply : float or array_like
        Absolute pressure of the stream [Pa].
    volume_flow_ambient : float or array_like
        Its volume flow at ambient pressure, ``G_a`` [m^3/s].
    p_ambient : float
        Absolute ambient pressure [Pa].

    Returns
    -------
    float or numpy.ndarray
        ``p_a G_a ln(p_s / p_a)`` [W].

    Raises
    ------
    ValueError
        If a pressure or the volume flow is not finite and positive.

    References
    ----------
    Eqs. (2) and (5) of the paper; Cai et al. (2006).

    Examples
    --------
    >>> round(air_power(1e6, 1e-3, 1e5), 1)  # 1 l/s (ambient) of 10-bar air
    230.3
    """
    ps = positive("p_supply", p_supply)
    ga, pa = positive("volume_flow_ambient", volume_flow_ambient), positive("p_ambient", p_ambient)
    return scalar_or_array(pa * ga * np.log(ps / pa))


def kinetic_share(velocity, pressure, temperature=293.15, *, p_ambient=P_ATM, gas_constant=R_AIR,
                  relative_to="total"):
    """Share of the kinetic power in the air power of a stream (the quantity of Fig. 2).

    Per unit mass flow the kinetic power of Eq. (3) is ``v^2 / 2`` and the
    isothermal (expansion) air power of Eq. (2) ``R T ln(p / p_a)``. With
    ``k = v^2 / (2 R T)`` the share is ``k / (k + ln(p / p_a))`` of their sum
    (``relative_to="total"``) or ``k / ln(p / p_a)`` of the expansion power
    alone (``relative_to="expansion"``); the paper's Fig. 2 does not say which.

    Parameters
    ----------
    velocity : float or array_like
        Mean air velocity [m/s], non-negative.
    pressure : float or array_like
        Absolute static pressure of the stream [Pa], above ``p_ambient``.
    temperature : float
        Static temperature of the stream [K].
    p_ambient : float
        Absolute ambient pressure [Pa].
    gas_constant : float
        Specific gas constant [J/(kg K)].
    relative_to : {"total", "expansion"}
        The reference power of the share.

    Returns
    -------
    float or numpy.ndarray
        The share [-].

    Raises
    ------
    ValueError
        If the velocity is negative, the pressure is not above ``p_ambient``, the temperature or ``p_ambient``
        is not positive, or ``relative_to`` is not one of the two options.

    References
    ----------
    Eqs. (2)-(3) and Fig. 2 of the paper; Cai et al. (2006).

    Examples
    --------
    >>> round(kinetic_share(50.0, 5e5), 4), round(kinetic_share(50.0, 5e5, relative_to="expansion"), 4)
    (0.0092, 0.0093)
    """
    v = nonnegative("velocity", velocity)
    p, t, pa = positive("pressure", pressure), positive("temperature", temperature), positive("p_ambient", p_ambient)
    if np.any(p <= pa):
        raise ValueError(f"the pressure must exceed the ambient pressure ({pa} Pa), got {pressure!r}")
    if relative_to not in ("total", "expansion"):
        raise ValueError(f"relative_to must be 'total' or 'expansion', got {relative_to!r}")
    k = v ** 2 / (2 * gas_constant * t)
    ref = np.log(p / pa) + (k if relative_to == "total" else 0.0)
    return scalar_or_array(k / ref)


def polytropic_loss(volume_ratio, exponent):
    """Work lost by a polytropic expansion against an isothermal one from the same state (Fig. 3).

    Parameters
    ----------
    volume_ratio : float
        ``V_2 / V_1`` of the expansion, above 1.
    exponent : float or array_like
        Polytropic exponent ``n >= 1`` (1: isothermal).

    Returns
    -------
    float or numpy.ndarray
        ``1 - W_n / W_1`` [-] with ``W_n`` the integral of Eq. (4).

    Raises
    ------
    ValueError
        If the volume ratio does not exceed 1, or an exponent is below 1 or not finite.

    References
    ----------
    Eq. (4) and Fig. 3 of the paper.

    Examples
    --------
    >>> polytropic_loss(10.0, 1.0), round(polytropic_loss(10.0, 1.4), 4)
    (0.0, 0.3465)
    """
    r = float(positive("volume_ratio", volume_ratio))
    if r <= 1:
        raise ValueError(f"the volume ratio of an expansion must exceed 1, got {volume_ratio!r}")
    n = np.asarray(exponent, dtype=float)
    if np.any(n < 1) or not np.all(np.isfinite(n)):
        raise ValueError(f"the polytropic exponent must be at least 1, got {exponent!r}")
    iso = math.log(r)
    dn = np.where(n > 1, n - 1, 1.0)
    work = np.where(n > 1, (1 - r ** (1 - n)) / dn, iso)
    return scalar_or_array(1 - work / iso)


# -- kinematics, Eqs. (8)-(10) ---------------------------------------------------------------------------------------

def piston_displacement(crank_angle, crank_radius, rod_length):
    """Piston travel from top dead centre, Eqs. (8)-(9).

    Parameters
    ----------
    crank_angle : float or array_like
        Crank angle from TDC [rad].
    crank_radius : float
        ``r``, half the stroke [m].
    rod_length : float
        ``L``, connecting-rod length [m], longer than ``r``.

    Returns
    -------
    float or numpy.ndarray
        ``y = L + r - L cos(beta) - r cos(phi)`` with ``sin(beta) = r sin(phi) / L`` [m].

    Raises
    ------
    ValueError
        If the crank radius or rod length is not positive, or the rod is not longer than the crank radius.

    References
    ----------
    Eqs. (8)-(9) of the paper.

    Examples
    --------
    >>> round(piston_displacement(math.pi, 0.05, 0.2), 12)  # bottom dead centre: the stroke
    0.1
    >>> round(piston_displacement(math.pi / 2, 0.05, 0.2) * 1e3, 3)  # past mid-stroke at 90 deg (finite rod)
    56.351
    """
    phi = np.asarray(crank_angle, dtype=float)
    r, rod = float(positive("crank_radius", crank_radius)), float(positive("rod_length", rod_length))
    if rod <= r:
        raise ValueError(f"the connecting rod ({rod} m) must be longer than the crank radius ({r} m)")
    beta = np.arcsin(r * np.sin(phi) / rod)
    return scalar_or_array(rod + r - rod * np.cos(beta) - r * np.cos(phi))


def displacement_volume(bore, stroke):
    """Swept volume ``pi D^2 S / 4`` of a cylinder.

    Parameters
    ----------
    bore : float
        Cylinder bore ``D`` [m].
    stroke : float
        Piston stroke ``S`` [m].

    Returns
    -------
    float
        The swept (displacement) volume [m^3].

    Raises
    ------
    ValueError
        If the bore or the stroke is not finite and positive.

    References
    ----------
    The displacement of the paper's Tables 1 and 2 (Eq. (10) over a full stroke).

    Examples
    --------
    >>> round(displacement_volume(0.1, 0.1) * 1e6, 1)  # cm^3
    785.4
    """
    return float(math.pi * positive("bore", bore) ** 2 * positive("stroke", stroke) / 4)


def clearance_volume(bore, stroke, compression_ratio):
    """Clearance volume that gives a compression ratio ``(V_d + V_c) / V_c``.

    Parameters
    ----------
    bore : float
        Cylinder bore [m].
    stroke : float
        Piston stroke [m].
    compression_ratio : float
        ``(V_d + V_c) / V_c`` [-], above 1.

    Returns
    -------
    float
        ``V_c = V_d / (compression_ratio - 1)`` [m^3].

    Raises
    ------
    ValueError
        If the bore or stroke is not positive, or the compression ratio does not exceed 1.

    References
    ----------
    The compression ratio of the paper's Table 1.

    Examples
    --------
    >>> round(clearance_volume(0.1, 0.1, 9.0) * 1e6, 2)  # one eighth of 785.4 cm^3
    98.17
    """
    eps = float(positive("compression_ratio", compression_ratio))
    if not eps > 1:
        raise ValueError(f"the compression ratio must exceed 1, got {compression_ratio!r}")
    return displacement_volume(bore, stroke) / (eps - 1)


def cylinder_volume(crank_angle, bore, stroke, rod_length, clearance):
    """Cylinder volume, Eq. (10) plus the clearance volume.

    Parameters
    ----------
    crank_angle : float or array_like
        Crank angle from TDC [rad].
    bore, stroke, rod_length : float
        Cylinder bore ``D``, stroke ``2 r`` and rod length ``L`` [m].
    clearance : float
        Clearance volume at TDC [m^3], non-negative.

    Returns
    -------
    float or numpy.ndarray
        ``pi D^2 y / 4 + V_c`` [m^3].

    Raises
    ------
    ValueError
        If a length is not positive, the rod is not longer than half the stroke, or the clearance is negative.

    References
    ----------
    Eq. (10) of the paper.

    Examples
    --------
    >>> vc = clearance_volume(0.1, 0.1, 9.0)
    >>> round(cylinder_volume(math.pi, 0.1, 0.1, 0.2, vc) / vc, 6)  # at BDC: the compression ratio
    9.0
    """
    y = piston_displacement(crank_angle, float(positive("stroke", stroke)) / 2, rod_length)
    vc = float(nonnegative("clearance", clearance))
    return scalar_or_array(math.pi * float(positive("bore", bore)) ** 2 * np.asarray(y) / 4 + vc)


# -- cam, Eqs. (17)-(20) ---------------------------------------------------------------------------------------------

def polydyne_exponents(n: int, ell: int) -> tuple[int, int, int, int]:
    """Exponents ``p, q, r, s = 2n, 2n + l, 2n + 2l, 2n + 4l`` of the polydyne cam, Eq. (20).

    Parameters
    ----------
    n : int
        The paper's ``n``, a positive integer.
    ell : int
        The paper's ``l``, a positive integer.

    Returns
    -------
    tuple of int
        ``(p, q, r, s)``.

    Raises
    ------
    ValueError
        If ``n`` or ``ell`` is not a positive integer.

    References
    ----------
    Eq. (20) of the paper.

    Examples
    --------
    >>> polydyne_exponents(2, 4)
    (4, 8, 12, 20)
    """
    if not (isinstance(n, (int, np.integer)) and isinstance(ell, (int, np.integer)) and n >= 1 and ell >= 1):
        raise ValueError(f"n and l must be positive integers, got {n!r}, {ell!r}")
    n, ell = int(n), int(ell)
    return 2 * n, 2 * n + ell, 2 * n + 2 * ell, 2 * n + 4 * ell


#: the boundary conditions of the polydyne cam at the end of the lift event (a = 1): the orders of the derivatives
#: set to zero (0 = lift, 1 = velocity, 2 = acceleration, 3 = jerk, 4 = snap)
CAM_END_CONDITIONS = {"jerk": (0, 1, 2, 3), "snap": (0, 1, 2, 4), "acceleration-free": (0, 1, 3, 4)}
__all__ += ["CAM_END_CONDITIONS"]


def polydyne_coefficients(h_max: float, n: int, ell: int, *, end: str = "jerk") -> dict[int, float]:
    """Coefficients of the polydyne cam lift of Eq. (17).

    ``C0 = h_max`` (Eq. 19) is the lift at the cam nose (``a = 0``); the
    other four solve the boundary conditions at the end of the event
    (``a = 1``). The paper says only that they follow "from boundary
    conditions [23]"; the usual polydyne set (``end="jerk"``) makes lift,
    velocity, acceleration and jerk vanish where the lift joins the base
    circle. Alternatives (:data:`CAM_END_CONDITIONS`) replace jerk by snap,
    or free the acceleration. The nose has zero slope by symmetry, since
    every exponent is at least 2.

    Parameters
    ----------
    h_max : float
        Maximum lift [m] (or any length unit; the coefficients share it).
    n, ell : int
        The integers of Eq. (20).
    end : str
        A key of :data:`CAM_END_CONDITIONS`.

    Returns
    -------
    dict
        ``{0: C0, p: Cp, q: Cq, r: Cr, s: Cs}`` keyed by exponent.

    Raises
    ------
    ValueError
        If ``h_max`` is not positive, ``n`` or ``ell`` is not a positive integer, or ``end`` is unknown.

    References
    ----------
    Eqs. (17)-(20) of the paper.

    Examples
    --------
    >>> c = polydyne_coefficients(1.0, 2, 4)
    >>> [round(c[e], 3) for e in (0, 4, 8, 12, 20)]
    [1.0, -3.75, 5.0, -2.5, 0.25]
    """
    h = float(positive("h_max", h_max))
    if end not in CAM_END_CONDITIONS:
        raise ValueError(f"unknown cam end conditions {end!r}; choose one of {sorted(CAM_END_CONDITIONS)}")
    exps = polydyne_exponents(n, ell)
    orders = CAM_END_CONDITIONS[end]
    m = np.array([[math.perm(e, k) if e >= k else 0.0 for e in exps] for k in orders], dtype=float)
    c = np.linalg.solve(m, np.array([-h, 0.0, 0.0, 0.0]))
    return {0: h, **{e: float(ci) for e, ci in zip(exps, c, strict=True)}}


def cam_lift(a, coefficients: dict[int, float], derivative: int = 0):
    """Lift of Eq. (17), or its ``derivative``-th derivative in ``a``, at ``a = x / x_B`` (Eq. 18).

    Parameters
    ----------
    a : float or array_like
        Cam angle over the half wrap angle [-]; the lift is zero outside ``|a| <= 1``.
    coefficients : dict
        From :func:`polydyne_coefficients`.
    derivative : int
        Order of the derivative (0: the lift itself).

    Returns
    -------
    float or numpy.ndarray
        The lift (unit of ``h_max``) or its derivative (that unit per unit ``a^k``).

    Raises
    ------
    ValueError
        If ``derivative`` is not a non-negative integer.

    References
    ----------
    Eqs. (17)-(18) of the paper.

    Examples
    --------
    >>> c = polydyne_coefficients(2.0, 2, 4)
    >>> cam_lift(0.0, c), abs(round(cam_lift(1.0, c), 9)), cam_lift(1.5, c)  # nose, end of the event, base circle
    (2.0, 0.0, 0.0)
    """
    a = np.asarray(a, dtype=float)
    if not (isinstance(derivative, (int, np.integer)) and derivative >= 0):
        raise ValueError(f"derivative must be a non-negative integer, got {derivative!r}")
    out = np.zeros_like(a)
    inside = np.abs(a) <= 1
    aa = np.abs(a[inside])
    for e, c in coefficients.items():
        if e >= derivative:
            out[inside] += c * math.perm(e, derivative) * aa ** (e - derivative)
    if derivative % 2 == 1:  # odd derivatives change sign with a
        out[inside] *= np.sign(a[inside])
    return scalar_or_array(out)


# -- flow, Eqs. (6)-(7) ----------------------------------------------------------------------------------------------

def critical_pressure_ratio(kappa: float = KAPPA_AIR) -> float:
    """Critical pressure ratio ``(2 / (kappa + 1)) ** (kappa / (kappa - 1))`` of Eq. (7).

    Parameters
    ----------
    kappa : float
        Ratio of specific heats [-], above 1.

    Returns
    -------
    float
        The downstream over upstream pressure ratio [-] at and below which the flow is choked (the paper's
        0.528 for air).

    Raises
    ------
    ValueError
        If ``kappa`` does not exceed 1.

    References
    ----------
    Eq. (7) of the paper.

    Examples
    --------
    >>> round(critical_pressure_ratio(1.3), 4), round(critical_pressure_ratio(1.67), 3)  # a triatomic and a monatomic gas
    (0.5457, 0.487)
    """
    k = float(positive("kappa", kappa))
    if k <= 1:
        raise ValueError(f"kappa must exceed 1, got {kappa!r}")
    return (2 / (k + 1)) ** (k / (k - 1))


def flow_function(pressure_ratio, kappa: float = KAPPA_AIR, gas_constant: float = R_AIR):
    """The function phi of Eq. (7) of the downstream over upstream pressure ratio.

    Parameters
    ----------
    pressure_ratio : float or array_like
        ``p_d / p_u`` in [0, 1].
    kappa : float
        Ratio of specific heats [-].
    gas_constant : float
        Specific gas constant [J/(kg K)].

    Returns
    -------
    float or numpy.ndarray
        phi [sqrt(kg K / J), i.e. s sqrt(K) / m]: constant (choked) at
        or below the critical ratio, subsonic above it, zero at 1.

    Raises
    ------
    ValueError
        If a pressure ratio lies outside [0, 1] or is not finite, or the gas constant is not positive.

    References
    ----------
    Eq. (7) of the paper; ISO 6358.

    Examples
    --------
    >>> round(flow_function(0.3), 5), flow_function(1.0)  # choked; no pressure difference, no flow
    (0.04041, 0.0)
    """
    b = np.asarray(pressure_ratio, dtype=float)
    if np.any(b < 0) or np.any(b > 1) or not np.all(np.isfinite(b)):
        raise ValueError(f"the pressure ratio p_d / p_u must lie in [0, 1], got {pressure_ratio!r}")
    k, rg = float(kappa), float(positive("gas_constant", gas_constant))
    choked = math.sqrt(k / rg * (2 / (k + 1)) ** ((k + 1) / (k - 1)))
    sub = np.sqrt(np.maximum(2 * k / ((k - 1) * rg) * (b ** (2 / k) - b ** ((k + 1) / k)), 0.0))
    return scalar_or_array(np.where(b <= critical_pressure_ratio(k), choked, sub))


def mass_flow(area, p_up, theta_up, p_down, *, kappa: float = KAPPA_AIR, gas_constant: float = R_AIR):
    """Mass flow through a restriction, Eq. (6) times the crank speed.

    Parameters
    ----------
    area : float or array_like
        Effective flow area [m^2], non-negative.
    p_up, p_down : float or array_like
        Absolute pressures on the two sides [Pa].
    theta_up : float
        Temperature of the side the air leaves [K].
    kappa, gas_constant : float
        Ratio of specific heats [-] and gas constant [J/(kg K)].

    Returns
    -------
    float or numpy.ndarray
        ``A p_u phi(p_d / p_u) / sqrt(theta_u)`` [kg/s]; negative when
        ``p_down > p_up`` (reverse flow, the roles of the sides swapped).

    Raises
    ------
    ValueError
        If the area is negative, or a pressure or the temperature is not positive.

    References
    ----------
    Eqs. (6)-(7) of the paper.

    Examples
    --------
    >>> round(mass_flow(1e-4, 1e6, 300.0, 1e5), 4)  # choked: 0.0404 A p / sqrt(T)
    0.2333
    """
    a = nonnegative("area", area)
    pu, pd = positive("p_up", p_up), positive("p_down", p_down)
    th = positive("theta_up", theta_up)
    hi, lo = np.maximum(pu, pd), np.minimum(pu, pd)
    g = a * hi * np.asarray(flow_function(lo / hi, kappa, gas_constant)) / np.sqrt(th)
    return scalar_or_array(np.where(pu >= pd, g, -g))


def valve_area(lift, valve_diameter, passage_diameter, *, n_valves: int = 1, discharge_coefficient: float = 1.0):
    """Effective flow area of ``n_valves`` poppet valves.

    The curtain area ``pi d_v h`` at low lift, limited by the passage area
    ``pi d_p^2 / 4``, times the discharge coefficient (referred to that
    geometric area), for each valve.

    Parameters
    ----------
    lift : float or array_like
        Valve lift [m], non-negative.
    valve_diameter, passage_diameter : float
        Valve head and minimum passage diameters [m].
    n_valves : int
        Number of valves in parallel.
    discharge_coefficient : float
        Discharge coefficient [-].

    Returns
    -------
    float or numpy.ndarray
        Effective area [m^2].

    Raises
    ------
    ValueError
        If the lift is negative, a diameter or the discharge coefficient is not positive, or ``n_valves`` is
        not a positive integer.

    References
    ----------
    Heywood (1988), Sec. 6.3; the effective areas of the paper's Fig. 8.

    Examples
    --------
    >>> round(valve_area(10e-3, 0.02, 0.01, n_valves=3) * 1e6, 1)  # passage-limited: 3 x pi 10^2 / 4 mm^2
    235.6
    >>> round(valve_area(0.5e-3, 0.02, 0.01) * 1e6, 2)  # low lift: the curtain pi 20 x 0.5 mm^2
    31.42
    """
    h = nonnegative("lift", lift)
    dv, dp = float(positive("valve_diameter", valve_diameter)), float(positive("passage_diameter", passage_diameter))
    if not (isinstance(n_valves, (int, np.integer)) and n_valves >= 1):
        raise ValueError(f"n_valves must be a positive integer, got {n_valves!r}")
    cd = float(positive("discharge_coefficient", discharge_coefficient))
    return scalar_or_array(n_valves * cd * np.minimum(math.pi * dv * h, math.pi * dp ** 2 / 4))


#: how two restrictions in series combine: ``1 / A^k = 1 / A_1^k + 1 / A_2^k``
SERIES_RULES = {"quadrature": 2.0, "cubic": 3.0, "min": math.inf}
__all__ += ["SERIES_RULES"]


def series_area(a1, a2, rule: str = "quadrature"):
    """Effective area of two restrictions in series.

    ``1 / A^k = 1 / A_1^k + 1 / A_2^k`` with ``k = 2`` (``"quadrature"``: the
    effective-area rule of JIS B 8390, exact for incompressible flow), ``k = 3``
    (``"cubic"``: the sonic-conductance rule of pneumatic catalogues after
    ISO 6358) or ``k -> infinity`` (``"min"``: the smaller one alone limits).

    Parameters
    ----------
    a1, a2 : float or array_like
        Effective areas [m^2], non-negative (0: shut).
    rule : str
        A key of :data:`SERIES_RULES`.

    Returns
    -------
    float or numpy.ndarray
        The combined area [m^2], never larger than the smaller one.

    Raises
    ------
    ValueError
        If an area is negative or not finite, or ``rule`` is unknown.

    Examples
    --------
    >>> round(series_area(3.0, 4.0), 6), round(series_area(3.0, 4.0, "min"), 6)
    (2.4, 3.0)
    """
    x, y = nonnegative("a1", a1), nonnegative("a2", a2)
    if rule not in SERIES_RULES:
        raise ValueError(f"unknown series rule {rule!r}; choose one of {sorted(SERIES_RULES)}")
    k = SERIES_RULES[rule]
    if math.isinf(k):
        return scalar_or_array(np.minimum(x, y))
    shut = (x <= 0) | (y <= 0)
    with np.errstate(divide="ignore"):
        out = (np.where(shut, 1.0, x) ** -k + np.where(shut, 1.0, y) ** -k) ** (-1 / k)
    return scalar_or_array(np.where(shut, 0.0, out))
