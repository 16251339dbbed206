"""The working cycle of a single-cylinder compressed-air engine (CAE), Eqs. (6)-(16).

:class:`Engine` holds the geometry, the valve train and the constants the
paper leaves open (discharge coefficients, heat transfer, friction, the
supply regulator); :func:`simulate` integrates the mass and energy balances
of the cylinder (Eqs. 11-13, with the restriction flows of Eqs. 6-7 through
the valves and the volume of Eqs. 8-10) over crank angle to the periodic
steady state and returns a :class:`CycleResult` (torque and power of
Eqs. 14-16, the air power of Eq. 2 and the efficiency).

The integrator is a fixed-step RK4 in crank angle compiled with numba
(written by hand: one revolution of the two-state ODE is repeated until
periodic, which scipy's ``solve_ivp`` does about two orders of magnitude
more slowly for the thousands of cycles a robustness sweep needs).
Pressures are absolute [Pa], temperatures [K], lengths [m], angles in
degrees where a name ends in ``_deg``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from ..validation import nonnegative, positive
from .components import (
    CAM_END_CONDITIONS,
    KAPPA_AIR,
    P_ATM,
    R_AIR,
    SERIES_RULES,
    cam_lift,
    critical_pressure_ratio,
    cylinder_volume,
    displacement_volume,
    flow_function,
    polydyne_coefficients,
    series_area,
    valve_area,
)

__all__ = ["CycleResult", "Engine", "Friction", "mean_piston_speed", "simulate", "valve_areas", "valve_lifts"]


def _scalar(name, value, check):
    """``check`` (a :mod:`mechrepro.validation` function) on one number, with a fast path for valid floats
    (engines are copied thousands of times in a sweep)."""
    if isinstance(value, (float, int)) and math.isfinite(value) and (value > 0 or (value == 0 and check is nonnegative)):
        return float(value)
    return float(check(name, value))


def mean_piston_speed(stroke, speed_rpm):
    """Mean piston speed ``2 S n / 60`` of a crank-slider.

    Parameters
    ----------
    stroke : float
        Piston stroke ``S`` [m].
    speed_rpm : float
        Crank speed ``n`` [rpm], non-negative.

    Returns
    -------
    float
        The mean piston speed [m/s].

    Raises
    ------
    ValueError
        If the stroke is not positive or the speed is negative (or either is not finite).

    Examples
    --------
    >>> round(mean_piston_speed(0.1, 900), 3)
    3.0
    """
    return 2 * _scalar("stroke", stroke, positive) * _scalar("speed_rpm", speed_rpm, nonnegative) / 60


@dataclass(frozen=True)
class Friction:
    """Friction mean effective pressure of the Chen-Flynn form, without its small quadratic term.

    ``fmep = constant + per_peak_pressure * p_peak + per_piston_speed * c_m``
    with ``p_peak`` the cycle's peak cylinder pressure above ambient [Pa] and
    ``c_m`` the mean piston speed [m/s]; the friction torque is
    ``fmep V_d / (2 pi)`` (one working stroke per revolution).

    Parameters
    ----------
    constant : float
        Speed- and load-independent part [Pa].
    per_peak_pressure : float
        Increase per pascal of peak gauge pressure [-] (ring loading).
    per_piston_speed : float
        Increase per m/s of mean piston speed [Pa s/m] (hydrodynamic friction).

    Raises
    ------
    ValueError
        If a coefficient is negative or not finite.

    References
    ----------
    Chen, S. K., Flynn, P. F. (1965), "Development of a single cylinder
    compression ignition research engine", SAE 650733; Heywood (1988), Sec. 13.6.
    The paper's friction torque ``T_f`` of Eq. (16) (not printed; its ref. [20]).

    Examples
    --------
    >>> f = Friction.from_shares(200e3, pressure_share=0.25, speed_share=0.25, peak_pressure=1e6, piston_speed=2.0)
    >>> round(f.fmep(1e6, 2.0)), round(f.fmep(5e5, 2.0))  # at the reference point; half the peak pressure
    (200000, 175000)
    """

    constant: float = 0.0
    per_peak_pressure: float = 0.0
    per_piston_speed: float = 0.0

    def __post_init__(self):
        for name in ("constant", "per_peak_pressure", "per_piston_speed"):
            _scalar(name, getattr(self, name), nonnegative)

    def fmep(self, peak_pressure, piston_speed) -> float:
        """The friction mean effective pressure at an operating point.

        Parameters
        ----------
        peak_pressure : float
            Peak cylinder pressure above ambient (gauge) [Pa], non-negative.
        piston_speed : float
            Mean piston speed [m/s], non-negative.

        Returns
        -------
        float
            The friction mean effective pressure [Pa].

        Raises
        ------
        ValueError
            If either argument is negative or not finite.

        Examples
        --------
        >>> Friction(constant=1e5, per_peak_pressure=0.01, per_piston_speed=1e4).fmep(2e6, 3.0)
        150000.0
        """
        return float(self.constant + self.per_peak_pressure * _scalar("peak_pressure", peak_pressure, nonnegative)
                     + self.per_piston_speed * _scalar("piston_speed", piston_speed, nonnegative))

    @classmethod
    def from_shares(cls, fmep: float, *, pressure_share: float = 0.0, speed_share: float = 0.0,
                    peak_pressure: float = 1.0, piston_speed: float = 1.0) -> Friction:
        """The friction of a given mean effective pressure at a reference point, split into shares.

        Parameters
        ----------
        fmep : float
            Friction mean effective pressure at the reference point [Pa], non-negative.
        pressure_share : float
            Share of the peak-pressure term in ``fmep`` at the reference point [-].
        speed_share : float
            Share of the piston-speed term in ``fmep`` at the reference point [-]; the two shares add up to at
            most 1 (the rest is the constant term).
        peak_pressure : float
            Peak gauge pressure of the reference point [Pa], positive.
        piston_speed : float
            Mean piston speed of the reference point [m/s], positive.

        Returns
        -------
        Friction
            The friction whose :meth:`fmep` at the reference point is ``fmep``.

        Raises
        ------
        ValueError
            If ``fmep`` or a share is negative, the shares add up to more than 1, or the reference point is not
            positive.

        Examples
        --------
        >>> Friction.from_shares(1e5, pressure_share=0.5, peak_pressure=1e6)
        Friction(constant=50000.0, per_peak_pressure=0.05, per_piston_speed=0.0)
        """
        f = float(nonnegative("fmep", fmep))
        sp, sv = float(nonnegative("pressure_share", pressure_share)), float(nonnegative("speed_share", speed_share))
        if sp + sv > 1:
            raise ValueError(f"the pressure and speed shares of the friction add up to more than 1 ({sp} + {sv})")
        return cls(constant=f * (1 - sp - sv), per_peak_pressure=f * sp / float(positive("peak_pressure", peak_pressure)),
                   per_piston_speed=f * sv / float(positive("piston_speed", piston_speed)))


@dataclass(frozen=True)
class Engine:
    """A single-cylinder compressed-air engine: geometry, valve train and the constants a model needs.

    One intake and one exhaust event per crank revolution (the cams turn
    with the crank, as in the paper's Fig. 4), each a polydyne lift
    (Eqs. 17-20) between its opening and closing crank angles. Copies with
    other values: ``dataclasses.replace(engine, intake_close_deg=105.0)``.
    The defaults are the paper's Table 1 bore and stroke with Table 3's
    initial values and our central unprinted constants, without regulator or
    friction (:func:`~mechrepro.air_engine.paper.paper_engines` builds the
    engines of the paper's figures).

    Parameters
    ----------
    bore, stroke : float
        Cylinder bore ``D`` and stroke [m].
    rod_length : float
        Connecting-rod length ``L`` [m], longer than half the stroke.
    clearance_height : float
        ``L_C``: height of the clearance volume at TDC, piston top to valve bottom [m].
    extra_clearance : float
        Clearance volume beyond the flat cylinder of height ``L_C`` (valve pockets, a head chamber) [m^3].
    n_intake, n_exhaust : int
        Number of intake and exhaust valves.
    intake_valve_diameter, exhaust_valve_diameter : float
        Valve head diameters (IHD, EHD) [m].
    intake_passage_diameter, exhaust_passage_diameter : float
        Minimum passage diameters behind each valve (EPD for the exhaust) [m].
    intake_lift, exhaust_lift : float
        Maximum lifts (IVL, EVL) [m]; 0 keeps a valve shut.
    intake_open_deg, intake_close_deg, exhaust_open_deg, exhaust_close_deg : float
        Valve timing [deg of crank after TDC], IVO < IVC <= EVO < EVC within one revolution.
    intake_cam, exhaust_cam : tuple of int
        ``(n, l)`` of Eq. (20).
    cam_end : str
        Boundary conditions of the cam coefficients (:data:`CAM_END_CONDITIONS`).
    intake_discharge_coefficient, exhaust_discharge_coefficient : float
        Discharge coefficients of the valves, referred to the geometric area of :func:`valve_area` [-].
    heat_transfer_coefficient : float
        ``h_e`` of Eq. (13) [W/(m^2 K)].
    friction : Friction
        The friction model (Eq. 16's ``T_f``).
    regulator_diameter : float or None
        Effective diameter of the supply regulator in series with the intake valves [m] (None: no regulator).
    regulator_rule : str
        How the regulator and the valves combine (:data:`SERIES_RULES`).
    gas_constant, kappa : float
        Gas constant [J/(kg K)] and ratio of specific heats [-].

    Raises
    ------
    ValueError
        If a length, diameter, discharge coefficient or the gas constant is not positive, a lift, the extra
        clearance or the heat-transfer coefficient is negative, a valve count is not a positive integer, the
        rod is not longer than the crank radius, the valve timing is out of order, ``cam_end`` or
        ``regulator_rule`` is unknown, ``friction`` is not a :class:`Friction`, or ``kappa`` does not exceed 1.

    References
    ----------
    The paper's Tables 1-3 (geometry and valve train), Eqs. (8)-(10) (volume), (17)-(20) (cams), (13) (``h_e``).

    Examples
    --------
    >>> e = Engine(bore=0.1, stroke=0.1, rod_length=0.2, clearance_height=0.1 / 8)
    >>> round(e.displacement * 1e3, 4), round(e.compression_ratio, 6)  # litres; a flat head
    (0.7854, 9.0)
    """

    bore: float = 0.085
    stroke: float = 0.088
    rod_length: float = 0.16
    clearance_height: float = 0.007
    extra_clearance: float = 0.0
    n_intake: int = 2
    n_exhaust: int = 2
    intake_valve_diameter: float = 0.016
    exhaust_valve_diameter: float = 0.016
    intake_passage_diameter: float = 0.012
    exhaust_passage_diameter: float = 0.012
    intake_lift: float = 3.2e-3
    exhaust_lift: float = 5.72e-3
    intake_open_deg: float = 0.0
    intake_close_deg: float = 90.0
    exhaust_open_deg: float = 180.0
    exhaust_close_deg: float = 360.0
    intake_cam: tuple[int, int] = (3, 6)
    exhaust_cam: tuple[int, int] = (6, 3)
    cam_end: str = "jerk"
    intake_discharge_coefficient: float = 0.8
    exhaust_discharge_coefficient: float = 0.8
    heat_transfer_coefficient: float = 200.0
    friction: Friction = field(default_factory=Friction)
    regulator_diameter: float | None = None
    regulator_rule: str = "quadrature"
    gas_constant: float = R_AIR
    kappa: float = KAPPA_AIR

    def __post_init__(self):
        for name in ("bore", "stroke", "rod_length", "clearance_height", "intake_valve_diameter",
                     "exhaust_valve_diameter", "intake_passage_diameter", "exhaust_passage_diameter",
                     "intake_discharge_coefficient", "exhaust_discharge_coefficient", "gas_constant"):
            _scalar(name, getattr(self, name), positive)
        for name in ("extra_clearance", "intake_lift", "exhaust_lift", "heat_transfer_coefficient"):
            _scalar(name, getattr(self, name), nonnegative)
        for name in ("n_intake", "n_exhaust"):
            if not (isinstance(getattr(self, name), (int, np.integer)) and getattr(self, name) >= 1):
                raise ValueError(f"{name} must be a positive integer, got {getattr(self, name)!r}")
        if self.rod_length <= self.stroke / 2:
            raise ValueError(f"the connecting rod ({self.rod_length} m) must be longer than the crank radius "
                             f"({self.stroke / 2} m)")
        if not (0 <= self.intake_open_deg < self.intake_close_deg <= self.exhaust_open_deg
                < self.exhaust_close_deg <= 360):
            raise ValueError("valve timing must be IVO < IVC <= EVO < EVC within one revolution [deg], got "
                             f"{self.intake_open_deg}, {self.intake_close_deg}, {self.exhaust_open_deg}, "
                             f"{self.exhaust_close_deg}")
        if self.cam_end not in CAM_END_CONDITIONS:
            raise ValueError(f"unknown cam_end {self.cam_end!r}; choose one of {sorted(CAM_END_CONDITIONS)}")
        if self.regulator_rule not in SERIES_RULES:
            raise ValueError(f"unknown regulator_rule {self.regulator_rule!r}; choose one of {sorted(SERIES_RULES)}")
        if self.regulator_diameter is not None:
            positive("regulator_diameter", self.regulator_diameter)
        if not isinstance(self.friction, Friction):
            raise ValueError(f"friction must be a Friction, got {type(self.friction).__name__}")
        if not self.kappa > 1:
            raise ValueError(f"kappa must exceed 1, got {self.kappa!r}")

    @property
    def displacement(self) -> float:
        """Swept volume [m^3]."""
        return displacement_volume(self.bore, self.stroke)

    @property
    def clearance(self) -> float:
        """Clearance volume ``pi D^2 L_C / 4`` plus ``extra_clearance`` [m^3]."""
        return math.pi * self.bore ** 2 * self.clearance_height / 4 + self.extra_clearance

    @property
    def compression_ratio(self) -> float:
        """``(V_d + V_c) / V_c`` [-]."""
        return (self.displacement + self.clearance) / self.clearance


def _event_lift(phi_deg, open_deg, close_deg, lift, cam, end):
    phi = np.asarray(phi_deg, dtype=float)
    if lift == 0:
        return np.zeros_like(phi)
    half = (close_deg - open_deg) / 2
    a = (phi - (open_deg + close_deg) / 2) / half
    return np.maximum(cam_lift(a, polydyne_coefficients(lift, *cam, end=end)), 0.0)  # round-off at the base circle


def valve_lifts(engine: Engine, phi_deg) -> tuple[np.ndarray, np.ndarray]:
    """Intake and exhaust valve lifts over crank angle, the polydyne cams of Eqs. (17)-(20).

    Parameters
    ----------
    engine : Engine
        The engine (its lifts, timing and cam exponents).
    phi_deg : float or array_like
        Crank angles [deg after TDC].

    Returns
    -------
    tuple of numpy.ndarray
        ``(intake, exhaust)`` lifts [m] at ``phi_deg`` (at least 1-d); zero outside each event.

    References
    ----------
    Eqs. (17)-(20) of the paper.

    Examples
    --------
    >>> from dataclasses import replace
    >>> h_in, h_ex = valve_lifts(replace(Engine(), intake_lift=3e-3, exhaust_lift=5e-3), [45.0, 270.0])
    >>> round(float(h_in[0]) * 1e3, 2), round(float(h_ex[1]) * 1e3, 2)  # mid-event: the cam noses [mm]
    (3.0, 5.0)
    """
    e = engine
    h_in = _event_lift(phi_deg, e.intake_open_deg, e.intake_close_deg, e.intake_lift, e.intake_cam, e.cam_end)
    h_ex = _event_lift(phi_deg, e.exhaust_open_deg, e.exhaust_close_deg, e.exhaust_lift, e.exhaust_cam, e.cam_end)
    return np.atleast_1d(h_in), np.atleast_1d(h_ex)


def valve_areas(engine: Engine, phi_deg) -> tuple[np.ndarray, np.ndarray]:
    """Effective intake and exhaust areas [m^2] over crank angle [deg after TDC] (the paper's Fig. 8).

    The intake area includes the supply regulator in series (when the
    engine has one), combined by the engine's ``regulator_rule``.

    Parameters
    ----------
    engine : Engine
        The engine.
    phi_deg : float or array_like
        Crank angles [deg after TDC].

    Returns
    -------
    tuple of numpy.ndarray
        ``(intake, exhaust)`` effective areas [m^2] at ``phi_deg`` (at least 1-d).

    References
    ----------
    The paper's Fig. 8; the areas enter Eq. (6).

    Examples
    --------
    >>> from dataclasses import replace
    >>> e = replace(Engine(), intake_passage_diameter=0.01, intake_discharge_coefficient=0.7)
    >>> a_in, a_ex = valve_areas(e, [45.0, 135.0])
    >>> round(float(a_in[0]) * 1e6, 1), float(a_in[1])  # 2 valves, passage-limited: 2 x 0.7 x pi 10^2 / 4; shut
    (110.0, 0.0)
    """
    e = engine
    h_in, h_ex = valve_lifts(e, phi_deg)
    a_in = np.asarray(valve_area(h_in, e.intake_valve_diameter, e.intake_passage_diameter, n_valves=e.n_intake,
                                 discharge_coefficient=e.intake_discharge_coefficient), float)
    if e.regulator_diameter is not None:
        a_in = np.asarray(series_area(a_in, math.pi * e.regulator_diameter ** 2 / 4, e.regulator_rule), float)
    a_ex = valve_area(h_ex, e.exhaust_valve_diameter, e.exhaust_passage_diameter, n_valves=e.n_exhaust,
                      discharge_coefficient=e.exhaust_discharge_coefficient)
    return np.atleast_1d(a_in), np.atleast_1d(np.asarray(a_ex, float))


_SCALARS = {  # CycleResult field -> label of summary()
    "speed_rpm": "speed [rpm]", "p_supply": "supply pressure, absolute [Pa]", "indicated_work": "indicated work [J]",
    "mass_in": "air in per revolution [kg]", "mass_out": "air out per revolution [kg]",
    "mean_temperature": "mean cylinder temperature [K]", "peak_pressure": "peak cylinder pressure, absolute [Pa]",
    "friction_mep": "friction mean effective pressure [Pa]", "torque": "output torque [N m]",
    "power": "output power [W]", "air_power": "air power of the supplied air [W]", "efficiency": "efficiency [-]",
    "enthalpy_in": "enthalpy in per revolution [J]", "heat_in": "wall heat in per revolution [J]",
    "cycles": "revolutions to the periodic state",
}


@dataclass(frozen=True)
class CycleResult:
    """The periodic steady state of one operating point (SI units), as :func:`simulate` returns it.

    Parameters
    ----------
    t : numpy.ndarray
        Time from TDC over one revolution [s].
    phi_deg, pressure, temperature, volume, mass : numpy.ndarray
        Crank angle [deg], cylinder pressure (absolute) [Pa], temperature [K], volume [m^3] and air mass [kg] at ``t``.
    speed_rpm, p_supply : float
        The operating point [rpm], [Pa absolute].
    indicated_work : float
        ``integral (p - p_a) dV`` per revolution [J].
    mass_in, mass_out : float
        Net air from the supply and to the exhaust per revolution [kg].
    mean_temperature : float
        Crank-angle mean of the cylinder temperature [K].
    peak_pressure : float
        Largest cylinder pressure (absolute) [Pa].
    friction_mep : float
        The engine's friction mean effective pressure at this point [Pa].
    torque, power : float
        Output torque, indicated minus friction (Eqs. 15-16; the reciprocating torque averages to zero over a
        revolution) [N m], and power (Eq. 14) [W].
    air_power : float
        Air power of the supplied air, Eq. (2) at the ambient temperature [W].
    efficiency : float
        ``power / air_power`` [-].
    enthalpy_in, heat_in : float
        Net enthalpy carried in by both valves and heat from the walls per revolution [J].
    cycles : int
        Revolutions simulated to reach the periodic state.
    """

    t: np.ndarray = field(repr=False)
    phi_deg: np.ndarray = field(repr=False)
    pressure: np.ndarray = field(repr=False)
    temperature: np.ndarray = field(repr=False)
    volume: np.ndarray = field(repr=False)
    mass: np.ndarray = field(repr=False)
    speed_rpm: float
    p_supply: float
    indicated_work: float
    mass_in: float
    mass_out: float
    mean_temperature: float
    peak_pressure: float
    friction_mep: float
    torque: float
    power: float
    air_power: float
    efficiency: float
    enthalpy_in: float
    heat_in: float
    cycles: int

    @property
    def indicated_torque(self) -> float:
        """Indicated torque ``W_i / (2 pi)`` [N m]."""
        return self.indicated_work / (2 * math.pi)

    def to_frame(self):
        """The traces over one revolution as a table.

        Returns
        -------
        pandas.DataFrame
            Indexed by ``t`` [s]: ``phi_deg`` [deg], ``pressure`` [Pa absolute], ``temperature`` [K], ``volume``
            [m^3] and ``mass`` [kg].
        """
        import pandas as pd

        return pd.DataFrame({"phi_deg": self.phi_deg, "pressure": self.pressure, "temperature": self.temperature,
                             "volume": self.volume, "mass": self.mass}, index=pd.Index(self.t, name="t"))

    def summary(self):
        """The scalar results as a labelled series.

        Returns
        -------
        pandas.Series
            One entry per scalar field, labelled with its unit (e.g. ``"output power [W]"``).
        """
        import pandas as pd

        return pd.Series({label: getattr(self, name) for name, label in _SCALARS.items()}, name="cycle")


def _kernel():
    """Compile (once) the fixed-step RK4 integrator of one revolution."""
    from numba import njit

    @njit(cache=True)
    def flow(area, pu, thu, pd, kappa, rg, bcrit, choked, lin):
        # Eq. (7), with the subsonic branch made linear for p_d/p_u > 0.999 (finite slope at equilibrium)
        if area <= 0.0:
            return 0.0
        sign = 1.0
        if pd > pu:
            pu, pd, sign = pd, pu, -1.0
        b = pd / pu
        if b <= bcrit:
            phi = choked
        elif b < 0.999:
            phi = math.sqrt(2.0 * kappa / ((kappa - 1.0) * rg) * (b ** (2.0 / kappa) - b ** ((kappa + 1.0) / kappa)))
        else:
            phi = lin * (1.0 - b) / 0.001
        return sign * area * pu * phi / math.sqrt(thu)

    @njit(cache=True)
    def rhs(m, th, v, dv, a_in, a_ex, c):
        # c: ps, ths, pa, tha, thw, omega, rg, kappa, cv, cp, he, bore, vc_height, bcrit, choked, lin
        ps, ths, pa, tha, thw, om, rg, kap, cv, cp, he, bore, hc, bcrit, choked, lin = c
        p = m * rg * th / v
        g_in = flow(a_in, ps, ths if ps >= p else th, p, kap, rg, bcrit, choked, lin)
        g_ex = -flow(a_ex, p, th if p >= pa else tha, pa, kap, rg, bcrit, choked, lin)  # positive into the cylinder
        h_in = cp * (ths if g_in > 0 else th)
        h_ex = cp * (tha if g_ex > 0 else th)
        y = v / (math.pi * bore * bore / 4.0) - hc
        area_w = math.pi * bore * bore / 2.0 + math.pi * bore * (y + hc)
        q = he * area_w * (thw - th)
        dm = (g_in + g_ex) / om
        dth = (q + h_in * g_in + h_ex * g_ex - cv * th * (g_in + g_ex) - p * dv * om) / (m * cv * om)
        return dm, dth, g_in, g_ex, p, (h_in * g_in + h_ex * g_ex) / om, q / om

    @njit(cache=True)
    def revolution(m0, th0, vol, dvol, ain, aex, c, h, trace_p, trace_t):
        n = (vol.size - 1) // 2
        m, th = m0, th0
        work, m_in, m_out, tsum, enth, heat = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        pa = c[2]
        om = c[5]
        for i in range(n):
            j = 2 * i
            k1m, k1t, g1i, g1e, p1, e1, q1 = rhs(m, th, vol[j], dvol[j], ain[j], aex[j], c)
            k2m, k2t, g2i, g2e, p2, e2, q2 = rhs(m + 0.5 * h * k1m, th + 0.5 * h * k1t, vol[j + 1], dvol[j + 1],
                                                 ain[j + 1], aex[j + 1], c)
            k3m, k3t, g3i, g3e, p3, e3, q3 = rhs(m + 0.5 * h * k2m, th + 0.5 * h * k2t, vol[j + 1], dvol[j + 1],
                                                 ain[j + 1], aex[j + 1], c)
            k4m, k4t, g4i, g4e, p4, e4, q4 = rhs(m + h * k3m, th + h * k3t, vol[j + 2], dvol[j + 2], ain[j + 2],
                                                 aex[j + 2], c)
            enth += h / 6.0 * (e1 + 2 * e2 + 2 * e3 + e4)
            heat += h / 6.0 * (q1 + 2 * q2 + 2 * q3 + q4)
            trace_p[i] = p1
            trace_t[i] = th
            work += h / 6.0 * ((p1 - pa) * dvol[j] + 2 * (p2 - pa) * dvol[j + 1] + 2 * (p3 - pa) * dvol[j + 1]
                               + (p4 - pa) * dvol[j + 2])
            m_in += h / 6.0 * (g1i + 2 * g2i + 2 * g3i + g4i) / om
            m_out -= h / 6.0 * (g1e + 2 * g2e + 2 * g3e + g4e) / om
            tsum += h / 6.0 * (th + 2 * (th + 0.5 * h * k1t) + 2 * (th + 0.5 * h * k2t) + th + h * k3t)
            m += h / 6.0 * (k1m + 2 * k2m + 2 * k3m + k4m)
            th += h / 6.0 * (k1t + 2 * k2t + 2 * k3t + k4t)
        return m, th, work, m_in, m_out, tsum / (n * h), enth, heat

    return revolution



@lru_cache(maxsize=256)
def _geometry(bore, stroke, rod, clearance, steps):
    """Crank angles [deg], volumes and dV/dphi at the RK4 nodes of one revolution (cached: many runs share them)."""
    phi_deg = np.linspace(0.0, 360.0, 2 * steps + 1)
    phi = np.radians(phi_deg)
    r = stroke / 2
    vol = np.asarray(cylinder_volume(phi, bore, stroke, rod, clearance))
    beta = np.arcsin(r * np.sin(phi) / rod)
    dvol = math.pi * bore ** 2 / 4 * (r * np.sin(phi) + r * r * np.sin(phi) * np.cos(phi) / (rod * np.cos(beta)))
    for a in (phi_deg, vol, dvol):
        a.flags.writeable = False
    return phi_deg, vol, dvol


_VALVE_FIELDS = ("intake_lift", "exhaust_lift", "intake_open_deg", "intake_close_deg", "exhaust_open_deg",
                 "exhaust_close_deg", "intake_cam", "exhaust_cam", "cam_end", "n_intake", "n_exhaust",
                 "intake_valve_diameter", "exhaust_valve_diameter", "intake_passage_diameter",
                 "exhaust_passage_diameter", "intake_discharge_coefficient", "exhaust_discharge_coefficient",
                 "regulator_diameter", "regulator_rule")


def _valve_key(engine: Engine) -> tuple:
    return tuple(getattr(engine, f) for f in _VALVE_FIELDS)


@lru_cache(maxsize=256)
def _areas(key, steps):
    """Valve areas at the RK4 nodes for the valve-train fields ``key`` (cached): :func:`valve_areas`, with the
    valves' own areas cached apart from the regulator in series (a calibration of the regulator moves only it)."""
    fields = dict(zip(_VALVE_FIELDS, key, strict=True))
    a_in, a_ex = _valve_only_areas(tuple(v for f, v in fields.items() if f not in _REGULATOR_FIELDS), steps)
    if fields["regulator_diameter"] is not None:
        a_in = np.asarray(series_area(a_in, math.pi * fields["regulator_diameter"] ** 2 / 4,
                                      fields["regulator_rule"]), float)
        a_in = np.atleast_1d(a_in)
        a_in.flags.writeable = False
    return a_in, a_ex


_REGULATOR_FIELDS = ("regulator_diameter", "regulator_rule")


@lru_cache(maxsize=256)
def _valve_only_areas(key, steps):
    """:func:`valve_areas` of the valves alone (no regulator) at the RK4 nodes, for the other valve-train fields."""
    names = [f for f in _VALVE_FIELDS if f not in _REGULATOR_FIELDS]
    engine = Engine(**dict(zip(names, key, strict=True)))
    a_in, a_ex = valve_areas(engine, np.linspace(0.0, 360.0, 2 * steps + 1))
    for a in (a_in, a_ex):
        a.flags.writeable = False
    return a_in, a_ex


@lru_cache(maxsize=16)
def _gas_constants(kappa: float, gas_constant: float) -> tuple[float, float]:
    """The critical pressure ratio and the flow function just below 1 of a gas (cached: every run asks)."""
    return critical_pressure_ratio(kappa), float(flow_function(0.999, kappa, gas_constant))


_REVOLUTION = None


def simulate(engine: Engine, speed_rpm: float, p_supply: float, *, theta_supply: float = 293.15,
             p_ambient: float = P_ATM, theta_ambient: float = 293.15, theta_wall: float | None = None,
             steps_per_rev: int = 720, tol: float = 1e-6, max_cycles: int = 400,
             start: tuple[float, float] | None = None) -> CycleResult:
    """Run the cycle of Eqs. (6)-(16) to its periodic steady state.

    Starting from ambient air at TDC (or from ``start``), revolutions are
    repeated until the cylinder mass and temperature at TDC change by less
    than ``tol`` (relative) from one revolution to the next.

    Parameters
    ----------
    engine : Engine
        The engine.
    speed_rpm : float
        Crank speed [rpm].
    p_supply : float
        Absolute supply pressure upstream of the intake (and of the regulator) [Pa].
    theta_supply : float
        Supply air temperature [K].
    p_ambient, theta_ambient : float
        Exhaust back pressure (absolute) [Pa] and ambient temperature [K].
    theta_wall : float, optional
        Wall temperature of Eq. (13) [K]; default ``theta_ambient`` (the paper's ``theta_a``).
    steps_per_rev : int
        RK4 steps per revolution; the default (0.5 deg) is converged to 0.1 % in power.
    tol : float
        Relative change at TDC that ends the run-in.
    max_cycles : int
        Revolutions allowed before giving up.
    start : tuple of float, optional
        Cylinder air mass [kg] and temperature [K] at TDC to start from (e.g. ``result.mass[0],
        result.temperature[0]`` of a neighbouring operating point: fewer revolutions to the periodic state).

    Returns
    -------
    CycleResult

    Raises
    ------
    ValueError
        For a non-positive speed, or a supply pressure not above ambient.
    RuntimeError
        If the integration diverges or no periodic state is reached in ``max_cycles``.

    References
    ----------
    Eqs. (6)-(16) of the paper.

    Examples
    --------
    >>> r = simulate(Engine(), 800, 1.6e6)
    >>> r.mass_in > 0 and abs(r.mass_in - r.mass_out) < 1e-5 * r.mass_in  # periodic: what enters leaves
    True
    >>> list(r.to_frame().columns)
    ['phi_deg', 'pressure', 'temperature', 'volume', 'mass']
    """
    global _REVOLUTION
    n_rpm = _scalar("speed_rpm", speed_rpm, positive)
    ps, pa = _scalar("p_supply", p_supply, positive), _scalar("p_ambient", p_ambient, positive)
    if ps <= pa:
        raise ValueError(f"the supply pressure ({ps} Pa) must exceed the ambient pressure ({pa} Pa), both absolute")
    if not isinstance(engine, Engine):
        raise ValueError(f"engine must be an Engine, got {type(engine).__name__}")
    if not (isinstance(steps_per_rev, (int, np.integer)) and steps_per_rev >= 36):
        raise ValueError(f"steps_per_rev must be an integer of at least 36, got {steps_per_rev!r}")
    if _REVOLUTION is None:
        _REVOLUTION = _kernel()
    e = engine
    phi_deg, vol, dvol = _geometry(e.bore, e.stroke, e.rod_length, e.clearance, int(steps_per_rev))
    a_in, a_ex = _areas(_valve_key(e), int(steps_per_rev))
    omega = 2 * math.pi * n_rpm / 60
    cv = e.gas_constant / (e.kappa - 1)
    cp = cv + e.gas_constant
    bcrit, lin = _gas_constants(e.kappa, e.gas_constant)
    choked = math.sqrt(e.kappa / e.gas_constant * (2 / (e.kappa + 1)) ** ((e.kappa + 1) / (e.kappa - 1)))
    thw = float(theta_ambient if theta_wall is None else positive("theta_wall", theta_wall))
    # the wall area uses the flat-head cylinder of height L_C plus the swept part
    hc = e.clearance / (math.pi * e.bore ** 2 / 4)
    c = np.array([ps, _scalar("theta_supply", theta_supply, positive), pa,
                  _scalar("theta_ambient", theta_ambient, positive),
                  thw, omega, e.gas_constant, e.kappa, cv, cp, e.heat_transfer_coefficient, e.bore, hc, bcrit,
                  choked, lin])
    h = 2 * math.pi / steps_per_rev
    if start is None:
        m, th = pa * vol[0] / (e.gas_constant * theta_ambient), float(theta_ambient)
    else:
        m, th = _scalar("start mass", start[0], positive), _scalar("start temperature", start[1], positive)
    trace_p, trace_t = np.empty(steps_per_rev), np.empty(steps_per_rev)
    for cycle in range(1, max_cycles + 1):
        m1, th1, work, m_in, m_out, t_mean, enthalpy, heat = _REVOLUTION(m, th, vol, dvol, a_in, a_ex, c, h,
                                                                         trace_p, trace_t)
        if not (np.isfinite(m1) and np.isfinite(th1) and m1 > 0 and th1 > 0):
            raise RuntimeError(f"the cycle diverged at {n_rpm} rpm, {ps} Pa: increase steps_per_rev")
        done = abs(m1 - m) <= tol * m and abs(th1 - th) <= tol * th
        m, th = m1, th1
        if done:
            n_cycles = cycle
            break
    else:
        raise RuntimeError(f"no periodic state after {max_cycles} revolutions at {n_rpm} rpm, {ps} Pa")
    p_peak = float(trace_p.max())
    c_m = mean_piston_speed(e.stroke, n_rpm)
    fmep = e.friction.fmep(max(p_peak - pa, 0.0), c_m)
    torque = (work - fmep * e.displacement) / (2 * math.pi)
    power = torque * omega  # = T n / 9550 in kW, Eq. (14)
    mdot = m_in * n_rpm / 60
    p_air = mdot * e.gas_constant * theta_ambient * math.log(ps / pa) if mdot > 0 else float("nan")
    vol_trace = vol[:-1:2].copy()
    return CycleResult(t=np.radians(phi_deg[:-1:2]) / omega, phi_deg=phi_deg[:-1:2].copy(), pressure=trace_p.copy(),
                       temperature=trace_t.copy(), volume=vol_trace,
                       mass=trace_p * vol_trace / (e.gas_constant * trace_t),
                       speed_rpm=n_rpm, p_supply=ps, indicated_work=float(work), mass_in=float(m_in),
                       mass_out=float(m_out), mean_temperature=float(t_mean), peak_pressure=p_peak,
                       friction_mep=fmep, torque=float(torque), power=float(power), air_power=float(p_air),
                       efficiency=float(power / p_air), enthalpy_in=float(enthalpy), heat_in=float(heat),
                       cycles=n_cycles)
