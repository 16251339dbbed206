"""The nonlinear model of Eqs. (1)-(9) in closed loop, and the force-step scenario of Fig. 8.

:func:`simulate` integrates the servovalve (Eq. 1), the orifice flows with
leakage (Eqs. 2-5), chamber continuity with the line volumes (Eqs. 6-7),
Newton's law of the rod (Eq. 8) with viscous (plus optional smooth Coulomb)
friction and the load cell ``F_e = K_S (x_p - x_L)`` (Eq. 9), with a
controller ``G(s)`` and prefilter ``F(s)`` given as python-control systems,
using ``scipy.integrate.solve_ivp`` (stiff methods) on a right-hand side compiled with numba
(:mod:`mechrepro.hydraulics._kernels`: the same arithmetic, the same results). :class:`ForceStepScenario`
is the test of Fig. 8 (a force step, then a filtered load displacement);
:func:`run_scenario`, :func:`scenario_metrics` and :func:`step_response_study`
run and measure it.

Modelling choices (not fixed by the paper)
    * Signed square roots in the valve (see :mod:`mechrepro.hydraulics.valve`).
    * Pressure floor: pressures are absolute; when a chamber pressure falls
      towards the vapour pressure ``p_min`` (1 kPa default) its negative rate
      of change is scaled smoothly to zero over a band ``p_band`` above
      ``p_min`` (a crude cavitation model), so no pressure goes below ``p_min``.
    * Saturation: the controller output is clipped to ``+-u_max`` (default the
      valve's nominal signal, 10 V). Anti-windup is off by default; with
      ``anti_windup=True`` the controller states are frozen while the output
      is saturated and the error would drive it further into saturation
      (conditional integration; it assumes a controller of positive gain).
    * The piston position ``x_p`` is measured from mid-stroke
      (``V_A = A_u L/2 + V_line + A_u x_p``, ``V_B = A_u L/2 + V_line - A_u x_p``);
      end stops are not modelled (volumes are kept above 1 % of the mid-stroke volume).
    * One effective bulk modulus per chamber (the system's ``beta_e``: Eq. 25
      with a hose, the fluid's ``beta_e`` with a pipe), as Eq. (28) assumes.

References
----------
Ledezma Perez, De Pieri, De Negri, SV-JME 64 (2018) 10, 579-589,
doi:10.5545/sv-jme.2018.5339, Eqs. (1)-(9), Sec. 5, Fig. 8.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import partial

import control
import numpy as np
import pandas as pd
from scipy.integrate import solve_ivp

from ..signal.steps import filtered_step_input, step_input, step_metrics
from ..validation import check_fields, finite, nonnegative, positive
from .system import HydraulicSystem
from .valve import steady_state_command

__all__ = ["ForceStepScenario", "SimulationResult", "run_scenario", "run_scenarios", "scenario_metrics", "simulate",
           "step_response_study"]

_SIGNALS = ("F_e", "F_H", "p_A", "p_B", "U_C", "U_sp", "x_p", "v_p", "x_L", "F_ref")


@dataclass(frozen=True)
class SimulationResult:
    """Time histories of :func:`simulate` (SI units; voltages in V).

    Parameters
    ----------
    t : numpy.ndarray
        Output times [s].
    F_e, F_H : numpy.ndarray
        Load-cell force ``K_S (x_p - x_L)`` and hydraulic force ``A_u (p_A - p_B)`` [N].
    p_A, p_B : numpy.ndarray
        Chamber pressures [Pa].
    U_C, U_sp : numpy.ndarray
        Control signal after saturation and spool voltage [V].
    x_p, v_p : numpy.ndarray
        Piston position from mid-stroke [m] and velocity [m/s].
    x_L, F_ref : numpy.ndarray
        Load displacement [m] and reference force (before the prefilter) [N].
    states : numpy.ndarray
        All ODE states, one row each (valve, pressures, piston, controller, prefilter).
    nfev : int
        Right-hand-side evaluations.
    success : bool
        Whether the solver reached ``t_end``.
    message : str
        The solver's message.

    Examples
    --------
    Built by :func:`simulate`; by hand (made-up samples):

    >>> z = np.zeros(2)
    >>> r = SimulationResult(t=np.array([0.0, 0.1]), F_e=np.array([0.0, 5.0]), F_H=z, p_A=z, p_B=z, U_C=z, U_sp=z,
    ...                      x_p=z, v_p=z, x_L=z, F_ref=z, states=np.zeros((6, 2)))
    >>> r.summary().loc["F_e"].tolist()
    [0.0, 5.0, 5.0]
    """

    t: np.ndarray
    F_e: np.ndarray
    F_H: np.ndarray
    p_A: np.ndarray
    p_B: np.ndarray
    U_C: np.ndarray
    U_sp: np.ndarray
    x_p: np.ndarray
    v_p: np.ndarray
    x_L: np.ndarray
    F_ref: np.ndarray
    states: np.ndarray = field(repr=False)
    nfev: int = 0
    success: bool = True
    message: str = ""

    def to_frame(self) -> pd.DataFrame:
        """The signals as a DataFrame indexed by time ``t`` [s], one column per signal.

        Returns
        -------
        pandas.DataFrame
            Columns ``F_e, F_H`` [N], ``p_A, p_B`` [Pa], ``U_C, U_sp`` [V], ``x_p`` [m], ``v_p`` [m/s], ``x_L`` [m],
            ``F_ref`` [N]; index ``t`` [s].
        """
        return pd.DataFrame({name: getattr(self, name) for name in _SIGNALS}, index=pd.Index(self.t, name="t"))

    def summary(self) -> pd.DataFrame:
        """Minimum, maximum and final value of each signal.

        Returns
        -------
        pandas.DataFrame
            One row per signal of :meth:`to_frame` (its units), columns ``min``, ``max``, ``final``.
        """
        frame = self.to_frame()
        return pd.DataFrame({"min": frame.min(), "max": frame.max(), "final": frame.iloc[-1]})


@dataclass(frozen=True)
class _Constant:
    """A constant signal [its unit]."""

    value: float

    def __call__(self, t):
        return self.value


def _as_function(name, f, default=0.0) -> Callable[[float], float]:
    if f is None:
        return _Constant(float(default))
    if callable(f):
        return f
    return _Constant(float(finite(name, f)))


def _ss_matrices(name, sys):
    if sys is None:
        return None
    if not isinstance(sys, control.LTI):
        raise ValueError(f"{name} must be a control.TransferFunction or StateSpace, got {type(sys).__name__}")
    if not sys.issiso() or sys.isdtime(strict=True):
        raise ValueError(f"{name} must be a continuous-time SISO system")
    s = control.ss(sys)
    return (np.asarray(s.A, float), np.asarray(s.B, float).ravel(), np.asarray(s.C, float).ravel(), float(s.D[0, 0]))


def _packed(block) -> np.ndarray:
    """A state-space block ``(A, B, C, D)`` as one array for the kernels: the rows of ``A``, then ``B``, then ``C``."""
    if block is None:
        return np.zeros((2, 0))
    A, B, C, _ = block
    return np.ascontiguousarray(np.vstack([A.reshape(len(B), len(B)), B[None, :], C[None, :]]), dtype=float)


def _signal_row(f) -> list:
    """``[kind, t0, amplitude, tau]`` of a signal for :func:`mechrepro.hydraulics._kernels.signal` (kind 3: any
    other callable, evaluated in Python); a step of :mod:`mechrepro.signal.steps` only when its own scalar fast
    path applies (finite Python or numpy floats), so the kernel's arithmetic is the same."""
    if isinstance(f, _Constant):
        return [0.0, 0.0, f.value, 0.0]
    if isinstance(f, partial) and not f.args and f.func in (step_input, filtered_step_input):
        kw = {"t0": 0.0, "amplitude": 1.0, **({"tau": 0.01} if f.func is filtered_step_input else {})}
        if set(f.keywords) <= set(kw):
            kw.update(f.keywords)
            if all(type(v) in (float, int, np.float64) and math.isfinite(v) for v in kw.values()) and \
                    kw.get("tau", 1.0) > 0:
                return [1.0 if f.func is step_input else 2.0, float(kw["t0"]), float(kw["amplitude"]),
                        float(kw.get("tau", 0.0))]
    return [3.0, 0.0, 0.0, 0.0]


