"""The QFT design problem of Sec. 4: the plant set over Table 2, the specifications of Eqs. (29)-(33), design frequencies.

This module builds what a QFT toolkit needs and reads what it returns; the
design itself (templates, bounds, loop shaping, verification) is
:mod:`mechrepro.qft`'s:

* :func:`read_transfer_functions`, :func:`read_design_frequencies`: the
  printed transfer functions (Eqs. 29, 30, 32, 35-37) and frequency sets
  Omega_1, Omega_2, Omega_5 from the paper's data folder;
* :class:`QFTSpecs` and :func:`qft_specs`: the specifications;
* :func:`uncertain_plant` and :func:`qft_problem`: Eq. (16) ``F_e/U_C`` over
  the parameter box of Table 2 (the grid, the nominal plant);
* :func:`verification_table`, :func:`worst_case`: readable summaries of
  ``qft.verify`` results;
* :func:`design_meets_specs`: whether a given design meets the specifications
  on every plant (for sweeps over the plant set the paper does not print).

Kept apart so that a later QFT toolkit can replace the design calls without
touching the plant model.

References
----------
Ledezma Perez, De Pieri, De Negri, SV-JME 64 (2018) 10, 579-589,
doi:10.5545/sv-jme.2018.5339, Sec. 4, Eqs. (16), (29)-(37), Table 2.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from functools import partial
from pathlib import Path

import control
import numpy as np
import pandas as pd

from ..validation import nonnegative, positive
from .linear import LinearPlant, open_loop_coefficients, open_loop_tf
from .system import HydraulicSystem
from .valve import Valve

__all__ = [
    "UNCERTAIN_PARAMETERS",
    "QFTProblem",
    "QFTSpecs",
    "TABLE2_CLAIMS",
    "design_margins",
    "design_meets_specs",
    "design_record",
    "prefilter_settling",
    "write_design_record",
    "qft_problem",
    "qft_specs",
    "read_design_frequencies",
    "read_transfer_functions",
    "table2_box",
    "tracking_limits",
    "uncertain_plant",
    "valve_inputs",
    "verification_table",
    "worst_case",
]

#: the uncertain parameters of Table 2, in its order (names of :class:`LinearPlant` fields)
UNCERTAIN_PARAMETERS = ("f_v", "k_qu", "k_c", "k_h", "omega_nv", "xi_v")
#: the claim-id stem of each parameter's row in ``claims.csv`` (``table2.<stem>.lo|nominal|hi``)
TABLE2_CLAIMS = {"f_v": "fv", "k_qu": "kqu", "k_c": "kc", "k_h": "kh", "omega_nv": "wnv", "xi_v": "xi"}


def table2_box(published: Callable[[str], float]) -> dict[str, tuple[float, float, float]]:
    """Table 2's uncertainty box, ``parameter -> (low, nominal, high)``, read from the printed claims.

    Parameters
    ----------
    published : callable
        ``claim id -> printed value`` (``Claims.published_value``, or a notebook's ``published``),
        asked for ``table2.<stem>.lo``, ``.nominal`` and ``.hi`` of every :data:`TABLE2_CLAIMS` stem.

    Returns
    -------
    dict
        One entry per :data:`UNCERTAIN_PARAMETERS` (units of :class:`LinearPlant`), as
        :func:`qft_problem` takes it.

    Raises
    ------
    ValueError
        When ``published`` is not callable.

    References
    ----------
    Table 2 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> box = table2_box(lambda cid: {"lo": 1.0, "nominal": 2.0, "hi": 3.0}[cid.rsplit(".", 1)[1]])
    >>> box["k_c"], list(box) == list(UNCERTAIN_PARAMETERS)
    ((1.0, 2.0, 3.0), True)
    """
    if not callable(published):
        raise ValueError(f"published must be a callable claim id -> value, got {type(published).__name__}")
    return {name: tuple(float(published(f"table2.{TABLE2_CLAIMS[name]}.{end}")) for end in ("lo", "nominal", "hi"))
            for name in UNCERTAIN_PARAMETERS}


def valve_inputs(valve: Valve, box: Mapping[str, tuple[float, float, float]]) -> list:
    """The servovalve's uncertain inputs of a sweep: ``K_vp`` within its printed digit, ``omega_nv``, ``xi_v`` of Table 2.

    Table 3 prints ``K_vp`` to one significant figure (3e-7), so any value within half a unit of that digit
    prints the same; Table 2 gives the ranges of the valve's natural frequency and damping ratio (+-20 % of the
    catalogue values). The central values are the valve's own.

    Parameters
    ----------
    valve : Valve
        The servovalve (its ``k_vp`` [m^3/(s Pa^0.5)], ``omega_nv`` [rad/s] and ``xi_v`` [-] are the centres).
    box : mapping
        Table 2's box, ``parameter -> (low, nominal, high)`` (:func:`table2_box`); ``omega_nv`` and ``xi_v``
        are used.

    Returns
    -------
    list of mechrepro.sweep.Uniform
        ``k_vp``, ``omega_nv`` and ``xi_v``, in that order (names of :class:`Valve` fields).

    Raises
    ------
    ValueError
        If ``box`` lacks ``omega_nv`` or ``xi_v``, or a central value lies outside its range.

    References
    ----------
    Tables 2 and 3 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> from mechrepro.hydraulics import Valve
    >>> v = Valve(k_vp=4e-7, k_vinp=1e-12, omega_nv=1000.0, xi_v=0.5, p_s=7e6)
    >>> [(i.name, i.low, i.high) for i in valve_inputs(v, {"omega_nv": (800.0, 1000.0, 1200.0),
    ...                                                     "xi_v": (0.4, 0.5, 0.6)})]
    [('k_vp', 3.5e-07, 4.5e-07), ('omega_nv', 800.0, 1200.0), ('xi_v', 0.4, 0.6)]
    """
    from ..sweep import Uniform

    missing = [k for k in ("omega_nv", "xi_v") if k not in box]
    if missing:
        raise ValueError(f"the box lacks {', '.join(missing)}; it has {', '.join(box) or 'nothing'}")
    half = 0.5 * 10.0 ** math.floor(math.log10(positive("valve.k_vp", valve.k_vp)))
    return [Uniform("k_vp", valve.k_vp - half, valve.k_vp + half, "Table 3's K_vp, printed to one digit",
                    central=valve.k_vp),
            Uniform("omega_nv", box["omega_nv"][0], box["omega_nv"][2], "Table 2's range", central=valve.omega_nv),
            Uniform("xi_v", box["xi_v"][0], box["xi_v"][2], "Table 2's range", central=valve.xi_v)]


def _table(source, filename) -> tuple[pd.DataFrame, str]:
    if isinstance(source, pd.DataFrame):
        return source.copy(), filename
    path = Path(source)
    path = path / filename if path.is_dir() else path
    return pd.read_csv(path, dtype=str, keep_default_na=False), str(path)


def _factors(text: str, where: str) -> np.ndarray:
    poly = np.array([1.0])
    for part in str(text).split(";"):
        try:
            coeffs = [float(x) for x in part.split()]
        except ValueError:
            raise ValueError(f"{where}: {part!r} is not a list of numbers") from None
        if not coeffs or not np.all(np.isfinite(coeffs)):
            raise ValueError(f"{where}: empty or non-finite polynomial factor {part!r}")
        poly = np.polymul(poly, coeffs)
    return poly


def read_transfer_functions(source: str | os.PathLike | pd.DataFrame) -> dict[str, control.TransferFunction]:
    """Printed transfer functions from ``transfer_functions.csv``.

    Columns ``name, equation, numerator, denominator, note``: numerator and
    denominator are products of polynomial factors, each a list of coefficients
    in descending powers of ``s``, factors separated by ``;`` (so Eq. (29) keeps
    its printed form: ``2116; 1 75`` over ``1 73.6 2116; 75``).

    Parameters
    ----------
    source : path or pandas.DataFrame
        A data folder holding ``transfer_functions.csv``, the file, or the table.

    Returns
    -------
    dict
        ``name -> control.TransferFunction``.

    Raises
    ------
    ValueError
        For a missing column, a repeated name or a malformed polynomial (naming the row).

    Examples
    --------
    >>> t = pd.DataFrame({"name": ["f"], "equation": ["Eq. (37)"], "numerator": ["484"],
    ...                   "denominator": ["1 44 484"], "note": [""]})
    >>> float(read_transfer_functions(t)["f"].dcgain())
    1.0
    """
    table, where = _table(source, "transfer_functions.csv")
    missing = [c for c in ("name", "equation", "numerator", "denominator") if c not in table.columns]
    if missing:
        raise ValueError(f"{where}: missing column(s) {', '.join(missing)}")
    if table["name"].duplicated().any():
        raise ValueError(f"{where}: repeated names {table['name'][table['name'].duplicated()].tolist()}")
    out = {}
    for i, row in table.iterrows():
        at = f"{where}: row {i + 2} ({row['name']})"
        out[str(row["name"])] = control.tf(_factors(row["numerator"], at), _factors(row["denominator"], at))
    return out


def read_design_frequencies(source: str | os.PathLike | pd.DataFrame) -> dict[str, np.ndarray]:
    """Frequency sets from ``design_frequencies.csv`` (columns ``set, omega``; rad/s).

    Parameters
    ----------
    source : path or pandas.DataFrame
        A data folder holding ``design_frequencies.csv``, the file, or the table.

    Returns
    -------
    dict
        ``set name -> sorted array of frequencies`` [rad/s].

    Raises
    ------
    ValueError
        When a column is missing or an ``omega`` is not a positive number.

    References
    ----------
    The sets Omega_1, Omega_2, Omega_5 of Eqs. (31)-(33), Ledezma Perez et al. (2018).

    Examples
    --------
    >>> t = pd.DataFrame({"set": ["omega_2", "omega_2"], "omega": ["10", "0.01"]})
    >>> read_design_frequencies(t)["omega_2"].tolist()
    [0.01, 10.0]
    """
    table, where = _table(source, "design_frequencies.csv")
    if not {"set", "omega"} <= set(table.columns):
        raise ValueError(f"{where}: needs columns set, omega")
    omega = pd.to_numeric(table["omega"], errors="coerce")
    if omega.isna().any() or (omega <= 0).any():
        raise ValueError(f"{where}: every omega must be a positive number")
    return {name: np.sort(omega[table["set"] == name].to_numpy(dtype=float)) for name in table["set"].unique()}


@dataclass(frozen=True)
class QFTSpecs:
    """The specifications of Sec. 4.

    Parameters
    ----------
    omega : array_like
        Design frequencies of stability and tracking, Omega_1 = Omega_5 [rad/s].
    omega_disturbance : array_like
        Design frequencies of disturbance rejection, Omega_2 [rad/s].
    delta1 : float
        Robust stability bound ``|T| <= delta_1`` (Eq. 31) [-].
    delta2 : control.TransferFunction
        Disturbance rejection bound ``|S| <= |delta_2(j omega)|`` (Eq. 32).
    upper, lower : control.TransferFunction
        Tracking models ``T_rU`` (Eq. 29) and ``T_rL`` (Eq. 30), the bounds of Eq. (33).

    Raises
    ------
    ValueError
        When a frequency or ``delta1`` is not positive, or ``delta2``, ``upper`` or ``lower`` is not a
        python-control system.

    Examples
    --------
    The frequencies are sorted (made-up specifications):

    >>> s = control.tf("s")
    >>> QFTSpecs(omega=[10.0, 1.0], omega_disturbance=[1.0], delta1=1.2, delta2=s / (s + 10),
    ...          upper=1 / (s + 1), lower=1 / (s + 2)).omega.tolist()
    [1.0, 10.0]
    """

    omega: np.ndarray
    omega_disturbance: np.ndarray
    delta1: float
    delta2: control.TransferFunction
    upper: control.TransferFunction
    lower: control.TransferFunction

    def __post_init__(self):
        for name in ("omega", "omega_disturbance"):
            object.__setattr__(self, name, np.sort(positive(f"QFTSpecs.{name}", getattr(self, name)).ravel()))
        object.__setattr__(self, "delta1", float(positive("QFTSpecs.delta1", self.delta1)))
        for name in ("delta2", "upper", "lower"):
            if not isinstance(getattr(self, name), control.LTI):
                raise ValueError(f"QFTSpecs.{name} must be a control system, got {type(getattr(self, name)).__name__}")

    def verify_options(self, *, dense: int | None = 300, t=None) -> dict:
        """Keyword arguments of ``mechrepro.qft.verify`` for these specifications.

        Parameters
        ----------
        dense : int or None
            Points log-spaced over the span of ``omega`` (None: the design frequencies themselves).
        t : array_like, optional
            Times of the step-envelope check [s] (None: no envelope check).

        Returns
        -------
        dict
            ``stability`` (``delta_1``), ``sensitivity`` (``delta_2``) with ``sensitivity_range`` [rad/s]
            (Omega_2's span), ``upper``, ``lower`` with ``tracking_range`` [rad/s] (Omega_1's span), ``omega``
            [rad/s] and, with ``t``, ``t`` [s].

        Examples
        --------
        >>> s = control.tf("s")
        >>> specs = QFTSpecs(omega=[1.0, 100.0], omega_disturbance=[1.0, 10.0], delta1=1.2, delta2=s / (s + 10),
        ...                  upper=1 / (s + 1), lower=1 / (s + 2))
        >>> opts = specs.verify_options(dense=3)
        >>> opts["omega"].tolist(), opts["sensitivity_range"], "t" in opts
        ([1.0, 10.0, 100.0], (1.0, 10.0), False)
        """
        w = self.omega if dense is None else np.geomspace(self.omega.min(), self.omega.max(), int(dense))
        out = dict(stability=self.delta1, sensitivity=self.delta2,
                   sensitivity_range=(float(self.omega_disturbance.min()), float(self.omega_disturbance.max())),
                   upper=self.upper, lower=self.lower, tracking_range=(float(self.omega.min()), float(self.omega.max())),
                   omega=w)
        if t is not None:
            out["t"] = np.asarray(t, float)
        return out


def qft_specs(transfer_functions: Mapping, frequencies: Mapping, *, delta1: float) -> QFTSpecs:
    """The specifications of Sec. 4 (Eqs. 29-33) from the printed transfer functions and frequency sets.

    The tables are those read by :func:`read_transfer_functions` and :func:`read_design_frequencies`.

    Parameters
    ----------
    transfer_functions : mapping
        Holds ``tr_upper`` (Eq. 29), ``tr_lower`` (Eq. 30) and ``delta2`` (Eq. 32).
    frequencies : mapping
        Holds ``omega_1`` (stability and tracking; Omega_5 is the same set) and ``omega_2``.
    delta1 : float
        Robust stability bound of Eq. (31) [-].

    Returns
    -------
    QFTSpecs
        The specifications, frequencies sorted.

    Raises
    ------
    ValueError
        When a transfer function or frequency set is missing, or :class:`QFTSpecs` rejects a value.

    References
    ----------
    Sec. 4, Eqs. (29)-(33) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> s = control.tf("s")
    >>> specs = qft_specs({"tr_upper": 1 / (s + 1), "tr_lower": 1 / (s + 2), "delta2": s / (s + 15)},
    ...                   {"omega_1": [0.1, 1.0], "omega_2": [0.1]}, delta1=1.3)
    >>> specs.verify_options(dense=None)["sensitivity_range"]
    (0.1, 0.1)
    """
    for key in ("tr_upper", "tr_lower", "delta2"):
        if key not in transfer_functions:
            raise ValueError(f"transfer_functions: no {key!r}")
    for key in ("omega_1", "omega_2"):
        if key not in frequencies:
            raise ValueError(f"frequencies: no set {key!r}")
    return QFTSpecs(omega=frequencies["omega_1"], omega_disturbance=frequencies["omega_2"], delta1=delta1,
                    delta2=transfer_functions["delta2"], upper=transfer_functions["tr_upper"],
                    lower=transfer_functions["tr_lower"])


def uncertain_plant(s, *, base: LinearPlant, f_v, k_qu, k_c, k_h, omega_nv, xi_v) -> control.TransferFunction:
    """``F_e/U_C`` of Eq. (16) [N/V] for one case of the parameter box (the QFT plant callable).

    Parameters
    ----------
    s : object
        Ignored (the QFT toolkit passes ``s``; the plant is returned as a transfer function).
    base : LinearPlant
        The fixed inputs (area, mass, load stiffness).
    f_v, k_qu, k_c, k_h, omega_nv, xi_v : float
        The uncertain parameters of Table 2 (units of :class:`LinearPlant`).

    Returns
    -------
    control.TransferFunction

    References
    ----------
    Eq. (16) and Table 2 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> p = LinearPlant(k_qu=5.6e-5, k_c=6.4e-13, k_h=2.24e6, a_u=1.5833e-3, m=13.1, f_v=100.0, k_s=2e7,
    ...                 omega_nv=1099.0, xi_v=0.9)
    >>> g = uncertain_plant(None, base=p, f_v=100.0, k_qu=5.6e-5, k_c=6.4e-13, k_h=2.24e6, omega_nv=1099.0, xi_v=0.9)
    >>> bool(abs(float(g.dcgain()) / float(open_loop_tf(p)[0].dcgain()) - 1) < 1e-12)
    True
    """
    plant = replace(base, f_v=f_v, k_qu=k_qu, k_c=k_c, k_h=k_h, omega_nv=omega_nv, xi_v=xi_v)
    return open_loop_tf(plant)[0]


@dataclass(frozen=True)
class QFTProblem:
    """A QFT design problem: what ``qft.templates`` and the bound functions need.

    Parameters
    ----------
    plant : callable
        ``plant(s, **case)`` returning Eq. (16) ``F_e/U_C`` [N/V] for one case (:func:`uncertain_plant`).
    params : dict
        Parameter name -> array of values, one entry per plant case (a full grid of the box; units of
        :class:`LinearPlant`).
    nominal : dict
        The nominal case (Table 2's nominal column).
    specs : QFTSpecs
        Specifications and design frequencies.
    """

    plant: Callable
    params: dict
    nominal: dict
    specs: QFTSpecs

    @property
    def n_cases(self) -> int:
        """Number of plant cases of the grid (the nominal case may be added by the toolkit)."""
        return len(next(iter(self.params.values())))


def qft_problem(system: HydraulicSystem, uncertainty: Mapping[str, tuple], specs: QFTSpecs, *,
                k_h: tuple | None = None, points: Mapping[str, int] | None = None,
                log=("f_v", "k_c")) -> QFTProblem:
    """The plant set of Sec. 4: Eq. (16) over the box of Table 2, with the system's fixed inputs.

    Parameters
    ----------
    system : HydraulicSystem
        Gives the fixed inputs of Eq. (16): piston area, mass and load stiffness ``K_S``.
    uncertainty : mapping
        ``name -> (low, nominal, high)`` for each of :data:`UNCERTAIN_PARAMETERS`
        (units of :class:`LinearPlant`; Table 2).
    specs : QFTSpecs
        The specifications.
    k_h : (float, float, float), optional
        ``(low, nominal, high)`` stiffness [N/m] replacing the one of ``uncertainty``
        (e.g. the range of Eqs. 23-24 for rigid pipes).
    points : mapping, optional
        Grid points per parameter (default 3 for ``f_v`` and ``k_c``, the two ends for the others).
    log : sequence of str
        Parameters gridded logarithmically (ranges over decades).

    Returns
    -------
    QFTProblem
        The plant callable, the grid of cases, the nominal case and ``specs``.

    Raises
    ------
    ValueError
        When ``system`` is not a :class:`HydraulicSystem`, ``specs`` is not a :class:`QFTSpecs`, or a
        parameter has no range or a range that is not ``0 < low <= high`` with a finite nominal inside it (only
        ``k_qu``'s nominal may lie outside its range).

    References
    ----------
    Sec. 4, Eq. (16) and Table 2 of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> import pathlib, mechrepro
    >>> from mechrepro.hydraulics import system_from_tables
    >>> sys = system_from_tables(pathlib.Path(mechrepro.__file__).parents[2] / "data" / "01-hydraulic-force-control")
    >>> s = control.tf("s")
    >>> specs = qft_specs({"tr_upper": 1 / (s + 1), "tr_lower": 1 / (s + 2), "delta2": s / (s + 15)},
    ...                   {"omega_1": [1.0], "omega_2": [1.0]}, delta1=1.3)
    >>> box = {"f_v": (100, 100, 3e4), "k_qu": (3.2e-5, 5.4e-5, 5.6e-5), "k_c": (6.4e-13, 6.4e-13, 7e-11),
    ...        "k_h": (2.2e6, 2.2e6, 4.1e6), "omega_nv": (879, 1099, 1319), "xi_v": (0.72, 0.9, 1.08)}
    >>> qft_problem(sys, box, specs).n_cases
    144
    """
    if not isinstance(system, HydraulicSystem):
        raise ValueError(f"system must be a hydraulics.HydraulicSystem, got {type(system).__name__}")
    if not isinstance(specs, QFTSpecs):
        raise ValueError(f"specs must be a QFTSpecs, got {type(specs).__name__}")
    box = dict(uncertainty)
    if k_h is not None:
        box["k_h"] = tuple(k_h)
    missing = [n for n in UNCERTAIN_PARAMETERS if n not in box]
    if missing:
        raise ValueError(f"uncertainty: no range for {', '.join(missing)}")
    ranges, nominal = {}, {}
    for name in UNCERTAIN_PARAMETERS:
        try:
            lo, nom, hi = (float(x) for x in box[name])
        except (TypeError, ValueError):
            raise ValueError(f"uncertainty[{name!r}] must be (low, nominal, high), got {box[name]!r}") from None
        if not (np.isfinite([lo, nom, hi]).all() and 0 < lo <= hi) or (name != "k_qu" and not lo <= nom <= hi):
            raise ValueError(f"uncertainty[{name!r}] needs 0 < low <= high and a finite nominal, got {box[name]!r}")
        ranges[name], nominal[name] = (lo, hi), nom
    from .. import qft

    pts = {"f_v": 3, "k_c": 3} if points is None else dict(points)
    axes = {n: (lo, hi, int(pts[n])) if pts.get(n, 2) != 2 else [lo, hi] for n, (lo, hi) in ranges.items()}
    plant = partial(uncertain_plant, base=system.linear_plant())
    return QFTProblem(plant=plant, params=qft.grid(**axes, log=tuple(log)), nominal=nominal, specs=specs)


def verification_table(checks: Mapping) -> pd.DataFrame:
    """One row per design: passed, number of stable closed loops, and the worst violation of each specification.

    Parameters
    ----------
    checks : mapping
        ``design name -> mechrepro.qft.Verification``.

    Returns
    -------
    pandas.DataFrame
        Columns ``passed``, ``stable plants`` and ``worst <spec>`` (dB for
        frequency-domain specifications, fraction of the step for the envelope; <= 0 met).

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> v = SimpleNamespace(passed=True, stable=np.array([True]), violations={"stability |T| (dB)": np.array([-1.0])})
    >>> verification_table({"a": v})["worst stability |T| (dB)"].tolist()
    [-1.0]
    """
    rows = {name: {"passed": bool(v.passed), "stable plants": int(np.sum(v.stable)),
                   **{f"worst {spec}": float(np.max(x)) for spec, x in v.violations.items()}}
            for name, v in checks.items()}
    return pd.DataFrame(rows).T


def worst_case(check, spec: str, cases: Mapping | None = None) -> dict:
    """The worst plant of one specification in a ``qft.verify`` result.

    Parameters
    ----------
    check : mechrepro.qft.Verification
        The verification.
    spec : str
        The start of the specification's name (``"stability"``, ``"sensitivity"``, ``"tracking"``, ``"step"``).
    cases : mapping, optional
        The template's parameter cases (``Templates.cases``), to name the worst plant's parameters.

    Returns
    -------
    dict
        ``violation`` (worst over the plants), ``plant`` (its index) and, with ``cases``, its parameters.

    Raises
    ------
    ValueError
        When no specification of ``check`` starts with ``spec``.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> v = SimpleNamespace(violations={"tracking |FT| (dB)": np.array([-1.0, 2.0])})
    >>> worst_case(v, "tracking", {"k_c": np.array([1e-12, 7e-11])})["k_c"]
    7e-11
    """
    keys = [k for k in check.violations if k.startswith(spec)]
    if not keys:
        raise ValueError(f"no specification starting with {spec!r}; checked: {', '.join(check.violations)}")
    values = np.asarray(check.violations[keys[0]], float)
    i = int(np.argmax(values))
    out = {"violation": float(values[i]), "plant": i}
    if cases is not None:
        out.update({k: float(np.asarray(v)[i]) for k, v in cases.items()})
    return out


def design_meets_specs(system: HydraulicSystem, uncertainty: Mapping[str, tuple], specs: QFTSpecs, *, controller,
                       prefilter=None, stiffness: str = "line") -> bool:
    """Whether a controller and prefilter meet Eqs. (31)-(33) on every plant of the set, at the design frequencies.

    The test a QFT design guarantees by construction (``mechrepro.qft.verify``
    at the design frequencies, closed-loop stability of every plant).

    Parameters
    ----------
    system : HydraulicSystem
        The plant (fixed inputs, and its stiffness range).
    uncertainty : mapping
        Table 2's box (see :func:`qft_problem`).
    specs : QFTSpecs
        The specifications.
    controller, prefilter : control.LTI
        ``G(s)`` [V/N] and ``F(s)`` [-].
    stiffness : {"line", "cylinder"}
        The stiffness range of the set: ``"line"``, Eqs. (24)-(23) with the
        system's line; ``"cylinder"``, the cylinder's mid-stroke stiffness alone
        (no line volume, one value).

    Returns
    -------
    bool
        True when every plant's closed loop is stable and meets the bounds at the design frequencies.

    Raises
    ------
    ValueError
        When ``stiffness`` is neither ``"line"`` nor ``"cylinder"``, ``"line"`` is asked of a system
        without a line volume, or :func:`qft_problem` rejects the inputs.

    References
    ----------
    Sec. 4, Eqs. (31)-(33) of Ledezma Perez et al. (2018).

    Examples
    --------
    Building and checking every template takes seconds; notebook 01 runs it. The choice of stiffness is
    checked first:

    >>> design_meets_specs(None, {}, None, controller=None, stiffness="spring")
    Traceback (most recent call last):
    ...
    ValueError: stiffness must be 'line' or 'cylinder', got 'spring'
    """
    from .. import qft

    lo, hi = _stiffness_bounds(system, stiffness)
    problem = qft_problem(system, uncertainty, specs, k_h=(lo, lo, hi))
    tpl = qft.templates(problem.plant, problem.params, specs.omega, nominal=problem.nominal)
    check = qft.verify(tpl.plants_tf, controller, prefilter, **specs.verify_options(dense=None))
    return bool(check.passed)


def design_record(controller, prefilter=None, *, note: str = "") -> dict:
    """A controller and prefilter as plain numbers, for a JSON file anyone can check the design with.

    Parameters
    ----------
    controller, prefilter : control.TransferFunction
        SISO ``G(s)`` [V/N] and ``F(s)`` [-].
    note : str
        What the design is.

    Returns
    -------
    dict
        ``G`` and ``F``: ``{"num": [...], "den": [...]}`` in descending powers of
        ``s`` with a monic denominator; ``note``.

    Examples
    --------
    >>> design_record(control.tf([2.0, 4.0], [2.0, 0.0]))["G"]
    {'num': [1.0, 2.0], 'den': [1.0, 0.0]}
    """

    def coefficients(sys):
        if not isinstance(sys, control.TransferFunction) or not sys.issiso():
            raise ValueError(f"expected a SISO control.TransferFunction, got {type(sys).__name__}")
        num, den = (np.ravel(c[0][0]).astype(float) for c in control.tfdata(sys))
        return {"num": [float(c / den[0]) for c in num], "den": [float(c / den[0]) for c in den]}

    out = {"G": coefficients(controller)}
    if prefilter is not None:
        out["F"] = coefficients(prefilter)
    out["note"] = str(note) + "; coefficients in descending powers of s, monic denominators"
    return out


def write_design_record(path, controller, prefilter=None, *, note: str = "") -> Path:
    """Write :func:`design_record` as JSON to ``path`` (creating its folder); returns the path.

    Parameters
    ----------
    path : str or os.PathLike
        The JSON file to write.
    controller, prefilter : control.TransferFunction
        SISO ``G(s)`` [V/N] and, optionally, ``F(s)`` [-].
    note : str
        What the design is.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    ValueError
        When ``controller`` or ``prefilter`` is not a SISO ``control.TransferFunction`` (:func:`design_record`).

    Examples
    --------
    >>> import tempfile
    >>> out = write_design_record(Path(tempfile.mkdtemp()) / "d" / "g.json", control.tf([1.0], [1.0, 0.0]))
    >>> out.name
    'g.json'
    """
    import json

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(design_record(controller, prefilter, note=note), indent=2) + "\n", encoding="utf-8")
    return path


def _stiffness_bounds(system: HydraulicSystem, stiffness: str) -> tuple[float, float]:
    """The plant set's K_H range [N/m]: Eqs. (23)-(24) with the line (``"line"``) or the cylinder alone."""
    if stiffness == "line":
        return system.stiffness_range()
    if stiffness == "cylinder":
        k = replace(system, line=None).stiffness()
        return k, k
    raise ValueError(f"stiffness must be 'line' or 'cylinder', got {stiffness!r}")


def _polynomial(sys) -> tuple[np.ndarray, np.ndarray]:
    """Numerator and denominator (descending powers of s) of a continuous SISO transfer function."""
    if not isinstance(sys, control.LTI) or not sys.issiso():
        raise ValueError(f"expected a SISO control system, got {type(sys).__name__}")
    num, den = (np.ravel(c[0][0]).astype(float) for c in control.tfdata(control.tf(sys)))
    return num, den


def _trimmed(p) -> np.ndarray:
    """The coefficients without leading zeros (``[0]`` if all are zero), as ``np.poly1d`` keeps them."""
    p = np.atleast_1d(np.asarray(p, float))
    p = p[np.argmax(p != 0):] if np.any(p != 0) else p[:0]
    return p if p.size else np.zeros(1)


def _polyadd(a, b) -> np.ndarray:
    """``np.polyadd`` of two coefficient arrays (descending powers): the shorter padded with leading zeros."""
    if a.size < b.size:
        a = np.concatenate([np.zeros(b.size - a.size), a])
    elif b.size < a.size:
        b = np.concatenate([np.zeros(a.size - b.size), b])
    return a + b


def design_margins(system: HydraulicSystem, uncertainty: Mapping[str, tuple], specs: QFTSpecs, *, controller,
                   prefilter=None, stiffness: str = "line", k_c_max: float | None = None, k_s: float | None = None,
                   tolerance: float = 0.0) -> dict:
    """How far a given design is from Eqs. (31)-(33) on the plant set, exactly at the design frequencies.

    What a QFT design guarantees by construction: the bounds hold at the
    frequencies it was designed on (Omega_1 for stability and tracking,
    Omega_2 for disturbance rejection) for every plant of the set, and every
    closed loop is stable. Eq. (16) is evaluated on the whole grid at once
    (:func:`open_loop_coefficients` per plant, polynomials at ``j omega``), and
    closed-loop stability from the roots of ``den_G D + num_G c0``: cheap
    enough to sweep the plant set the paper does not print.

    Parameters
    ----------
    system : HydraulicSystem
        The plant (fixed inputs, and its stiffness range).
    uncertainty : mapping
        The box (see :func:`qft_problem`; Table 2's is :func:`table2_box`).
    specs : QFTSpecs
        The specifications and design frequencies.
    controller, prefilter : control.LTI
        ``G(s)`` [V/N] and ``F(s)`` [-] (default 1).
    stiffness : {"line", "cylinder"}
        The set's stiffness range: Eqs. (24)-(23) with the system's line, or
        the cylinder's mid-stroke stiffness alone (one value).
    k_c_max : float, optional
        Upper end of the flow-pressure coefficient [m^3/(s Pa)] replacing the box's
        (the top of the plant set; it must not be below the box's lower end).
    k_s : float, optional
        Load stiffness [N/m] replacing the system's.
    tolerance : float
        Excess [dB] still counted as met (a verification tolerance), >= 0.

    Returns
    -------
    dict
        ``stability``, ``sensitivity``, ``tracking``: the worst excess over the
        plants and design frequencies [dB] (<= 0: met; tracking counts both
        limits of Eq. 33); ``worst`` [dB], their maximum; ``stable`` (bool:
        every closed loop); ``meets`` (bool: stable and ``worst <= tolerance``);
        ``k_c_worst_sensitivity`` [m^3/(s Pa)], the ``K_c`` of the worst plant of
        disturbance rejection.

    Raises
    ------
    ValueError
        When ``tolerance`` is negative, ``stiffness`` is neither ``"line"`` nor ``"cylinder"`` (or
        ``"line"`` is asked of a system without a line volume), ``k_s`` or ``k_c_max`` is not positive,
        ``k_c_max`` is below the box's lower end, a controller or prefilter is not a SISO system, or
        :func:`qft_problem` rejects the box.

    References
    ----------
    Sec. 4, Eqs. (16), (31)-(33) and Table 2 of Ledezma Perez et al. (2018).

    Examples
    --------
    A single plant of a proportional loop, against a direct python-control computation:

    >>> import pathlib, mechrepro
    >>> from mechrepro.hydraulics import system_from_tables
    >>> sys = system_from_tables(pathlib.Path(mechrepro.__file__).parents[2] / "data" / "01-hydraulic-force-control",
    ...                          line="pipe", k_s=2e7)
    >>> s = control.tf("s")
    >>> specs = qft_specs({"tr_upper": 1 / (s + 1), "tr_lower": 1 / (s + 2), "delta2": s / (s + 15)},
    ...                   {"omega_1": [1.0, 10.0], "omega_2": [1.0]}, delta1=1.3)
    >>> p = sys.linear_plant(k_h=sys.stiffness())
    >>> box = {n: (getattr(p, n),) * 3 for n in UNCERTAIN_PARAMETERS}
    >>> out = design_margins(sys, box, specs, controller=control.tf([1e-4], [1.0]), stiffness="cylinder")
    >>> L = open_loop_tf(replace(p, k_h=replace(sys, line=None).stiffness()))[0] * 1e-4
    >>> t = abs(complex(control.evalfr(control.feedback(L, 1), 10j)))
    >>> bool(abs(out["stability"] - max(20 * np.log10(t), 20 * np.log10(abs(complex(
    ...     control.evalfr(control.feedback(L, 1), 1j))))) + 20 * np.log10(1.3)) < 1e-9), out["stable"]
    (True, True)
    """
    tolerance = float(nonnegative("tolerance", tolerance))
    lo, hi = _stiffness_bounds(system, stiffness)
    if k_s is not None:
        system = replace(system, k_s=float(positive("k_s", k_s)))
    box = dict(uncertainty)
    if k_c_max is not None:
        k_lo, k_nom, _ = box["k_c"]
        k_top = float(positive("k_c_max", k_c_max))
        if k_top < k_lo:
            raise ValueError(f"k_c_max={k_c_max!r} is below the box's lower end {k_lo!r}")
        box["k_c"] = (k_lo, min(k_nom, k_top), k_top)
    problem = qft_problem(system, box, specs, k_h=(lo, lo, hi))
    base = system.linear_plant()
    grid = {k: np.asarray(v, float) for k, v in problem.params.items()}
    coef = open_loop_coefficients(replace(base, **{k: float(v[0]) for k, v in grid.items()}), **grid)
    den = np.stack(np.broadcast_arrays(*coef.a[::-1]), axis=1)  # descending powers, one plant per row
    c0 = np.broadcast_to(np.asarray(coef.c0, float), den.shape[:1])
    num_g, den_g = _polynomial(controller)
    num_f, den_f = _polynomial(prefilter) if prefilter is not None else (np.ones(1), np.ones(1))

    def at(poly, w):  # rows of polynomials (descending powers) at j w: np.polyval's Horner steps, all rows at once
        jw = 1j * np.asarray(w, float)
        if poly.ndim != 2:
            return np.polyval(poly, jw)
        y = np.zeros((poly.shape[0], jw.size), complex)
        for k in range(poly.shape[1]):
            y = y * jw + poly[:, k:k + 1]
        return y

    def loop(w):
        return c0[:, None] / at(den, w) * (at(num_g, w) / at(den_g, w))[None, :]

    def db(x):
        return 20.0 * np.log10(np.abs(x))

    def weight(sys, w):
        n, d = _polynomial(sys)
        return at(n, w) / at(d, w)

    w1, w2 = specs.omega, specs.omega_disturbance
    L1, L2 = loop(w1), loop(w2)
    t = L1 / (1.0 + L1)
    ft = t * (at(num_f, w1) / at(den_f, w1))[None, :]
    up, low = db(weight(specs.upper, w1)), db(weight(specs.lower, w1))
    sens = db(1.0 / (1.0 + L2)) - db(weight(specs.delta2, w2))[None, :]
    out = {"stability": float(np.max(db(t) - 20.0 * np.log10(specs.delta1))), "sensitivity": float(np.max(sens)),
           "tracking": float(np.max(np.maximum(db(ft) - up[None, :], low[None, :] - db(ft))))}
    # closed-loop characteristic polynomials den_G D + num_G c0, all plants at once (companion matrices)
    # np.polyadd(np.polymul(den_g, d), np.polymul(num_g, [c])) without np.poly1d: its leading zeros trimmed here
    ng, dg = _trimmed(num_g), _trimmed(den_g)
    char = np.array([_polyadd(np.convolve(dg, d if d[0] != 0 else _trimmed(d)), np.convolve(ng, [c if c != 0 else 0.0]))
                     for d, c in zip(den, c0, strict=True)])
    char = char / char[:, :1]
    n = char.shape[1] - 1
    companion = np.zeros((len(char), n, n))
    companion[:, 0, :] = -char[:, 1:]
    companion[:, np.arange(1, n), np.arange(n - 1)] = 1.0
    stable = bool(np.all(np.linalg.eigvals(companion).real < 0))
    worst = max(out.values())
    return {**out, "worst": worst, "stable": stable, "meets": bool(stable and worst <= tolerance),
            "k_c_worst_sensitivity": float(grid["k_c"][int(np.argmax(np.max(sens, axis=1)))])}


def tracking_limits(transfer_functions: Mapping, *, overshoot_max: float, readings=("step", "figures"),
                    t=None) -> dict:
    """The time-domain content of the tracking limits of Eqs. (29)-(30), as printed and as their second-order parts.

    Sec. 4 converts time-domain limits (settling times, overshoot) into the
    second-order models of Eqs. (29)-(30) and then adds a zero and a pole that
    "relax the requirements ... without affecting the responses in the time
    domain". This measures both forms (:func:`mechrepro.signal.step_info_table`,
    1 % band) and how much the added zero and pole change them.

    Parameters
    ----------
    transfer_functions : mapping
        Holds ``tr_upper``, ``tr_lower`` (as printed) and ``tr_upper_2nd``, ``tr_lower_2nd``
        (their second-order parts), as :func:`read_transfer_functions` returns them.
    overshoot_max : float
        The upper limit's "maximum overshoot" [%], a bound.
    readings : (str, str)
        Names of the two measures of "affecting the responses": the largest difference
        of the step responses (fraction of the step), and the relative change of the
        figures the specifications state (:func:`mechrepro.signal.step_figure_changes`).
    t : array_like, optional
        Times of the step responses [s] (default 0 to 1 s, 5001 points).

    Returns
    -------
    dict
        ``info``: the step-info table; ``upper_settling``, ``lower_settling`` [s] and
        ``upper_overshoot_within`` (bool: at most ``overshoot_max``), each ``{"as printed": ...,
        "its second-order part": ...}``; ``lower_no_overshoot`` (bool); ``relax``: ``reading ->
        values`` (for :func:`mechrepro.sweep.within_threshold_of`); ``zeta_upper`` [-], the damping
        of the upper limit's second-order part (NaN if it is not of second order), and
        ``zeta_for_overshoot`` [-], the damping whose overshoot is ``overshoot_max``; ``summary``: the numbers
        flat, for quoting: ``<limit>_Overshoot`` [%] and ``<limit>_SettlingTime`` [s] of each limit,
        ``relax_step_upper``/``_lower`` (largest step difference [% of the step]), ``relax_os_upper``,
        ``relax_ts_upper``, ``relax_os_lower``, ``relax_ts_lower`` (relative changes of the stated figures [%])
        and the two damping ratios.

    Raises
    ------
    ValueError
        When a transfer function is missing, ``readings`` does not name two measures, or
        ``overshoot_max`` is negative.

    References
    ----------
    Sec. 4, Eqs. (29)-(30) of Ledezma Perez et al. (2018).

    Examples
    --------
    >>> s = control.tf("s")
    >>> lim = tracking_limits({"tr_upper": 1 / (0.1 * s + 1), "tr_upper_2nd": 1 / (0.1 * s + 1),
    ...                        "tr_lower": 1 / (0.2 * s + 1), "tr_lower_2nd": 1 / (0.2 * s + 1)}, overshoot_max=1.0)
    >>> lim["upper_overshoot_within"]["as printed"], max(lim["relax"]["step"]), round(lim["zeta_for_overshoot"], 3)
    (True, 0.0, 0.826)
    """
    from ..signal.steps import max_step_difference, step_figure_changes, step_info_table

    names = ("tr_upper", "tr_lower", "tr_upper_2nd", "tr_lower_2nd")
    missing = [n for n in names if n not in transfer_functions]
    if missing:
        raise ValueError(f"transfer_functions: no {', '.join(missing)}")
    if len(readings) != 2:
        raise ValueError(f"readings must name the two measures, got {readings!r}")
    overshoot_max = float(nonnegative("overshoot_max", overshoot_max))
    t = np.linspace(0.0, 1.0, 5001) if t is None else np.asarray(t, float)
    tf = transfer_functions
    info = step_info_table({n: tf[n] for n in names}, t=t, threshold=0.01)

    def both(column, f=float):
        return {"as printed": f(info.loc[f"tr_{column[0]}", column[1]]),
                "its second-order part": f(info.loc[f"tr_{column[0]}_2nd", column[1]])}

    den = np.ravel(control.tfdata(tf["tr_upper_2nd"])[1][0][0])
    log_os = math.log(overshoot_max / 100.0) if overshoot_max > 0 else -math.inf
    relax = {readings[0]: [max_step_difference(tf[f"tr_{n}_2nd"], tf[f"tr_{n}"], t) for n in ("upper", "lower")],
             readings[1]: [x for n in ("upper", "lower")
                           for x in step_figure_changes(info, f"tr_{n}_2nd", f"tr_{n}").values()]}
    zeta = {"zeta_upper": float(den[1] / (2 * math.sqrt(den[2] * den[0]))) if den.size == 3 else math.nan,
            "zeta_for_overshoot": -log_os / math.hypot(math.pi, log_os) if math.isfinite(log_os) else 1.0}
    summary = {f"{row}_{col}": float(info.loc[row, col]) for row in info.index for col in ("Overshoot", "SettlingTime")}
    summary |= {f"relax_step_{n}": 100.0 * v for n, v in zip(("upper", "lower"), relax[readings[0]], strict=True)}
    summary |= {f"relax_{k}": 100.0 * v for k, v in zip(("os_upper", "ts_upper", "os_lower", "ts_lower"),
                                                         relax[readings[1]], strict=True)}
    return {"info": info, "upper_settling": both(("upper", "SettlingTime")),
            "lower_settling": both(("lower", "SettlingTime")),
            "upper_overshoot_within": both(("upper", "Overshoot"), lambda x: bool(x <= overshoot_max)),
            "lower_no_overshoot": bool(info.loc["tr_lower", "Overshoot"] < 1e-9),
            "relax": relax, **zeta, "summary": summary | zeta}


def prefilter_settling(prefilter, settling_time: float, *, threshold: float = 0.01) -> dict:
    """How fast a prefilter lets a tracking response ``F T`` settle: its own step and its slow pole.

    The step of ``F T`` carries the mode of ``F``'s slowest pole ``p`` with the
    amplitude ``r T(p)``, ``r`` the residue of ``F(s)/s`` there. It fits inside the
    settling band at ``settling_time`` only if ``|T(p)| <= threshold exp(-p t) / |r|``:
    a ``T`` that nearly vanishes at ``p`` (a controller zero cancelling the
    prefilter's pole). Used for Eq. (35) against the 0.20 s of Sec. 5.

    Parameters
    ----------
    prefilter : control.TransferFunction
        A stable prefilter ``F(s)`` of unit DC gain with real, distinct poles.
    settling_time : float
        The settling time to test [s].
    threshold : float
        Settling band, a fraction of the step (0.01: 1 %).

    Returns
    -------
    dict
        ``settling_time`` (``F``'s own step, [s]), ``slow_pole`` and ``fast_pole`` [1/s], ``residue``
        (of ``F(s)/s`` at it), ``t_bound`` (the largest ``|T(p)|`` the settling time
        allows, ignoring the other modes) and ``within`` (``F``'s own step settles by
        ``settling_time``).

    Raises
    ------
    ValueError
        When ``prefilter`` is not a stable SISO transfer function with real, distinct poles,
        or ``settling_time`` or ``threshold`` is not positive.

    Examples
    --------
    >>> s = control.tf("s")
    >>> r = prefilter_settling(6 / ((s + 2) * (s + 3)), 1.0)
    >>> round(r["slow_pole"], 6), round(r["residue"], 6), r["within"]
    (-2.0, -3.0, False)
    """
    from ..signal.steps import step_info_table

    if not isinstance(prefilter, control.TransferFunction) or prefilter.ninputs != 1 or prefilter.noutputs != 1:
        raise ValueError("prefilter must be a SISO control.TransferFunction")
    t_s = float(positive("settling_time", settling_time))
    band = float(positive("threshold", threshold))
    poles = np.asarray(prefilter.poles())
    if poles.size == 0 or np.any(np.abs(poles.imag) > 1e-9) or np.any(poles.real >= 0) or \
            np.unique(np.round(poles.real, 9)).size != poles.size:
        raise ValueError(f"prefilter must have real, distinct, stable poles, got {poles}")
    p = float(poles.real.max())
    num, den = (np.ravel(x) for x in control.tfdata(prefilter))
    residue = float(np.polyval(num, p) / (p * np.polyval(np.polyder(den), p)))  # of F(s)/s at the simple pole p
    horizon = np.linspace(0.0, 20.0 / abs(p), 20001)
    ts_f = float(step_info_table({"F": prefilter}, t=horizon, threshold=band).loc["F", "SettlingTime"])
    return {"settling_time": ts_f, "slow_pole": p, "fast_pole": float(poles.real.min()), "residue": residue,
            "t_bound": band * math.exp(-p * t_s) / abs(residue), "within": bool(ts_f <= t_s)}
