"""The whole force-control rig as one parameter object, and its loader from the paper's tables.

:class:`HydraulicSystem` composes a :class:`~mechrepro.hydraulics.Valve`, a
:class:`~mechrepro.hydraulics.Cylinder`, a :class:`~mechrepro.hydraulics.Fluid`,
the line between valve and cylinder (:class:`~mechrepro.hydraulics.Hose`,
:class:`~mechrepro.hydraulics.Pipe` or none) and the load stiffness ``K_S``.
:func:`system_from_tables` builds it from ``data/<paper>/appendix.csv``
(Table 3 and the inputs stated in Secs. 3.3-5). Variants are made with
``dataclasses.replace`` (on the system or on one of its parts).

References
----------
Ledezma Perez, De Pieri, De Negri, SV-JME 64 (2018) 10, 579-589,
doi:10.5545/sv-jme.2018.5339, Table 3 and Secs. 3.3-5.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from ..validation import check_fields
from .linear import LinearPlant
from .stiffness import Cylinder, Fluid, Hose, Pipe, stiffness_max, stiffness_min
from .valve import Valve, null_point_coefficients

__all__ = ["APPENDIX_COLUMNS", "HydraulicSystem", "read_appendix", "system_from_tables"]

#: the columns of ``appendix.csv``
APPENDIX_COLUMNS = ("name", "symbol", "value", "unit", "source")


@dataclass(frozen=True)
class HydraulicSystem:
    """A valve-controlled symmetric cylinder pressing on a load through a load cell (Eqs. 1-9).

    Parameters
    ----------
    valve : Valve
        Servovalve and supply.
    cylinder : Cylinder
        Piston area, stroke, moving mass and friction.
    fluid : Fluid
        Bulk moduli of the oil.
    k_s : float
        Load stiffness ``K_S`` (load cell and environment) [N/m], > 0.
    line : Hose, Pipe or None
        The line between the valve and each chamber (None: cylinder alone).

    Raises
    ------
    ValueError
        When ``valve``, ``cylinder`` or ``fluid`` is not of its class, ``line`` is not a :class:`Hose`, a
        :class:`Pipe` or None, or ``k_s`` is not a positive number.

    Examples
    --------
    A made-up rig: the cylinder alone has ``4 beta_e A_u^2/(A_u L)`` = 1e7 N/m at mid-stroke (Eq. 24), and
    each 1 m pipe of 10 mm adds ``pi/4 * 1e-4`` m^3 of oil per chamber, which softens it:

    >>> from dataclasses import replace
    >>> rig = HydraulicSystem(valve=Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6),
    ...                       cylinder=Cylinder(a_u=1e-3, stroke=0.4, m=10.0, f_v=100.0), fluid=Fluid(beta_e=1e9),
    ...                       k_s=1e7, line=Pipe(d=0.01, length=1.0))
    >>> round(replace(rig, line=None).stiffness()), round(rig.stiffness())
    (10000000, 7180302)
    """

    valve: Valve
    cylinder: Cylinder
    fluid: Fluid
    k_s: float
    line: Hose | Pipe | None = None

    def __post_init__(self):
        for name, cls in (("valve", Valve), ("cylinder", Cylinder), ("fluid", Fluid)):
            if not isinstance(getattr(self, name), cls):
                raise ValueError(f"HydraulicSystem.{name} must be a hydraulics.{cls.__name__}, "
                                 f"got {type(getattr(self, name)).__name__}")
        if self.line is not None and not isinstance(self.line, (Hose, Pipe)):
            raise ValueError(f"HydraulicSystem.line must be a Hose, a Pipe or None, got {type(self.line).__name__}")
        check_fields(self, positive_fields=("k_s",))

    @property
    def beta_e(self) -> float:
        """Effective bulk modulus of the chamber oil with its line [Pa] (Eq. 25 for a hose)."""
        return self.fluid.beta_e if self.line is None else self.line.bulk_modulus(self.fluid)

    @property
    def v_line(self) -> float:
        """Line volume per chamber [m^3]."""
        return 0.0 if self.line is None else self.line.volume

    @property
    def v_chamber0(self) -> float:
        """Chamber volume at mid-stroke with its line, ``A_u L/2 + V_line`` [m^3]."""
        return self.cylinder.half_volume + self.v_line

    def null_coefficients(self) -> tuple[float, float]:
        """``(K_qU0, K_c0)`` of the valve at the null point, Eqs. (11)-(12).

        Returns
        -------
        (float, float)
            ``K_qU0`` [m^3/(s V)] and ``K_c0`` [m^3/(s Pa)], as :func:`~mechrepro.hydraulics.null_point_coefficients`.

        Examples
        --------
        ``K_qU0 = (K_vp/U_Cn) sqrt(dp/2)`` and ``K_c0 = 2 K_vinp/sqrt(8 dp)`` with ``dp = 8e6`` Pa:

        >>> rig = HydraulicSystem(valve=Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6),
        ...                       cylinder=Cylinder(a_u=1e-3, stroke=0.4, m=10.0), fluid=Fluid(beta_e=1e9), k_s=1e7)
        >>> rig.null_coefficients()
        (4e-05, 2.5e-13)
        """
        return null_point_coefficients(self.valve)

    def stiffness(self) -> float:
        """Mid-stroke hydraulic stiffness ``4 beta_e A_u^2/(A_u L + 2 V_line)`` [N/m], Eq. (24) (Eq. 28 for a hose).

        Returns
        -------
        float
            ``K_Hmin`` [N/m], with :attr:`beta_e` (Eq. 25 for a hose) and the line volume per chamber.
        """
        return float(stiffness_min(self.beta_e, self.cylinder, self.v_line))

    def stiffness_range(self) -> tuple[float, float]:
        """``(K_Hmin, K_Hmax)`` [N/m]: mid-stroke (Eq. 24) and stroke end (Eq. 23; needs a line).

        Returns
        -------
        (float, float)
            ``K_Hmin`` (Eq. 24) and ``K_Hmax`` (Eq. 23) [N/m].

        Raises
        ------
        ValueError
            When the system has no line volume (``line`` is None or of zero length): Eq. (23) is infinite.

        Examples
        --------
        >>> rig = HydraulicSystem(valve=Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6),
        ...                       cylinder=Cylinder(a_u=1e-3, stroke=0.4, m=10.0), fluid=Fluid(beta_e=1e9),
        ...                       k_s=1e7, line=Pipe(d=0.01, length=1.0))
        >>> tuple(round(k) for k in rig.stiffness_range())
        (7180302, 14822086)
        """
        if self.v_line <= 0:
            raise ValueError("the stroke-end stiffness of Eq. (23) needs a line volume (line is None or empty)")
        return self.stiffness(), float(stiffness_max(self.beta_e, self.cylinder, self.v_line))

    def linear_plant(self, *, k_h: float | None = None) -> LinearPlant:
        """The linear model of Eq. (16) at the null point (``K_qU0``, ``K_c0``) with this system's stiffness.

        Parameters
        ----------
        k_h : float, optional
            Hydraulic stiffness [N/m] that replaces the stiffness of :meth:`stiffness` (default: that one).

        Returns
        -------
        LinearPlant
            The inputs of Eq. (16): null-point coefficients (Eqs. 11-12, ``i = 0``), ``K_H``, the cylinder's
            ``A_u``, ``M``, ``f_v``, the load's ``K_S`` and the valve's ``omega_nv``, ``xi_v``.

        Examples
        --------
        >>> rig = HydraulicSystem(valve=Valve(k_vp=2e-7, k_vinp=1e-9, omega_nv=1000.0, xi_v=0.7, p_s=8e6),
        ...                       cylinder=Cylinder(a_u=1e-3, stroke=0.4, m=10.0), fluid=Fluid(beta_e=1e9), k_s=1e7)
        >>> p = rig.linear_plant(k_h=4e6)
        >>> p.k_qu, p.k_c, p.k_h, p.k_s
        (4e-05, 2.5e-13, 4000000.0, 10000000.0)
        """
        k_qu0, k_c0 = self.null_coefficients()
        c, v = self.cylinder, self.valve
        return LinearPlant(k_qu=k_qu0, k_c=k_c0, k_h=self.stiffness() if k_h is None else k_h, a_u=c.a_u, m=c.m,
                           f_v=c.f_v, k_s=self.k_s, omega_nv=v.omega_nv, xi_v=v.xi_v)


def read_appendix(source) -> pd.Series:
    """The inputs of ``appendix.csv`` as a Series ``name -> value`` (SI units; the table is its ``attrs["table"]``).

    Parameters
    ----------
    source : path or pandas.DataFrame
        A data folder holding ``appendix.csv``, the file itself, or the table
        (columns ``name, symbol, value, unit, source``).

    Returns
    -------
    pandas.Series
        Float values indexed by name.

    Raises
    ------
    ValueError
        For a missing column, a repeated or empty name, or a value that is not a finite number
        (naming the row).

    Examples
    --------
    >>> t = pd.DataFrame({"name": ["p_s"], "symbol": ["p_S"], "value": [7e6], "unit": ["Pa"], "source": ["Table 3"]})
    >>> float(read_appendix(t)["p_s"])
    7000000.0
    """
    if isinstance(source, pd.DataFrame):
        table, where = source.copy(), "appendix table"
    else:
        path = Path(source)
        path = path / "appendix.csv" if path.is_dir() else path
        table, where = pd.read_csv(path), str(path)
    missing = [c for c in APPENDIX_COLUMNS if c not in table.columns]
    if missing:
        raise ValueError(f"{where}: missing column(s) {', '.join(missing)}")
    names = table["name"].astype(str).str.strip()
    if (names == "").any() or names.duplicated().any():
        raise ValueError(f"{where}: names must be non-empty and unique, got {names[names.duplicated()].tolist()}")
    values = pd.to_numeric(table["value"], errors="coerce")
    bad = ~values.apply(lambda x: pd.notna(x) and abs(x) != float("inf"))
    if bad.any():
        row = int(bad.to_numpy().nonzero()[0][0])
        raise ValueError(f"{where}: row {row + 2} ({names.iloc[row]}): value {table['value'].iloc[row]!r} is not a number")
    out = pd.Series(values.to_numpy(dtype=float), index=names.to_numpy(), name="value")
    out.attrs["table"] = table
    return out


def system_from_tables(source: str | os.PathLike | pd.DataFrame, *, line: str = "hose", k_s: float | None = None,
                       beta_0: float | None = None, eps: float | None = None, expansion: float | None = None,
                       hose_length: float | None = None, r_beta: float | None = None,
                       f_v: float | None = None) -> HydraulicSystem:
    """The rig of the paper (Table 3, Secs. 3.3-5) from ``appendix.csv``.

    Parameters
    ----------
    source : path or pandas.DataFrame
        As for :func:`read_appendix`.
    line : {"hose", "pipe", "none"}
        The HVE hose of Sec. 3.3, the rigid pipe of the Appendix, or the cylinder alone.
    k_s : float, optional
        Load stiffness [N/m] (default ``k_s_design``: 2e7 N/m, the value of
        Secs. 3.3-4 "for the QFT controller design and dynamic simulation";
        the load cell alone is ``k_s_cell``).
    beta_0 : float, optional
        Fluid bulk modulus of Eq. (25) [Pa] (not printed; default: ``beta_e`` of Table 3).
    eps : float, optional
        Hose ``dE/dp`` [m^3/(m Pa)] (not printed; default ``E / p_e_ref``: a straight
        E-versus-p line through the origin and the catalogue point).
    expansion : float, optional
        Hose volumetric expansion ``E`` [m^3/m] (default ``e_text``, the value of Sec. 3.3;
        Table 3 prints ``e_table3``).
    hose_length : float, optional
        ``L_ho`` [m] (default ``l_ho``).
    r_beta : float, optional
        Dynamic/static hose bulk modulus ratio [-] (default ``r_beta``).
    f_v : float, optional
        Viscous friction [N s/m] (default ``f_v_nominal``, Table 2).

    Returns
    -------
    HydraulicSystem
        The rig, validated (every part checks its fields).

    Raises
    ------
    ValueError
        When ``line`` is not one of the three choices, the table lacks a row the rig needs, a value is not a
        finite number (:func:`read_appendix`), or a part rejects its value (e.g. a non-positive area).

    Examples
    --------
    >>> import mechrepro, pathlib
    >>> data = pathlib.Path(mechrepro.__file__).parents[2] / "data" / "01-hydraulic-force-control"
    >>> round(system_from_tables(data, line="pipe").stiffness() / 1e7, 4)
    1.3701
    """
    a = read_appendix(source)

    def get(name):
        if name not in a.index:
            raise ValueError(f"appendix: no row {name!r}")
        return float(a[name])

    if line not in ("hose", "pipe", "none"):
        raise ValueError(f"line must be 'hose', 'pipe' or 'none', got {line!r}")
    valve = Valve(k_vp=get("k_vp"), k_vinp=get("k_vinp"), omega_nv=get("omega_nv"), xi_v=get("xi_v"),
                  p_s=get("p_s"), p_t=get("p_t"), u_n=get("u_n"))
    cylinder = Cylinder(a_u=get("a_u"), stroke=get("stroke"), m=get("m"), f_v=get("f_v_nominal") if f_v is None else f_v)
    fluid = Fluid(beta_e=get("beta_e"), beta_0=beta_0)
    part = None
    if line == "hose":
        e = get("e_text") if expansion is None else expansion
        part = Hose(d=get("d_ho"), length=get("l_ho") if hose_length is None else hose_length, expansion=e,
                    eps=e / get("p_e_ref") if eps is None else eps, r_beta=get("r_beta") if r_beta is None else r_beta)
    elif line == "pipe":
        part = Pipe(d=get("d_p"), length=get("l_p"))
    return HydraulicSystem(valve=valve, cylinder=cylinder, fluid=fluid, k_s=get("k_s_design") if k_s is None else k_s,
                           line=part)