def _kernels():
    """The compiled right-hand side (:mod:`mechrepro.hydraulics._kernels`), numba loaded on first use."""
    from . import _kernels

    return _kernels


def _initial_state(system, force0, x_l0, r0, ctrl, pre, u_max) -> np.ndarray:
    """The exact static equilibrium holding ``F_e = force0`` [N] (see :func:`simulate`), all states."""
    valve, a = system.valve, system.cylinder.a_u
    nc = 0 if ctrl is None else len(ctrl[1])
    nf = 0 if pre is None else len(pre[1])
    p_l0, dp = force0 / a, valve.dp
    if abs(p_l0) >= dp:
        raise ValueError(f"force0={force0!r} needs |p_L| >= p_s - p_t")
    u0 = float(steady_state_command(valve, p_l0)) if valve.k_vinp > 0 else 0.0
    if abs(u0) > u_max:
        raise ValueError(f"force0={force0!r} needs a spool voltage {u0!r} beyond u_max")
    y0 = np.zeros(6 + nc + nf)
    y0[0] = u0
    y0[2] = valve.p_t + (dp + p_l0) / 2.0
    y0[3] = valve.p_t + (dp - p_l0) / 2.0
    y0[4] = x_l0 + force0 / system.k_s
    rf0 = r0
    if pre is not None:  # prefilter at rest on the initial reference
        Af, Bf, Cf, Df = pre
        xf0 = np.linalg.lstsq(Af, -Bf * r0, rcond=None)[0]
        y0[6 + nc:] = xf0
        rf0 = float(Cf @ xf0 + Df * r0)
    if ctrl is not None:  # controller at rest, its output the holding command
        Ac, Bc, Cc, Dc = ctrl
        e0 = rf0 - force0
        lhs = np.vstack([Ac, Cc[None, :]])
        rhs0 = np.concatenate([-Bc * e0, [u0 - Dc * e0]])
        y0[6:6 + nc] = np.linalg.lstsq(lhs, rhs0, rcond=None)[0]
    return y0


