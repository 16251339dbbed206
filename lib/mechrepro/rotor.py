"""A dimensionless Jeffcott rotor with a breathing transverse crack under run-up.

The model of the cracked-rotor paper of SV-JME 64 (2018) 10, Eqs. (1)-(6),
with the repairs and choices it leaves open (each stated here):

- **Crack-direction stiffness, Eq. (2).** The extracted second branch reads
  ``... - sin(4 pi)/(8 pi) ...``; it must be ``sin(4 phi)/(8 pi)`` (the mirror
  of the fourth branch), which makes ``k_zeta(alpha, phi)`` continuous over
  the revolution (:func:`crack_stiffness`; tested at the four branch points).
  Its open value ``1 - alpha/pi + sin(4 alpha)/(4 pi)`` is exactly the ratio
  of the second moment of area of the shaft section without the circular
  segment of half-angle alpha, about the centre axis parallel to the crack
  edge, to that of the full circle.
- **The other stiffness terms of Eq. (3)** are not given. ``k_eta`` is taken
  by default from the second moment of the cracked section about the
  perpendicular centre axis (:func:`open_crack_stiffness`), breathing with
  the same opening fraction as ``k_zeta`` (``Rotor.k_eta = "section"``); the
  alternative ``"rigid"`` keeps ``k_eta = k`` (the crack weakens only its own
  direction, as in the simplest hinge models). ``k_zeta_eta = 0`` because the
  open section is symmetric about the crack direction. The neutral-axis shift
  is neglected, as in Eq. (2).
- **Nonlinear restoring forces** ``N_x, N_y`` (cited, not given): the form of
  Yamamoto and Ishida, *Linear and Nonlinear Rotordynamics* (Wiley, 2001),
  derived from the potential
  ``U = eps_c (x^3 + x y^2) + eps_s (x^2 y + y^3) + beta0 (x^2 + y^2)^2 / 4``:
  ``N_x = eps_c (3x^2 + y^2) + 2 eps_s x y + beta0 (x^2 + y^2) x`` and
  ``N_y = 2 eps_c x y + eps_s (x^2 + 3y^2) + beta0 (x^2 + y^2) y``
  (:func:`nonlinear_forces`). How the printed coefficients are normalised is
  not known; :mod:`mechrepro.cracked_rotor` sweeps factors on them.
- **Angles.** The rotor turns by ``Phi(t) = omega0 t + lambda t^2 / 2 + phi0``;
  the crack direction is ``Phi + beta`` (beta: crack against unbalance); the
  breathing angle of Eq. (2) is ``phi = Phi + beta - theta`` with theta the
  whirl (inclination) angle ``atan2(y, x)``, and Eq. (3) turns the crack-frame
  stiffness by the crack direction ``Phi + beta``.
- **Unbalance.** The inertia force of the eccentric mass is
  ``e (omega^2 cos Phi + lambda sin Phi, omega^2 sin Phi - lambda cos Phi)``;
  the extracted Eq. (4) prints ``+ e lambda cos`` in the second line, which
  is the sign of the tangential term reversed (``Rotor.tangential =
  "derived"`` or ``"printed"``).
- x is vertical: the gravity term of Eq. (4) is +1 (static deflection
  ``delta = m g / k`` is the length unit); time is in ``1/omega_n``, speeds in
  ``omega_n``, the run-up rate in ``omega_n^2``.

The integrators are compiled with numba (:func:`simulate`): a fixed-step RK4,
and an adaptive Dormand-Prince 5(4), the scheme of scipy's RK45, which copes
with the kinks of the breathing stiffness; ``benchmarks/rotor_benchmark.py``
compares the latter with ``scipy.integrate.solve_ivp`` on a plain Python
right-hand side (:func:`rhs_python`) at equal accuracy. Written by hand
because a Python right-hand side in ``solve_ivp`` is about 200 times slower.

The test rig of the paper's Sec. 4 is :class:`Rig`, its first critical speed
:func:`critical_speed`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .validation import finite, nonnegative, positive

__all__ = ["K_ETA_MODELS", "TANGENTIAL_TERMS", "Response", "Rig", "Rotor", "RunUp", "closing_branch_as_extracted",
           "crack_depth_ratio", "crack_half_angle", "crack_stiffness", "critical_speed", "nonlinear_forces",
           "open_crack_stiffness", "opening_degree", "opening_events", "revolution_envelope", "rhs_python", "simulate",
           "static_deflection"]

#: the models of the perpendicular stiffness k_eta of Eq. (3), which the paper does not give
K_ETA_MODELS = ("section", "rigid")
#: the sign of the tangential unbalance term of Eq. (4): as derived, or as printed in the second line
TANGENTIAL_TERMS = ("derived", "printed")


def _alpha(alpha) -> float:
    a = float(finite("the crack half-angle alpha", alpha))
    if not 0 <= a < math.pi / 2:
        raise ValueError(f"the crack half-angle alpha must lie in [0, pi/2), got {alpha!r}")
    return a


def crack_stiffness(alpha: float, phi):
    """Crack-direction stiffness ``k_zeta(alpha, phi) / k`` of Eq. (2), repaired.

    Parameters
    ----------
    alpha : float
        Crack half-angle [rad], in [0, pi/2) (0: no crack).
    phi : float or array_like
        Breathing angle [rad] (2 pi periodic): open for ``-pi/2 + alpha <= phi < pi/2 - alpha``,
        then closing, closed (``k_zeta = k``) and opening.

    Returns
    -------
    float or ndarray
        ``k_zeta / k`` [-].

    Raises
    ------
    ValueError
        If ``alpha`` is not finite or lies outside [0, pi/2), or ``phi`` is not finite.

    References
    ----------
    Eq. (2) of the paper, with ``sin(4 phi)`` for the extracted ``sin(4 pi)`` of the second branch.

    Examples
    --------
    >>> round(crack_stiffness(math.pi / 6, 0.0), 4), crack_stiffness(math.pi / 6, math.pi)
    (0.9022, 1.0)
    """
    a = _alpha(alpha)
    p = np.mod(finite("phi", phi) + math.pi / 2 - a, 2 * math.pi) - math.pi / 2 + a
    open_value = 1 - a / math.pi + math.sin(4 * a) / (4 * math.pi)
    out = np.ones_like(p)
    if a == 0:
        return out if out.ndim else float(out)
    is_open = p < math.pi / 2 - a
    closing = (p >= math.pi / 2 - a) & (p < math.pi / 2 + a)
    opening = (p >= 3 * math.pi / 2 - a) & (p < 3 * math.pi / 2 + a)
    out[is_open] = open_value
    with np.errstate(divide="ignore", invalid="ignore"):
        pc = p[closing]
        out[closing] = (0.75 - a / (2 * math.pi) + math.sin(4 * a) / (8 * math.pi) + pc / (2 * math.pi)
                        - np.sin(4 * pc) / (8 * math.pi) + (np.cos(pc) / np.sin(pc)) / math.pi
                        * (math.cos(a) ** 4 - np.sin(pc) ** 4))
        po = p[opening]
        out[opening] = (1.75 - a / (2 * math.pi) + math.sin(4 * a) / (8 * math.pi) - po / (2 * math.pi)
                        + np.sin(4 * po) / (8 * math.pi) - (np.cos(po) / np.sin(po)) / math.pi
                        * (math.cos(a) ** 4 - np.sin(po) ** 4))
    return out if out.ndim else float(out)


def closing_branch_as_extracted(alpha: float, phi):
    """The second (closing) branch of Eq. (2) as the extracted text prints it, with ``sin(4 pi)``.

    Only to show the extraction error: at ``phi = pi/2 + alpha`` it overshoots the closed value 1
    by ``sin(4 alpha) / (8 pi)`` (:func:`crack_stiffness` is the repaired, continuous form).

    Parameters
    ----------
    alpha : float
        Crack half-angle [rad], in [0, pi/2).
    phi : float or array_like
        Breathing angle [rad] within the closing branch ``[pi/2 - alpha, pi/2 + alpha)``.

    Returns
    -------
    float or ndarray
        ``k_zeta / k`` as extracted [-].

    Raises
    ------
    ValueError
        If ``alpha`` is not finite or lies outside [0, pi/2), or ``phi`` is not finite.

    References
    ----------
    The second branch of Eq. (2) of the paper, as printed.

    Examples
    --------
    >>> a = math.pi / 6
    >>> round(float(closing_branch_as_extracted(a, math.pi / 2 + a)) - 1.0, 4)  # sin(4 a) / (8 pi)
    0.0345
    """
    a = _alpha(alpha)
    p = finite("phi", phi)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = (0.75 - a / (2 * math.pi) + math.sin(4 * a) / (8 * math.pi) + p / (2 * math.pi)
               - math.sin(4 * math.pi) / (8 * math.pi) + (np.cos(p) / np.sin(p)) / math.pi
               * (math.cos(a) ** 4 - np.sin(p) ** 4))
    return out if np.ndim(out) else float(out)


@lru_cache(maxsize=64)
def _open_crack_stiffness(a: float) -> tuple[float, float]:
    from scipy.integrate import quad

    def strip(y, power):  # integral over the chord strip at height y of x^power dx
        half = math.sqrt(max(1 - y * y, 0.0))
        return 2 * half ** (power + 1) / (power + 1)

    i0 = math.pi / 4
    ix = quad(lambda y: y * y * strip(y, 0), math.cos(a), 1.0)[0]  # about the axis parallel to the chord
    iy = quad(lambda y: strip(y, 2), math.cos(a), 1.0)[0]  # about the perpendicular axis
    return 1 - ix / i0, 1 - iy / i0


def open_crack_stiffness(alpha: float) -> tuple[float, float]:
    """Stiffness ratios ``(k_zeta, k_eta) / k`` of the fully open crack.

    Second moments of area of the circle minus the circular segment of half-angle alpha,
    about the centre axes parallel and perpendicular to the crack edge, over ``pi R^4 / 4``
    (neutral-axis shift neglected, as in Eq. 2).

    Parameters
    ----------
    alpha : float
        Crack half-angle [rad], in [0, pi/2).

    Returns
    -------
    (float, float)
        ``k_zeta / k`` (equal to the open value of Eq. 2) and ``k_eta / k`` [-].

    Raises
    ------
    ValueError
        If ``alpha`` is not finite or lies outside [0, pi/2).

    References
    ----------
    The open branch of Eq. (2) and the ``k_eta`` of Eq. (3) of the paper (not given there; see the module
    docstring).

    Examples
    --------
    >>> [round(v, 4) for v in open_crack_stiffness(math.pi / 6)]
    [0.9022, 0.9941]
    """
    return _open_crack_stiffness(_alpha(alpha))


def crack_depth_ratio(alpha: float) -> float:
    """Depth of the straight-fronted crack of half-angle alpha over the shaft diameter, ``(1 - cos alpha) / 2``.

    Parameters
    ----------
    alpha : float
        Crack half-angle [rad], in [0, pi/2).

    Returns
    -------
    float
        Depth over diameter [-]: the circular segment cut by a chord that subtends ``2 alpha``.

    Raises
    ------
    ValueError
        If ``alpha`` is not finite or lies outside [0, pi/2).

    References
    ----------
    The crack of "about five per cent of the depth of the rotor's diameter" of Sec. 3.1 of the paper,
    and the half-angle alpha of Fig. 2 and Eq. (2).

    Examples
    --------
    >>> round(crack_depth_ratio(math.pi / 6), 4)
    0.067
    """
    return (1 - math.cos(_alpha(alpha))) / 2


def crack_half_angle(depth_ratio: float) -> float:
    """The half-angle of the straight-fronted crack of a given depth: the inverse of :func:`crack_depth_ratio`.

    Parameters
    ----------
    depth_ratio : float
        Crack depth over shaft diameter [-], in ``[0, 0.5)``.

    Returns
    -------
    float
        Half-angle alpha [rad], ``acos(1 - 2 depth_ratio)``.

    Raises
    ------
    ValueError
        If ``depth_ratio`` is not finite or lies outside [0, 0.5).

    Examples
    --------
    >>> round(math.degrees(crack_half_angle(0.05)), 2)
    25.84
    >>> round(crack_half_angle(crack_depth_ratio(math.pi / 6)), 12) == round(math.pi / 6, 12)
    True
    """
    d = float(finite("the crack depth ratio", depth_ratio))
    if not 0 <= d < 0.5:
        raise ValueError(f"the crack depth ratio must lie in [0, 0.5) (at most half the diameter), got {depth_ratio!r}")
    return math.acos(1 - 2 * d)


def nonlinear_forces(x, y, beta0: float, eps_c: float, eps_s: float):
    """Nonlinear restoring forces ``N_x, N_y`` of Eq. (4) (Yamamoto & Ishida's form).

    Parameters
    ----------
    x, y : float or array_like
        Displacements [delta].
    beta0 : float
        Symmetric (cubic) nonlinear coefficient [-].
    eps_c, eps_s : float
        Asymmetric (quadratic) nonlinear coefficients [-].

    Returns
    -------
    (ndarray, ndarray)
        ``N_x, N_y`` [k delta], the gradient of the potential in the module docstring.

    References
    ----------
    Eq. (1) of the paper (cited there as ref. [16]); Yamamoto & Ishida (2001).

    Examples
    --------
    >>> [float(f) for f in nonlinear_forces(1.0, 0.0, 0.1, 0.1, 0.1)]
    [0.4, 0.1]
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    r2 = x * x + y * y
    nx = eps_c * (3 * x * x + y * y) + 2 * eps_s * x * y + beta0 * r2 * x
    ny = 2 * eps_c * x * y + eps_s * (x * x + 3 * y * y) + beta0 * r2 * y
    return nx, ny


@dataclass(frozen=True)
class Rotor:
    """Dimensionless parameters of Eq. (4), and the model choices the paper leaves open.

    The defaults are the computational parameters of Sec. 3 of the paper and its crack angle of
    Sec. 3.1; the units are those of Eq. (4): lengths in ``delta = m g / k``, time in ``1/omega_n``.

    Parameters
    ----------
    damping : float
        ``c / (m omega_n)`` [-] (the paper: 0.1).
    unbalance : float
        ``e / delta`` [-] (the paper: 0.1).
    alpha : float
        Crack half-angle [rad], in [0, pi/2); 0 is the healthy rotor (the paper: pi/6).
    beta : float
        Angle between crack direction and unbalance [rad] (the paper: 0).
    beta0 : float
        Symmetric nonlinear coefficient ``beta^(0)`` [-] (the paper: 0.1).
    eps_c, eps_s : float
        Asymmetric nonlinear coefficients ``eps_c^(1), eps_s^(1)`` [-] (the paper: 0.1).
    gravity : float
        The gravity term of Eq. (4) [-] (1 in the units of the static deflection).
    k_eta : str
        Model of the perpendicular stiffness of Eq. (3), one of :data:`K_ETA_MODELS`.
    tangential : str
        Sign of the tangential unbalance term, one of :data:`TANGENTIAL_TERMS`.

    Raises
    ------
    ValueError
        If ``alpha`` lies outside [0, pi/2), ``damping`` or ``unbalance`` is negative, any number is not
        finite, or ``k_eta`` or ``tangential`` is not one of its models.

    References
    ----------
    Eqs. (1)-(4) and Sec. 3 of the paper.

    Examples
    --------
    >>> from dataclasses import replace
    >>> healthy = replace(Rotor(), alpha=0.0)
    >>> healthy.alpha, healthy.damping
    (0.0, 0.1)
    """

    damping: float = 0.1
    unbalance: float = 0.1
    alpha: float = math.pi / 6
    beta: float = 0.0
    beta0: float = 0.1
    eps_c: float = 0.1
    eps_s: float = 0.1
    gravity: float = 1.0
    k_eta: str = "section"
    tangential: str = "derived"

    def __post_init__(self):
        _alpha(self.alpha)
        nonnegative("the damping c", self.damping)
        nonnegative("the unbalance e", self.unbalance)
        for name in ("beta", "beta0", "eps_c", "eps_s", "gravity"):
            finite(name, getattr(self, name))
        if self.k_eta not in K_ETA_MODELS:
            raise ValueError(f"k_eta must be one of {K_ETA_MODELS}, got {self.k_eta!r}")
        if self.tangential not in TANGENTIAL_TERMS:
            raise ValueError(f"tangential must be one of {TANGENTIAL_TERMS}, got {self.tangential!r}")

    def stiffness_open(self) -> tuple[float, float]:
        """``(k_zeta, k_eta) / k`` of the fully open crack under this rotor's ``k_eta`` model.

        Returns
        -------
        (float, float)
            ``k_zeta / k`` (:func:`open_crack_stiffness`) and ``k_eta / k`` [-]: the section's value for
            ``k_eta="section"``, 1 for ``"rigid"``.
        """
        kz, ke = open_crack_stiffness(self.alpha)
        return kz, (ke if self.k_eta == "section" else 1.0)


@dataclass(frozen=True)
class RunUp:
    """A run-up at constant rate: ``omega(t) = omega0 + lam t`` for ``0 <= t <= t_end``.

    A negative rate is a run-down (the deceleration of the paper's Conclusion 2); the speed
    must stay non-negative, ``omega0 + lam t_end >= 0``. Eq. (4) holds for either sign: its
    tangential unbalance term is ``e lambda`` with the signed rate.

    Parameters
    ----------
    lam : float
        Run-up rate ``lambda / omega_n^2`` [-]: positive (run-up), 0 (constant speed) or negative
        (run-down).
    t_end : float
        Time horizon [1/omega_n], positive.
    omega0 : float
        Start speed [omega_n], non-negative.
    phi0 : float
        Initial rotation angle [rad].

    Raises
    ------
    ValueError
        If a number is not finite, ``t_end`` is not positive, ``omega0`` is negative, or a run-down
        would reverse the rotation before ``t_end``.

    References
    ----------
    The phase ``omega0 t + lambda t^2 / 2 + phi0`` of Eqs. (1) and (4) of the paper.

    Examples
    --------
    >>> run = RunUp.to_speed(0.01, 2.5, omega0=0.2)
    >>> round(run.t_end, 9), round(run.omega_end, 9)
    (230.0, 2.5)
    >>> down = RunUp.to_speed(-0.01, 0.2, omega0=2.5)  # a run-down
    >>> round(down.t_end, 9), round(down.omega_end, 9)
    (230.0, 0.2)
    """

    lam: float
    t_end: float
    omega0: float = 0.0
    phi0: float = 0.0

    def __post_init__(self):
        finite("the run-up rate lam", self.lam)
        positive("the time horizon t_end", self.t_end)
        nonnegative("the start speed omega0", self.omega0)
        finite("phi0", self.phi0)
        if self.omega0 + self.lam * self.t_end < -1e-12 * max(1.0, self.omega0):
            raise ValueError(f"the run-up rate lam = {self.lam!r} would reverse the rotation before t_end = "
                             f"{self.t_end!r} (start speed {self.omega0!r}): the speed must stay non-negative")

    @classmethod
    def to_speed(cls, lam: float, omega_end: float, *, omega0: float = 0.0, phi0: float = 0.0) -> RunUp:
        """The run-up (or run-down) from ``omega0`` to ``omega_end`` at rate ``lam``.

        Parameters
        ----------
        lam : float
            Rate ``lambda / omega_n^2`` [-]: positive for a run-up, negative for a run-down.
        omega_end : float
            End speed [omega_n]: above ``omega0`` for a run-up, below it for a run-down.
        omega0 : float, keyword-only
            Start speed [omega_n], non-negative.
        phi0 : float, keyword-only
            Initial rotation angle [rad].

        Returns
        -------
        RunUp
            With ``t_end = (omega_end - omega0) / lam`` [1/omega_n].

        Raises
        ------
        ValueError
            If ``lam`` is 0 or not finite, ``omega_end`` lies on the wrong side of ``omega0`` for the sign
            of ``lam``, or the run-up is invalid (see the class).
        """
        finite("the run-up rate lam", lam)
        if lam > 0 and not omega_end > omega0:
            raise ValueError(f"omega_end ({omega_end!r}) must exceed omega0 ({omega0!r}) for a run-up")
        if lam < 0 and not omega_end < omega0:
            raise ValueError(f"omega_end ({omega_end!r}) must lie below omega0 ({omega0!r}) for a run-down")
        if lam == 0:
            raise ValueError("the run-up rate lam must not be 0 to reach another speed")
        return cls(lam=float(lam), t_end=(omega_end - omega0) / lam, omega0=float(omega0), phi0=float(phi0))

    @property
    def omega_end(self) -> float:
        """Speed at ``t_end`` [omega_n]."""
        return self.omega0 + self.lam * self.t_end

    def rotation(self, t):
        """Rotation angle ``Phi(t) = omega0 t + lam t^2 / 2 + phi0`` [rad].

        Parameters
        ----------
        t : float or array_like
            Time [1/omega_n].

        Returns
        -------
        ndarray
            ``Phi`` [rad] at each time (0-d for a scalar).

        Examples
        --------
        >>> float(RunUp(lam=2.0, t_end=1.0, omega0=1.0).rotation(1.0))
        2.0
        """
        t = np.asarray(t, dtype=float)
        return self.omega0 * t + 0.5 * self.lam * t * t + self.phi0

    def speed(self, t):
        """Running speed ``omega(t) = omega0 + lam t`` [omega_n].

        Parameters
        ----------
        t : float or array_like
            Time [1/omega_n].

        Returns
        -------
        ndarray
            ``omega`` [omega_n] at each time (0-d for a scalar).
        """
        return self.omega0 + self.lam * np.asarray(t, dtype=float)


@dataclass(frozen=True)
class Response:
    """A run-up response of Eq. (4).

    Made by :func:`simulate`; the fields are stored as given, not checked.

    Parameters
    ----------
    t : ndarray
        Time [1/omega_n].
    x, y : ndarray
        Vertical and horizontal displacement [delta].
    omega : ndarray
        Running speed [omega_n].
    rotation : ndarray
        Rotation angle Phi [rad].
    breathing : ndarray
        Breathing angle phi of Eq. (2) [rad], ``rotation + beta - atan2(y, x)``.

    References
    ----------
    Eqs. (2) and (4) of the paper.

    Examples
    --------
    >>> resp = simulate(Rotor(alpha=0.0), RunUp(lam=0.0, t_end=10.0, omega0=0.5))
    >>> list(resp.to_frame().columns), round(resp.summary()["omega_end"], 3)
    (['t', 'x', 'y', 'omega', 'rotation', 'breathing'], 0.5)
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    omega: np.ndarray
    rotation: np.ndarray
    breathing: np.ndarray

    @property
    def radius(self) -> np.ndarray:
        """Whirl radius ``R = sqrt(x^2 + y^2)`` [delta] of Eq. (5)."""
        return np.hypot(self.x, self.y)

    def to_frame(self):
        """The response as a pandas DataFrame, one column per signal.

        Returns
        -------
        pandas.DataFrame
            Columns ``t``, ``x``, ``y``, ``omega``, ``rotation``, ``breathing`` (units as in the class).
        """
        import pandas as pd

        return pd.DataFrame({k: getattr(self, k) for k in ("t", "x", "y", "omega", "rotation", "breathing")})

    def summary(self) -> dict:
        """Span, speeds and the largest whirl radius (and the speed where it occurs).

        Returns
        -------
        dict
            ``t_end`` [1/omega_n], ``omega_start`` and ``omega_end`` [omega_n], ``max_radius`` [delta] and
            ``omega_at_max_radius`` [omega_n], all floats.
        """
        r = self.radius
        i = int(np.argmax(r))
        return {"t_end": float(self.t[-1]), "omega_start": float(self.omega[0]), "omega_end": float(self.omega[-1]),
                "max_radius": float(r[i]), "omega_at_max_radius": float(self.omega[i])}


def _forcing_sign(rotor: Rotor) -> float:
    return -1.0 if rotor.tangential == "derived" else 1.0


def rhs_python(t: float, s, rotor: Rotor, run: RunUp) -> list:
    """Right-hand side of Eq. (4) in plain Python (the reference of the benchmark and the tests).

    Parameters
    ----------
    t : float
        Time [1/omega_n].
    s : sequence of 4 floats
        State ``(x, y, vx, vy)`` [delta, delta/(1/omega_n)].
    rotor : Rotor
        Parameters and model choices.
    run : RunUp
        The speed programme.

    Returns
    -------
    list of 4 floats
        ``(vx, vy, ax, ay)`` [delta/(1/omega_n), delta/(1/omega_n)^2].

    References
    ----------
    Eqs. (2)-(4) of the paper.

    Examples
    --------
    >>> still = Rotor(alpha=0.0, beta0=0.0, eps_c=0.0, eps_s=0.0, unbalance=0.0)
    >>> rhs_python(0.0, [1.0, 0.0, 0.0, 0.0], still, RunUp(lam=0.0, t_end=1.0))  # at rest, gravity balanced
    [0.0, 0.0, 0.0, 0.0]
    """
    x, y, vx, vy = s
    rot = float(run.rotation(t))
    w = run.omega0 + run.lam * t
    psi = rot + rotor.beta
    theta = math.atan2(y, x)
    kz_open, ke_open = rotor.stiffness_open()
    kz = float(crack_stiffness(rotor.alpha, psi - theta))
    frac = 0.0 if kz_open == 1.0 else (1.0 - kz) / (1.0 - kz_open)
    ke = 1.0 - (1.0 - ke_open) * frac
    c2, s2 = math.cos(psi) ** 2, math.sin(psi) ** 2
    kx, ky, kxy = kz * c2 + ke * s2, kz * s2 + ke * c2, (kz - ke) * math.sin(psi) * math.cos(psi)
    nx, ny = nonlinear_forces(x, y, rotor.beta0, rotor.eps_c, rotor.eps_s)
    e = rotor.unbalance
    fx = rotor.gravity + e * (w * w * math.cos(rot) + run.lam * math.sin(rot))
    fy = e * (w * w * math.sin(rot) + _forcing_sign(rotor) * run.lam * math.cos(rot))
    ax = fx - rotor.damping * vx - kx * x - kxy * y - float(nx)
    ay = fy - rotor.damping * vy - ky * y - kxy * x - float(ny)
    return [vx, vy, ax, ay]


def _kernel():
    from ._rotor_kernels import integrate, integrate_adaptive

    return integrate, integrate_adaptive


_INTEGRATE = None


def simulate(rotor: Rotor, run: RunUp, *, dt: float = 0.01, sample_every: int = 1, state0=None,
             rtol: float | None = None) -> Response:
    """Integrate Eq. (4) over a run-up, compiled with numba.

    Parameters
    ----------
    rotor : Rotor
        Parameters and model choices.
    run : RunUp
        Start speed, rate and horizon ``t_end`` (from ``t = 0``).
    dt : float, keyword-only
        Step of the fixed-step RK4 [1/omega_n]; with ``rtol``, the output interval is
        ``dt * sample_every``.
    sample_every : int, keyword-only
        Keep every ``sample_every``-th step (a positive integer).
    state0 : None, "static" or sequence of 4 floats, keyword-only
        Initial ``(x, y, vx, vy)``; None: at rest at the linear static deflection
        ``(gravity, 0)``; ``"static"``: at rest at the static equilibrium of the
        nonlinear rotor (:func:`static_deflection`).
    rtol : float, optional, keyword-only
        Use the adaptive Dormand-Prince 5(4) (scipy's RK45 scheme) with this relative
        tolerance (absolute tolerance ``rtol / 100``) instead of the RK4.

    Returns
    -------
    Response
        The samples from ``t = 0`` to ``t_end``.

    Raises
    ------
    ValueError
        If ``dt`` or ``rtol`` is not positive, ``sample_every`` is not a positive integer, ``state0`` is
        neither None, ``"static"`` nor four finite numbers, or no static equilibrium is found
        (:func:`static_deflection`).

    References
    ----------
    Eq. (4) of the paper (the Runge-Kutta method of its Sec. 3).

    Examples
    --------
    >>> resp = simulate(Rotor(), RunUp.to_speed(0.01, 2.5), state0="static")
    >>> s = resp.summary()
    >>> round(s["omega_end"], 2), 1.0 < s["omega_at_max_radius"] < 1.6
    (2.5, True)
    """
    global _INTEGRATE
    positive("the step dt", dt)
    if int(sample_every) != sample_every or sample_every < 1:
        raise ValueError(f"sample_every must be a positive integer, got {sample_every!r}")
    if _INTEGRATE is None:
        _INTEGRATE = _kernel()
    kz_open, ke_open = rotor.stiffness_open()
    prm = np.array([rotor.damping, rotor.unbalance, rotor.alpha, rotor.beta, rotor.beta0, rotor.eps_c, rotor.eps_s,
                    rotor.gravity, run.omega0, run.lam, run.phi0, kz_open, ke_open, _forcing_sign(rotor)])
    if isinstance(state0, str):
        if state0 != "static":
            raise ValueError(f"state0 must be None, 'static' or (x, y, vx, vy), got {state0!r}")
        state0 = [*static_deflection(rotor), 0.0, 0.0]
    s0 = finite("state0", state0 if state0 is not None else [rotor.gravity, 0.0, 0.0, 0.0])
    if s0.shape != (4,):
        raise ValueError(f"state0 must hold (x, y, vx, vy), got shape {s0.shape}")
    if rtol is not None:  # adaptive Dormand-Prince 5(4), output every sample_every * dt
        positive("rtol", rtol)
        t = np.linspace(0.0, run.t_end, int(math.ceil(run.t_end / (dt * sample_every))) + 1)
        states = np.empty((t.size, 4))
        _INTEGRATE[1](s0, t, rtol, rtol * 1e-2, prm, states)
        x, y = states[:, 0], states[:, 1]
    else:  # fixed-step RK4
        n = int(math.ceil(run.t_end / dt))
        out = np.empty((n // int(sample_every) + 2, 5))
        k = _INTEGRATE[0](s0, 0.0, run.t_end / n, n, int(sample_every), prm, out)
        t, x, y = out[:k, 0], out[:k, 1], out[:k, 2]
    rot = run.rotation(t)
    return Response(t, x, y, run.speed(t), rot, rot + rotor.beta - np.arctan2(y, x))


def static_deflection(rotor: Rotor) -> tuple[float, float]:
    """Static position of the uncracked nonlinear rotor under gravity.

    The root of ``x + N_x = gravity, y + N_y = 0`` (Eq. 4 at rest with ``k = 1``). The
    asymmetric term ``eps_s`` pushes it sideways: ``N_y(x, 0) = eps_s x^2``. It is the
    natural starting state of a run-up from rest.

    Parameters
    ----------
    rotor : Rotor
        Parameters (only ``gravity``, ``beta0``, ``eps_c`` and ``eps_s`` enter).

    Returns
    -------
    (float, float)
        ``(x, y)`` [delta].

    Raises
    ------
    ValueError
        If the root finder finds no equilibrium near the linear deflection ``(gravity, 0)``.

    Examples
    --------
    >>> x0, y0 = static_deflection(Rotor(beta0=0.0, eps_c=0.0, eps_s=0.0))
    >>> round(x0, 12), round(y0, 12)
    (1.0, 0.0)
    """
    from scipy.optimize import root

    def balance(s):
        nx, ny = nonlinear_forces(s[0], s[1], rotor.beta0, rotor.eps_c, rotor.eps_s)
        return [s[0] + float(nx) - rotor.gravity, s[1] + float(ny)]

    sol = root(balance, [rotor.gravity, 0.0], tol=1e-13)
    if np.max(np.abs(balance(sol.x))) > 1e-10:  # judged by the residual (the solver may stall at 1e-16)
        raise ValueError(f"no static equilibrium found near the linear deflection: {sol.message}")
    return float(sol.x[0]), float(sol.x[1])


def opening_degree(response: Response, crack_depth: float, length: float) -> np.ndarray:
    """Crack opening and closing degree, Eqs. (5)-(6).

    ``p = tau cos(phi)`` with ``tau = 4 a R / sqrt(l^2 + 4 R^2)`` and ``R = sqrt(x^2 + y^2)``
    while the crack faces the tension side (``|phi| <= pi/2``), 0 otherwise.

    Parameters
    ----------
    response : Response
        The run-up response (:func:`simulate`).
    crack_depth : float
        Crack depth a [delta] (the displacements' length unit), positive.
    length : float
        Rotor length l [delta] (same unit), positive.

    Returns
    -------
    ndarray
        p at each sample, in the unit of ``crack_depth`` [delta] (``tau`` of Eq. 5 is a length).
        For ``R << l``, ``p = (4 a / l) R cos(phi)``.

    Raises
    ------
    ValueError
        If ``crack_depth`` or ``length`` is not positive.

    References
    ----------
    Eqs. (5)-(6) of the paper.

    Examples
    --------
    >>> resp = simulate(Rotor(), RunUp(lam=0.0, t_end=20.0, omega0=0.5))
    >>> p = opening_degree(resp, crack_depth=0.05, length=10.0)
    >>> bool(p.min() >= 0 and p.max() > 0)
    True
    """
    positive("the crack depth", crack_depth)
    positive("the rotor length", length)
    r = response.radius
    tau = 4 * crack_depth * r / np.sqrt(length ** 2 + 4 * r ** 2)
    phi = np.mod(response.breathing + math.pi, 2 * math.pi) - math.pi
    return np.where(np.abs(phi) <= math.pi / 2, tau * np.cos(phi), 0.0)


def opening_events(p) -> np.ndarray:
    """Indices at which the crack starts to open: ``p`` (Eq. 6) rises from 0 to a positive value.

    Parameters
    ----------
    p : array_like
        Opening degree samples (:func:`opening_degree`; any unit).

    Returns
    -------
    ndarray of int
        The indices ``i`` with ``p[i] > 0`` and ``p[i - 1] <= 0``.

    Raises
    ------
    ValueError
        If ``p`` is not finite.

    References
    ----------
    The "crack's opening and closing number" of Sec. 3.2 of the paper.

    Examples
    --------
    >>> opening_events([0, 0.1, 0.2, 0, 0, 0.3, 0, 0.1]).tolist()
    [1, 5, 7]
    """
    p = finite("p", p)
    return np.flatnonzero((p[1:] > 0) & (p[:-1] <= 0)) + 1


def revolution_envelope(response: Response, values) -> tuple[np.ndarray, np.ndarray]:
    """The largest of ``values`` within each complete revolution of the rotor.

    Parameters
    ----------
    response : Response
        The run-up response (:func:`simulate`), for its times and rotation angle.
    values : array_like
        Samples on ``response.t`` (e.g. the opening degree), in any unit.

    Returns
    -------
    (ndarray, ndarray)
        The time at the start of each complete revolution and the maximum within it (the
        envelope a plot of ``values`` shows): [1/omega_n] and the unit of ``values``.

    Raises
    ------
    ValueError
        If ``values`` is not finite or not sampled on ``response.t``, or the response covers less than
        one complete revolution.

    Examples
    --------
    >>> resp = simulate(Rotor(), RunUp(lam=0.0, t_end=20 * math.pi, omega0=1.0))
    >>> t0, peaks = revolution_envelope(resp, resp.x)
    >>> t0.size
    10
    """
    v = finite("values", values)
    if v.shape != response.t.shape:
        raise ValueError(f"values must be sampled on the response's times {response.t.shape}, got {v.shape}")
    turn = np.floor((response.rotation - response.rotation[0]) / (2 * math.pi)).astype(int)
    bounds = np.concatenate([[0], np.flatnonzero(np.diff(turn)) + 1])  # first sample of each revolution
    if bounds.size < 2:
        raise ValueError("the response covers less than one complete revolution")
    peaks = np.maximum.reduceat(v, bounds)[:-1]  # the last revolution is incomplete
    return response.t[bounds[:-1]], peaks


@dataclass(frozen=True)
class Rig:
    """The test rig of Sec. 4.1: a shaft with a disc at midspan (SI units).

    Parameters
    ----------
    shaft_diameter, shaft_length : float
        Shaft diameter and length [m] (the paper: 0.010 and 0.505).
    disc_diameter, disc_thickness : float
        Disc diameter and thickness [m] (the paper: 0.100 and 0.020).
    modulus : float
        Young's modulus [Pa] (steel, not printed: 206 GPa).
    density : float
        Density [kg/m^3] (steel, not printed: 7850).

    Raises
    ------
    ValueError
        If any field is not finite and positive.

    References
    ----------
    Sec. 4.1 and Fig. 9 of the paper.

    Examples
    --------
    >>> round(Rig().disc_mass, 3), round(Rig().shaft_mass, 3)
    (1.233, 0.311)
    """

    shaft_diameter: float = 0.010
    shaft_length: float = 0.505
    disc_diameter: float = 0.100
    disc_thickness: float = 0.020
    modulus: float = 206e9
    density: float = 7850.0

    def __post_init__(self):
        for name in ("shaft_diameter", "shaft_length", "disc_diameter", "disc_thickness", "modulus", "density"):
            positive(name, getattr(self, name))

    @property
    def disc_mass(self) -> float:
        """Mass of the disc, a steel cylinder [kg]."""
        return self.density * math.pi * self.disc_diameter ** 2 / 4 * self.disc_thickness

    @property
    def shaft_mass(self) -> float:
        """Mass of the shaft, a steel cylinder [kg]."""
        return self.density * math.pi * self.shaft_diameter ** 2 / 4 * self.shaft_length


def critical_speed(rig: Rig, *, stiffness_coefficient: float = 48.0, shaft_mass_share: float = 0.0) -> float:
    """First critical speed [Hz] of the rig's shaft carrying its disc at midspan.

    ``sqrt(k / m) / 2 pi`` with the bending stiffness at midspan ``k = C E I / L^3``,
    ``I = pi d^4 / 64``, and the disc mass plus a share of the shaft mass.

    Parameters
    ----------
    rig : Rig
        Shaft and disc dimensions and material.
    stiffness_coefficient : float, keyword-only
        C [-], positive: 48 for a simply supported shaft (both bearings let it tilt), 768/7 = 109.7 for
        one end clamped (a bearing that stops the tilt), 192 for both ends clamped.
    shaft_mass_share : float, keyword-only
        Share [-], non-negative, of the shaft mass lumped at the disc (0: massless shaft; 17/35 = 0.486:
        Rayleigh's value for the simply supported shaft).

    Returns
    -------
    float
        [Hz]. Bearing compliance is neglected (ball bearings are some hundred times stiffer
        than this shaft).

    Raises
    ------
    ValueError
        If ``stiffness_coefficient`` is not positive or ``shaft_mass_share`` is negative.

    Examples
    --------
    >>> round(critical_speed(Rig()), 1)
    27.8
    """
    positive("stiffness_coefficient", stiffness_coefficient)
    nonnegative("shaft_mass_share", shaft_mass_share)
    i = math.pi * rig.shaft_diameter ** 4 / 64
    k = stiffness_coefficient * rig.modulus * i / rig.shaft_length ** 3
    m = rig.disc_mass + shaft_mass_share * rig.shaft_mass
    return math.sqrt(k / m) / (2 * math.pi)
