"""Choosing the hydraulic stiffness and the hose (Sec. 3): Eqs. (19)-(21), the trade-off, and the Sec. 3.3 chain.

* :func:`required_stiffness` (Eq. 21) and its inverse
  :func:`proportional_gain_for_stiffness`: the stiffness a proportional
  controller needs for a first-order closed loop of time constant ``tau_d``;
* :func:`design_tradeoff`: Eq. (21) and Eq. (28) together, the trade-off
  between ``K_H``, ``K_p`` and ``L_ho`` of Sec. 3.2;
* :func:`hose_sizing_study`: the hose stiffness of Sec. 3.3 and the two
  statements of Sec. 3.2 about Eq. (28), as a function of the two inputs the
  paper does not print (``beta_0``, ``eps``), for robustness sweeps.

Written by hand from the paper's equations.

References
----------
Ledezma Perez, De Pieri, De Negri, SV-JME 64 (2018) 10, 579-589,
doi:10.5545/sv-jme.2018.5339, Eqs. (19)-(28), Secs. 3.2-3.3.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..validation import nonnegative, positive, scalar_or_array
from .stiffness import (
    Hose,
    fluid_modulus_for_stiffness,
    hose_eps_for_stiffness,
    hose_length_for_stiffness,
    stiffness_for_hose_length,
)
from .system import HydraulicSystem

__all__ = ["design_tradeoff", "hose_inputs_for_stiffness", "hose_sizing_study", "proportional_gain_for_stiffness",
           "proportional_gain_readings", "required_stiffness"]


def _system(system) -> HydraulicSystem:
    if not isinstance(system, HydraulicSystem):
        raise ValueError(f"system must be a hydraulics.HydraulicSystem, got {type(system).__name__}")
    return system


def required_stiffness(system: HydraulicSystem, k_p, *, tau_d: float):
    """Hydraulic stiffness [N/m] for a first-order closed loop of time constant ``tau_d``, Eq. (21).

    ``K_H = K_S A_u^2 / (K_S tau_d (K_c0 + A_u K_p K_qU0) - A_u^2)``.

    Parameters
    ----------
    system : HydraulicSystem
        Its ``k_s``, the cylinder's area and the valve's null-point coefficients are used.
    k_p : array_like
        Proportional gain [V/N], >= 0.
    tau_d : float
        Desired time constant [s], > 0.

    Returns
    -------
    float or numpy.ndarray
        ``K_H`` [N/m]. A non-positive denominator means no finite stiffness is
        fast enough: ``inf`` (denominator 0) or a negative value is returned.

    Raises
    ------
    ValueError
        When ``system`` is not a :class:`HydraulicSystem`, ``k_p`` is negative or not finite, or ``tau_d`` is not
        positive.

    Notes
    -----
    From Eq. (19) with ``G = K_p``: pole ``-(K_c0 + A_u K_p K_qU0) K_eq / A_u^2 = -1/tau_d``
    and ``1/K_eq = 1/K_H + 1/K_S``.

    References
    ----------
    Eqs. (19)-(21) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> from mechrepro.hydraulics import Cylinder, Fluid, Hose, HydraulicSystem, Valve
    >>> rig = HydraulicSystem(valve=Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6),
    ...                       cylinder=Cylinder(a_u=1e-3, stroke=0.4, m=10.0, f_v=100.0), fluid=Fluid(beta_e=1e9),
    ...                       k_s=1e7, line=Hose(d=0.01, length=1.0, expansion=1e-5, eps=1e-12, r_beta=4.0))
    >>> k = required_stiffness(rig, 1e-4, tau_d=0.1)
    >>> round(float(k))
    3076923
    >>> round(float(proportional_gain_for_stiffness(rig, k, tau_d=0.1)), 12)
    0.0001
    """
    s = _system(system)
    k_p, tau = nonnegative("k_p", k_p), float(positive("tau_d", tau_d))
    k_qu0, k_c0 = s.null_coefficients()
    a_u = s.cylinder.a_u
    den = s.k_s * tau * (k_c0 + a_u * k_p * k_qu0) - a_u**2
    with np.errstate(divide="ignore"):
        return scalar_or_array(s.k_s * a_u**2 / den)


def proportional_gain_for_stiffness(system: HydraulicSystem, k_h, *, tau_d: float):
    """Proportional gain ``K_p`` [V/N] that gives the time constant ``tau_d`` [s] with stiffness ``k_h``, Eq. (21) inverted.

    ``K_p = (A_u^2/(tau_d K_eq) - K_c0) / (A_u K_qU0)``, ``K_eq = K_S K_H/(K_S + K_H)``.

    Parameters
    ----------
    system : HydraulicSystem
        Its ``k_s``, the cylinder's area and the valve's null-point coefficients are used.
    k_h : array_like
        Hydraulic stiffness [N/m], > 0.
    tau_d : float
        Desired time constant [s], > 0.

    Returns
    -------
    float or numpy.ndarray
        ``K_p`` [V/N]; negative when the leakage alone already makes the loop faster than ``tau_d``.

    Raises
    ------
    ValueError
        When ``system`` is not a :class:`HydraulicSystem`, or ``k_h`` or ``tau_d`` is not positive.

    References
    ----------
    Eq. (21) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> from mechrepro.hydraulics import Cylinder, Fluid, Hose, HydraulicSystem, Valve
    >>> rig = HydraulicSystem(valve=Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6),
    ...                       cylinder=Cylinder(a_u=1e-3, stroke=0.4, m=10.0, f_v=100.0), fluid=Fluid(beta_e=1e9),
    ...                       k_s=1e7, line=Hose(d=0.01, length=1.0, expansion=1e-5, eps=1e-12, r_beta=4.0))
    >>> round(proportional_gain_for_stiffness(rig, 3e6, tau_d=0.1) * 1e4, 4)
    1.0208
    """
    s = _system(system)
    k_h, tau = positive("k_h", k_h), float(positive("tau_d", tau_d))
    k_qu0, k_c0 = s.null_coefficients()
    a_u = s.cylinder.a_u
    k_eq = s.k_s * k_h / (s.k_s + k_h)
    return scalar_or_array((a_u**2 / (tau * k_eq) - k_c0) / (a_u * k_qu0))


def proportional_gain_readings(systems: dict, k_h: float, *, tau_d: float, k_h_rounding: float = 0.0) -> dict:
    """Eq. (21) inverted for several readings of the system, with the change the rounding of the stiffness causes.

    Each reading is passed to :func:`proportional_gain_for_stiffness`; the bound is the change of ``K_p`` when
    ``k_h`` moves by ``k_h_rounding`` either way (the rounding of a printed stiffness).

    Parameters
    ----------
    systems : dict
        Reading -> :class:`HydraulicSystem` (e.g. the design ``K_S`` and the Appendix's load cell).
    k_h : float
        The stiffness [N/m] (e.g. the printed one).
    tau_d : float
        Desired time constant [s], > 0.
    k_h_rounding : float
        Half a unit of the last printed digit of ``k_h`` [N/m], >= 0 and below ``k_h``.

    Returns
    -------
    dict
        ``values``: reading -> ``K_p`` [V/N]; ``bounds``: reading -> ``|K_p(k_h + r) - K_p(k_h - r)| / 2`` [V/N].

    Raises
    ------
    ValueError
        When ``systems`` is empty or holds something other than a :class:`HydraulicSystem`, ``k_h`` or ``tau_d``
        is not positive, or ``k_h_rounding`` is negative or not below ``k_h``.

    References
    ----------
    Eq. (21) and Sec. 3.3 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> from mechrepro.hydraulics import Cylinder, Fluid, Hose, HydraulicSystem, Valve
    >>> rig = HydraulicSystem(valve=Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6),
    ...                       cylinder=Cylinder(a_u=1e-3, stroke=0.4, m=10.0, f_v=100.0), fluid=Fluid(beta_e=1e9),
    ...                       k_s=1e7, line=Hose(d=0.01, length=1.0, expansion=1e-5, eps=1e-12, r_beta=4.0))
    >>> out = proportional_gain_readings({"rig": rig}, 3e6, tau_d=0.1, k_h_rounding=5e4)
    >>> round(out["values"]["rig"] * 1e4, 4), round(out["bounds"]["rig"] * 1e6, 3)
    (1.0208, 1.389)
    """
    if not systems:
        raise ValueError("systems needs at least one reading -> HydraulicSystem")
    k_h, r = float(positive("k_h", k_h)), float(nonnegative("k_h_rounding", k_h_rounding))
    if r >= k_h:
        raise ValueError(f"k_h_rounding must be below k_h, got {k_h_rounding!r}")
    gain = {name: (lambda k, s=sys: float(proportional_gain_for_stiffness(s, k, tau_d=tau_d)))
            for name, sys in systems.items()}
    return {"values": {n: g(k_h) for n, g in gain.items()},
            "bounds": {n: abs(g(k_h + r) - g(k_h - r)) / 2 for n, g in gain.items()}}


def _hose_system(system) -> tuple[HydraulicSystem, Hose]:
    s = _system(system)
    if not isinstance(s.line, Hose):
        raise ValueError(f"system.line must be a hydraulics.Hose, got {type(s.line).__name__}")
    return s, s.line


def design_tradeoff(system: HydraulicSystem, k_p, *, tau_d: float) -> dict:
    """Trade-off of Sec. 3.2: stiffness (Eq. 21) and hose length (Eq. 28) for a set of proportional gains.

    Parameters
    ----------
    system : HydraulicSystem
        A system whose line is a :class:`Hose` (its diameter, expansion, ``eps`` and ``r_beta``).
    k_p : array_like
        Proportional gains [V/N], >= 0.
    tau_d : float
        Desired time constant [s], > 0.

    Returns
    -------
    dict
        ``k_p`` [V/N], ``k_h`` [N/m] (Eq. 21; NaN where it has no positive finite
        solution), ``l_ho`` [m] (Eq. 28; NaN there too) and ``feasible`` (positive
        finite stiffness and non-negative hose length).

    Raises
    ------
    ValueError
        When ``system`` is not a :class:`HydraulicSystem`, its line is not a :class:`Hose`, ``k_p`` is negative or
        ``tau_d`` is not positive.

    References
    ----------
    Eqs. (21), (28) and Sec. 3.2 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> from mechrepro.hydraulics import Cylinder, Fluid, Hose, HydraulicSystem, Valve
    >>> rig = HydraulicSystem(valve=Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6),
    ...                       cylinder=Cylinder(a_u=1e-3, stroke=0.4, m=10.0, f_v=100.0), fluid=Fluid(beta_e=1e9),
    ...                       k_s=1e7, line=Hose(d=0.01, length=1.0, expansion=1e-5, eps=1e-12, r_beta=4.0))

    A larger gain asks for a softer system (Eq. 21), so a longer hose (Eq. 28):

    >>> out = design_tradeoff(rig, [2e-4, 4e-4], tau_d=0.1)
    >>> [round(float(k)) for k in out["k_h"]], [round(float(x), 3) for x in out["l_ho"]]
    ([1379310, 655738], [2.282, 7.61])
    >>> out["feasible"].tolist()
    [True, True]
    """
    s, hose = _hose_system(system)
    k_p = np.atleast_1d(nonnegative("k_p", k_p))
    k_h = np.atleast_1d(np.asarray(required_stiffness(s, k_p, tau_d=tau_d), dtype=float))
    ok = np.isfinite(k_h) & (k_h > 0)
    l_ho = np.full_like(k_h, np.nan)
    if np.any(ok):
        l_ho[ok] = np.atleast_1d(hose_length_for_stiffness(k_h[ok], hose, s.cylinder, s.fluid))
    feasible = ok & (np.nan_to_num(l_ho, nan=-1.0) >= 0)
    return {"k_p": k_p, "k_h": np.where(ok, k_h, np.nan), "l_ho": l_ho, "feasible": feasible}


def hose_sizing_study(system: HydraulicSystem, *, beta_0: float, eps: float, target_k_h: float,
                      alt_expansion: float, k_h_grid=(1e6, 4e6), expansion_factors=(0.5, 1.0, 2.0)) -> dict:
    """The hose stiffness of Sec. 3.3 and the statements of Sec. 3.2 about Eq. (28), at given ``beta_0`` and ``eps``.

    Parameters
    ----------
    system : HydraulicSystem
        A system whose line is the :class:`Hose` of the design (diameter, length, ``E``, ``r_beta``).
    beta_0 : float
        Fluid bulk modulus [Pa] (not printed by the paper).
    eps : float
        Hose ``dE/dp`` [m^3/(m Pa)] (not printed by the paper).
    target_k_h : float
        A stiffness to compare with [N/m] (the printed one) and to size hoses for, > 0.
    alt_expansion : float
        A second printing of ``E`` [m^3/m], > 0; its slope is scaled with it (``eps E_alt/E``).
    k_h_grid : (float, float)
        Stiffness range [N/m] for the monotonicity of Eq. (28) (20 log-spaced points), > 0.
    expansion_factors : sequence of float
        Factors on ``E`` [-], > 0 (with ``eps`` scaled alike: expansion proportional to pressure).

    Returns
    -------
    dict
        ``k_h`` [N/m]: mid-stroke stiffness with the hose (Eqs. 24, 25, 27 = Eq. 28);
        ``k_h_alt`` [N/m]: the same with ``alt_expansion``; ``closer_to_target``
        (bool): ``E`` gives a stiffness closer to ``target_k_h`` than ``alt_expansion``;
        ``lower_kh_longer`` (bool): Eq. (28) needs a longer hose for a lower
        stiffness over ``k_h_grid``; ``more_expansion_shorter`` (bool): a larger
        ``E`` needs a shorter hose for ``target_k_h``.

    Raises
    ------
    ValueError
        When ``system`` is not a :class:`HydraulicSystem`, its line is not a :class:`Hose`, or one of ``beta_0``,
        ``eps``, ``target_k_h``, ``alt_expansion``, ``k_h_grid``, ``expansion_factors`` is not positive.

    References
    ----------
    Eqs. (24)-(28) and Secs. 3.2-3.3 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> from mechrepro.hydraulics import Cylinder, Fluid, Hose, HydraulicSystem, Valve
    >>> rig = HydraulicSystem(valve=Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6),
    ...                       cylinder=Cylinder(a_u=1e-3, stroke=0.4, m=10.0, f_v=100.0), fluid=Fluid(beta_e=1e9),
    ...                       k_s=1e7, line=Hose(d=0.01, length=1.0, expansion=1e-5, eps=1e-12, r_beta=4.0))
    >>> out = hose_sizing_study(rig, beta_0=1e9, eps=1e-12, target_k_h=2e6, alt_expansion=2e-5)
    >>> round(out["k_h"] / 1e6, 4), round(out["k_h_alt"] / 1e6, 4), out["closer_to_target"]
    (1.8779, 1.1821, True)
    >>> out["lower_kh_longer"], out["more_expansion_shorter"]
    (True, True)
    """
    s, hose = _hose_system(system)
    cyl = s.cylinder
    fluid = replace(s.fluid, beta_0=float(positive("beta_0", beta_0)))
    hose = replace(hose, eps=float(positive("eps", eps)))
    target = float(positive("target_k_h", target_k_h))
    alt = replace(hose, expansion=float(positive("alt_expansion", alt_expansion)),
                  eps=hose.eps * alt_expansion / hose.expansion)
    k_h = float(stiffness_for_hose_length(hose, cyl, fluid))
    k_h_alt = float(stiffness_for_hose_length(alt, cyl, fluid))
    lo, hi = (float(x) for x in positive("k_h_grid", k_h_grid))
    lengths = hose_length_for_stiffness(np.geomspace(lo, hi, 20), hose, cyl, fluid)
    by_e = [float(hose_length_for_stiffness(target, replace(hose, expansion=f * hose.expansion, eps=f * hose.eps),
                                            cyl, fluid)) for f in sorted(positive("expansion_factors",
                                                                                  expansion_factors))]
    return {"k_h": k_h, "k_h_alt": k_h_alt,
            "closer_to_target": bool(abs(k_h / target - 1) < abs(k_h_alt / target - 1)),
            "lower_kh_longer": bool(np.all(np.diff(lengths) < 0)),
            "more_expansion_shorter": bool(np.all(np.diff(by_e) < 0))}



def hose_inputs_for_stiffness(system: HydraulicSystem, k_h: float) -> dict:
    """What the unprinted inputs of Eq. (28) must be for the system's hose to give ``k_h``, one at a time.

    Parameters
    ----------
    system : HydraulicSystem
        The rig with its hose (length, diameter, expansion, slope ``eps``) and fluid.
    k_h : float
        Target stiffness [N/m] (e.g. the printed one), > 0.

    Returns
    -------
    dict
        ``eps_at_beta0`` [m^3/(m Pa)]: the slope ``dE/dp`` that gives ``k_h`` at the fluid's ``beta_0``;
        ``beta0_for_cat`` [Pa]: the ``beta_0`` that gives it at the hose's ``eps``;
        ``l_fixed_eps`` [m]: the length needed by a hose of twice the expansion at the same slope;
        ``beta_ho_ss`` [Pa]: the static hose modulus of Eq. (27).

    Raises
    ------
    ValueError
        When ``system`` is not a :class:`HydraulicSystem`, its line is not a :class:`Hose`, or ``k_h`` is not
        positive.

    References
    ----------
    Eqs. (24)-(28) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> from mechrepro.hydraulics import Cylinder, Fluid, Hose, HydraulicSystem, Valve
    >>> rig = HydraulicSystem(valve=Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6),
    ...                       cylinder=Cylinder(a_u=1e-3, stroke=0.4, m=10.0, f_v=100.0), fluid=Fluid(beta_e=1e9),
    ...                       k_s=1e7, line=Hose(d=0.01, length=1.0, expansion=1e-5, eps=1e-12, r_beta=4.0))

    At the rig's own stiffness the inputs come back:

    >>> out = hose_inputs_for_stiffness(rig, rig.stiffness())
    >>> round(out["beta0_for_cat"] / rig.fluid.beta_0, 6), round(out["eps_at_beta0"] / rig.line.eps, 6)
    (1.0, 1.0)
    """
    system, hose = _hose_system(system)
    k_h = float(positive("k_h", k_h))
    twice = replace(hose, expansion=2 * hose.expansion)
    return {"eps_at_beta0": float(hose_eps_for_stiffness(k_h, hose, system.cylinder, system.fluid)),
            "beta0_for_cat": float(fluid_modulus_for_stiffness(k_h, hose, system.cylinder)),
            "l_fixed_eps": float(hose_length_for_stiffness(k_h, twice, system.cylinder, system.fluid)),
            "beta_ho_ss": float(hose.static_bulk_modulus)}