def simulate(system: HydraulicSystem, t_end: float, *, t_start: float = 0.0, reference=None, x_load=None,
             controller=None, prefilter=None, u_command=None, force0: float = 0.0, anti_windup: bool = False,
             t_eval=None, dt: float = 1e-3, method: str = "LSODA", max_step: float = 1e-2, rtol: float = 1e-6,
             atol=None, p_min: float = 1e3, p_band: float = 1e4, u_max: float | None = None) -> SimulationResult:
    """Simulate the nonlinear force control system of Eqs. (1)-(9) with ``solve_ivp``.

    Parameters
    ----------
    system : HydraulicSystem
        The plant.
    t_end : float
        End of the simulation [s], after ``t_start``.
    t_start : float
        Start of the simulation [s] (default 0).
    reference : callable or float, optional
        Reference force ``F_ref(t)`` [N] (default 0), e.g. a
        ``functools.partial`` of :func:`mechrepro.signal.step_input`.
    x_load : callable or float, optional
        Load displacement ``x_L(t)`` [m] (default 0), e.g. a filtered step.
    controller : control.LTI, optional
        ``G(s)`` from the force error ``F_ref,f - F_e`` [N] to ``U_C`` [V]. Without it
        the loop is open and ``U_C = u_command(t)``.
    prefilter : control.LTI, optional
        ``F(s)`` applied to the reference (default: none).
    u_command : callable or float, optional
        Open-loop valve command [V], used only when ``controller`` is None (default 0).
    force0 : float
        Initial preload [N]: the initial state is the exact static equilibrium
        holding ``F_e = force0`` (pressures symmetric about ``(p_S + p_T)/2``,
        spool at :func:`~mechrepro.hydraulics.steady_state_command`, controller
        and prefilter at rest).
    anti_windup : bool
        Freeze the controller states while the output is saturated and the error
        pushes further into saturation (default False).
    t_eval : array_like, optional
        Output times [s]; default ``t_start, t_start + dt, ...``.
    dt : float
        Output sample time [s] when ``t_eval`` is not given.
    method : str
        Integrator of ``scipy.integrate.solve_ivp`` (stiff methods: 'LSODA', 'BDF', 'Radau').
    max_step : float
        Largest solver step [s], > 0.
    rtol : float
        Relative tolerance of the solver [-], > 0.
    atol : float or array_like, optional
        Absolute tolerance of the solver, per state in the state's unit; default per-state scales
        (1e-7 V, 1e-2 Pa, 1e-11 m, ...).
    p_min, p_band : float
        Vapour-pressure floor (>= 0, below ``p_S``) and the width of its smooth band (> 0) [Pa].
    u_max : float, optional
        Saturation of the controller output [V], > 0 (default: the valve's ``u_n``).

    Returns
    -------
    SimulationResult
        Time histories; ``F_H = A_u (p_A - p_B)``, ``x_p`` from mid-stroke.

    Raises
    ------
    ValueError
        When ``system`` is not a :class:`HydraulicSystem`; ``t_end`` is not after ``t_start``; ``dt``,
        ``max_step``, ``rtol``, ``p_band`` or ``u_max`` is not positive; ``p_min`` is negative or not below
        ``p_S``; a constant input or ``t_eval`` is not finite; ``controller`` or ``prefilter`` is not a
        continuous-time SISO python-control system; or ``force0`` cannot be held (``|force0/A_u| >= p_S - p_T``,
        or its holding command exceeds ``u_max``).

    Notes
    -----
    States ``[U_Csp, dU_Csp/dt, p_A, p_B, x_p, v_p, controller..., prefilter...]``;
    ``dp_A/dt = beta_e/V_A (q_vA - A_u v_p)``, ``dp_B/dt = beta_e/V_B (A_u v_p - q_vB)``
    (Eqs. 6-7), ``M dv/dt = F_H - f_v v - f_c tanh(v/v_c) - F_e`` (Eq. 8).

    References
    ----------
    Eqs. (1)-(9) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> import pathlib, mechrepro
    >>> from mechrepro.hydraulics import system_from_tables
    >>> sys = system_from_tables(pathlib.Path(mechrepro.__file__).parents[2] / "data" / "01-hydraulic-force-control")
    >>> res = simulate(sys, 0.05)
    >>> float(np.max(np.abs(res.F_e)))
    0.0

    The initial state is the equilibrium that holds ``force0`` (made-up 2 kN), so an open loop at the holding
    command stays there:

    >>> res = simulate(sys, 0.05, force0=2e3, u_command=steady_state_command(sys.valve, 2e3 / sys.cylinder.a_u))
    >>> round(float(res.F_e[-1]), 3)
    2000.0
    """
    if not isinstance(system, HydraulicSystem):
        raise ValueError(f"system must be a hydraulics.HydraulicSystem, got {type(system).__name__}")
    t0, t1 = float(finite("t_start", t_start)), float(finite("t_end", t_end))
    if not t1 > t0:
        raise ValueError(f"t_end must be after t_start, got t_start={t0!r}, t_end={t1!r}")
    positive("dt", dt)
    positive("max_step", max_step)
    positive("rtol", rtol)
    p_min, p_band = float(nonnegative("p_min", p_min)), float(positive("p_band", p_band))
    force0 = float(finite("force0", force0))
    f_ref = _as_function("reference", reference)
    x_l = _as_function("x_load", x_load)
    u_cmd = _as_function("u_command", u_command)
    ctrl = _ss_matrices("controller", controller)
    pre = _ss_matrices("prefilter", prefilter)
    nc = 0 if ctrl is None else len(ctrl[1])
    nf = 0 if pre is None else len(pre[1])

    valve, cyl = system.valve, system.cylinder
    u_max = valve.u_n if u_max is None else float(positive("u_max", u_max))
    if p_min >= valve.p_s:
        raise ValueError(f"p_min must be below p_s, got {p_min!r}")
    p_s, p_t, beta, a, m = valve.p_s, valve.p_t, system.beta_e, cyl.a_u, cyl.m
    k_vp, k_vinp, u_n, w, xi, k_s = valve.k_vp, valve.k_vinp, valve.u_n, valve.omega_nv, valve.xi_v, system.k_s
    f_v, f_c, v_c = cyl.f_v, cyl.f_c, cyl.v_c
    v0 = system.v_chamber0
    v_floor = 0.01 * v0
    w2, zw = w * w, 2.0 * xi * w

    y0 = _initial_state(system, force0, float(x_l(t0)), float(f_ref(t0)), ctrl, pre, u_max)

    prm = np.array([p_s, p_t, beta, a, m, k_vp, k_vinp, u_n, w2, zw, k_s, f_v, f_c, v_c, v0, v_floor, p_min, p_band,
                    u_max, float(bool(anti_windup)), 0.0 if ctrl is None else ctrl[3], 0.0 if pre is None else pre[3],
                    float(ctrl is not None), float(pre is not None)])
    mc, mf = _packed(ctrl), _packed(pre)
    sig = np.array([_signal_row(f) for f in (f_ref, x_l, u_cmd)])
    kern = _kernels()
    python_signals = [f if row[0] == 3.0 else None for f, row in zip((f_ref, x_l, u_cmd), sig, strict=True)]
    if ctrl is not None:
        python_signals[2] = None
    if any(f is not None for f in python_signals):
        def rhs(t, y):  # the model compiled (_kernels.rhs), the signals it does not know evaluated here
            given = np.array([0.0 if f is None else float(f(t)) for f in python_signals])
            return kern.rhs(t, y, given, prm, mc, mf, sig)
    else:
        given0 = np.zeros(3)

        def rhs(t, y):
            return kern.rhs(t, y, given0, prm, mc, mf, sig)

    if atol is None:
        atol = np.concatenate([[1e-7, 1e-4, 1e-2, 1e-2, 1e-11, 1e-9], np.full(nc + nf, 1e-9)])
    if t_eval is None:
        n = int(math.floor((t1 - t0) / dt + 1e-9))
        t_eval = np.minimum(t0 + dt * np.arange(n + 1), t1)  # no sample past t_end by rounding
    else:
        t_eval = finite("t_eval", t_eval)
    sol = solve_ivp(rhs, (t0, t1), y0, method=method, t_eval=t_eval, max_step=max_step, rtol=rtol, atol=atol)
    Y, t = sol.y, sol.t
    xl = np.array([float(x_l(ti)) for ti in t])
    fref = np.array([float(f_ref(ti)) for ti in t])
    u_open = np.zeros(t.size) if ctrl is not None else np.array([float(u_cmd(ti)) for ti in t])
    uc = kern.commands(np.ascontiguousarray(Y, dtype=float), fref, xl, u_open, prm, mc, mf)
    return SimulationResult(t=t, F_e=k_s * (Y[4] - xl), F_H=a * (Y[2] - Y[3]), p_A=Y[2].copy(), p_B=Y[3].copy(),
                            U_C=uc, U_sp=Y[0].copy(), x_p=Y[4].copy(), v_p=Y[5].copy(), x_L=xl, F_ref=fref,
                            states=Y, nfev=int(sol.nfev), success=bool(sol.success), message=str(sol.message))


