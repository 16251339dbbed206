"""The linear model: open loop of Eq. (16), its reduction Eq. (18), poles (Table 1) and output impedance.

A :class:`LinearPlant` holds the inputs of Eqs. (10)-(18) (the valve
coefficients at an operating point, the stiffness, the mechanics);
:meth:`mechrepro.hydraulics.HydraulicSystem.linear_plant` builds one at the
null point. Variants are ``dataclasses.replace(plant, k_h=...)``.

* :func:`open_loop_coefficients`, :func:`open_loop_tf`: Eq. (16) exactly as
  printed; :func:`linear_state_space` derives the same model independently
  from Eqs. (1), (9), (10), (14), (15) (the tests show the two agree);
* :func:`reduced_tf`, :func:`reduced_model_poles`: Eq. (18) and its poles
  (Table 1); :func:`open_loop_poles`: the roots of Eq. (16);
* :func:`pole_table`, :func:`pole_structure`, :func:`stiffness_for_hydraulic_pole`,
  :func:`friction_for_mechanical_pole`: Table 1 and what its printed poles imply;
* :func:`reduced_model_error`: how far Eq. (18) is from Eq. (16) (Sec. 3.1.2);
* :func:`output_impedance`, :func:`reduced_disturbance_tf`: the disturbance
  path ``F_e/X_L`` (Sec. 3.1.1).

Transfer functions are python-control objects; roots are numpy's; the
friction that matches a pole is found with :func:`scipy.optimize.brentq`.

References
----------
Ledezma Perez, De Pieri, De Negri, SV-JME 64 (2018) 10, 579-589,
doi:10.5545/sv-jme.2018.5339, Eqs. (10)-(19), Table 1.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace

import control
import numpy as np
import pandas as pd
from scipy.optimize import brentq

from ..signal.steps import max_bode_difference
from ..validation import check_fields, finite, positive

__all__ = [
    "LinearPlant",
    "OpenLoopCoefficients",
    "calibrated_mechanical_poles",
    "comparison_frequencies",
    "friction_for_mechanical_pole",
    "implied_by_poles",
    "linear_state_space",
    "lower_output_impedance",
    "open_loop_coefficients",
    "open_loop_poles",
    "open_loop_tf",
    "output_impedance",
    "pole_structure",
    "pole_table",
    "reduced_disturbance_tf",
    "reduced_model_error",
    "reduced_model_joint_search",
    "reduced_model_poles",
    "reduced_tf",
    "stiffness_for_hydraulic_pole",
    "table1_diagnosis",
    "table1_study",
]


@dataclass(frozen=True)
class LinearPlant:
    """Inputs of the linear model of Eqs. (10)-(18).

    Parameters
    ----------
    k_qu : float
        Flow-voltage gain ``K_qUi`` [m^3/(s V)], > 0 (Eq. 11; ``K_qU0`` at null).
    k_c : float
        Flow-pressure coefficient ``K_ci`` [m^3/(s Pa)], >= 0 (Eq. 12; ``K_c0`` at null).
    k_h : float
        Hydraulic stiffness ``K_H`` [N/m], > 0 (Eq. 13).
    a_u : float
        Useful piston area [m^2], > 0.
    m : float
        Moving mass [kg], > 0.
    f_v : float
        Viscous friction coefficient [N s/m], >= 0.
    k_s : float
        Load (cell and environment) stiffness ``K_S`` [N/m], > 0.
    omega_nv : float
        Valve natural frequency [rad/s], > 0.
    xi_v : float
        Valve damping ratio [-], > 0.

    Raises
    ------
    ValueError
        When a field is not a number or breaks its bound (``k_c``, ``f_v`` >= 0; the others > 0).

    Examples
    --------
    A made-up plant: equal oil and load springs in series give half of either, and the hydraulic pole of
    Eq. (18) is ``-K_c K_eq/A_u^2``:

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> p.k_eq, round(p.hydraulic_pole, 12)
    (5000000.0, -1.25)
    """

    k_qu: float
    k_c: float
    k_h: float
    a_u: float
    m: float
    f_v: float
    k_s: float
    omega_nv: float
    xi_v: float

    def __post_init__(self):
        check_fields(self, positive_fields=("k_qu", "k_h", "a_u", "m", "k_s", "omega_nv", "xi_v"),
                     nonnegative_fields=("k_c", "f_v"))

    @property
    def k_eq(self) -> float:
        """Equivalent stiffness ``K_eq = K_S K_H / (K_S + K_H)`` of oil spring and load [N/m]."""
        return self.k_s * self.k_h / (self.k_s + self.k_h)

    @property
    def hydraulic_pole(self) -> float:
        """The real pole of the hydraulic term of Eq. (18), ``-K_c K_eq / A_u^2`` [1/s]."""
        return -self.k_c * self.k_eq / self.a_u**2


def _plant(plant) -> LinearPlant:
    if not isinstance(plant, LinearPlant):
        raise ValueError(f"plant must be a hydraulics.LinearPlant, got {type(plant).__name__}")
    return plant


@dataclass(frozen=True)
class OpenLoopCoefficients:
    """Coefficients of Eq. (16): ``a`` = (a0..a5), ``b`` = (b0..b4), ``c0`` (ascending powers of s).

    Parameters
    ----------
    a : tuple of float or numpy.ndarray
        ``a0..a5``, the denominator ``D(s)`` of Eq. (16) (SI units; ``a5 = A_u^2 M`` [m^4 kg]).
    b : tuple of float or numpy.ndarray
        ``b0..b4``, the disturbance numerator ``N_2(s)/(K_S s)`` of Eq. (17).
    c0 : float or numpy.ndarray
        ``c0 = A_u K_H K_qU0 K_S omega_nv^2``, the control numerator ``N_1`` of Eq. (17).

    Examples
    --------
    Built by :func:`open_loop_coefficients`.
    """

    a: tuple[float, ...]
    b: tuple[float, ...]
    c0: float


def open_loop_coefficients(plant: LinearPlant, **arrays) -> OpenLoopCoefficients:
    """The coefficients a0..a5, b0..b4 and c0 of Eq. (16), exactly as printed.

    Parameters
    ----------
    plant : LinearPlant
        The inputs of Eq. (16).
    **arrays : array_like
        Optional arrays replacing fields of ``plant`` (names of :class:`LinearPlant`), to
        evaluate many plants at once (a QFT grid); every coefficient is then an array.
        They must be finite and in the fields' ranges.

    Returns
    -------
    OpenLoopCoefficients
        ``a`` (denominator), ``b`` (disturbance numerator), ``c0`` (control numerator), ascending powers of s.

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`, an array names no field, or an array is not finite or out of its
        field's range.

    References
    ----------
    Eq. (16) of Ledezma Perez et al. (2018).

    Examples
    --------
    The static gain ``c0/a0`` of ``F_e/U_C`` is ``K_qU A_u/K_c`` = 1.6e5 N/V, and arrays give one plant each:

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> c = open_loop_coefficients(p)
    >>> round(c.c0 / c.a[0], 6)
    160000.0
    >>> open_loop_coefficients(p, k_h=np.array([1e6, 1e7])).c0.shape
    (2,)
    """
    p = _plant(plant)
    fields = ("k_qu", "k_c", "k_h", "a_u", "m", "f_v", "k_s", "omega_nv", "xi_v")
    unknown = sorted(set(arrays) - set(fields))
    if unknown:
        raise ValueError(f"unknown LinearPlant field(s) {', '.join(unknown)}")
    v = {}
    for name in fields:
        if name in arrays:
            x = finite(name, arrays[name])
            if np.any(x < 0) or (name not in ("k_c", "f_v") and np.any(x == 0)):
                raise ValueError(f"{name} out of range (must be {'>= 0' if name in ('k_c', 'f_v') else '> 0'})")
            v[name] = x
        else:
            v[name] = getattr(p, name)
    kq, kc, kh, a, m, f, ks, w, xi = (v[n] for n in fields)
    a2, z, w2, ck = a * a, 2.0 * xi * w, w * w, kc * kh
    coef_a = (
        w2 * ck * ks,
        w2 * a2 * (kh + ks) + ck * (z * ks + w2 * f),
        z * a2 * (kh + ks) + w2 * a2 * f + ck * (z * f + w2 * m + ks),
        z * a2 * f + w2 * a2 * m + ck * (z * m + f) + a2 * (kh + ks),
        z * a2 * m + a2 * f + ck * m,
        a2 * m,
    )
    coef_b = (
        w2 * a2 * kh + w2 * f * ck,
        z * a2 * kh + w2 * a2 * f + ck * (z * f + w2 * m),
        z * a2 * f + w2 * a2 * m + a2 * kh + ck * (z * m + f),
        z * a2 * m + a2 * f + ck * m,
        a2 * m,
    )
    return OpenLoopCoefficients(a=coef_a, b=coef_b, c0=a * kh * kq * ks * w2)


def open_loop_tf(plant: LinearPlant):
    """Open-loop transfer functions ``(P_u, P_x) = (F_e/U_C, F_e/X_L)`` of Eq. (16) [N/V], [N/m].

    Parameters
    ----------
    plant : LinearPlant
        The inputs of Eq. (16).

    Returns
    -------
    (control.TransferFunction, control.TransferFunction)
        ``P_u = c0 / A(s)`` and ``P_x = -K_S s B(s) / A(s)``.

    References
    ----------
    Eq. (16) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> float(open_loop_tf(p)[1].dcgain())
    0.0
    """
    c = open_loop_coefficients(plant)
    den = list(c.a[::-1])
    p_u = control.tf([c.c0], den)
    p_x = control.tf([-plant.k_s * b for b in c.b[::-1]] + [0.0], den)
    return p_u, p_x


def linear_state_space(plant: LinearPlant) -> control.StateSpace:
    """Linear model of Eqs. (1), (9), (10), (14), (15) as a state space, derived independently of Eq. (16).

    States ``[U_Csp, dU_Csp/dt, p_L, x_p, v_p]``, inputs ``[U_C, x_L]``, output
    ``F_e = K_S (x_p - x_L)``:

    * ``d2U_Csp/dt2 = omega^2 (U_C - U_Csp) - 2 xi omega dU_Csp/dt`` (Eq. 1),
    * ``dp_L/dt = K_H/A_u^2 (K_qU U_Csp - K_c p_L - A_u v_p)`` (Eqs. 10, 14),
    * ``M dv_p/dt = A_u p_L - f_v v_p - K_S (x_p - x_L)`` (Eqs. 9, 15).

    Parameters
    ----------
    plant : LinearPlant
        The inputs of the linear model.

    Returns
    -------
    control.StateSpace
        Inputs ``U_C`` [V], ``x_L`` [m]; output ``F_e`` [N].

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`.

    References
    ----------
    Eqs. (1), (9), (10), (14), (15) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> sys = linear_state_space(p)
    >>> sys.nstates, sys.ninputs
    (5, 2)
    """
    p = _plant(plant)
    kq, kc, kh, a, m, f, ks, w, xi = p.k_qu, p.k_c, p.k_h, p.a_u, p.m, p.f_v, p.k_s, p.omega_nv, p.xi_v
    g = kh / a**2
    A = np.array([
        [0.0, 1.0, 0.0, 0.0, 0.0],
        [-w * w, -2.0 * xi * w, 0.0, 0.0, 0.0],
        [g * kq, 0.0, -g * kc, 0.0, -g * a],
        [0.0, 0.0, 0.0, 0.0, 1.0],
        [0.0, 0.0, a / m, -ks / m, -f / m],
    ])
    B = np.array([[0.0, 0.0], [w * w, 0.0], [0.0, 0.0], [0.0, 0.0], [0.0, ks / m]])
    C = np.array([[0.0, 0.0, 0.0, ks, 0.0]])
    D = np.array([[0.0, -ks]])
    return control.ss(A, B, C, D, inputs=["U_C", "x_L"], outputs=["F_e"])


def reduced_tf(plant: LinearPlant) -> control.TransferFunction:
    """Reduced open loop ``F_e/U_C`` of Eq. (18): hydraulic first order x mechanical and valve second orders [N/V].

    ``(K_qU0 K_eq/A_u)/(s + K_c0 K_eq/A_u^2) * d0/(s^2 + d1 s + d0) * e0/(s^2 + e1 s + e0)``
    with ``d0 = (K_H + K_S)/M``, ``d1 = f_v/M``, ``e0 = omega^2``, ``e1 = 2 xi omega``.

    Parameters
    ----------
    plant : LinearPlant
        The inputs of Eq. (18).

    Returns
    -------
    control.TransferFunction
        ``F_e/U_C`` [N/V].

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`.

    References
    ----------
    Eq. (18) of Ledezma Perez et al. (2018).

    Examples
    --------
    Its static gain equals that of Eq. (16), ``K_qU A_u/K_c``:

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> round(float(reduced_tf(p).dcgain()), 6), round(float(open_loop_tf(p)[0].dcgain()), 6)
    (160000.0, 160000.0)
    """
    p = _plant(plant)
    d0, d1, w = (p.k_h + p.k_s) / p.m, p.f_v / p.m, p.omega_nv
    hyd = control.tf([p.k_qu * p.k_eq / p.a_u], [1.0, p.k_c * p.k_eq / p.a_u**2])
    return hyd * control.tf([d0], [1.0, d1, d0]) * control.tf([w * w], [1.0, 2.0 * p.xi_v * w, w * w])


def _pair(c1, c0):
    r = np.roots([1.0, c1, c0]).astype(complex)
    return tuple(sorted(r, key=lambda z: -z.imag))


def reduced_model_poles(plant: LinearPlant) -> dict:
    """Poles of Eq. (18) (Table 1 layout): hydraulic, mechanical and valve [1/s].

    Parameters
    ----------
    plant : LinearPlant
        The inputs of Eq. (18) (``k_qu`` is not used).

    Returns
    -------
    dict
        ``hydraulic``: ``-K_c K_eq/A_u^2`` (float); ``mechanical``, ``valve``: the
        roots of ``s^2 + d1 s + d0`` and ``s^2 + e1 s + e0`` (complex pairs,
        positive imaginary part first).

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`.

    References
    ----------
    Eq. (18) and Table 1 of Ledezma Perez et al. (2018).

    Examples
    --------
    A valve of ``omega_nv`` = 1000 rad/s and ``xi_v`` = 0.6 has its poles at ``-600 +- 800j``:

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> v = reduced_model_poles(p)["valve"][0]
    >>> round(float(v.real), 6), round(float(v.imag), 6)
    (-600.0, 800.0)
    """
    p = _plant(plant)
    return {
        "hydraulic": p.hydraulic_pole,
        "mechanical": _pair(p.f_v / p.m, (p.k_h + p.k_s) / p.m),
        "valve": _pair(2.0 * p.xi_v * p.omega_nv, p.omega_nv**2),
    }


def open_loop_poles(plant: LinearPlant) -> np.ndarray:
    """Roots of the denominator of Eq. (16) [1/s], sorted by real part (descending).

    Parameters
    ----------
    plant : LinearPlant
        The inputs of Eq. (16) (``k_qu`` does not enter the denominator).

    Returns
    -------
    numpy.ndarray
        Five complex poles; compare :func:`reduced_model_poles`.

    References
    ----------
    Eq. (16) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> len(open_loop_poles(p))
    5
    """
    c = open_loop_coefficients(plant)
    r = np.roots(c.a[::-1]).astype(complex)
    return r[np.lexsort((-r.imag, -r.real))]


def _mechanical_root(plant: LinearPlant) -> complex:
    """The lightly damped mechanical pole (positive imaginary part) among the roots of Eq. (16)."""
    target = reduced_model_poles(plant)["mechanical"][0]
    roots = open_loop_poles(plant)
    return complex(roots[np.argmin(np.abs(roots - target))])


def pole_table(plant: LinearPlant, k_h_values, *, k_h_rounding: float = 0.0) -> pd.DataFrame:
    """Table 1: the poles of Eq. (18) for several hydraulic stiffnesses, with the roots of Eq. (16) beside them.

    Parameters
    ----------
    plant : LinearPlant
        The other inputs (its ``k_h`` is replaced by each value).
    k_h_values : array_like
        Hydraulic stiffnesses [N/m].
    k_h_rounding : float
        Relative uncertainty of each stiffness (e.g. half a printed digit over the
        printed value); when positive, each column ``c`` gets a ``c_bound``: the
        first-order change of ``c`` over that uncertainty,
        ``|c(K_H (1 + r)) - c(K_H (1 - r))| / 2`` (as in
        :func:`mechrepro.book.rounding.rounding_bound`).

    Returns
    -------
    pandas.DataFrame
        One row per stiffness, index ``K_H [N/m]``; columns ``hydraulic``
        (``-K_c K_eq/A_u^2``), ``mech_re``, ``mech_im`` (the mechanical pair),
        ``valve_re``, ``valve_im`` (the valve pair) [1/s], and the same mechanical
        pair and real pole from the roots of Eq. (16): ``mech_re_16``,
        ``mech_im_16``, ``hydraulic_16``.

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`, a stiffness is not positive, or ``k_h_rounding`` is not finite.

    References
    ----------
    Eqs. (16), (18) and Table 1 of Ledezma Perez et al. (2018).

    Examples
    --------
    The valve poles do not depend on ``K_H``; the hydraulic pole scales with ``K_eq``:

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> t = pole_table(p, [1e7, 1e6])
    >>> t["valve_re"].round(6).tolist(), t["hydraulic"].round(4).tolist()
    ([-600.0, -600.0], [-1.25, -0.2273])
    """
    base = _plant(plant)
    rows = []
    for kh in positive("k_h_values", k_h_values).ravel():
        p = replace(base, k_h=float(kh))
        red = reduced_model_poles(p)
        roots = open_loop_poles(p)
        mech16 = _mechanical_root(p)
        rows.append({"K_H [N/m]": float(kh), "hydraulic": red["hydraulic"],
                     "mech_re": red["mechanical"][0].real, "mech_im": red["mechanical"][0].imag,
                     "valve_re": red["valve"][0].real, "valve_im": red["valve"][0].imag,
                     "mech_re_16": mech16.real, "mech_im_16": mech16.imag,
                     "hydraulic_16": float(roots[np.argmin(np.abs(roots - red["hydraulic"]))].real)})
    table = pd.DataFrame(rows).set_index("K_H [N/m]")
    r = float(finite("k_h_rounding", k_h_rounding))
    if r > 0:
        k = table.index.to_numpy()
        up, down = pole_table(base, k * (1 + r)).to_numpy(), pole_table(base, k * (1 - r)).to_numpy()
        table = table.join(pd.DataFrame(np.abs(up - down) / 2, index=table.index,
                                        columns=[f"{c}_bound" for c in table.columns]))
    return table


def pole_structure(plant: LinearPlant, k_h_values, *, f_v: float | None = None, model: str = "eq18",
                   dominance_ratio: float = 0.1, elasticity_limit: float = 0.1) -> dict:
    """The structure of Table 1's poles, as numbers and as the two statements of Sec. 3.1.2.

    Parameters
    ----------
    plant : LinearPlant
        The other inputs (``k_h`` replaced by each value).
    k_h_values : array_like
        Hydraulic stiffnesses [N/m], in the order of the table (decreasing).
    f_v : float, optional
        Friction [N s/m] (default: the plant's).
    model : {"eq18", "eq16"}
        Read the mechanical pair from the factors of Eq. (18) or from the roots of Eq. (16).
    dominance_ratio : float
        The real pole "dominates" when its magnitude is below this fraction of
        every other pole's [-].
    elasticity_limit : float
        The damped mechanical frequency is "loosely influenced" by ``K_H`` when
        ``d ln(omega_d) / d ln(K_H)`` over the table stays below this [-] (a
        frequency set by ``K_H`` alone would have 0.5).

    Returns
    -------
    dict
        ``mech_re_<i>`` [1/s] for each row ``i``; ``dominant`` (bool): the real
        pole is below ``dominance_ratio`` of the others in every row and more so
        as ``K_H`` falls; ``insensitive`` (bool); ``elasticity`` [-].

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`, ``model`` is not one of the two, ``dominance_ratio`` or
        ``elasticity_limit`` is not positive, or fewer than two (positive) stiffnesses are given.

    References
    ----------
    Eqs. (16), (18), Table 1 and Sec. 3.1.2 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> out = pole_structure(p, [1e7, 1e6, 1e5])
    >>> out["dominant"], out["insensitive"]
    (True, True)
    """
    if model not in ("eq18", "eq16"):
        raise ValueError(f"model must be 'eq18' or 'eq16', got {model!r}")
    base = _plant(plant) if f_v is None else replace(_plant(plant), f_v=f_v)
    dominance_ratio = float(positive("dominance_ratio", dominance_ratio))
    elasticity_limit = float(positive("elasticity_limit", elasticity_limit))
    table = pole_table(base, k_h_values)
    if len(table) < 2:
        raise ValueError("k_h_values needs at least two stiffnesses")
    suffix = "_16" if model == "eq16" else ""
    mech = table[f"mech_re{suffix}"].to_numpy() + 1j * table[f"mech_im{suffix}"].to_numpy()
    valve = table["valve_re"].to_numpy() + 1j * table["valve_im"].to_numpy()
    ratio = np.abs(table["hydraulic"].to_numpy()) / np.minimum(np.abs(mech), np.abs(valve))
    k_h = table.index.to_numpy()
    order = np.argsort(-k_h)  # decreasing stiffness
    dominant = bool(np.all(ratio < dominance_ratio) and np.all(np.diff(ratio[order]) < 0))
    im = np.abs(mech.imag)
    elasticity = float(abs(math.log(im.max() / im.min()) / math.log(k_h.max() / k_h.min())))
    out = {f"mech_re_{i}": float(x) for i, x in enumerate(mech.real)}
    out.update(dominant=dominant, insensitive=bool(elasticity < elasticity_limit), elasticity=elasticity)
    return out


def stiffness_for_hydraulic_pole(plant: LinearPlant, pole):
    """The hydraulic stiffness [N/m] for which ``-K_c K_eq/A_u^2`` equals ``pole`` [1/s] (Eq. 18 solved for ``K_H``).

    Parameters
    ----------
    plant : LinearPlant
        Its ``k_c``, ``a_u`` and ``k_s`` are used.
    pole : array_like
        Real hydraulic pole [1/s], < 0, with ``|pole| < K_c K_S / A_u^2``.

    Returns
    -------
    float or numpy.ndarray
        ``K_H = 1 / (1/K_eq - 1/K_S)`` [N/m] with ``K_eq = -pole A_u^2 / K_c``.

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`, ``pole`` is not finite, ``plant.k_c`` is zero, or the pole needs a
        ``K_eq`` outside ``(0, K_S)``.

    References
    ----------
    Eq. (18) and Table 1 of Ledezma Perez et al. (2018).

    Examples
    --------
    A pole at -1/s needs ``K_eq = A_u^2/K_c`` = 4e6 N/m, so ``K_H = 1/(1/4e6 - 1/1e7)``; the plant's own pole
    gives its own stiffness back:

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> round(stiffness_for_hydraulic_pole(p, -1.0)), round(stiffness_for_hydraulic_pole(p, p.hydraulic_pole))
    (6666667, 10000000)
    """
    p = _plant(plant)
    pole = finite("pole", pole)
    if p.k_c <= 0:
        raise ValueError("plant.k_c must be positive: without leakage the hydraulic pole sits at 0")
    k_eq = -pole * p.a_u**2 / p.k_c
    if np.any(k_eq <= 0) or np.any(k_eq >= p.k_s):
        raise ValueError(f"pole={pole!r} needs 0 < K_eq < K_S, got K_eq={k_eq!r}")
    out = 1.0 / (1.0 / k_eq - 1.0 / p.k_s)
    return out.item() if np.ndim(out) == 0 else out


def friction_for_mechanical_pole(plant: LinearPlant, real_part, *, model: str = "eq18", k_h: float | None = None,
                                 bracket=(1.0, 1e5)):
    """The friction ``f_v`` [N s/m] that puts the real part of the mechanical pole pair at ``real_part`` [1/s].

    Parameters
    ----------
    plant : LinearPlant
        The other inputs.
    real_part : array_like
        Target real parts [1/s], < 0 (one friction each).
    model : {"eq18", "eq16"}
        ``-f_v/(2M)`` of Eq. (18) (solved in closed form), or the root of Eq. (16)
        (solved with :func:`scipy.optimize.brentq` over ``bracket``).
    k_h : float, optional
        Hydraulic stiffness [N/m] replacing the plant's (Eq. 16 depends on it).
    bracket : (float, float)
        Search interval for ``f_v`` [N s/m] with ``model="eq16"``.

    Returns
    -------
    float or numpy.ndarray
        ``f_v`` [N s/m].

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`, ``real_part`` is not finite or not negative, ``model`` is not one of
        the two, ``bracket`` is not positive, or (``"eq16"``) ``bracket`` does not enclose the friction.

    References
    ----------
    Eqs. (16), (18) and Table 1 of Ledezma Perez et al. (2018).

    Examples
    --------
    Eq. (18): ``f_v = -2 M Re`` (here 2 x 10 kg x 8/s); the roots of Eq. (16) need a little less:

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> friction_for_mechanical_pole(p, -8.0), round(friction_for_mechanical_pole(p, -8.0, model="eq16"), 2)
    (160.0, 147.5)
    """
    p = _plant(plant) if k_h is None else replace(_plant(plant), k_h=k_h)
    re = finite("real_part", real_part)
    if np.any(re >= 0):
        raise ValueError(f"real_part must be negative, got {real_part!r}")
    if model == "eq18":
        out = -2.0 * p.m * re
    elif model == "eq16":
        lo, hi = (float(b) for b in positive("bracket", bracket))
        out = np.array([brentq(lambda f, r=r: _mechanical_root(replace(p, f_v=f)).real - r, lo, hi, xtol=1e-9)
                        for r in re.ravel()]).reshape(re.shape)
    else:
        raise ValueError(f"model must be 'eq18' or 'eq16', got {model!r}")
    return out.item() if np.ndim(out) == 0 else out


def calibrated_mechanical_poles(plant: LinearPlant, k_h_values, *, real_part: float, rounding: float = 0.0,
                                model: str = "eq16") -> dict:
    """Calibrate the friction on one row of Table 1 and predict the mechanical real parts of the others.

    ``f_v`` is fitted so that the mechanical pair of the first stiffness has
    the real part ``real_part`` (:func:`friction_for_mechanical_pole`); the
    other rows are then out-of-sample checks. The fitted friction is only known
    to within the rounding of its target, so each predicted real part comes
    with the change that rounding causes (half the change between the frictions
    fitted to ``real_part -+ rounding``).

    Parameters
    ----------
    plant : LinearPlant
        The other inputs (its ``k_h`` and ``f_v`` are replaced).
    k_h_values : array_like
        Stiffnesses of the rows [N/m]; the first is the calibration row.
    real_part : float
        Printed real part of the calibration row [1/s], < 0.
    rounding : float
        Half a unit of its last printed digit [1/s], >= 0.
    model : {"eq16", "eq18"}
        Roots of Eq. (16), or the factor of Eq. (18) (``-f_v/2M``, the same in every row).

    Returns
    -------
    dict
        ``f_v`` [N s/m] and ``f_v_range`` (fitted to the ends of the rounding);
        ``mech_re`` [1/s] (one per row) and ``mech_re_bound`` [1/s].

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`, a stiffness is not positive, ``rounding`` is negative or not finite,
        ``model`` is not one of the two, or :func:`friction_for_mechanical_pole` finds no friction.

    References
    ----------
    Eqs. (16), (18) and Table 1 of Ledezma Perez et al. (2018).

    Examples
    --------
    In Eq. (18) the real part is the same in every row:

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> out = calibrated_mechanical_poles(p, [1e7, 1e6], real_part=-8.0, rounding=0.05, model="eq18")
    >>> [round(float(x), 9) for x in out["mech_re"]], round(out["f_v"], 6), out["f_v_range"]
    ([-8.0, -8.0], 160.0, (159.0, 161.0))
    """
    k_h = positive("k_h_values", k_h_values).ravel()
    rounding = float(finite("rounding", rounding))
    if rounding < 0:
        raise ValueError(f"rounding must be >= 0, got {rounding!r}")
    if model not in ("eq16", "eq18"):
        raise ValueError(f"model must be 'eq16' or 'eq18', got {model!r}")
    targets = float(real_part) + np.array([0.0, -rounding, rounding])
    fits = friction_for_mechanical_pole(plant, targets, model=model, k_h=float(k_h[0]))
    column = "mech_re_16" if model == "eq16" else "mech_re"
    parts = np.array([pole_table(replace(_plant(plant), f_v=float(f)), k_h)[column].to_numpy() for f in fits])
    return {"f_v": float(fits[0]), "f_v_range": (float(min(fits[1:])), float(max(fits[1:]))),
            "mech_re": parts[0], "mech_re_bound": np.abs(parts[2] - parts[1]) / 2}


def comparison_frequencies(plant: LinearPlant, *, w_min: float = 0.01, w_max: float = 1e4,
                           points: int = 4000) -> np.ndarray:
    """Frequencies [rad/s] for comparing Eq. (16) with Eq. (18): log-spaced, refined around the mechanical resonance.

    ``points`` log-spaced values over ``[w_min, w_max]`` plus ``points`` linear
    ones within +-3 % of ``sqrt((K_H + K_S)/M)`` (where it lies in the band),
    where the lightly damped mechanical mode makes the two models differ most.

    Parameters
    ----------
    plant : LinearPlant
        The inputs (its stiffnesses and mass set the resonance).
    w_min, w_max : float
        Band [rad/s], ``0 < w_min < w_max``.
    points : int
        Points of each part (>= 10).

    Returns
    -------
    numpy.ndarray
        Sorted unique frequencies [rad/s].

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`, or the band or ``points`` breaks its bounds.

    References
    ----------
    Sec. 3.1.2 of Ledezma Perez et al. (2018) (the comparison of Eqs. 16 and 18).

    Examples
    --------
    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> w = comparison_frequencies(p, w_max=1e3)
    >>> float(w[0]), float(w[-1])
    (0.01, 1000.0)
    """
    p = _plant(plant)
    w_min, w_max = float(positive("w_min", w_min)), float(positive("w_max", w_max))
    if not w_min < w_max or int(points) < 10:
        raise ValueError(f"need 0 < w_min < w_max and points >= 10, got {w_min!r}, {w_max!r}, {points!r}")
    w_res = math.sqrt((p.k_h + p.k_s) / p.m)
    near = w_res * np.linspace(0.97, 1.03, int(points))
    near = near[(near >= w_min) & (near <= w_max)]
    return np.unique(np.concatenate([np.geomspace(w_min, w_max, int(points)), near]))


def reduced_model_error(plant: LinearPlant, *, w_min: float = 0.01, w_max: float = 1e4, k_h: float | None = None,
                        f_v: float | None = None, k_s: float | None = None, phase_limit: float | None = None,
                        printed: Mapping | None = None) -> dict:
    """How far Eq. (18) is from Eq. (16): the largest magnitude and phase differences over a band.

    Parameters
    ----------
    plant : LinearPlant
        The inputs of both models.
    w_min, w_max : float
        Band of the comparison [rad/s] (:func:`comparison_frequencies`).
    k_h, f_v, k_s : float, optional
        Replace the plant's stiffness [N/m], friction [N s/m] or load stiffness [N/m]
        (for sweeps over what the paper leaves open).
    phase_limit : float, optional
        A phase difference [deg]; the result then holds ``w_phase_limit``, the
        lowest frequency [rad/s] at which the difference exceeds it (``w_max`` if never).
    printed : mapping, optional
        A printed pair ``{"mag_db", "mag_tol", "phase_deg", "phase_tol"}`` [dB, deg] (values and half a unit of
        their last digits); the result then holds ``pair_within``: both differences print as the pair at once.

    Returns
    -------
    dict
        ``mag_db`` [dB] and ``phase_deg`` [deg]: the largest differences
        (:func:`mechrepro.signal.steps.max_bode_difference`); ``w_phase_peak``
        [rad/s]: where the phase differs most; ``np_per_rad`` [Np/rad]: the magnitude difference in nepers over
        the phase difference in radians. The two models share their gains at zero and infinite frequency and
        are minimum phase, so the logarithm and the angle of their ratio are a Hilbert pair (Bode's gain-phase
        relation) and this ratio stays of order one.

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`, the band is not ``0 < w_min < w_max``, ``phase_limit`` is not
        positive, a replaced value breaks its :class:`LinearPlant` bound, or ``printed`` lacks a key.

    References
    ----------
    Sec. 3.1.2 (Eq. 18 as an approximation of Eq. 16) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> reduced_model_error(p, w_max=100.0)["mag_db"] < 1e-3
    True
    """
    p = _plant(plant)
    changes = {k: v for k, v in (("k_h", k_h), ("f_v", f_v), ("k_s", k_s)) if v is not None}
    p = replace(p, **changes) if changes else p
    w = comparison_frequencies(p, w_min=w_min, w_max=w_max)
    full, red = open_loop_tf(p)[0], reduced_tf(p)
    mag, phase = max_bode_difference(full, red, w)
    ratio = np.asarray(control.frequency_response(red, w).complex).ravel() / \
        np.asarray(control.frequency_response(full, w).complex).ravel()
    out = {"mag_db": mag, "phase_deg": phase, "w_phase_peak": float(w[np.argmax(np.abs(np.angle(ratio)))]),
           "np_per_rad": float(np.divide(mag * math.log(10) / 20, math.radians(phase))) if phase > 0 else math.inf}
    if printed is not None:
        missing = sorted({"mag_db", "mag_tol", "phase_deg", "phase_tol"} - set(printed))
        if missing:
            raise ValueError(f"printed lacks {missing}")
        out["pair_within"] = bool(abs(mag - printed["mag_db"]) <= printed["mag_tol"]
                                  and abs(phase - printed["phase_deg"]) <= printed["phase_tol"])
    if phase_limit is not None:
        over = np.abs(np.degrees(np.angle(ratio))) > float(positive("phase_limit", phase_limit))
        out["w_phase_limit"] = float(w[np.argmax(over)]) if over.any() else float(w[-1])
    return out


def reduced_model_joint_search(plant: LinearPlant, *, mag_db: float, phase_deg: float, mag_tol: float,
                               phase_tol: float, box: dict | None = None, starts=None, n_starts: int = 1,
                               maxiter: int = 40) -> dict:
    """A targeted search for inputs at which :func:`reduced_model_error` gives a printed pair *at once*.

    Minimises the distance ``max(|mag - mag_db|/mag_tol, |phase - phase_deg|/phase_tol)``
    (``<= 1``: both printed values reproduced) with Nelder-Mead in log coordinates
    over the continuous inputs of ``box``, once per value of each listed input,
    from the closest samples of a sweep.

    Parameters
    ----------
    plant : LinearPlant
        The inputs of Eqs. (16) and (18).
    mag_db, phase_deg : float
        The printed largest differences [dB], [deg].
    mag_tol, phase_tol : float
        Their printed precision (half a unit of the last digit) [dB], [deg], > 0.
    box : dict, optional
        ``name -> (low, high)`` (searched, log-scaled) or ``name -> [values]`` (each tried), for
        keyword arguments of :func:`reduced_model_error` (``k_h``, ``f_v``, ``k_s``, ``w_max``);
        default: the inputs of ``starts`` (a ``SweepResult``).
    starts : mechrepro.sweep.SweepResult or pandas.DataFrame, optional
        Sweep samples with a column per name of ``box`` and ``mag_db``, ``phase_deg`` (a
        ``SweepResult`` or its ``frame``): the ``n_starts`` closest per listed value start the
        search (default: the centre of the box).
    n_starts : int
        Starts per listed value.
    maxiter : int
        Nelder-Mead iterations per start.

    Returns
    -------
    dict
        ``distance`` [-]: the smallest distance found (> 1: no searched point gives both);
        ``point``: its inputs; ``mag_db``, ``phase_deg`` there; ``evaluations``.

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`, a tolerance is not positive, there is no ``box`` and ``starts`` is not
        a ``SweepResult``, ``box`` has no continuous (low, high) input, or a range is not positive.

    References
    ----------
    Sec. 3.1.2 of Ledezma Perez et al. (2018).

    Examples
    --------
    A made-up pair no band of this plant gives (a 5 dB difference):

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> out = reduced_model_joint_search(p, mag_db=5.0, phase_deg=1.0, mag_tol=0.05, phase_tol=0.0005,
    ...                                  box={"w_max": (100.0, 1e4)}, maxiter=10)
    >>> out["distance"] > 1
    True
    """
    from scipy.optimize import minimize

    p = _plant(plant)
    mag_tol, phase_tol = float(positive("mag_tol", mag_tol)), float(positive("phase_tol", phase_tol))
    if box is None:  # the box of the sweep whose samples start the search
        if not hasattr(starts, "inputs"):
            raise ValueError("give box, or a SweepResult as starts to take its inputs as the box")
        box = {i.name: list(i.options) if hasattr(i, "options") else (i.low, i.high) for i in starts.inputs}
    starts = getattr(starts, "frame", starts)
    cont = {k: tuple(float(x) for x in positive(k, v)) for k, v in box.items() if isinstance(v, tuple)}
    listed = {k: list(v) for k, v in box.items() if not isinstance(v, tuple)}
    if not cont:
        raise ValueError("box needs at least one continuous (low, high) input to search")
    names = list(cont)
    lo, hi = np.log([cont[n][0] for n in names]), np.log([cont[n][1] for n in names])
    evaluations = 0

    def distance(kw):
        nonlocal evaluations
        evaluations += 1
        e = reduced_model_error(p, **kw)
        return max(abs(e["mag_db"] - mag_db) / mag_tol, abs(e["phase_deg"] - phase_deg) / phase_tol), e

    combos = [dict(zip(listed, v, strict=True)) for v in np.array(np.meshgrid(*listed.values())).T.reshape(
        -1, len(listed))] if listed else [{}]
    best = {"distance": math.inf}
    for fixed in combos:
        fixed = {k: float(v) for k, v in fixed.items()}
        if starts is not None:
            rows = starts
            for k, v in fixed.items():
                rows = rows[np.isclose(rows[k].astype(float), v)]
            d = np.maximum(np.abs(rows["mag_db"] - mag_db) / mag_tol, np.abs(rows["phase_deg"] - phase_deg) / phase_tol)
            x0s = [np.log(rows.loc[i, names].to_numpy(float)) for i in d.sort_values().index[:int(n_starts)]]
        else:
            x0s = [(lo + hi) / 2]
        for x0 in x0s or [(lo + hi) / 2]:
            res = minimize(lambda x, fixed=fixed: distance(fixed | dict(zip(names, np.exp(np.clip(x, lo, hi)),
                                                                            strict=True)))[0],
                           np.clip(x0, lo, hi), method="Nelder-Mead", bounds=list(zip(lo, hi, strict=True)),
                           options={"maxiter": int(maxiter), "xatol": 1e-3, "fatol": 1e-3})
            point = fixed | dict(zip(names, np.exp(np.clip(res.x, lo, hi)).tolist(), strict=True))
            dist, e = distance(point)
            if dist < best["distance"]:
                best = {"distance": float(dist), "point": point, "mag_db": e["mag_db"], "phase_deg": e["phase_deg"]}
    return {**best, "evaluations": evaluations}


def reduced_disturbance_tf(plant: LinearPlant) -> control.TransferFunction:
    """Disturbance path ``F_e/X_L = -K_eq s / (s + K_c K_eq/A_u^2)`` [N/m] without mass, friction and valve dynamics.

    With ``M = 0``, ``f_v = 0`` and the valve closed (``U_Csp = 0``): ``A_u p_L = F_e``
    (Eq. 15), ``x_p = x_L + F_e/K_S`` (Eq. 9) and ``-K_c p_L = A_u dx_p/dt +
    A_u^2/K_H dp_L/dt`` (Eqs. 10, 14). Its pole is the hydraulic pole of Eq. (18);
    its high-frequency gain (the initial value of a step response) is ``-K_eq``.

    Parameters
    ----------
    plant : LinearPlant
        Its ``k_c``, ``k_h``, ``k_s``, ``a_u`` are used.

    Returns
    -------
    control.TransferFunction
        ``F_e/X_L`` [N/m].

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`.

    References
    ----------
    Eqs. (9), (10), (14), (15), (18) and Sec. 3.1.1 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> g = reduced_disturbance_tf(p)
    >>> round(float(g.num[0][0][0] / g.den[0][0][0]) / p.k_eq, 9)
    -1.0
    """
    p = _plant(plant)
    return control.tf([-p.k_eq, 0.0], [1.0, -p.hydraulic_pole])


def output_impedance(plant: LinearPlant, *, band=(1.0, 100.0), points: int = 50, controller=None) -> dict:
    """The disturbance path ``F_e/X_L`` of Eq. (16): its limits and its size over a band.

    Parameters
    ----------
    plant : LinearPlant
        The inputs of Eq. (16).
    band : (float, float)
        Band [rad/s] over which the mean ``|F_e/X_L|`` is taken (default: above the
        hydraulic pole, below the mechanical resonance).
    points : int
        Log-spaced points of the band.
    controller : control.LTI, optional
        A proper controller ``G(s)`` [V/N]: adds ``initial_closed_loop`` [N/m], the same
        limit for the closed loop of Eq. (17), ``-N_2/(D + G N_1)`` (``N_1 = c0`` is a
        constant, so ``G N_1`` cannot change the leading term: it is ``-K_S`` for any
        proper ``G``).

    Returns
    -------
    dict
        ``k_eq`` [N/m]; ``initial`` [N/m]: ``lim_{s->inf} F_e/X_L`` of Eq. (16), the
        force per metre just after an ideal load step (initial value theorem,
        ``-K_S b4/a5 = -K_S``); ``initial_massless`` [N/m]: the same limit for
        :func:`reduced_disturbance_tf` (``-K_eq``); ``dc`` [N/m]: ``F_e/X_L`` at 0
        (0: the zero at the origin); ``band_mean`` [N/m].

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`, ``band`` is not positive with low < high, or ``controller`` is not a
        proper SISO system.

    References
    ----------
    Eqs. (16)-(17) and Sec. 3.1.1 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> out = output_impedance(p)
    >>> out["dc"], round(out["initial"] / p.k_s, 9)
    (0.0, -1.0)

    With a PI controller, the initial value of the closed loop of Eq. (17) is still ``-K_S``:

    >>> round(output_impedance(p, controller=control.tf([1e-3, 2e-3], [1.0, 0.0]))["initial_closed_loop"] / p.k_s, 9)
    -1.0
    """
    p = _plant(plant)
    lo, hi = (float(b) for b in positive("band", band))
    if not lo < hi:
        raise ValueError(f"band must be (low, high) with low < high, got {band!r}")
    p_x = open_loop_tf(p)[1]
    num, den = (np.ravel(c[0][0]) for c in control.tfdata(p_x))
    w = np.geomspace(lo, hi, int(points))
    mid = np.abs(np.asarray(control.frequency_response(p_x, w).complex).ravel())
    g = reduced_disturbance_tf(p)
    out = {"k_eq": p.k_eq, "initial": float(num[0] / den[0]) if num.size == den.size else 0.0,
           "initial_massless": float(g.num[0][0][0] / g.den[0][0][0]), "dc": float(abs(num[-1] / den[-1])),
           "band_mean": float(mid.mean())}
    if controller is not None:
        if not isinstance(controller, control.LTI) or not controller.issiso():
            raise ValueError(f"controller must be a SISO control system, got {type(controller).__name__}")
        num_g, den_g = (np.ravel(c[0][0]).astype(float) for c in control.tfdata(control.tf(controller)))
        num_g = np.trim_zeros(num_g, "f")
        if num_g.size > den_g.size:
            raise ValueError("controller must be proper (numerator degree <= denominator degree)")
        c = open_loop_coefficients(p)
        closed_den = np.polyadd(np.polymul(den_g, np.array(c.a[::-1])), np.polymul(num_g, [c.c0]))
        closed_num = np.polymul(den_g, num)  # -N_2 times den_G
        out["initial_closed_loop"] = (float(closed_num[0] / closed_den[0]) if closed_num.size == closed_den.size
                                      else 0.0)
    return out


def lower_output_impedance(plant: LinearPlant, other: LinearPlant, *, w_low: float, w_high: float,
                           points: int = 50) -> bool:
    """Whether ``plant`` has the lower output impedance: mean ``|F_e/X_L|`` of Eq. (16) over a band.

    Parameters
    ----------
    plant, other : LinearPlant
        The two systems (e.g. with hoses and with rigid pipes).
    w_low, w_high : float
        The band [rad/s] over which ``|F_e/X_L|`` is averaged (log-spaced points).
    points : int
        Points of the band.

    Returns
    -------
    bool

    References
    ----------
    Secs. 3.1.1 and 5 of Ledezma Perez et al. (2018).

    Examples
    --------
    A softer oil spring (1e6 against 1e7 N/m) lowers it:

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> lower_output_impedance(replace(p, k_h=1e6), p, w_low=1.0, w_high=100.0)
    True
    """
    band = (w_low, w_high)
    return bool(output_impedance(plant, band=band, points=points)["band_mean"]
                < output_impedance(other, band=band, points=points)["band_mean"])


def implied_by_poles(plant: LinearPlant, k_h: float, *, hydraulic=None, mech_re=None, mech_im=None) -> dict:
    """What printed poles of one row of Table 1 imply about the inputs of Eqs. (16) and (18).

    Parameters
    ----------
    plant : LinearPlant
        The inputs (its ``k_h`` is replaced by ``k_h``).
    k_h : float
        The row's hydraulic stiffness [N/m].
    hydraulic : float, optional
        Printed real (hydraulic) pole [1/s].
    mech_re : array_like, optional
        Printed real part(s) of the mechanical pair [1/s] (e.g. the ends of its rounding interval).
    mech_im : array_like, optional
        Printed imaginary part(s) of the mechanical pair [rad/s].

    Returns
    -------
    dict
        With ``hydraulic``: ``scale`` (printed over computed pole) and ``k_h``
        (the stiffness that pole needs, :func:`stiffness_for_hydraulic_pole`).
        With ``mech_re``: ``f_v_eq18`` and ``f_v_eq16``, the frictions it needs
        (:func:`friction_for_mechanical_pole`). With ``mech_im``: ``k_h_mech``, the
        stiffness for which ``|pole|^2 = (K_H + K_S)/M`` (Eq. 18's ``d0``) with the
        computed real part.

    Raises
    ------
    ValueError
        When ``plant`` is not a :class:`LinearPlant`, ``k_h`` is not positive, a printed value is not finite, or it cannot be
        met (:func:`stiffness_for_hydraulic_pole`, :func:`friction_for_mechanical_pole`).

    References
    ----------
    Eqs. (16), (18) and Table 1 of Ledezma Perez et al. (2018).

    Examples
    --------
    Half the plant's hydraulic pole needs half its ``K_eq`` (2.5e6 N/m), so ``K_H = 1/(1/2.5e6 - 1/1e7)``:

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> out = implied_by_poles(p, 1e7, hydraulic=p.hydraulic_pole / 2)
    >>> round(out["scale"], 12), round(out["k_h"])
    (0.5, 3333333)
    """
    p = replace(_plant(plant), k_h=float(positive("k_h", k_h)))
    out = {}
    if hydraulic is not None:
        out["scale"] = float(finite("hydraulic", hydraulic)) / p.hydraulic_pole
        out["k_h"] = stiffness_for_hydraulic_pole(p, hydraulic)
    if mech_re is not None:
        out["f_v_eq18"] = friction_for_mechanical_pole(p, mech_re, model="eq18")
        out["f_v_eq16"] = friction_for_mechanical_pole(p, mech_re, model="eq16")
    if mech_im is not None:
        re = reduced_model_poles(p)["mechanical"][0].real
        out["k_h_mech"] = p.m * (finite("mech_im", mech_im) ** 2 + re**2) - p.k_s
    return out


def table1_diagnosis(plant: LinearPlant, rows: dict, *, hydraulic: dict, mech_im: dict) -> dict:
    """What Table 1's printed hydraulic poles and mechanical frequencies imply (:func:`implied_by_poles`, per row).

    Parameters
    ----------
    plant : LinearPlant
        The Appendix inputs (``k_h`` replaced per row).
    rows : dict
        Row label -> hydraulic stiffness [N/m]; the first row is the reference for the single-row results.
    hydraulic : dict
        Row label -> printed hydraulic pole [1/s].
    mech_im : dict
        Row label -> the interval (low, high) a printed imaginary part stands for [rad/s].

    Returns
    -------
    dict
        ``implied_lo``, ``implied_hi``: the smallest and largest ratio of the stiffness each printed
        hydraulic pole needs to the row's label [-]; ``pole_factor``: printed over computed pole of
        the first row [-]; ``kc_needed`` [m^3/(s Pa)] and ``au_needed`` [m^2]: the ``K_c`` or the
        area that factor needs with the other inputs as printed; ``kh_im_lo``, ``kh_im_hi`` [N/m]:
        the stiffness range the first row's imaginary part allows.

    Raises
    ------
    ValueError
        When ``rows`` is empty, a row lacks its printed pole or imaginary part, ``plant`` is not a :class:`LinearPlant`, or a
        printed value cannot be met (:func:`implied_by_poles`).

    References
    ----------
    Eqs. (16), (18) and Table 1 of Ledezma Perez et al. (2018).

    Examples
    --------
    Made-up "printed" values: half the plant's hydraulic pole and an imaginary part near ``sqrt(2e6)``:

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> d = table1_diagnosis(p, {"1": 1e7}, hydraulic={"1": p.hydraulic_pole / 2}, mech_im={"1": (1410.0, 1420.0)})
    >>> round(d["pole_factor"], 12), round(d["kc_needed"] / p.k_c, 12)
    (0.5, 0.5)
    """
    if not rows:
        raise ValueError("rows needs at least one row label -> stiffness")
    missing = [k for k in rows if k not in hydraulic or k not in mech_im]
    if missing:
        raise ValueError(f"no printed hydraulic pole or imaginary part for rows {missing}")
    p = _plant(plant)
    imp = {k: implied_by_poles(p, kh, hydraulic=hydraulic[k], mech_im=np.asarray(mech_im[k], float))
           for k, kh in rows.items()}
    first = next(iter(rows))
    scale = imp[first]["scale"]
    return {"implied_lo": min(imp[k]["k_h"] / rows[k] for k in rows),
            "implied_hi": max(imp[k]["k_h"] / rows[k] for k in rows),
            "pole_factor": scale, "kc_needed": p.k_c * scale, "au_needed": p.a_u / math.sqrt(scale),
            "kh_im_lo": float(np.min(imp[first]["k_h_mech"])), "kh_im_hi": float(np.max(imp[first]["k_h_mech"]))}


def table1_study(plant: LinearPlant, k_hn: float, *, real_part: float, real_part_rounding: float = 0.0,
                 k_h_rounding: float = 0.0, fractions=(1.0, 0.1, 0.01), printed_real_parts=None) -> dict:
    """Table 1 recomputed, with the unprinted friction calibrated on the first row's mechanical real part.

    Parameters
    ----------
    plant : LinearPlant
        The Appendix inputs (``k_h``, ``f_v`` replaced).
    k_hn : float
        The nominal stiffness ``K_Hn`` [N/m]; the rows are ``fractions`` of it.
    real_part, real_part_rounding : float
        The first row's printed mechanical real part and half a unit of its last digit [1/s].
    k_h_rounding : float
        Relative rounding of ``K_Hn`` (for each column's ``_bound``, :func:`pole_table`).
    fractions : sequence of float
        The rows, as fractions of ``K_Hn``.
    printed_real_parts : mapping, optional
        Row label -> ``(printed real part, half a unit of its last digit)`` [1/s] of every row; when given, the
        frictions whose Eq. (16) roots print as each row are intersected (``common_f_v``).

    Returns
    -------
    dict
        ``rows``: label (the fraction as printed, e.g. ``"0.1"``) -> stiffness [N/m];
        ``calibration``: ``"eq16"`` / ``"eq18"`` -> :func:`calibrated_mechanical_poles`;
        ``poles``: :func:`pole_table` with the friction fitted on the roots of Eq. (16);
        ``structure``: :func:`pole_structure` at that friction (Eq. 16's roots); with ``printed_real_parts``,
        ``f_v_per_row``: label -> ``(lo, hi)`` frictions [N s/m] whose root prints as that row, and ``common_f_v``:
        their intersection ``(lo, hi)`` (``lo > hi`` when no one friction gives every row).

    Raises
    ------
    ValueError
        When ``k_hn`` or a fraction is not positive, ``plant`` is not a :class:`LinearPlant`, or the calibration fails
        (:func:`calibrated_mechanical_poles`).

    References
    ----------
    Eqs. (16), (18) and Table 1 of Ledezma Perez et al. (2018).

    Examples
    --------
    The friction fitted on the first row reproduces its real part there (made-up target -8/s):

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7, omega_nv=1000.0,
    ...                 xi_v=0.6)
    >>> out = table1_study(p, 1e7, real_part=-8.0)
    >>> list(out["rows"]), round(float(out["poles"]["mech_re_16"].iloc[0]), 9), out["structure"]["dominant"]
    (['1', '0.1', '0.01'], -8.0, True)
    """
    k_hn = float(positive("k_hn", k_hn))
    rows = {f"{float(f):g}": float(f) * k_hn for f in positive("fractions", fractions).ravel()}
    p = replace(_plant(plant), k_h=k_hn)
    cal = {m: calibrated_mechanical_poles(p, list(rows.values()), real_part=real_part, rounding=real_part_rounding,
                                          model=m) for m in ("eq16", "eq18")}
    f_v = cal["eq16"]["f_v"]
    out = {"rows": rows, "calibration": cal,
           "poles": pole_table(replace(p, f_v=f_v), list(rows.values()), k_h_rounding=k_h_rounding),
           "structure": pole_structure(p, list(rows.values()), f_v=f_v, model="eq16")}
    if printed_real_parts is not None:
        missing = sorted(set(rows) - set(printed_real_parts))
        if missing:
            raise ValueError(f"printed_real_parts lacks the rows {missing}")
        per_row = {}
        for label, k_h in rows.items():
            value, half = (float(x) for x in printed_real_parts[label])
            ends = friction_for_mechanical_pole(p, [value - abs(half), value + abs(half)], model="eq16", k_h=k_h)
            per_row[label] = (float(min(ends)), float(max(ends)))
        out["f_v_per_row"] = per_row
        out["common_f_v"] = (max(lo for lo, _ in per_row.values()), min(hi for _, hi in per_row.values()))
    return out
