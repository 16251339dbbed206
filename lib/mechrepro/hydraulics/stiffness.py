"""Hydraulic stiffness of a cylinder with its lines, and hose sizing (Eqs. 13, 22-28).

Parameter objects: :class:`Cylinder` (area, stroke, mass, friction),
:class:`Fluid` (bulk moduli), and the line between valve and cylinder, a
rigid :class:`Pipe` or a :class:`Hose` of high volumetric expansion.

* hydraulic stiffness ``beta_e (A_A^2/V_A + A_B^2/V_B)`` (Eq. 13,
  :func:`two_chamber_stiffness`), its maximum at a stroke end (Eq. 23,
  :func:`stiffness_max`) and minimum at mid-stroke (Eq. 24,
  :func:`stiffness_min`);
* hose diameter (Eq. 22), static hose bulk modulus from catalogue data
  (Eq. 27), effective bulk modulus of oil and hose (Eq. 25);
* the hose length for a stiffness (Eq. 28, :func:`hose_length_for_stiffness`)
  and its inverse derived directly from Eqs. (24), (25), (27)
  (:func:`stiffness_for_hose_length`), and the slope ``eps = dE/dp`` that
  gives a stiffness (:func:`hose_eps_for_stiffness`).

What Eq. (28) assumes (checked algebraically and by the tests): Eq. (24) at
mid-stroke with ``V_ho = pi D_ho^2 L_ho / 4`` per chamber and *one* effective
bulk modulus ``beta_e`` of Eq. (25) applied to the whole trapped volume
``A_u L / 2 + V_ho`` of each chamber (the oil in the cylinder is given the
hose-softened modulus too), no pipe volume; ``r_2`` in Eqs. (25), (28) is
``r_beta``. With that reading Eq. (28) is the exact inverse of
(24)+(25)+(27). Eq. (23) is exactly the two-chamber form at a stroke end.
In :func:`two_chamber_stiffness` the piston position is measured from the end
of chamber A as in Eqs. (23)-(24) (``0 <= x_p <= L``).

Written by hand from the paper's equations (no library sizes hoses).

References
----------
Ledezma Perez, De Pieri, De Negri, SV-JME 64 (2018) 10, 579-589,
doi:10.5545/sv-jme.2018.5339, Eqs. (13), (22)-(28), Table 3.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..validation import check_fields, finite, nonnegative, positive, scalar_or_array

__all__ = [
    "Cylinder",
    "Fluid",
    "Hose",
    "Pipe",
    "bulk_modulus_for_stiffness",
    "effective_bulk_modulus",
    "effective_bulk_modulus_static",
    "fluid_modulus_for_stiffness",
    "hose_diameter",
    "hose_eps_for_stiffness",
    "hose_length_for_stiffness",
    "hose_static_bulk_modulus",
    "hydraulic_stiffness",
    "line_volume",
    "next_hose_size",
    "stiffness_for_hose_length",
    "stiffness_max",
    "stiffness_min",
    "two_chamber_stiffness",
]


@dataclass(frozen=True)
class Cylinder:
    """A double-rod (symmetric) cylinder with its moving mass and friction (Table 3).

    Parameters
    ----------
    a_u : float
        Useful piston area ``A_u = A_A = A_B`` [m^2], > 0.
    stroke : float
        Piston stroke ``L`` [m], > 0.
    m : float
        Moving mass ``M`` [kg], > 0.
    f_v : float
        Viscous friction coefficient ``f_v`` [N s/m], >= 0 (Eq. 15; Table 2 gives 100 to 3e4).
    f_c : float
        Coulomb friction [N], >= 0, smoothed as ``f_c tanh(v/v_c)`` in the
        nonlinear model (a model element of ours; default 0).
    v_c : float
        Velocity scale of the smoothed Coulomb friction [m/s], > 0.

    Raises
    ------
    ValueError
        When a field is not a number or breaks its bound (``a_u``, ``stroke``, ``m``, ``v_c`` > 0; ``f_v``, ``f_c`` >= 0).

    Examples
    --------
    >>> Cylinder(a_u=1.5833e-3, stroke=0.5, m=13.1, f_v=100.0).m
    13.1
    """

    a_u: float
    stroke: float
    m: float
    f_v: float = 0.0
    f_c: float = 0.0
    v_c: float = 1e-3

    def __post_init__(self):
        check_fields(self, positive_fields=("a_u", "stroke", "m", "v_c"), nonnegative_fields=("f_v", "f_c"))

    @property
    def half_volume(self) -> float:
        """Oil volume of one chamber at mid-stroke, ``A_u L / 2`` [m^3]."""
        return self.a_u * self.stroke / 2.0


@dataclass(frozen=True)
class Fluid:
    """Bulk moduli of the hydraulic oil.

    Parameters
    ----------
    beta_e : float
        Effective bulk modulus of the oil in the cylinder and in rigid lines [Pa]
        (Table 3: 1.2e9 Pa), > 0.
    beta_0 : float, optional
        Bulk modulus of the fluid itself, ``beta_0`` of Eq. (25), combined with a
        hose's modulus [Pa] (not printed by the paper; default ``beta_e``).

    Raises
    ------
    ValueError
        When a modulus is not a positive number.

    Examples
    --------
    >>> Fluid(beta_e=1.2e9).beta_0
    1200000000.0
    """

    beta_e: float
    beta_0: float | None = None

    def __post_init__(self):
        if self.beta_0 is None:
            object.__setattr__(self, "beta_0", self.beta_e)
        check_fields(self, positive_fields=("beta_e", "beta_0"))


@dataclass(frozen=True)
class Pipe:
    """A rigid pipe between valve and one chamber.

    Parameters
    ----------
    d : float
        Inner diameter ``D_p`` [m], > 0.
    length : float
        Length ``L_p`` [m], >= 0.

    Raises
    ------
    ValueError
        When ``d`` is not positive or ``length`` is negative (or either is not a number).

    Examples
    --------
    >>> round(Pipe(d=10.5e-3, length=0.5).volume * 1e5, 4)
    4.3295
    """

    d: float
    length: float

    def __post_init__(self):
        check_fields(self, positive_fields=("d",), nonnegative_fields=("length",))

    @property
    def volume(self) -> float:
        """Oil volume ``pi D^2 L / 4`` [m^3]."""
        return float(line_volume(self.d, self.length))

    def bulk_modulus(self, fluid: Fluid) -> float:
        """Effective bulk modulus of the chamber oil with this line [Pa]: the fluid's ``beta_e`` (the pipe is rigid).

        Parameters
        ----------
        fluid : Fluid
            The oil.

        Returns
        -------
        float
            ``fluid.beta_e`` [Pa].
        """
        return fluid.beta_e


@dataclass(frozen=True)
class Hose:
    """A hose of high volumetric expansion between valve and one chamber (Table 3, Sec. 3.3).

    Parameters
    ----------
    d : float
        Inner diameter ``D_ho`` [m], > 0.
    length : float
        Length ``L_ho`` [m], >= 0.
    expansion : float
        Volumetric expansion ``E = Delta V_ho / L_ho`` at the working pressure
        [m^3/m], >= 0 (catalogue value).
    eps : float
        ``eps = dE/dp``, slope of the catalogue's E-versus-p line [m^3/(m Pa)], > 0
        (not printed by the paper).
    r_beta : float
        Ratio of dynamic to static hose bulk modulus ``beta_ho/beta_hoSS`` [-], > 0
        (``r_2`` of Eqs. 25, 28; 4 to 5 for nylon braid hoses).

    Raises
    ------
    ValueError
        When ``d``, ``eps`` or ``r_beta`` is not positive, or ``length`` or ``expansion`` is negative
        (or a field is not a number).

    Examples
    --------
    >>> h = Hose(d=12.7e-3, length=1.5, expansion=1.56e-5, eps=1.56e-5 / 7e6, r_beta=5.0)
    >>> round(h.static_bulk_modulus / 1e7, 3)
    6.384
    """

    d: float
    length: float
    expansion: float
    eps: float
    r_beta: float

    def __post_init__(self):
        check_fields(self, positive_fields=("d", "eps", "r_beta"), nonnegative_fields=("length", "expansion"))

    @property
    def volume(self) -> float:
        """Oil volume ``pi D^2 L / 4`` [m^3] at rest."""
        return float(line_volume(self.d, self.length))

    @property
    def static_bulk_modulus(self) -> float:
        """Static hose bulk modulus ``beta_hoSS`` of Eq. (27) [Pa]."""
        return float(hose_static_bulk_modulus(self.d, self.expansion, self.eps))

    def bulk_modulus(self, fluid: Fluid) -> float:
        """Effective bulk modulus of fluid and hose, Eq. (25) with ``beta_ho = r_beta beta_hoSS`` [Pa].

        Parameters
        ----------
        fluid : Fluid
            The oil (its ``beta_0`` [Pa] is used).

        Returns
        -------
        float
            ``beta_e = r_beta beta_0 beta_hoSS / (beta_0 + r_beta beta_hoSS)`` [Pa] (``beta_hoSS`` of Eq. 27).

        Examples
        --------
        Oil and hardened hose of equal moduli halve the modulus (made-up hose: ``beta_hoSS`` = 5e8 Pa,
        ``r_beta`` = 2):

        >>> import math
        >>> h = Hose(d=0.01, length=1.0, expansion=0.0, eps=math.pi * 1e-4 / 4 / 5e8, r_beta=2.0)
        >>> round(h.bulk_modulus(Fluid(beta_e=1e9)) / 1e9, 9)
        0.5
        """
        return float(effective_bulk_modulus_static(fluid.beta_0, self.static_bulk_modulus, self.r_beta))


def _cylinder(cylinder) -> Cylinder:
    if not isinstance(cylinder, Cylinder):
        raise ValueError(f"cylinder must be a hydraulics.Cylinder, got {type(cylinder).__name__}")
    return cylinder


def line_volume(d, length):
    """Oil volume ``pi D^2 L / 4`` [m^3] of a pipe or hose of inner diameter ``d`` [m] and length ``length`` [m].

    Parameters
    ----------
    d : array_like
        Inner diameter [m], > 0.
    length : array_like
        Length [m], >= 0.

    Returns
    -------
    float or numpy.ndarray
        Volume [m^3].

    Raises
    ------
    ValueError
        When ``d`` is not positive or ``length`` is negative.

    References
    ----------
    ``V_ho`` of Eqs. (23)-(24), (28) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> round(line_volume(0.0127, 1.5) * 1e4, 4)
    1.9002
    """
    d, length = positive("d", d), nonnegative("length", length)
    return scalar_or_array(math.pi * d * d * length / 4.0)


def hydraulic_stiffness(beta_e, a_u, v):
    """Hydraulic stiffness ``K_H = 2 beta_e A_u^2 / V`` [N/m] of a symmetric cylinder with equal chamber volumes, Eq. (13).

    Parameters
    ----------
    beta_e : array_like
        Effective bulk modulus [Pa].
    a_u : array_like
        Useful piston area [m^2].
    v : array_like
        Chamber volume ``V`` (equal in both chambers) [m^3].

    Returns
    -------
    float or numpy.ndarray
        ``K_H`` [N/m].

    Raises
    ------
    ValueError
        When an input is not positive.

    References
    ----------
    Eq. (13) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> float(hydraulic_stiffness(1e9, 1e-3, 2e-4))
    10000000.0
    """
    beta_e, a_u, v = positive("beta_e", beta_e), positive("a_u", a_u), positive("v", v)
    return scalar_or_array(2.0 * beta_e * a_u**2 / v)


def two_chamber_stiffness(x_p, beta_e, cylinder: Cylinder, v_line, *, a_b=None, v_line_b=None):
    """General two-chamber stiffness ``beta_e (A_A^2/V_A + A_B^2/V_B)`` [N/m] versus piston position, Eq. (13).

    Parameters
    ----------
    x_p : array_like
        Piston position measured from the end of chamber A [m], ``0 <= x_p <= stroke``.
    beta_e : float
        Effective bulk modulus [Pa].
    cylinder : Cylinder
        Its area (side A) [m^2] and stroke [m] are used.
    v_line : float
        Dead (line) volume of side A [m^3], e.g. ``Pipe(...).volume``.
    a_b, v_line_b : float, optional
        Area [m^2] and line volume [m^3] of side B (default: those of side A).

    Returns
    -------
    float or numpy.ndarray
        Stiffness [N/m]; ``V_A = V_line,A + A_A x_p``, ``V_B = V_line,B + A_B (L - x_p)``.

    Raises
    ------
    ValueError
        When ``cylinder`` is not a :class:`Cylinder`, ``x_p`` is not finite or outside ``[0, stroke]``,
        ``beta_e`` or ``a_b`` is not positive, a line volume is negative, or a chamber volume would vanish at
        a stroke end.

    References
    ----------
    Eqs. (13), (23), (24) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> cyl = Cylinder(a_u=1.5833e-3, stroke=0.5, m=13.1)
    >>> k_mid = two_chamber_stiffness(0.25, 1.2e9, cyl, 1e-4)
    >>> bool(abs(k_mid - stiffness_min(1.2e9, cyl, 1e-4)) < 1e-6 * k_mid)
    True
    """
    cyl = _cylinder(cylinder)
    x = finite("x_p", x_p)
    beta_e = positive("beta_e", beta_e)
    a_a = cyl.a_u
    a_b = a_a if a_b is None else positive("a_b", a_b)
    v_a = nonnegative("v_line", v_line)
    v_b = v_a if v_line_b is None else nonnegative("v_line_b", v_line_b)
    if np.any(x < 0) or np.any(x > cyl.stroke):
        raise ValueError(f"x_p must lie in [0, stroke={cyl.stroke!r}], got {x_p!r}")
    vol_a = v_a + a_a * x
    vol_b = v_b + a_b * (cyl.stroke - x)
    if np.any(vol_a <= 0) or np.any(vol_b <= 0):
        raise ValueError("v_line must be positive when x_p reaches a stroke end (a chamber volume would vanish)")
    return scalar_or_array(beta_e * (a_a**2 / vol_a + a_b**2 / vol_b))


def stiffness_max(beta_e, cylinder: Cylinder, v_line):
    """Maximum hydraulic stiffness at a stroke end, Eq. (23), as printed [N/m].

    ``K_Hmax = beta_e A_u^2 (A_u L + 2 V_ho) / (V_ho (A_u L + V_ho))``.

    Parameters
    ----------
    beta_e : array_like
        Effective bulk modulus [Pa].
    cylinder : Cylinder
        Its area ``A_u`` [m^2] and stroke ``L`` [m] are used.
    v_line : array_like
        Line volume of each chamber ``V_ho`` [m^3], > 0.

    Returns
    -------
    float or numpy.ndarray
        ``K_Hmax`` [N/m], equal to :func:`two_chamber_stiffness` at ``x_p = 0`` (or ``L``).

    Raises
    ------
    ValueError
        When ``cylinder`` is not a :class:`Cylinder`, or ``beta_e`` or ``v_line`` is not positive.

    References
    ----------
    Eq. (23) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> cyl = Cylinder(a_u=1.5833e-3, stroke=0.5, m=13.1)
    >>> k = stiffness_max(1.2e9, cyl, 1e-4)
    >>> bool(abs(k - two_chamber_stiffness(0.0, 1.2e9, cyl, 1e-4)) < 1e-9 * k)
    True
    """
    cyl = _cylinder(cylinder)
    beta_e, v = positive("beta_e", beta_e), positive("v_line", v_line)
    a, length = cyl.a_u, cyl.stroke
    return scalar_or_array(beta_e * a**2 * (a * length + 2.0 * v) / (v * (a * length + v)))


def stiffness_min(beta_e, cylinder: Cylinder, v_line):
    """Minimum hydraulic stiffness at mid-stroke, Eq. (24) [N/m].

    ``K_Hmin = 4 beta_e A_u^2 / (A_u L + 2 V_ho)``.

    Parameters
    ----------
    beta_e : array_like
        Effective bulk modulus [Pa].
    cylinder : Cylinder
        Its area ``A_u`` [m^2] and stroke ``L`` [m] are used.
    v_line : array_like
        Line volume per chamber ``V_ho`` [m^3] (zero allowed: cylinder alone).

    Returns
    -------
    float or numpy.ndarray
        ``K_Hmin`` [N/m].

    Raises
    ------
    ValueError
        When ``cylinder`` is not a :class:`Cylinder`, ``beta_e`` is not positive or ``v_line`` is negative.

    References
    ----------
    Eq. (24) of Ledezma Perez et al. (2018).

    Examples
    --------
    The cylinder alone: ``4 beta_e A_u^2/(A_u L)`` = ``2 beta_e A_u^2/V`` of Eq. (13) with ``V = A_u L/2``:

    >>> cyl = Cylinder(a_u=1e-3, stroke=0.4, m=10.0)
    >>> float(stiffness_min(1e9, cyl, 0.0)), float(hydraulic_stiffness(1e9, 1e-3, cyl.half_volume))
    (10000000.0, 10000000.0)
    """
    cyl = _cylinder(cylinder)
    beta_e, v = positive("beta_e", beta_e), nonnegative("v_line", v_line)
    return scalar_or_array(4.0 * beta_e * cyl.a_u**2 / (cyl.a_u * cyl.stroke + 2.0 * v))


def bulk_modulus_for_stiffness(k_h, cylinder: Cylinder, v_line):
    """Effective bulk modulus [Pa] that makes Eq. (24) give the stiffness ``k_h`` [N/m] (Eq. 24 solved for ``beta_e``).

    ``beta_e = K_H (A_u L + 2 V_ho) / (4 A_u^2)``.

    Parameters
    ----------
    k_h : array_like
        Mid-stroke stiffness [N/m].
    cylinder : Cylinder
        Its area [m^2] and stroke [m] are used.
    v_line : array_like
        Line volume per chamber [m^3].

    Returns
    -------
    float or numpy.ndarray
        ``beta_e`` [Pa].

    Raises
    ------
    ValueError
        When ``cylinder`` is not a :class:`Cylinder`, ``k_h`` is not positive or ``v_line`` is negative.

    References
    ----------
    Eq. (24) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> cyl = Cylinder(a_u=1e-3, stroke=0.5, m=10.0)
    >>> round(bulk_modulus_for_stiffness(stiffness_min(1.2e9, cyl, 1e-4), cyl, 1e-4) / 1e9, 6)
    1.2
    """
    cyl = _cylinder(cylinder)
    k_h, v = positive("k_h", k_h), nonnegative("v_line", v_line)
    return scalar_or_array(k_h * (cyl.a_u * cyl.stroke + 2.0 * v) / (4.0 * cyl.a_u**2))


def hose_diameter(q_max, v_oil):
    """Hose inner diameter ``D_ho = sqrt(4 q_max / (pi v_oil))`` [m], Eq. (22).

    Parameters
    ----------
    q_max : array_like
        Maximum flow rate [m^3/s].
    v_oil : array_like
        Recommended fluid velocity in the line [m/s] (2-4 m/s for pressure lines).

    Returns
    -------
    float or numpy.ndarray
        ``D_ho`` [m].

    Raises
    ------
    ValueError
        When ``q_max`` or ``v_oil`` is not positive.

    References
    ----------
    Eq. (22) of Ledezma Perez et al. (2018).

    Examples
    --------
    A flow of ``pi/4 * 1e-4`` m^3/s at 1 m/s needs a bore of 10 mm:

    >>> import math
    >>> round(float(hose_diameter(math.pi / 4 * 1e-4, 1.0)) * 1e3, 9)
    10.0
    """
    q, v = positive("q_max", q_max), positive("v_oil", v_oil)
    return scalar_or_array(np.sqrt(4.0 * q / (math.pi * v)))


def hose_static_bulk_modulus(d_ho, expansion, eps):
    """Static hose bulk modulus ``beta_hoSS = (A_ho + E)/eps = (pi D^2 + 4 E)/(4 eps)`` [Pa], Eq. (27).

    Parameters
    ----------
    d_ho : array_like
        Hose inner diameter [m]; ``A_ho = pi D_ho^2/4`` [m^2].
    expansion : array_like
        Volumetric expansion per unit length ``E = Delta V_ho / L_ho`` at the working
        pressure [m^3/m = m^2] (catalogue value), >= 0.
    eps : array_like
        ``dE/dp``, slope of the catalogue E-versus-p line [m^3/(m Pa) = m^2/Pa].

    Returns
    -------
    float or numpy.ndarray
        ``beta_hoSS`` [Pa].

    Raises
    ------
    ValueError
        When ``d_ho`` or ``eps`` is not positive, or ``expansion`` is negative.

    Notes
    -----
    Eq. (26) with ``V_0ho = A_ho L_ho`` and ``Delta V_ho = E L_ho``:
    ``(1 + E/A_ho) dp/d(E/A_ho) = (A_ho + E)/eps``.

    References
    ----------
    Eqs. (26)-(27) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> round(hose_static_bulk_modulus(0.0127, 0.0, 1e-12) / 1e8, 4)
    1.2668
    """
    d, e, eps = positive("d_ho", d_ho), nonnegative("expansion", expansion), positive("eps", eps)
    return scalar_or_array((math.pi * d * d + 4.0 * e) / (4.0 * eps))


def effective_bulk_modulus(beta_0, beta_ho):
    """Series combination ``beta_e = beta_0 beta_ho / (beta_0 + beta_ho)`` [Pa] of oil and hose, Eq. (25).

    Parameters
    ----------
    beta_0 : array_like
        Fluid bulk modulus [Pa].
    beta_ho : array_like
        Dynamic hose bulk modulus [Pa].

    Returns
    -------
    float or numpy.ndarray
        ``beta_e`` [Pa].

    Raises
    ------
    ValueError
        When a modulus is not positive.

    References
    ----------
    Eq. (25) (first form) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> effective_bulk_modulus(2e9, 2e9)
    1000000000.0
    """
    b0, bh = positive("beta_0", beta_0), positive("beta_ho", beta_ho)
    return scalar_or_array(b0 * bh / (b0 + bh))


def effective_bulk_modulus_static(beta_0, beta_ho_ss, r_beta):
    """``beta_e = r_beta beta_0 beta_hoSS / (beta_0 + r_beta beta_hoSS)`` [Pa], Eq. (25) second form.

    Parameters
    ----------
    beta_0 : array_like
        Fluid bulk modulus [Pa].
    beta_ho_ss : array_like
        Static hose bulk modulus [Pa].
    r_beta : array_like
        Dynamic hardening ratio ``beta_ho / beta_hoSS`` [-] (4-5 for nylon braid
        hoses); the paper prints it as ``r_2``.

    Returns
    -------
    float or numpy.ndarray
        ``beta_e`` [Pa].

    Raises
    ------
    ValueError
        When an input is not positive.

    References
    ----------
    Eq. (25) (second form) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> effective_bulk_modulus_static(2e9, 4e8, 5.0)
    1000000000.0
    """
    r = positive("r_beta", r_beta)
    return effective_bulk_modulus(beta_0, r * positive("beta_ho_ss", beta_ho_ss))


def _hose_parts(hose, cylinder, fluid):
    if not isinstance(hose, Hose):
        raise ValueError(f"hose must be a hydraulics.Hose, got {type(hose).__name__}")
    if not isinstance(fluid, Fluid):
        raise ValueError(f"fluid must be a hydraulics.Fluid, got {type(fluid).__name__}")
    return hose, _cylinder(cylinder), fluid


def hose_length_for_stiffness(k_h, hose: Hose, cylinder: Cylinder, fluid: Fluid):
    """Hose length per chamber [m] for a mid-stroke stiffness ``k_h`` [N/m], Eq. (28) as printed.

    ``L_ho = 8 A_u^2 r_b beta_0 (pi D^2 + 4E) / (pi D^2 K_H (4 eps beta_0 + r_b (pi D^2 + 4E))) - 2 A_u L/(pi D^2)``

    Parameters
    ----------
    k_h : array_like
        Desired hydraulic stiffness [N/m].
    hose : Hose
        Its diameter, expansion ``E``, slope ``eps`` and ``r_beta`` are used (not its length).
    cylinder : Cylinder
        Its area ``A_u`` [m^2] and stroke ``L`` [m] are used.
    fluid : Fluid
        Its ``beta_0`` [Pa] is used.

    Returns
    -------
    float or numpy.ndarray
        ``L_ho`` [m]; negative when the cylinder alone is already softer than ``k_h``.

    Raises
    ------
    ValueError
        When ``hose``, ``cylinder`` or ``fluid`` is not of its class, or ``k_h`` is not positive.

    Notes
    -----
    Assumes Eq. (24) at mid-stroke, ``V_ho = pi D^2 L_ho / 4`` per chamber, no
    pipe volume, and the effective modulus of Eqs. (25), (27) for the whole
    volume ``A_u L/2 + V_ho`` of each chamber.

    References
    ----------
    Eq. (28) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> hose = Hose(d=0.0127, length=1.5, expansion=1.56e-5, eps=2e-12, r_beta=5.0)
    >>> cyl, oil = Cylinder(a_u=1.5833e-3, stroke=0.5, m=13.1), Fluid(beta_e=1.2e9, beta_0=1.6e9)
    >>> round(hose_length_for_stiffness(stiffness_for_hose_length(hose, cyl, oil), hose, cyl, oil), 9)
    1.5
    """
    hose, cyl, fluid = _hose_parts(hose, cylinder, fluid)
    k_h = positive("k_h", k_h)
    a_u, r, b0, e, eps = cyl.a_u, hose.r_beta, fluid.beta_0, hose.expansion, hose.eps
    pd2 = math.pi * hose.d**2
    first = 8.0 * a_u**2 * r * b0 * (pd2 + 4.0 * e) / (pd2 * k_h * (4.0 * eps * b0 + r * (pd2 + 4.0 * e)))
    return scalar_or_array(first - 2.0 * a_u * cyl.stroke / pd2)


def stiffness_for_hose_length(hose: Hose, cylinder: Cylinder, fluid: Fluid, *, length=None):
    """Mid-stroke hydraulic stiffness [N/m] with hoses of length ``length`` per chamber (Eqs. 24, 25, 27 combined).

    ``beta_hoSS`` from Eq. (27), ``beta_e`` from Eq. (25) with ``beta_ho = r_beta beta_hoSS``,
    ``V_ho = pi D_ho^2 L_ho/4`` and ``K_H = 4 beta_e A_u^2 / (A_u L + 2 V_ho)`` (Eq. 24).

    Parameters
    ----------
    hose : Hose
        The hose (its length is used unless ``length`` is given).
    cylinder : Cylinder
        Its area [m^2] and stroke [m] are used.
    fluid : Fluid
        Its ``beta_0`` [Pa] is used.
    length : array_like, optional
        Hose lengths ``L_ho`` [m] (default: ``hose.length``).

    Returns
    -------
    float or numpy.ndarray
        ``K_H`` [N/m].

    Raises
    ------
    ValueError
        When ``hose``, ``cylinder`` or ``fluid`` is not of its class, or ``length`` is negative.

    References
    ----------
    Eqs. (24), (25), (27) of Ledezma Perez et al. (2018) (the direct form of Eq. 28).

    Examples
    --------
    >>> hose = Hose(d=0.0127, length=1.5, expansion=1.56e-5, eps=2e-12, r_beta=5.0)
    >>> oil = Fluid(beta_e=1.2e9, beta_0=1.6e9)
    >>> round(stiffness_for_hose_length(hose, Cylinder(a_u=1.5833e-3, stroke=0.5, m=13.1), oil) / 1e6, 4)
    2.4904
    """
    hose, cyl, fluid = _hose_parts(hose, cylinder, fluid)
    length = hose.length if length is None else nonnegative("length", length)
    return stiffness_min(hose.bulk_modulus(fluid), cyl, line_volume(hose.d, length))


def hose_eps_for_stiffness(k_h, hose: Hose, cylinder: Cylinder, fluid: Fluid, *, beta_0=None):
    """``eps = dE/dp`` [m^3/(m Pa)] for which Eq. (28) gives stiffness ``k_h`` [N/m] with this hose's length.

    Eq. (24) solved for ``beta_e`` (:func:`bulk_modulus_for_stiffness`), Eq. (25) for
    ``beta_ho = beta_0 beta_e/(beta_0 - beta_e)``, ``beta_hoSS = beta_ho/r_beta`` and
    Eq. (27) for ``eps = (A_ho + E)/beta_hoSS``.

    Parameters
    ----------
    k_h : array_like
        Mid-stroke stiffness [N/m].
    hose : Hose
        Its diameter, length, expansion and ``r_beta`` are used (not its ``eps``).
    cylinder : Cylinder
        Its area [m^2] and stroke [m] are used.
    fluid : Fluid
        Its ``beta_0`` [Pa] is used.
    beta_0 : array_like, optional
        Fluid bulk moduli [Pa] replacing ``fluid.beta_0`` (one ``eps`` each).

    Returns
    -------
    float or numpy.ndarray
        ``eps`` [m^3/(m Pa)].

    Raises
    ------
    ValueError
        When the needed ``beta_e`` is not below ``beta_0`` (no hose compliance can give it), ``hose``,
        ``cylinder`` or ``fluid`` is not of its class, ``k_h`` or ``beta_0`` is not positive, or the hose has
        no length.

    References
    ----------
    Eqs. (24), (25), (27), (28) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> hose = Hose(d=0.0127, length=1.5, expansion=1.56e-5, eps=1.0, r_beta=5.0)
    >>> oil = Fluid(beta_e=1.2e9, beta_0=1.6e9)
    >>> round(hose_eps_for_stiffness(2.4904e6, hose, Cylinder(a_u=1.5833e-3, stroke=0.5, m=13.1), oil) * 1e12, 3)
    2.0
    """
    hose, cyl, fluid = _hose_parts(hose, cylinder, fluid)
    k_h = positive("k_h", k_h)
    if not hose.length > 0:
        raise ValueError("hose.length must be positive to solve for eps")
    b0 = fluid.beta_0 if beta_0 is None else positive("beta_0", beta_0)
    beta_e = bulk_modulus_for_stiffness(k_h, cyl, hose.volume)
    if np.any(np.asarray(beta_e) >= b0):
        raise ValueError(f"k_h={k_h!r} needs beta_e={beta_e!r} >= beta_0={b0!r}: no hose compliance can give it")
    beta_ss = b0 * beta_e / (b0 - beta_e) / hose.r_beta
    return scalar_or_array(np.asarray((math.pi * hose.d**2 / 4.0 + hose.expansion) / beta_ss))


def fluid_modulus_for_stiffness(k_h, hose: Hose, cylinder: Cylinder):
    """The fluid bulk modulus ``beta_0`` [Pa] for which the hose gives the mid-stroke stiffness ``k_h`` [N/m].

    Eq. (24) solved for ``beta_e``, then Eq. (25) for ``beta_0 = 1/(1/beta_e - 1/(r_beta beta_hoSS))``
    with ``beta_hoSS`` of Eq. (27).

    Parameters
    ----------
    k_h : array_like
        Mid-stroke stiffness [N/m].
    hose : Hose
        The hose (diameter, length, expansion, ``eps``, ``r_beta``).
    cylinder : Cylinder
        Its area [m^2] and stroke [m] are used.

    Returns
    -------
    float or numpy.ndarray
        ``beta_0`` [Pa].

    Raises
    ------
    ValueError
        When the needed ``beta_e`` is not below the hose's own ``r_beta beta_hoSS``
        (no fluid can give it), ``hose`` or ``cylinder`` is not of its class, or ``k_h`` is not positive.

    References
    ----------
    Eqs. (24), (25), (27) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> hose = Hose(d=0.0127, length=1.5, expansion=1.56e-5, eps=2e-12, r_beta=5.0)
    >>> cyl = Cylinder(a_u=1.5833e-3, stroke=0.5, m=13.1)
    >>> round(fluid_modulus_for_stiffness(2.4904e6, hose, cyl) / 1e9, 3)
    1.6
    """
    if not isinstance(hose, Hose):
        raise ValueError(f"hose must be a hydraulics.Hose, got {type(hose).__name__}")
    cyl = _cylinder(cylinder)
    beta_e = bulk_modulus_for_stiffness(positive("k_h", k_h), cyl, hose.volume)
    beta_ho = hose.r_beta * hose.static_bulk_modulus
    if np.any(np.asarray(beta_e) >= beta_ho):
        raise ValueError(f"k_h={k_h!r} needs beta_e={beta_e!r} >= the hose's modulus {beta_ho!r}")
    return scalar_or_array(1.0 / (1.0 / np.asarray(beta_e) - 1.0 / beta_ho))


def next_hose_size(sizes, d):
    """The smallest commercial hose whose bore is at least ``d`` (Sec. 3.3: the size after Eq. 22).

    Parameters
    ----------
    sizes : path or pandas.DataFrame
        ``hose_sizes.csv`` (or a data folder holding it): columns ``dash`` and ``inside_diameter_mm``.
    d : float
        Required bore [m] (:func:`hose_diameter`).

    Returns
    -------
    pandas.Series
        The chosen row (``dash``, ``inside_diameter_mm``, ...).

    Raises
    ------
    ValueError
        For a missing column, a ``d`` that is not positive, or no size large enough.

    Examples
    --------
    >>> import pandas as pd
    >>> t = pd.DataFrame({"dash": [-6, -8], "inside_diameter_mm": [9.5, 12.7]})
    >>> int(next_hose_size(t, 0.01009)["dash"])
    -8
    """
    from pathlib import Path

    import pandas as pd

    if not isinstance(sizes, pd.DataFrame):
        path = Path(sizes)
        sizes = pd.read_csv(path / "hose_sizes.csv" if path.is_dir() else path)
    if not {"dash", "inside_diameter_mm"} <= set(sizes.columns):
        raise ValueError("sizes needs columns dash and inside_diameter_mm")
    d_mm = 1e3 * float(positive("d", d))
    big = sizes[sizes["inside_diameter_mm"].astype(float) >= d_mm].sort_values("inside_diameter_mm")
    if big.empty:
        raise ValueError(f"no hose size has a bore of at least {d_mm:.2f} mm")
    return big.iloc[0]