@dataclass(frozen=True)
class ForceStepScenario:
    """The test of Fig. 8: a reference force step, then a filtered step of the load position.

    Parameters
    ----------
    step_force : float
        Height of the reference step [N].
    step_time : float
        Time of the reference step [s].
    disturbance : float
        Final load displacement ``x_L`` [m] (default 0: no disturbance).
    disturbance_time : float
        Start of the load displacement [s], after ``step_time``.
    disturbance_tau : float
        Time constant of the first-order filter of the load step [s], > 0.
    t_start, t_end : float
        Simulated interval [s], ``t_start < step_time < disturbance_time < t_end``.

    Raises
    ------
    ValueError
        When a field is not finite (``disturbance_time`` may be infinite), ``disturbance_tau`` is not positive,
        ``step_time`` is not inside ``(t_start, t_end)``, or ``disturbance_time`` does not follow ``step_time``.

    Examples
    --------
    >>> sc = ForceStepScenario(step_force=4e3, step_time=2.0, disturbance=5e-3, disturbance_time=3.0,
    ...                        disturbance_tau=0.05, t_start=1.5, t_end=4.5)
    >>> sc.reference(2.5), sc.x_load(1.0)
    (4000.0, 0.0)
    """

    step_force: float
    step_time: float
    disturbance: float = 0.0
    disturbance_time: float = math.inf
    disturbance_tau: float = 0.05
    t_start: float = 0.0
    t_end: float = 1.0

    def __post_init__(self):
        check_fields(self, finite_fields=("step_force", "step_time", "disturbance", "t_start", "t_end"),
                     positive_fields=("disturbance_tau",))
        if not self.t_start < self.step_time < self.t_end:
            raise ValueError(f"ForceStepScenario: need t_start < step_time < t_end, got {self.t_start!r}, "
                             f"{self.step_time!r}, {self.t_end!r}")
        if not self.disturbance_time > self.step_time:
            raise ValueError(f"ForceStepScenario.disturbance_time must follow step_time, got {self.disturbance_time!r}")

    @classmethod
    def from_appendix(cls, appendix, *, step_force: float, disturbance: float = 0.0, disturbance_tau: float = 0.05,
                      t_start: float = 0.0, t_end: float | None = None) -> ForceStepScenario:
        """The scenario of Fig. 8 with the step and disturbance times of ``appendix.csv``.

        Parameters
        ----------
        appendix : mapping
            :func:`~mechrepro.hydraulics.read_appendix`: its ``step_time`` and ``disturbance_time`` [s] are used.
        step_force, disturbance, disturbance_tau, t_start : float
            As in the class.
        t_end : float, optional
            End [s] (default: 1.5 s after the disturbance starts).

        Returns
        -------
        ForceStepScenario
            The scenario, validated.

        Raises
        ------
        ValueError
            When ``appendix`` lacks a numeric ``step_time`` or ``disturbance_time``, or the scenario is invalid.

        Examples
        --------
        >>> sc = ForceStepScenario.from_appendix({"step_time": 2.0, "disturbance_time": 3.0}, step_force=4e3,
        ...                                      disturbance=5e-3, t_start=1.5)
        >>> sc.step_time, sc.disturbance_time, sc.t_end
        (2.0, 3.0, 4.5)
        """
        try:
            step_time, disturbance_time = float(appendix["step_time"]), float(appendix["disturbance_time"])
        except (KeyError, TypeError, ValueError):
            raise ValueError("appendix needs numeric 'step_time' and 'disturbance_time' (read_appendix)") from None
        return cls(step_force=step_force, step_time=step_time, disturbance=disturbance,
                   disturbance_time=disturbance_time, disturbance_tau=disturbance_tau, t_start=t_start,
                   t_end=disturbance_time + 1.5 if t_end is None else t_end)

    @property
    def reference(self) -> Callable:
        """``F_ref(t)`` [N]: :func:`mechrepro.signal.step_input`."""
        return partial(step_input, t0=self.step_time, amplitude=self.step_force)

    @property
    def x_load(self) -> Callable:
        """``x_L(t)`` [m]: :func:`mechrepro.signal.filtered_step_input` (0 without a finite ``disturbance_time``)."""
        if not math.isfinite(self.disturbance_time) or self.disturbance == 0:
            return partial(step_input, t0=self.t_end + 1.0, amplitude=0.0)
        return partial(filtered_step_input, t0=self.disturbance_time, amplitude=self.disturbance,
                       tau=self.disturbance_tau)


def run_scenario(system: HydraulicSystem, scenario: ForceStepScenario, *, controller, prefilter=None,
                 dt: float = 5e-4, **options) -> SimulationResult:
    """Simulate ``scenario`` on ``system`` in closed loop (:func:`simulate`).

    Parameters
    ----------
    system : HydraulicSystem
        The plant.
    scenario : ForceStepScenario
        Reference step and load displacement.
    controller, prefilter : control.LTI
        ``G(s)`` [V/N] and ``F(s)`` [-].
    dt : float
        Output sample time [s].
    **options : dict
        Further keyword options of :func:`simulate` (solver settings, ``u_max``...).

    Returns
    -------
    SimulationResult
        The closed-loop time histories over ``scenario``'s interval.

    Raises
    ------
    ValueError
        When ``scenario`` is not a :class:`ForceStepScenario`, or :func:`simulate` rejects an input.

    References
    ----------
    Sec. 5 and Fig. 8 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> import pathlib, mechrepro, control
    >>> from mechrepro.hydraulics import system_from_tables
    >>> sys = system_from_tables(pathlib.Path(mechrepro.__file__).parents[2] / "data" / "01-hydraulic-force-control",
    ...                          line="pipe")
    >>> sc = ForceStepScenario(step_force=1e3, step_time=0.05, t_start=0.0, t_end=0.1)
    >>> res = run_scenario(sys, sc, controller=control.tf([0.0005, 0.002], [1.0, 0.0]))
    >>> bool(res.success)
    True
    """
    if not isinstance(scenario, ForceStepScenario):
        raise ValueError(f"scenario must be a ForceStepScenario, got {type(scenario).__name__}")
    return simulate(system, scenario.t_end, t_start=scenario.t_start, reference=scenario.reference,
                    x_load=scenario.x_load, controller=controller, prefilter=prefilter, dt=dt, **options)


def scenario_metrics(result: SimulationResult, scenario: ForceStepScenario, system: HydraulicSystem, *,
                     threshold: float = 0.01) -> dict:
    """What Sec. 5 reads from Fig. 8: the step's overshoot and settling, and the effect of the load motion.

    Parameters
    ----------
    result : SimulationResult
        A run of ``scenario`` (:func:`run_scenario`).
    scenario : ForceStepScenario
        The scenario.
    system : HydraulicSystem
        The simulated system (for ``K_eq``).
    threshold : float
        Settling band as a fraction of the step (0.01: ``t_S1%``).

    Returns
    -------
    dict
        ``overshoot`` [%] and ``settling_time`` [s after the step] of ``F_e``
        before the disturbance (:func:`mechrepro.signal.step_metrics`);
        ``force_change`` [N]: the largest ``|F_e - step_force|`` after the
        disturbance starts; ``k_eq_x`` [N]: ``K_eq`` times the displacement (the
        open-loop plateau of Sec. 3.1.1); ``u_range_step``, ``u_range_disturbance``
        [V]: range of ``U_C`` between step and disturbance, and after it.

    References
    ----------
    Secs. 3.1.1 and 5 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> import pathlib, mechrepro, control
    >>> from mechrepro.hydraulics import system_from_tables
    >>> sys = system_from_tables(pathlib.Path(mechrepro.__file__).parents[2] / "data" / "01-hydraulic-force-control",
    ...                          line="pipe")
    >>> sc = ForceStepScenario(step_force=1e3, step_time=0.05, disturbance=1e-4, disturbance_time=0.9,
    ...                        t_start=0.0, t_end=1.0)
    >>> res = run_scenario(sys, sc, controller=control.tf([0.0005, 0.002], [1.0, 0.0]),
    ...                    prefilter=control.tf([484.0], [1.0, 44.0, 484.0]))
    >>> m = scenario_metrics(res, sc, sys)
    >>> m["overshoot"] < 1.0 and m["force_change"] < m["k_eq_x"]
    True
    """
    t, f_e, u = result.t, result.F_e, result.U_C
    before = t < scenario.disturbance_time
    after = ~before
    m = step_metrics(t[before], f_e[before], t0=scenario.step_time, final=scenario.step_force, initial=0.0,
                     threshold=threshold)
    k_h = system.stiffness()
    step_part = (t >= scenario.step_time) & before
    return {**m, "force_change": float(np.max(np.abs(f_e[after] - scenario.step_force))) if after.any() else 0.0,
            "k_eq_x": system.k_s * k_h / (system.k_s + k_h) * abs(scenario.disturbance),
            "u_range_step": float(np.ptp(u[step_part])),
            "u_range_disturbance": float(np.ptp(u[after])) if after.any() else 0.0}


def run_scenarios(cases: dict, scenario: ForceStepScenario, *, dt: float = 5e-4, **options):
    """Run one scenario on several systems and measure each run (:func:`run_scenario`, :func:`scenario_metrics`).

    Parameters
    ----------
    cases : dict
        ``name -> (system, controller, prefilter)``.
    scenario : ForceStepScenario
        The scenario.
    dt : float
        Output sample time [s].
    **options : dict
        Further keyword options of :func:`simulate`.

    Returns
    -------
    (dict, pandas.DataFrame)
        ``name -> SimulationResult``, and one row of :func:`scenario_metrics` per name.

    References
    ----------
    Sec. 5 and Fig. 8 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> import pathlib, mechrepro, control
    >>> from mechrepro.hydraulics import system_from_tables
    >>> sys = system_from_tables(pathlib.Path(mechrepro.__file__).parents[2] / "data" / "01-hydraulic-force-control",
    ...                          line="pipe")
    >>> sc = ForceStepScenario(step_force=1e3, step_time=0.05, t_start=0.0, t_end=0.2)
    >>> runs, table = run_scenarios({"pipes": (sys, control.tf([0.0005, 0.002], [1.0, 0.0]), None)}, sc)
    >>> list(table.index), bool(runs["pipes"].success)
    (['pipes'], True)
    """

    runs = {name: run_scenario(system, scenario, controller=g, prefilter=f, dt=dt, **options)
            for name, (system, g, f) in cases.items()}
    table = pd.DataFrame({name: scenario_metrics(runs[name], scenario, system)
                          for name, (system, _, _) in cases.items()}).T
    return runs, table


def _lti_key(sys):
    """The coefficients that define an LTI system, as a hashable tuple (None for None)."""
    if sys is None:
        return None
    if isinstance(sys, control.TransferFunction):
        num, den = (np.ravel(c[0][0]) for c in control.tfdata(sys))
        return ("tf", tuple(num.tolist()), tuple(den.tolist()))
    s = control.ss(sys)
    return ("ss",) + tuple(tuple(np.ravel(np.asarray(m, float)).tolist()) for m in (s.A, s.B, s.C, s.D))


_STEP_RUNS: dict = {}  # the last few step simulations of this process, by their exact inputs (see below)


def _step_simulation(system, scenario, t_end, controller, prefilter, dt, x0) -> SimulationResult:
    """The reference step of :func:`step_response_study`, simulated once per distinct input in this process.

    A sweep evaluates the same simulation many times where only the reading of its result changes (a
    tolerance scanned for the value where a verdict flips, a reading, the tube): the simulation is
    deterministic, so an identical input returns the same result. Nothing is kept beyond the process.
    """
    key = (repr(system), float(t_end), float(scenario.step_time), float(scenario.step_force), _lti_key(controller),
           _lti_key(prefilter), float(dt), float(x0))
    if key not in _STEP_RUNS:
        if len(_STEP_RUNS) >= 8:
            _STEP_RUNS.pop(next(iter(_STEP_RUNS)))
        _STEP_RUNS[key] = simulate(system, t_end, t_start=scenario.step_time - 0.05, reference=scenario.reference,
                                   controller=controller, prefilter=prefilter, dt=dt, x_load=x0)
    return _STEP_RUNS[key]


_TUBES: dict = {}  # unit-step responses of the tracking limits on the times of a study, by their exact inputs


def _unit_step(sys, t) -> np.ndarray:
    """The unit-step response of ``sys`` at the times ``t`` [s] (``control.forced_response``), once per distinct
    system and time grid in this process: every point of a sweep measures against the same tube."""
    key = (_lti_key(sys), t.size, t.tobytes())
    if key not in _TUBES:
        if len(_TUBES) >= 8:
            _TUBES.pop(next(iter(_TUBES)))
        _TUBES[key] = np.asarray(control.forced_response(sys, t, np.ones_like(t)).outputs).ravel()
        _TUBES[key].flags.writeable = False
    return _TUBES[key]


def step_response_study(system: HydraulicSystem, scenario: ForceStepScenario, *, controller, prefilter=None,
                        overshoot_max: float, settling_range: tuple, f_v: float | None = None,
                        k_s: float | None = None, f_c: float | None = None, window: float = 0.6,
                        dt: float = 1e-3, x_p0: float | None = None, k_vp: float | None = None,
                        omega_nv: float | None = None, xi_v: float | None = None, delay: float | None = None,
                        pade_order: int = 2, tube: tuple | None = None, tube_tolerance: float = 0.0,
                        reading: str = "stated figures") -> dict:
    """The reference step of ``scenario`` alone, with friction and load stiffness replaced (for sweeps).

    Simulates from 0.05 s before the step to ``window`` after it (or to the
    disturbance, if earlier) and measures the step response of ``F_e``.

    Parameters
    ----------
    system : HydraulicSystem
        The plant.
    scenario : ForceStepScenario
        Its step (height and time) is used.
    controller, prefilter : control.LTI
        ``G(s)`` [V/N] and ``F(s)`` [-].
    overshoot_max : float
        Largest overshoot that meets the specification [%].
    settling_range : (float, float)
        Settling times [s] that meet the specification (between the tracking limits).
    f_v : float, optional
        Viscous friction [N s/m] (default: the cylinder's).
    k_s : float, optional
        Load stiffness [N/m] (default: the system's).
    f_c : float, optional
        Coulomb friction [N] (default: the cylinder's).
    window : float
        Simulated time after the step [s].
    dt : float
        Output sample time [s].
    x_p0 : float, optional
        Piston position at the block, from mid-stroke [m] (default 0): the load
        sits at ``x_p0``, so the chamber volumes, and the stiffness, are those of
        that position (Eq. 23 at the stroke ends, Eq. 24 at mid-stroke).
    k_vp, omega_nv, xi_v : float, optional
        Valve flow coefficient [m^3/(s Pa^0.5)], natural frequency [rad/s] and
        damping [-] (default: the valve's).
    delay : float, optional
        A time delay of the controller [s], >= 0 (a digital controller's hold and
        computation; about half the sample time for a zero-order hold), as a Padé
        approximant of order ``pade_order`` in series with ``G``.
    pade_order : int
        Order of that approximant.
    tube : (control.LTI, control.LTI), optional
        The upper and lower tracking limits ``B_U``, ``B_L`` (Eqs. 29-30) whose unit-step responses bound the
        normalised force response in time, the specification as Sec. 4 defines it ("the force responses of the
        system always fall within ... upper and lower limits").
    tube_tolerance : float
        How far outside the tube [% of the step] still counts as inside (>= 0; 0: "strictly").
    reading : {"stated figures", "tube"}
        What ``misses_specs`` tests: the overshoot and settling time the specifications state, or the tube
        (needs ``tube``).

    Returns
    -------
    dict
        ``overshoot`` [%], ``settling_time`` [s] (1 % band; NaN if the response does not settle within the
        window), ``misses_specs`` (bool: under ``"stated figures"``, the overshoot exceeds ``overshoot_max`` or
        the settling time lies outside ``settling_range``; under ``"tube"``, the response leaves the tube by more
        than ``tube_tolerance``) and, with ``tube``, ``tube_excess`` [% of the step]: the largest excursion above
        ``B_U`` or below ``B_L`` over the window (0 for a response inside it: all three start at 0).

    Raises
    ------
    ValueError
        When ``x_p0`` is not finite or not inside the stroke, ``delay`` is negative, ``window`` is not positive,
        ``reading`` is unknown or ``"tube"`` without ``tube``, ``tube_tolerance`` is negative, or :func:`simulate`
        rejects an input.

    References
    ----------
    Sec. 5 and Fig. 8 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> import pathlib, mechrepro, control
    >>> from mechrepro.hydraulics import system_from_tables
    >>> sys = system_from_tables(pathlib.Path(mechrepro.__file__).parents[2] / "data" / "01-hydraulic-force-control",
    ...                          line="pipe")
    >>> sc = ForceStepScenario(step_force=4e3, step_time=2.0, t_start=1.5, t_end=3.0)
    >>> out = step_response_study(sys, sc, controller=control.tf([0.0005, 0.002], [1.0, 0.0]),
    ...                           prefilter=control.tf([484.0], [1.0, 44.0, 484.0]), overshoot_max=1.0,
    ...                           settling_range=(0.1, 0.3), f_v=3e4)
    >>> out["misses_specs"]
    False
    """
    cyl = system.cylinder
    changes = {k: float(v) for k, v in (("f_v", f_v), ("f_c", f_c)) if v is not None}
    valve_changes = {k: float(v) for k, v in (("k_vp", k_vp), ("omega_nv", omega_nv), ("xi_v", xi_v))
                     if v is not None}
    sys_ = replace(system, cylinder=replace(cyl, **changes) if changes else cyl,
                   valve=replace(system.valve, **valve_changes) if valve_changes else system.valve,
                   k_s=system.k_s if k_s is None else float(k_s))
    x0 = 0.0 if x_p0 is None else float(finite("x_p0", x_p0))
    if abs(x0) >= cyl.stroke / 2:
        raise ValueError(f"x_p0 must lie inside the stroke (|x_p0| < {cyl.stroke / 2!r} m), got {x_p0!r}")
    if delay is not None and float(nonnegative("delay", delay)) > 0:
        controller = controller * control.tf(*control.pade(float(delay), int(pade_order)))
    lo, hi = (float(x) for x in settling_range)
    if reading not in ("stated figures", "tube"):
        raise ValueError(f"reading must be 'stated figures' or 'tube', got {reading!r}")
    tol = float(nonnegative("tube_tolerance", tube_tolerance))
    t_end = min(scenario.step_time + float(positive("window", window)), scenario.disturbance_time)
    res = _step_simulation(sys_, scenario, t_end, controller, prefilter, float(positive("dt", dt)), x0)
    m = step_metrics(res.t, res.F_e, t0=scenario.step_time, final=scenario.step_force, initial=0.0)
    out = {**m, "misses_specs": not bool(m["overshoot"] <= overshoot_max and lo <= m["settling_time"] <= hi)}
    if tube is not None:
        after = res.t >= scenario.step_time
        t_rel, y = res.t[after] - scenario.step_time, res.F_e[after] / scenario.step_force
        upper, lower = (_unit_step(b, t_rel) for b in tube)
        out["tube_excess"] = 100.0 * float(max(np.max(y - upper), np.max(lower - y)))
        if reading == "tube":
            out["misses_specs"] = bool(out["tube_excess"] > tol)
    elif reading == "tube":
        raise ValueError("reading 'tube' needs the tracking limits: give tube=(upper, lower)")
    return out
